#include "wmrnav/ompl/BenchmarkRunner.h"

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
#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/ompl/ControllerRegistry.h"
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

// ---- minimal JSON output ------------------------------------------------------------------
std::string jnum(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string jstr(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      o += '\\', o += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else
      o += c;
  }
  return o + "\"";
}
std::string jpose(const Pose2& p) {
  return "[" + jnum(p.x) + "," + jnum(p.y) + "," + jnum(p.yaw) + "]";
}
std::string jpoly(const Polygon& poly) {
  std::string o = "[";
  for (std::size_t i = 0; i < poly.size(); ++i)
    o += (i ? "," : "") + std::string("[") + jnum(poly[i].x()) + "," + jnum(poly[i].y()) + "]";
  return o + "]";
}

std::string sceneJson(const Scene& s) {
  std::ostringstream o;
  const auto& b = s.bounds;
  o << "{\"bounds\":[" << jnum(b.xmin) << "," << jnum(b.ymin) << "," << jnum(b.xmax) << ","
    << jnum(b.ymax) << "],\"footprint\":" << jpoly(s.robot.footprint) << ",\"obstacles\":[";
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) o << (i ? "," : "") << jpoly(s.obstacles[i]);
  o << "]";
  if (s.hasGrid()) {
    // Run lengths of blocked/free cells, row-major from cell (0, 0), starting with free.
    const auto& g = *s.grid;
    o << ",\"grid\":{\"width\":" << g.width() << ",\"height\":" << g.height()
      << ",\"resolution\":" << jnum(g.resolution()) << ",\"origin\":[" << jnum(g.origin().x())
      << "," << jnum(g.origin().y()) << "],\"runs\":[";
    bool cur = false, first = true;
    long run = 0;
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x) {
        const bool blk = g.blocked(x, y);
        if (blk != cur) {
          o << (first ? "" : ",") << run;
          first = false;
          run = 0;
          cur = blk;
        }
        ++run;
      }
    o << (first ? "" : ",") << run << "]}";
  }
  o << "}";
  return o.str();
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

// Why a tracking run failed, for the CSV's `failure` column (empty on success); the checks in
// the order the simulator ends a run. "final error": stopped, but off the goal by more than the
// tolerance (see final_position_error).
const char* trackingFailure(const TrackingMetrics& m) {
  if (m.success) return "";
  if (m.collided) return "collision";
  if (m.leftBounds) return "left bounds";
  if (m.timedOut) return "time-out";
  return "final error";
}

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
  std::ostringstream expJson;
  bool firstExp = true;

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
    bench.addExperimentParameter("start", "VARCHAR(128)", jpose(q.start));
    bench.addExperimentParameter("goal", "VARCHAR(128)", jpose(q.goal));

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
      run["smoothing time REAL"] = jnum(smoothed ? smoothed->lastPostProcessTime() : 0.0);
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
      run["path length REAL"] = jnum(m.length);
      run["max curvature REAL"] = jnum(m.maxCurvature);
      run["normalized curvature REAL"] = jnum(m.normalizedCurvature);
      run["aol REAL"] = jnum(m.aol);
      run["cusps INTEGER"] = std::to_string(m.cusps);
      run["min clearance REAL"] = jnum(m.minClearance);
      run["mean clearance REAL"] = jnum(m.meanClearance);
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

    expJson << (firstExp ? "" : ",\n") << "{\"name\":" << jstr(expName)
            << ",\"scene\":" << jstr(sc.name) << ",\"scene_file\":" << jstr(sc.file)
            << ",\"query\":" << jstr(q.label) << ",\"query_index\":" << key[1]
            << ",\"time_limit\":" << jnum(tl) << ",\"start\":" << jpose(q.start)
            << ",\"goal\":" << jpose(q.goal)
            << ",\"log\":" << jstr(fs::path(log).filename().string()) << ",\"planners\":{";
    firstExp = false;
    bool firstP = true;
    for (const auto& n : names) {
      const auto& b = best[n];
      expJson << (firstP ? "" : ",") << jstr(n)
              << ":{\"type\":" << jstr(config.planners[plannerIdx[&n - &names[0]]].type)
              << ",\"runs\":" << b.runs << ",\"solved\":" << b.solved;
      firstP = false;
      if (b.have) {
        expJson << ",\"best_run\":" << b.run << ",\"exact\":" << (b.exact ? "true" : "false")
                << ",\"collides\":" << (b.collides ? "true" : "false")
                << ",\"length\":" << jnum(b.length) << ",\"path\":[";
        for (std::size_t i = 0; i < b.path.size(); ++i)
          expJson << (i ? "," : "") << jpose(b.path[i]);
        expJson << "]";
      }
      expJson << "}";
    }
    expJson << "}}";
  }
  progress.finish();

  result.pathsFile =
      (fs::path(opt.outDir) / (sanitizeFileName(config.name) + shardTag + ".paths.json")).string();
  AtomicOutputFile jsFile(result.pathsFile);
  auto& js = jsFile.stream();
  js << "{\"format\":\"wmrnav-bench-paths/1\",\"config\":" << jstr(config.name) << ",\"shard\":["
     << opt.shardIndex << "," << opt.shardCount << "],\"scenes\":{";
  bool firstS = true;
  for (const auto& [idx, s] : scenes) {
    js << (firstS ? "" : ",\n") << jstr(config.scenes[idx].name) << ":" << sceneJson(*s);
    firstS = false;
  }
  js << "},\n\"experiments\":[\n" << expJson.str() << "\n]}\n";
  jsFile.commit();  // throws "error writing ..." (disk full), leaving no partial sidecar
  return result;
}

TrackingRunResult runTrackingBenchmark(const BenchmarkConfig& config, const std::string& outDir,
                                       bool progress) {
  const auto& tc = config.tracking;
  if (!tc.enabled) throw InvalidArgument(config.sourcePath + ": no tracking: section");
  auto& controllers = ControllerRegistry::instance();
  for (const auto& c : tc.controllers)
    if (!controllers.contains(c) && (controllers.loadPlugins(), !controllers.contains(c)))
      (void)controllers.create(c, RobotDescription{});  // throws, listing the known names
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
  std::ostringstream js;
  js << "{\"format\":\"wmrnav-tracking/1\",\"config\":" << jstr(config.name)
     << ",\"path_planner\":" << jstr(tc.pathPlanner) << ",\"scenes\":{";
  for (std::size_t i = 0; i < config.scenes.size(); ++i)
    js << (i ? ",\n" : "") << jstr(config.scenes[i].name) << ":"
       << sceneJson(config.scenes[i].scene);
  js << "},\n\"experiments\":[\n";
  bool firstExp = true;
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
      js << (firstExp ? "" : ",\n") << "{\"scene\":" << jstr(sc.name)
         << ",\"query\":" << jstr(q.label) << ",\"start\":" << jpose(q.start)
         << ",\"goal\":" << jpose(q.goal) << ",\"reference\":[";
      firstExp = false;
      for (std::size_t i = 0; i < ref.size(); ++i) js << (i ? "," : "") << jpose(ref[i]);
      js << "],\"traces\":{";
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
              << m.goalReached << "," << m.collided << "," << m.timedOut << ","
              << jnum(m.timeToGoal) << "," << jnum(m.rmsCrossTrack) << "," << jnum(m.maxCrossTrack)
              << "," << jnum(m.rmsHeadingError) << "," << jnum(m.controlEffort) << ","
              << jnum(m.pathLength) << "," << jnum(path.length()) << ","
              << jnum(m.finalPositionError) << "," << jnum(wall) << "," << trackingFailure(m)
              << "\n";
          ++res.runs;
          if (run == 0) {
            js << (ci ? "," : "") << jstr(cname)
               << ":{\"success\":" << (m.success ? "true" : "false") << ",\"trace\":[";
            // Every 5th sample (10 Hz at the default 50 Hz) keeps the file small.
            for (std::size_t i = 0; i < r.trace.size(); i += 5)
              js << (i ? "," : "") << "[" << jnum(r.trace[i].pose.x) << ","
                 << jnum(r.trace[i].pose.y) << "]";
            js << ","
               << "[" << jnum(r.finalPose.x) << "," << jnum(r.finalPose.y) << "]]}";
          }
        }
        if (progress) std::cerr << "track:   " << cname << ": " << tc.runs << " runs\n";
      }
      js << "}}";
    }
  }
  js << "\n]}\n";
  AtomicOutputFile traces(res.tracesFile);
  traces.stream() << js.str();
  traces.commit();
  csvFile.commit();
  return res;
}

}  // namespace wmrnav
