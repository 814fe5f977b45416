// Navigation benchmarks (thread CPU time, median of --reps repetitions; shared loaded machine):
//  1. Replanning after a local map change on the Bench-MR warehouse (warehouse.svg,
//     warehouse_robot.svg) and the ROS warehouse (0.30 x 0.30 m footprint): the robot has driven
//     15 % of its D* Lite plan when a 1 m box appears on the plan 2 m ahead. Rows: D* Lite
//     repair (moveStart + setBlocked + computeShortestPath), the same class from scratch on the
//     changed map, and wmrnav::AStar (cell lattice, OMPL) on the changed scene (setup + solve,
//     and solve alone). Ratio = row / D* Lite from scratch and row / AStar setup + solve.
//  2. The closed loop: 60 s simulated with the 10 walkers of maps/dynamic/crowd.yaml (goal
//     tolerance 0, so the run lasts the full 60 s), per controller, safety layer included.
//  --sweep N [--first-seed S] [--held-out]: the scenario x controller x variant table of
//  docs/results/navigation.md (--held-out: the default variant only).
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "BenchData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/navigation/DStarLite.h"
#include "wmrnav/navigation/DynamicScenario.h"
#include "wmrnav/navigation/KnownMap.h"
#include "wmrnav/navigation/Navigator.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/SceneLoader.h"

using namespace wmrnav;

namespace {

double cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double timeIt(int reps, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const double c0 = cpu();
    f();
    t.push_back(cpu() - c0);
  }
  return median(t);
}

void replanBench(const char* label, Scene scene, double resolution, double boxSize, int reps) {
  const double infl = scene.robot.footprint.circumscribedRadius() + 0.05;
  KnownMap map(scene, resolution, infl);
  const DStarLite::Cell s = map.cellOf(scene.start->position());
  const DStarLite::Cell g = map.cellOf(scene.goal->position());
  DStarLite base(map.width(), map.height(), map.blocked());
  base.reset(s, g);
  if (!base.computeShortestPath()) {
    std::printf("| %s | no path on the known map |\n", label);
    return;
  }
  const auto path = base.path();
  const std::size_t k0 = path.size() * 15 / 100;
  const int ahead = static_cast<int>(std::ceil(2.0 / resolution));
  // The box goes on the plan 2 m ahead (further ahead if it would cut every route).
  std::size_t kb = std::min(path.size() - 2, k0 + static_cast<std::size_t>(ahead));
  Polygon box;
  KnownMap changedMap = map;
  std::vector<DStarLite::Cell> changed;
  for (;; kb += 4) {
    if (kb + 2 >= path.size()) {
      std::printf("| %s | every box position cuts all routes |\n", label);
      return;
    }
    const Eigen::Vector2d c = map.centre(path[kb].x, path[kb].y);
    box = Polygon::rectangle(boxSize, boxSize, c.x(), c.y());
    changedMap = map;
    changed = changedMap.addObstacle(box);
    DStarLite probe(changedMap.width(), changedMap.height(), changedMap.blocked());
    probe.reset(path[k0], g);
    if (probe.computeShortestPath()) break;
  }
  std::uint64_t repairExp = 0, scratchExp = 0;
  double repairCost = 0, scratchCost = 0;
  // The repair starts from a copy of the searched state, made outside the timed part.
  std::vector<double> tr;
  for (int r = 0; r < reps; ++r) {
    DStarLite d = base;
    const double c0 = cpu();
    d.moveStart(path[k0]);
    for (const auto& cell : changed) d.setBlocked(cell.x, cell.y, true);
    d.computeShortestPath();
    tr.push_back(cpu() - c0);
    repairExp = d.lastExpansions();
    repairCost = d.startDistance();
  }
  const double tRepair = median(tr);
  const double tScratch = timeIt(reps, [&] {
    DStarLite d(changedMap.width(), changedMap.height(), changedMap.blocked());
    d.reset(path[k0], g);
    d.computeShortestPath();
    scratchExp = d.lastExpansions();
    scratchCost = d.startDistance();
  });
  Scene changedScene = scene;
  changedScene.obstacles.push_back(box);
  const Eigen::Vector2d p0 = map.centre(path[k0].x, path[k0].y);
  // Start yaw along the plan (the first of 8 headings from there that is valid).
  double yaw0 =
      std::atan2(double(path[k0 + 1].y - path[k0].y), double(path[k0 + 1].x - path[k0].x));
  {
    CollisionWorld w(changedScene);
    for (int k = 0; k < 8 && !w.isValid({p0.x(), p0.y(), yaw0}); ++k) yaw0 += kPi / 4;
  }
  double tSetup = 0, tSolve = 0;
  std::string status;
  {
    std::vector<double> a, b;
    for (int r = 0; r < reps; ++r) {
      const double c0 = cpu();
      auto ss = makeSimpleSetup(changedScene);
      auto planner = std::make_shared<AStar>(ss->getSpaceInformation());
      ss->setPlanner(planner);
      ompl::base::ScopedState<> st(ss->getStateSpace()), gl(ss->getStateSpace());
      auto* sp = st->as<ompl::base::SE2StateSpace::StateType>();
      sp->setXY(p0.x(), p0.y());
      sp->setYaw(yaw0);
      auto* gp = gl->as<ompl::base::SE2StateSpace::StateType>();
      gp->setXY(scene.goal->x, scene.goal->y);
      gp->setYaw(scene.goal->yaw);
      ss->setStartAndGoalStates(st, gl);
      ss->setup();
      const double c1 = cpu();
      const auto res = ss->solve(60.0);
      const double c2 = cpu();
      status = res.asString();
      a.push_back(c2 - c0);
      b.push_back(c2 - c1);
    }
    tSetup = median(a);
    tSolve = median(b);
  }
  const double rep = tRepair;
  std::printf("| %s | %dx%d | %.2f | D* Lite repair | %.3f | %llu | %.1f | %.1f %% | %.1f %% |\n",
              label, map.width(), map.height(), resolution, rep * 1e3,
              static_cast<unsigned long long>(repairExp), repairCost * resolution,
              100.0 * rep / tScratch, 100.0 * rep / tSetup);
  std::printf("| %s | | | D* Lite from scratch | %.3f | %llu | %.1f | 100 %% | %.1f %% |\n", label,
              tScratch * 1e3, static_cast<unsigned long long>(scratchExp), scratchCost * resolution,
              100.0 * tScratch / tSetup);
  std::printf("| %s | | | wmrnav::AStar setup + solve (%s) | %.3f | | | | 100 %% |\n", label,
              status.c_str(), tSetup * 1e3);
  std::printf("| %s | | | wmrnav::AStar solve only | %.3f | | | | %.1f %% |\n", label, tSolve * 1e3,
              100.0 * tSolve / tSetup);
}

}  // namespace

/// Every shipped scenario x controller x variant x seeds: success, collisions, reasons, time to
/// goal, minimum distance, safety-layer interventions (the docs/results/navigation.md table).
/// Variants: prediction on (the default), off (plain replanning on the current sensor
/// picture; the safety layer then treats obstacles as standing still), and prediction on
/// with the safety layer off (what the loop did before the layer existed). heldOut: only the
/// default variant.
void sweep(int firstSeed, int seeds, bool heldOut) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(
           std::filesystem::path(WMRNAV_SOURCE_DIR) / "maps/dynamic"))
    if (e.path().extension() == ".yaml" &&
        e.path().filename().string().find(".scene.") == std::string::npos)
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::printf("\n## Scenarios x controllers x variants, seeds %d..%d\n\n", firstSeed,
              firstSeed + seeds - 1);
  std::printf(
      "| scenario | controller | prediction | safety layer | success | collisions | other "
      "failures | mean time to goal [s] | min distance [m] (worst run) | mean min distance [m] | "
      "replans (mean) | interventions (mean steps) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  struct Variant {
    bool pred, safety;
  };
  std::vector<Variant> variants{{true, true}};
  if (!heldOut) variants = {{true, true}, {false, true}, {true, false}};
  for (const auto& f : files) {
    const DynamicScenario sc = loadDynamicScenario(f);
    for (const char* c : {"fuzzy", "pure_pursuit", "kanayama"})
      for (const Variant& v : variants) {
        int ok = 0, coll = 0, other = 0;
        double tsum = 0, dmin = 1e9, dsum = 0, rsum = 0, isum = 0;
        std::string reasons;
        for (int seed = firstSeed; seed < firstSeed + seeds; ++seed) {
          NavigatorOptions o;
          o.controller = c;
          o.usePrediction = v.pred;
          o.safetyLayer = v.safety;
          o.seed = static_cast<std::uint64_t>(seed);
          const NavResult r = navigate(sc, o);
          if (r.success) {
            ++ok;
            tsum += r.timeToGoal;
          } else if (r.collided) {
            ++coll;
          } else {
            ++other;
            if (reasons.find(r.reason) == std::string::npos) reasons += " " + r.reason;
          }
          dmin = std::min(dmin, r.minObstacleDistance);
          dsum += r.minObstacleDistance;
          rsum += r.replans;
          isum += r.safetyInterventions;
        }
        std::printf(
            "| %s | %s | %s | %s | %d/%d | %d | %d%s | %.1f | %.3f | %.3f | %.1f | %.0f |\n",
            sc.name.c_str(), c, v.pred ? "on" : "off", v.safety ? "on" : "off", ok, seeds, coll,
            other, reasons.c_str(), ok ? tsum / ok : 0.0, dmin, dsum / seeds, rsum / seeds,
            isum / seeds);
      }
  }
}

int main(int argc, char** argv) {
  int reps = 5, seeds = 0, firstSeed = 1;
  bool heldOut = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--held-out")) heldOut = true;
    if (i + 1 >= argc) continue;
    if (!std::strcmp(argv[i], "--reps")) reps = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--sweep")) seeds = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--first-seed")) firstSeed = std::max(1, std::atoi(argv[i + 1]));
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  if (seeds > 0) {
    sweep(firstSeed, seeds, heldOut);
    return 0;
  }
  std::printf("## Replanning after a local map change (CPU ms, median of %d)\n\n", reps);
  std::printf(
      "| map | cells | res [m] | search | time [ms] | expansions | cost [m] | vs own "
      "scratch | vs AStar setup+solve |\n|---|---|---|---|---|---|---|---|---|\n");
  const auto data = bench::dataDir();
  if (std::filesystem::exists(data / "polygon/warehouse.svg")) {
    Scene s = loadScene((data / "polygon/warehouse.svg").string());
    s.robot.footprint = loadFootprint((data / "polygon/warehouse_robot.svg").string());
    for (const auto& q : benchmr::polygonQueries())
      if (std::string(q.map) == "warehouse" && q.index == 0) {
        s.start = q.start;
        s.goal = q.goal;
      }
    replanBench("Bench-MR warehouse", s, 0.25, 1.0, reps);
  }
  if (std::filesystem::exists(data / "ros/warehouse.yaml")) {
    Scene s = loadScene((data / "ros/warehouse.yaml").string());
    s.robot.footprint = Polygon::rectangle(0.30, 0.30);
    // Start and goal: free cells of the inflated map far apart (lower left, upper right).
    KnownMap m(s, s.grid->resolution(), s.robot.footprint.circumscribedRadius() + 0.05);
    auto firstFree = [&](bool fromLow) {
      for (int d = 0; d < m.width() + m.height(); ++d)
        for (int x = 0; x <= d; ++x) {
          const int y = d - x;
          const int cx = fromLow ? x : m.width() - 1 - x, cy = fromLow ? y : m.height() - 1 - y;
          if (cx >= 0 && cy >= 0 && cx < m.width() && cy < m.height() && !m.isBlocked(cx, cy))
            return m.centre(cx, cy);
        }
      return m.centre(0, 0);
    };
    const auto a = firstFree(true), b = firstFree(false);
    s.start = Pose2(a.x(), a.y(), 0.0);
    s.goal = Pose2(b.x(), b.y(), 0.0);
    replanBench("ROS warehouse", s, s.grid->resolution(), 0.5, reps);
  }
  std::printf("\n## Closed loop, 60 s simulated, 10 moving obstacles (crowd.yaml)\n\n");
  std::printf(
      "| controller | simulated [s] | CPU [ms] | replans | replanning CPU [ms] |\n"
      "|---|---|---|---|---|\n");
  const DynamicScenario sc = loadDynamicScenario(
      (std::filesystem::path(WMRNAV_SOURCE_DIR) / "maps/dynamic/crowd.yaml").string());
  for (const char* c : {"fuzzy", "pure_pursuit", "kanayama"}) {
    NavigatorOptions o;
    o.controller = c;
    o.goalTolerance = 1e-9;  // never "arrived": the loop runs the full 60 s
    o.timeout = 60.0;
    NavResult last;
    const double t = timeIt(reps, [&] { last = navigate(sc, o); });
    std::printf("| %s | %.1f | %.1f | %d | %.1f |\n", c, last.time, t * 1e3, last.replans,
                last.replanTime * 1e3);
  }
  return 0;
}
