// Plan → smooth → track on real scenes: for every shipped scene and the Bench-MR parking maps
// (5 start/goal queries each, BENCHMR.md 3.6), plan once with A* + B-spline (runPipeline, track
// off) and run each controller with its default parameters on the SAME smoothed path, no
// disturbances. Prints a Markdown table (success, time to goal, RMS / max cross-track error, RMS
// wheel-speed error, failure cause); --csv writes the same rows, --json-dir one report per run in
// the shape of `wmrnav track --json` (python/plot_tracking.py plots it).
// Figures: docs/bench/tracking_pipeline.md.
// Then times a full tracked run of the default scene with the fuzzy controller (simulate() with
// collision checks, no trace; median of repetitions, acceptance: <= 10 ms wall).
//
//   bench_tracking [--csv FILE] [--json-dir DIR] [--reps N] [--only SUBSTRING]
//                  [--plan-time S (per attempt, default 10)] [--margin M (default: Pipeline's)]
//   bench_tracking --clearance-ab [--reps N] [--only SUBSTRING]
//
// --clearance-ab (issue 12): per case, the fuzzy controller tracks three smoothed paths, all in
// this process: A = clearance off (clearance_weight 0, no floor, any_angle 0), B = clearance on
// (0.5, floor auto, any_angle 1) with the smoother's step 0 off (false cusps kept: the
// smoother before session 6), C = clearance on with the default smoother. Simulated time to
// goal and the spline's max curvature of each, ratios to A, cusps of the smoothed path, and
// the smoother's thread CPU time B vs C on the same raw path (alternating, median of N).
//
// Car parameters for the parking maps (car.svg is 4.25 m x 2.43 m; the Bench-MR scenes do not
// carry wheel data): wheel radius 0.3 m, half axle 0.8 m (1.6 m track), 6 rad/s (1.8 m/s top
// speed), 6 rad/s^2 (1.8 m/s^2). Reference point = footprint vertex mean, as Bench-MR centres it.
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "BenchData.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/core/JsonWriter.h"
#include "wmrnav/geometry/Path.h"
#include "wmrnav/pipeline/Pipeline.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace fs = std::filesystem;
using namespace wmrnav;

namespace {

struct Case {
  std::string label;  // scene/query
  std::shared_ptr<const Scene> scene;
};

RobotDescription carRobot(const Polygon& footprint) {
  RobotDescription r;
  r.footprint = footprint;
  r.wheelRadius = 0.3;
  r.halfAxle = 0.8;
  r.maxWheelSpeed = 6.0;
  r.maxWheelAccel = 6.0;
  return r;
}

std::vector<Case> loadCases(const std::string& only) {
  std::vector<Case> cases;
  for (const char* name : {"default", "office", "narrow_passage"}) {
    if (!only.empty() && std::string(name).find(only) == std::string::npos) continue;
    cases.push_back({name, std::make_shared<const Scene>(loadScene(
                               bench::projectMap((std::string(name) + ".yaml").c_str())))});
  }
  const fs::path poly = bench::dataDir() / "polygon";
  if (!fs::exists(poly / "car.svg")) {
    std::fprintf(stderr, "shared data not found under %s: parking maps skipped\n",
                 poly.string().c_str());
    return cases;
  }
  const Polygon car = loadFootprint((poly / "car.svg").string());
  std::string loaded;
  std::shared_ptr<Scene> base;
  for (const auto& q : benchmr::polygonQueries()) {
    if (std::string(q.map).rfind("parking", 0) != 0) continue;
    const std::string label = std::string(q.map) + "/" + std::to_string(q.index);
    if (!only.empty() && label.find(only) == std::string::npos) continue;
    if (loaded != q.map) {
      base = std::make_shared<Scene>(loadScene((poly / (std::string(q.map) + ".svg")).string()));
      base->robot = carRobot(car);
      loaded = q.map;
    }
    auto s = std::make_shared<Scene>(*base);
    s->start = q.start;
    s->goal = q.goal;
    cases.push_back({label, s});
  }
  return cases;
}

std::string failureCause(const TrackingMetrics& m) {
  char buf[96];
  if (m.collided) {
    std::snprintf(buf, sizeof buf, "collision at %.1f s", m.collisionTime);
    return buf;
  }
  if (m.leftBounds) return "left bounds";
  if (m.timedOut) return "timeout";
  if (!m.success) {
    std::snprintf(buf, sizeof buf, "goal error %.2f m / %.2f rad", m.finalPositionError,
                  m.finalYawError);
    return buf;
  }
  return "";
}

void writeRunJson(const fs::path& file, const Case& c, const std::string& controller,
                  const std::vector<Pose2>& path, const SimResult& r) {
  std::ofstream out(file);
  JsonWriter w(out, 0);
  const auto& m = r.metrics;
  w.beginObject().field("scene", c.label).field("status", "Exact solution");
  w.key("smoothed_path").beginArray();
  for (const auto& p : path) w.numbers({p.x, p.y, p.yaw});
  w.endArray();
  w.key("tracking").beginObject().field("controller", controller);
  w.key("metrics")
      .beginObject()
      .field("success", m.success)
      .field("collision", m.collided)
      .field("timed_out", m.timedOut)
      .field("time_to_goal_s", m.timeToGoal)
      .field("rms_cross_track_error", m.rmsCrossTrack)
      .field("max_cross_track_error", m.maxCrossTrack)
      .field("rms_wheel_speed_error", m.rmsWheelSpeedError)
      .endObject();
  w.key("trace").beginObject().key("columns").beginArray();
  for (const char* col : {"t", "x", "y", "yaw", "u_R", "u_L", "ideal_u_R", "ideal_u_L",
                          "cross_track_error", "heading_error"})
    w.value(col);
  w.endArray().key("rows").beginArray();
  for (const auto& s : r.trace)
    w.numbers({s.t, s.pose.x, s.pose.y, s.pose.yaw, s.applied.uR, s.applied.uL, s.ideal.uR,
               s.ideal.uL, s.crossTrack, s.headingError});
  w.endArray().endObject().endObject().endObject();
  out << "\n";
}

std::string fileSafe(std::string s) {
  std::replace(s.begin(), s.end(), '/', '_');
  return s;
}

// OMPL 1.5.2's asString() has no name for ABORT ("Unknown status"); wmrnav::AStar returns it
// when the open list is exhausted (the goal is unreachable on the lattice).
std::string statusName(const ompl::base::PlannerStatus& s) {
  if (s == ompl::base::PlannerStatus::ABORT) return "ABORT: unreachable on the lattice";
  return s.asString();
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

// Changes of the direction of travel in a path (turns on the spot in between do not count).
int cuspsOf(const std::vector<Pose2>& path) {
  int cusps = 0, last = kTurnOnSpot;
  for (int g : travelDirections(path)) {
    if (g == kTurnOnSpot) continue;
    if (last != kTurnOnSpot && g != last) ++cusps;
    last = g;
  }
  return cusps;
}

int clearanceAB(const std::vector<Case>& cases, int reps) {
  PipelineOptions off, on;
  off.track = on.track = false;
  off.plannerParams = {{"clearance_weight", "0"}, {"clearance_floor", "0"}, {"any_angle", "0"}};
  on.plannerParams = {{"clearance_weight", "0.5"}, {"clearance_floor", "auto"}, {"any_angle", "1"}};
  PipelineOptions mainSmoother = on;  // B: the smoother without step 0
  mainSmoother.smoother.driveFalseCuspsForwards = false;
  std::printf(
      "| case | raw [m] off / on | time to goal [s] A / B / C | C / A | B / A | max curvature "
      "[1/m] A / B / C | cusps B / C | smoother CPU [ms] B / C | failures |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& c : cases) {
    auto world = std::make_shared<const CollisionWorld>(*c.scene);
    const PipelineResult a = runPipeline(c.scene, off, world);
    const PipelineResult b = runPipeline(c.scene, mainSmoother, world);
    const PipelineResult cc = runPipeline(c.scene, on, world);
    if (!a.solved() || !b.solved() || !cc.solved()) {
      std::printf("| %s | not solved | | | | | | | |\n", c.label.c_str());
      continue;
    }
    std::string failures;
    auto track = [&](const PipelineResult& pr, const char* which) {
      auto controller = makeController("fuzzy", c.scene->robot);
      SimOptions sim;
      sim.start = *c.scene->start;
      sim.timeout = 300.0;
      const auto m =
          simulate(*world, ReferencePath(trackingReference(pr.trackedPath(), *c.scene->goal)),
                   *controller, sim);
      if (!m.success)
        failures += std::string(failures.empty() ? "" : "; ") + which + ": " + failureCause(m);
      return m.success ? m.timeToGoal : NAN;
    };
    const double tA = track(a, "A"), tB = track(b, "B"), tC = track(cc, "C");
    auto kappa = [](const PipelineResult& pr) {
      return pr.smoothing && pr.smoothing->valid ? pr.smoothing->maxCurvature : NAN;
    };
    // The smoother alone, B vs C, on C's raw path and against the world C smoothed in.
    Scene inflated = *c.scene;
    inflated.robot.footprint = c.scene->robot.footprint.buffered(cc.smoothingMargin);
    const CollisionWorld sw(inflated);
    BSplineSmootherOptions sb = on.smoother, sc = on.smoother;
    sb.driveFalseCuspsForwards = false;
    std::vector<double> cpuB, cpuC;
    for (int i = 0; i < reps; ++i) {
      for (int which = 0; which < 2; ++which) {
        const BSplineSmoother sm(which == 0 ? sb : sc);
        const double c0 = threadCpuSeconds();
        const SmoothingResult r = sm.smooth(cc.rawPath, sw);
        (which == 0 ? cpuB : cpuC).push_back(threadCpuSeconds() - c0);
        if (!r.valid) std::fprintf(stderr, "%s: smoothing invalid\n", c.label.c_str());
      }
    }
    std::printf(
        "| %s | %.2f / %.2f | %.1f / %.1f / %.1f | %.2f | %.2f | %.2f / %.2f / %.2f | %d / %d | "
        "%.2f / %.2f | %s |\n",
        c.label.c_str(), a.rawMetrics.length, cc.rawMetrics.length, tA, tB, tC, tC / tA, tB / tA,
        kappa(a), kappa(b), kappa(cc), cuspsOf(b.trackedPath()), cuspsOf(cc.trackedPath()),
        1e3 * median(cpuB), 1e3 * median(cpuC), failures.c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string csvFile, jsonDir, only;
  int reps = 31;
  bool clearance = false;
  PipelineOptions po;
  po.track = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--csv")
      csvFile = next();
    else if (a == "--json-dir")
      jsonDir = next();
    else if (a == "--reps")
      reps = std::max(1, std::atoi(next().c_str()));
    else if (a == "--only")
      only = next();
    else if (a == "--clearance-ab")
      clearance = true;
    else if (a == "--plan-time")
      po.planningTime = std::atof(next().c_str());
    else if (a == "--margin")
      po.safetyMargin = std::atof(next().c_str());
    else {
      std::fprintf(stderr,
                   "usage: %s [--csv FILE] [--json-dir DIR] [--reps N] [--only TEXT]\n"
                   "  [--plan-time S] [--margin M] [--clearance-ab]\n",
                   argv[0]);
      return 2;
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  if (clearance) return clearanceAB(loadCases(only), reps);
  if (!jsonDir.empty()) fs::create_directories(jsonDir);
  std::FILE* csv = nullptr;
  if (!csvFile.empty()) {
    csv = std::fopen(csvFile.c_str(), "w");
    if (!csv) {
      std::fprintf(stderr, "cannot write %s\n", csvFile.c_str());
      return 2;
    }
    std::fprintf(csv,
                 "case,plan_margin_m,smooth_margin_m,raw_length_m,smoothed_length_m,smoothed_valid,"
                 "controller,success,"
                 "collision,timed_out,time_to_goal_s,rms_cte_m,max_cte_m,rms_wheel_err_rad_s,"
                 "final_pos_err_m,final_yaw_err_rad\n");
  }

  std::printf(
      "| scene/query | path [m] (raw → smoothed, plan / smooth margin [m]) | controller | success "
      "| "
      "time to goal [s] | RMS CTE [cm] | max CTE [cm] | RMS wheel err [rad/s] | "
      "failure |\n|---|---|---|---|---|---|---|---|---|\n");
  int runs = 0, successes = 0;
  std::shared_ptr<const CollisionWorld> defaultWorld;
  std::shared_ptr<const Scene> defaultScene;
  std::vector<Pose2> defaultRef;
  for (const auto& c : loadCases(only)) {
    auto world = std::make_shared<const CollisionWorld>(*c.scene);
    const PipelineResult pr = runPipeline(c.scene, po, world);
    if (!pr.solved()) {
      std::printf("| %s | not solved (%s) | – | – | – | – | – | – | planning |\n", c.label.c_str(),
                  statusName(pr.status).c_str());
      continue;
    }
    const auto ref = trackingReference(pr.trackedPath(), *c.scene->goal);
    if (c.label == "default") defaultWorld = world, defaultScene = c.scene, defaultRef = ref;
    const bool smoothedValid = pr.smoothing && pr.smoothing->valid;
    char pathCol[96];
    std::snprintf(pathCol, sizeof pathCol, "%.2f → %.2f%s, %.3f / %.3f", pr.rawMetrics.length,
                  pr.smoothedMetrics.length, smoothedValid ? "" : " (INVALID, raw tracked)",
                  pr.safetyMargin, pr.smoothingMargin);
    for (const auto& name : controllerNames()) {
      auto controller = makeController(name, c.scene->robot);
      SimOptions sim;
      sim.start = *c.scene->start;
      sim.timeout = 300.0;
      sim.recordTrace = !jsonDir.empty();
      const SimResult r = simulateTrace(ReferencePath(ref), *controller, sim, world.get());
      const auto& m = r.metrics;
      ++runs;
      successes += m.success;
      std::printf("| %s | %s | %s | %s | %.1f | %.1f | %.1f | %.2f | %s |\n", c.label.c_str(),
                  pathCol, name.c_str(), m.success ? "yes" : "**no**", m.timeToGoal,
                  100.0 * m.rmsCrossTrack, 100.0 * m.maxCrossTrack, m.rmsWheelSpeedError,
                  failureCause(m).c_str());
      std::fflush(stdout);
      if (csv)
        std::fprintf(csv, "%s,%.3f,%.3f,%.4f,%.4f,%d,%s,%d,%d,%d,%.3f,%.5f,%.5f,%.5f,%.4f,%.4f\n",
                     c.label.c_str(), pr.safetyMargin, pr.smoothingMargin, pr.rawMetrics.length,
                     pr.smoothedMetrics.length, smoothedValid, name.c_str(), m.success, m.collided,
                     m.timedOut, m.timeToGoal, m.rmsCrossTrack, m.maxCrossTrack,
                     m.rmsWheelSpeedError, m.finalPositionError, m.finalYawError);
      if (!jsonDir.empty())
        writeRunJson(fs::path(jsonDir) / (fileSafe(c.label) + "-" + name + ".json"), c, name, ref,
                     r);
    }
  }
  if (csv) std::fclose(csv);
  std::printf("\n%d / %d runs reached the goal without collision\n", successes, runs);

  // Acceptance 5: wall time of one full tracked run of the default scene (fuzzy, 50 Hz, collision
  // checks on, metrics only). The path and world are prepared outside the timed region.
  if (defaultWorld) {
    const ReferencePath path(defaultRef);
    auto controller = makeController("fuzzy", defaultScene->robot);
    SimOptions sim;
    sim.start = *defaultScene->start;
    sim.timeout = 300.0;
    std::vector<double> wall, cpu;
    TrackingMetrics m;
    for (int i = 0; i < reps; ++i) {
      const double c0 = threadCpuSeconds();
      const auto t0 = std::chrono::steady_clock::now();
      m = simulate(*defaultWorld, path, *controller, sim);
      wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      cpu.push_back(threadCpuSeconds() - c0);
    }
    // Thread CPU time as well: on a shared machine wall time includes waiting for a core.
    std::printf(
        "\ndefault scene, fuzzy, %d steps (%.1f s simulated at %.0f Hz, %s), %d runs: "
        "wall median %.2f ms (min %.2f), thread CPU median %.2f ms (acceptance: <= 10 ms)\n",
        m.steps, m.steps / sim.rate, sim.rate, m.success ? "success" : "FAILED", reps,
        1e3 * median(wall), 1e3 * *std::min_element(wall.begin(), wall.end()), 1e3 * median(cpu));
  }
  return 0;
}
