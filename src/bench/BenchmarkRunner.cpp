#include "wmrnav/bench/BenchmarkRunner.h"

#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/ControllerRegistry.h"
#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/JsonWriter.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/ompl/PlannerRegistry.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/SmoothedPlanner.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace wmrnav {

std::string sanitizeFileName(const std::string& s) {
  std::string out;
  for (char c : s)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return out;
}

namespace {

// Numbers in OMPL log properties and the tracking CSV ("null" when not finite, as in the JSON).
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string poseText(const Pose2& p) {
  return "[" + num(p.x) + "," + num(p.y) + "," + num(p.yaw) + "]";
}

void writePose(JsonWriter& w, const Pose2& p) { w.numbers({p.x, p.y, p.yaw}); }
void writePolygon(JsonWriter& w, const Polygon& poly) {
  w.beginArray();
  for (std::size_t i = 0; i < poly.size(); ++i) w.numbers({poly[i].x(), poly[i].y()});
  w.endArray();
}

void writeScene(JsonWriter& w, const Scene& s) {
  const auto& b = s.bounds;
  w.beginObject().key("bounds").numbers({b.xmin, b.ymin, b.xmax, b.ymax}).key("footprint");
  writePolygon(w, s.robot.footprint);
  w.key("obstacles").beginArray();
  for (const auto& o : s.obstacles) writePolygon(w, o);
  w.endArray();
  if (s.hasGrid()) {
    // Run lengths of blocked/free cells, row-major from cell (0, 0), starting with free.
    const auto& g = *s.grid;
    w.key("grid")
        .beginObject()
        .field("width", g.width())
        .field("height", g.height())
        .field("resolution", g.resolution())
        .key("origin")
        .numbers({g.origin().x(), g.origin().y()})
        .key("runs")
        .beginArray();
    bool cur = false;
    std::int64_t run = 0;
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x) {
        const bool blk = g.blocked(x, y);
        if (blk != cur) {
          w.value(run);
          run = 0;
          cur = blk;
        }
        ++run;
      }
    w.value(run).endArray().endObject();
  }
  w.endObject();
}

std::string fmtClock(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", t / 60, t % 60);
  return buf;
}

struct Progress {
  bool enabled = true, tty = false;
  std::size_t total = 0, done = 0;
  // ETA per planner config: an anytime planner uses its whole time limit, A* a few ms of it, so
  // one pooled rate is far off. Each config's remaining budget is scaled by the fraction of the
  // limit its finished runs used (1 until one has finished: an upper bound).
  std::map<std::string, double> remaining, usedFraction;
  std::map<std::string, unsigned> finished;
  std::string lastPlanner;
  double lastBudget = 0.0;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now(), lastStart = t0;

  double fraction(const std::string& planner) const {
    const auto it = finished.find(planner);
    return it == finished.end() || it->second == 0 ? 1.0 : usedFraction.at(planner) / it->second;
  }
  void show(const std::string& exp, const std::string& planner, unsigned run, unsigned runs,
            double budget) {
    const auto now = std::chrono::steady_clock::now();
    if (!lastPlanner.empty() && lastBudget > 0) {
      usedFraction[lastPlanner] +=
          std::chrono::duration<double>(now - lastStart).count() / lastBudget;
      ++finished[lastPlanner];
    }
    lastPlanner = planner;
    lastBudget = budget;
    lastStart = now;
    remaining[planner] -= budget;
    if (!enabled) return;
    ++done;
    const double el = std::chrono::duration<double>(now - t0).count();
    double eta = fraction(planner) * budget;
    for (const auto& [name, left] : remaining) eta += std::max(0.0, left) * fraction(name);
    std::ostringstream line;
    line << "[" << done << "/" << total << "] " << exp << " | " << planner << " run " << run << "/"
         << runs << " | elapsed " << fmtClock(el) << " ETA " << fmtClock(eta);
    if (tty)
      std::cerr << "\r\033[K" << line.str() << std::flush;
    else if (run == 1)
      std::cerr << line.str() << "\n";  // one line per planner when logging to a file
  }
  void finish() {
    if (enabled && tty) std::cerr << "\n";
  }
};

// Debian's OMPL 1.5.2 defines OMPL_VERSION as "", so the log's first line reads "OMPL version "
// and ompl_benchmark_statistics stores the version as "OMPL version". Put the number in.
std::string fixVersionLine(std::string text) {
  const std::string bad = "OMPL version \n";
  if (text.compare(0, bad.size(), bad) != 0) return text;
  text.replace(0, bad.size(),
               "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                   std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) +
                   "\n");
  return text;
}

struct BestPath {
  bool have = false, exact = false, collides = true;
  double length = INFINITY;
  unsigned run = 0;
  std::vector<Pose2> path;
  unsigned solved = 0, runs = 0;
};

// Better = exact before approximate, collision-free before colliding, then shorter.
bool better(bool exact, bool collides, double length, const BestPath& b) {
  if (!b.have) return true;
  if (exact != b.exact) return exact;
  if (collides != b.collides) return !collides;
  return length < b.length;
}

}  // namespace

BenchmarkRunResult runBenchmark(const BenchmarkConfig& config, const BenchmarkRunOptions& opt) {
  const auto tasks =
      shardTasks(benchmarkTasks(config), opt.shardIndex, opt.shardCount);  // validates the shard
  const unsigned runs = opt.runsOverride ? opt.runsOverride : config.runs;
  BenchmarkRunResult result;
  std::error_code ec;
  fs::create_directories(opt.outDir, ec);
  if (!fs::is_directory(opt.outDir))
    throw Error("bench: cannot create output folder '" + opt.outDir + "'");
  const std::string shardTag = opt.shardCount > 1 ? ".shard-" + std::to_string(opt.shardIndex) +
                                                        "-of-" + std::to_string(opt.shardCount)
                                                  : "";
  auto& registry = PlannerRegistry::instance();

  // Group the shard's tasks by experiment (scene, query, time limit), keeping order.
  std::vector<std::pair<std::array<std::size_t, 3>, std::vector<std::size_t>>> groups;
  for (const auto& t : tasks) {
    const std::array<std::size_t, 3> key{t.scene, t.query, t.timeLimit};
    if (groups.empty() || groups.back().first != key) groups.push_back({key, {}});
    groups.back().second.push_back(t.planner);
  }

  Progress progress;
  progress.enabled = opt.progress;
  progress.tty = ::isatty(STDERR_FILENO) != 0;
  progress.total = tasks.size() * runs;
  for (const auto& t : tasks)
    progress.remaining[config.planners[t.planner].name] += config.timeLimits[t.timeLimit] * runs;

  std::map<std::size_t, std::shared_ptr<const CollisionWorld>> worlds;
  std::map<std::size_t, std::shared_ptr<const Scene>> scenes;
  std::ostringstream expJson;  // the experiments array, written after the scenes it refers to
  JsonWriter ew(expJson, 0);
  ew.beginArray();

  for (const auto& [key, plannerIdx] : groups) {
    const auto& sc = config.scenes[key[0]];
    const auto& q = sc.queries[key[1]];
    const double tl = config.timeLimits[key[2]];
    if (!worlds.count(key[0])) {
      scenes[key[0]] = std::make_shared<const Scene>(sc.scene);
      worlds[key[0]] = std::make_shared<const CollisionWorld>(sc.scene);
    }
    auto scene = std::make_shared<Scene>(sc.scene);
    scene->start = q.start;
    scene->goal = q.goal;
    const auto world = worlds[key[0]];
    SimpleSetupOptions so;
    so.realVector = sc.realVector;
    so.goalThreshold = sc.goalThreshold;
    auto ss = makeSimpleSetup(scene, so, world);
    const auto si = ss->getSpaceInformation();

    char tlbuf[32];
    std::snprintf(tlbuf, sizeof tlbuf, "%g", tl);
    const std::string expName = sc.name + "/" + q.label + "/" + tlbuf + "s";
    ot::Benchmark bench(*ss, expName);
    bench.addExperimentParameter("scene", "VARCHAR(256)", sc.name);
    bench.addExperimentParameter("scene_file", "VARCHAR(1024)", sc.file);
    bench.addExperimentParameter("query", "VARCHAR(256)", q.label);
    bench.addExperimentParameter("query_index", "INTEGER", std::to_string(key[1]));
    bench.addExperimentParameter("start", "VARCHAR(128)", poseText(q.start));
    bench.addExperimentParameter("goal", "VARCHAR(128)", poseText(q.goal));

    std::vector<std::string> names;
    for (std::size_t pi : plannerIdx) {
      const auto& pc = config.planners[pi];
      ob::PlannerPtr p;
      try {
        p = registry.create(pc.type, si, pc.params);
      } catch (const InvalidArgument& e) {
        throw InvalidArgument(config.sourcePath + ": planner_configs." + pc.name + ": " + e.what());
      }
      p->setName(pc.name);
      // OMPL's BIT*/ABIT* rename themselves in setup() when k-nearest and named "BITstar" /
      // "ABITstar" (to "kBITstar" / "kABITstar"); the log must carry the config name. Checked
      // by name: calling setup() here before Benchmark does corrupts BIT*'s state.
      {
        std::string knn;
        if ((pc.name == "BITstar" || pc.name == "ABITstar") &&
            p->params().hasParam("use_k_nearest") && p->params().getParam("use_k_nearest", knn) &&
            knn == "1")
          throw InvalidArgument(config.sourcePath + ": planner_configs." + pc.name +
                                ": OMPL renames a k-nearest " + pc.name + " to 'k" + pc.name +
                                "' during setup; choose another config name");
      }
      bench.addPlanner(p);
      names.push_back(pc.name);
    }

    std::map<std::string, BestPath> best;
    unsigned runNo = 0;
    std::string current;
    bench.setPlannerSwitchEvent([&](const ob::PlannerPtr&) { runNo = 0; });
    bench.setPreRunEvent(
        [&](const ob::PlannerPtr& p) { progress.show(expName, p->getName(), ++runNo, runs, tl); });
    bench.setPostRunEvent([&](const ob::PlannerPtr& p, ot::Benchmark::RunProperties& run) {
      auto& b = best[p->getName()];
      ++b.runs;
      const auto pdef = p->getProblemDefinition();
      const auto* smoothed = dynamic_cast<const SmoothedPlanner*>(p.get());
      run["smoothing time REAL"] = num(smoothed ? smoothed->lastPostProcessTime() : 0.0);
      // The clearance the B-spline kept (BSplineSmootherOptions::keepClearance), 0 without.
      run["smoothing clearance margin REAL"] = num(
          smoothed && smoothed->lastPostProcessApplied() ? smoothed->lastClearanceMargin() : 0.0);
      if (!pdef || !pdef->hasSolution()) return;
      const auto* geo = dynamic_cast<const og::PathGeometric*>(pdef->getSolutionPath().get());
      if (!geo || geo->getStateCount() == 0) return;
      const std::vector<Pose2> poses = pathToPoses(*geo);
      PathMetrics m;
      try {
        m = computePathMetrics(poses, world.get());
      } catch (const Error&) {
        return;  // non-finite states: leave the metrics empty (NULL in the database)
      }
      bool collides = m.collides;
      for (std::size_t i = 0; !collides && i + 1 < poses.size(); ++i)
        collides = world->motionInCollision(poses[i], poses[i + 1]);
      if (poses.size() == 1) collides = collides || !world->isValid(poses[0]);
      run["path length REAL"] = num(m.length);
      run["max curvature REAL"] = num(m.maxCurvature);
      run["normalized curvature REAL"] = num(m.normalizedCurvature);
      run["aol REAL"] = num(m.aol);
      run["cusps INTEGER"] = std::to_string(m.cusps);
      run["min clearance REAL"] = num(m.minClearance);
      run["mean clearance REAL"] = num(m.meanClearance);
      run["median clearance REAL"] = num(m.medianClearance);
      run["footprint collision BOOLEAN"] = collides ? "1" : "0";
      run["path states INTEGER"] = std::to_string(geo->getStateCount());
      const bool exact = pdef->hasExactSolution();
      if (exact && !collides) ++b.solved;
      if (better(exact, collides, m.length, b)) {
        b.have = true;
        b.exact = exact;
        b.collides = collides;
        b.length = m.length;
        b.run = b.runs;
        b.path = poses;
      }
    });

    ot::Benchmark::Request req(tl, config.memoryLimit, runs, 0.1, /*displayProgress=*/false,
                               /*saveConsoleOutput=*/false, /*simplify=*/false);
    bench.benchmark(req);
    const std::string log =
        (fs::path(opt.outDir) /
         (sanitizeFileName(config.name + "." + sc.name + "." + q.label + "." + tlbuf + "s") +
          shardTag + ".log"))
            .string();
    // Written to a temporary and renamed when complete: a sweep killed (or a disk full) half-way
    // keeps the logs of its completed experiments and leaves no partial log.
    {
      std::ostringstream text;
      if (!bench.saveResultsToStream(text)) throw Error("bench: cannot write '" + log + "'");
      AtomicOutputFile f(log);
      f.stream() << fixVersionLine(text.str());
      f.commit();
    }
    result.logFiles.push_back(log);
    result.tasks += plannerIdx.size();
    result.runs += plannerIdx.size() * runs;

    ew.beginObject()
        .field("name", expName)
        .field("scene", sc.name)
        .field("scene_file", sc.file)
        .field("query", q.label)
        .field("query_index", static_cast<std::uint64_t>(key[1]))
        .field("time_limit", tl)
        .key("start");
    writePose(ew, q.start);
    ew.key("goal");
    writePose(ew, q.goal);
    ew.field("log", fs::path(log).filename().string()).key("planners").beginObject();
    for (const auto& n : names) {
      const auto& b = best[n];
      ew.key(n)
          .beginObject()
          .field("type", config.planners[plannerIdx[&n - &names[0]]].type)
          .field("runs", b.runs)
          .field("solved", b.solved);
      if (b.have) {
        ew.field("best_run", b.run)
            .field("exact", b.exact)
            .field("collides", b.collides)
            .field("length", b.length)
            .key("path")
            .beginArray();
        for (const auto& p : b.path) writePose(ew, p);
        ew.endArray();
      }
      ew.endObject();
    }
    ew.endObject().endObject();
  }
  progress.finish();

  result.pathsFile =
      (fs::path(opt.outDir) / (sanitizeFileName(config.name) + shardTag + ".paths.json")).string();
  ew.endArray();
  AtomicOutputFile jsFile(result.pathsFile);
  auto& js = jsFile.stream();
  JsonWriter w(js, 0);
  w.beginObject()
      .field("format", "wmrnav-bench-paths/1")
      .field("config", config.name)
      .key("shard")
      .beginArray()
      .value(static_cast<std::int64_t>(opt.shardIndex))
      .value(static_cast<std::int64_t>(opt.shardCount))
      .endArray()
      .key("scenes")
      .beginObject();
  for (const auto& [idx, sceneInfo] : scenes) {
    w.key(config.scenes[idx].name);
    writeScene(w, *sceneInfo);
  }
  w.endObject().key("experiments").raw(expJson.str()).endObject();
  js << "\n";
  jsFile.commit();  // throws "error writing ..." (disk full), leaving no partial sidecar
  return result;
}

TrackingRunResult runTrackingBenchmark(const BenchmarkConfig& config, const std::string& outDir,
                                       bool progress) {
  const auto& tc = config.tracking;
  if (!tc.enabled) throw InvalidArgument(config.sourcePath + ": no tracking: section");
  auto& controllers = ControllerRegistry::instance();
  for (const auto& c : tc.controllers)
    (void)controllers.create(c, RobotDescription{});  // unknown names throw, listing the known
  const auto pc =
      std::find_if(config.planners.begin(), config.planners.end(),
                   [&](const BenchmarkPlannerConfig& p) { return p.name == tc.pathPlanner; });
  if (pc == config.planners.end())
    throw InvalidArgument("tracking.path_planner '" + tc.pathPlanner +
                          "' is not a selected planner");
  std::error_code ec;
  fs::create_directories(outDir, ec);
  TrackingRunResult res;
  res.csvFile = (fs::path(outDir) / (sanitizeFileName(config.name) + ".tracking.csv")).string();
  res.tracesFile = (fs::path(outDir) / (sanitizeFileName(config.name) + ".tracking.json")).string();
  AtomicOutputFile csvFile(res.csvFile);  // renamed into place when the sweep completes
  auto& csv = csvFile.stream();
  csv << "scene,query,controller,run,success,goal_reached,collided,timed_out,time_to_goal,"
         "rms_cross_track,max_cross_track,rms_heading_error,control_effort,executed_length,"
         "reference_length,final_position_error,wall_time,failure\n";
  std::ostringstream js;  // written whole (AtomicOutputFile) when the sweep completes
  JsonWriter w(js, 0);
  w.beginObject()
      .field("format", "wmrnav-tracking/1")
      .field("config", config.name)
      .field("path_planner", tc.pathPlanner)
      .key("scenes")
      .beginObject();
  for (const auto& sc : config.scenes) {
    w.key(sc.name);
    writeScene(w, sc.scene);
  }
  w.endObject().key("experiments").beginArray();
  for (const auto& sc : config.scenes) {
    const auto world = std::make_shared<const CollisionWorld>(sc.scene);
    for (std::size_t qi = 0; qi < sc.queries.size(); ++qi) {
      const auto& q = sc.queries[qi];
      ++res.queries;
      auto scene = std::make_shared<Scene>(sc.scene);
      scene->start = q.start;
      scene->goal = q.goal;
      std::shared_ptr<const CollisionWorld> planWorld = world;
      if (tc.planInflation > 0 && !scene->robot.footprint.empty()) {
        std::vector<Polygon::Point> grown;
        for (const auto& v : scene->robot.footprint.vertices())
          grown.push_back(v.norm() > 0 ? Eigen::Vector2d(v * (1.0 + tc.planInflation / v.norm()))
                                       : v);
        scene->robot.footprint = Polygon(grown);
        planWorld = std::make_shared<const CollisionWorld>(*scene);
      }
      SimpleSetupOptions so;
      so.realVector = sc.realVector;
      so.goalThreshold = sc.goalThreshold;
      auto ss = makeSimpleSetup(scene, so, planWorld);
      ss->setPlanner(
          PlannerRegistry::instance().create(pc->type, ss->getSpaceInformation(), pc->params));
      const bool planned = ss->solve(tc.planTime) == ob::PlannerStatus::EXACT_SOLUTION;
      if (progress)
        std::cerr << "track: " << sc.name << " " << q.label << " path by " << pc->name << ": "
                  << (planned ? "found" : "NOT FOUND") << "\n";
      if (!planned) {
        ++res.failedPlans;
        continue;
      }
      const std::vector<Pose2> ref = pathToPoses(ss->getSolutionPath());
      const ReferencePath path(ref);
      w.beginObject().field("scene", sc.name).field("query", q.label).key("start");
      writePose(w, q.start);
      w.key("goal");
      writePose(w, q.goal);
      w.key("reference").beginArray();
      for (const auto& p : ref) writePose(w, p);
      w.endArray().key("traces").beginObject();
      for (std::size_t ci = 0; ci < tc.controllers.size(); ++ci) {
        const std::string& cname = tc.controllers[ci];
        auto ctrl = controllers.create(cname, sc.scene.robot);
        for (unsigned run = 0; run < tc.runs; ++run) {
          SimOptions opt;
          opt.disturbances.seed = run + 1;
          opt.disturbances.wheelSpeedNoise = tc.wheelSpeedNoise;
          opt.disturbances.initialOffset = tc.initialOffset;
          opt.recordTrace = run == 0;
          const auto t0 = std::chrono::steady_clock::now();
          const SimResult r = simulateTrace(path, *ctrl, opt, world.get());
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const auto& m = r.metrics;
          csv << sc.name << "," << q.label << "," << cname << "," << run << "," << m.success << ","
              << m.goalReached << "," << m.collided << "," << m.timedOut << "," << num(m.timeToGoal)
              << "," << num(m.rmsCrossTrack) << "," << num(m.maxCrossTrack) << ","
              << num(m.rmsHeadingError) << "," << num(m.controlEffort) << "," << num(m.pathLength)
              << "," << num(path.length()) << "," << num(m.finalPositionError) << "," << num(wall)
              << "," << failureReason(m) << "\n";
          ++res.runs;
          if (run == 0) {
            w.key(cname).beginObject().field("success", m.success).key("trace").beginArray();
            // Every 5th sample (10 Hz at the default 50 Hz) keeps the file small.
            for (std::size_t i = 0; i < r.trace.size(); i += 5)
              w.numbers({r.trace[i].pose.x, r.trace[i].pose.y});
            w.numbers({r.finalPose.x, r.finalPose.y}).endArray().endObject();
          }
        }
        if (progress) std::cerr << "track:   " << cname << ": " << tc.runs << " runs\n";
      }
      w.endObject().endObject();
    }
  }
  w.endArray().endObject();
  js << "\n";
  AtomicOutputFile traces(res.tracesFile);
  traces.stream() << js.str();
  traces.commit();
  csvFile.commit();
  return res;
}

}  // namespace wmrnav
