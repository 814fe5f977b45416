// Post-smoothers on the same A* path: wmrnav's BSplineSmoother against OMPL's
// PathSimplifier::smoothBSpline (default arguments) and PathSimplifier::simplifyMax, on the shipped
// scenes and Bench-MR's parking1-3 + warehouse queries (shared/maps/BENCHMR.md 3.6). Every method
// works in the same SimpleSetup (makeSimpleSetup: footprint validity checker, exact motion
// validator) and the same CollisionWorld (real footprint, no safety margin), so only the
// smoothing differs. Per map (medians over its queries): length, max curvature and AOL
// (Bench-MR definitions), min footprint clearance, time, and collisions found by an
// independent re-check of the output with FCL: every pose with isValid, every consecutive pair
// with motionInCollision (continuous). Then the timing of smoothing + full verification of
// each warehouse query's A* path (the smoothing issue's target: <= 2 ms median for ~100 m),
// against re-checking the same output pose to pose with motionInCollision (baseline).
//
//   bench_smoothers [timing_runs=25] [benchmr_resolution] [only_map]
// A* lattice: shipped scenes at A*'s default (0.05 m), parking maps 0.1 m ("heading" lattice,
// 32 headings, reversing) and the warehouse 0.2 m as in tests/ompl/test_smoothing_maps.cpp (finer
// lattices cost seconds per query with these large footprints), or benchmr_resolution for all
// Bench-MR maps; only_map restricts the run to one map name (e.g. parking1).
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "BenchData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/ompl/FootprintMotionValidator.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/SmoothedPlanner.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace wmrnav;

namespace {

struct Query {
  std::string map;  // row label
  std::string file;
  bool shared;
  std::string footprint;
  bool hasPoses;
  Pose2 start, goal;
};

std::vector<Query> queries() {
  std::vector<Query> q;
  for (const char* m : {"default", "office", "narrow_passage"})
    q.push_back({m,
                 bench::projectMap((std::string(m) + ".yaml").c_str()).string(),
                 false,
                 "",
                 false,
                 {},
                 {}});
  for (const auto& p : benchmr::polygonQueries()) {
    if (std::string(p.map) == "warehouse2")
      continue;  // the comparison covers parking1-3 + warehouse
    const std::string env = p.map;
    q.push_back({env, (bench::dataDir() / ("polygon/" + env + ".svg")).string(), true,
                 (bench::dataDir() / ("polygon/" + benchmr::footprintFor(env))).string(), true,
                 p.start, p.goal});
  }
  return q;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpuNow() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Independent FCL re-check of an output path: invalid poses + colliding consecutive motions.
int collisions(const std::vector<Pose2>& path, const CollisionWorld& world) {
  int bad = 0;
  for (const auto& p : path) bad += world.isValid(p) ? 0 : 1;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    bad += world.motionInCollision(path[i], path[i + 1]) ? 1 : 0;
  return bad;
}

struct Sample {
  double length, kappa, aol, clearance, timeMs;
  int collisions;
};

// The last two: OMPL's smoothers with OMPL's default DiscreteMotionValidator (states every
// 0.005 x the space's extent, as makeSimpleSetup sets and Bench-MR uses) instead of wmrnav's exact
// motion validator: what OMPL's checks miss when motions are only sampled.
const char* kMethods[] = {"A* raw (reference)",
                          "wmrnav BSplineSmoother k=3",
                          "wmrnav BSplineSmoother k=4",
                          "OMPL smoothBSpline",
                          "OMPL simplifyMax",
                          "OMPL smoothBSpline, discrete validator",
                          "OMPL simplifyMax, discrete validator"};
constexpr int kNumMethods = 7;

std::string loadavg() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

/// SE2 whose interpolate() keeps the yaw in OMPL's own half-open range [-pi, pi). OMPL 1.5.2's
/// SO2StateSpace::interpolate can return exactly +pi (its wrap test is `> pi`), which its
/// satisfiesBounds rejects, and Debian's libompl asserts on that in SO2StateSpace::distance:
/// PathSimplifier::smoothBSpline aborts on paths that head along -x (the heading lattice's
/// exact +-pi headings hit it). The OMPL rows run on this space; nothing else differs.
class HalfOpenSE2 : public ob::SE2StateSpace {
 public:
  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override {
    ob::SE2StateSpace::interpolate(from, to, t, state);
    auto* yaw = state->as<StateType>()->as<ob::SO2StateSpace::StateType>(1);
    if (yaw->value >= boost::math::constants::pi<double>())
      yaw->value -= 2.0 * boost::math::constants::pi<double>();
  }
};

/// A SpaceInformation like makeSimpleSetup's (footprint checker, same checking resolution) on
/// HalfOpenSE2, with wmrnav's exact motion validator or OMPL's DiscreteMotionValidator.
ob::SpaceInformationPtr omplRowsSpace(const ob::SpaceInformationPtr& like,
                                      std::shared_ptr<const Scene> scene,
                                      std::shared_ptr<const CollisionWorld> world, bool discrete) {
  auto space = std::make_shared<HalfOpenSE2>();
  space->setBounds(like->getStateSpace()->as<ob::SE2StateSpace>()->getBounds());
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<FootprintValidityChecker>(si, scene, world));
  if (discrete)
    si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
  else
    si->setMotionValidator(std::make_shared<FootprintMotionValidator>(si, world));
  si->setStateValidityCheckingResolution(like->getStateValidityCheckingResolution());
  si->setup();
  return si;
}

}  // namespace

int main(int argc, char** argv) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const int timingRuns = argc > 1 ? std::max(20, std::atoi(argv[1])) : 25;
  const double benchmrResolution = argc > 2 ? std::atof(argv[2]) : 0.0;
  const std::string onlyMap = argc > 3 ? argv[3] : "";
  std::printf("load average at start: %s\n", loadavg().c_str());

  std::map<std::string, std::array<std::vector<Sample>, kNumMethods>> perMap;
  std::vector<std::string> order;
  std::map<std::string, int> skipped;
  std::vector<std::vector<Pose2>> warehousePaths;  // A*'s raw path per warehouse query
  std::shared_ptr<const CollisionWorld> warehouseWorld;
  Pose2 queryStart, queryGoal;  // a shipped scene's own start and goal

  // One SimpleSetup (and A*) per map: its configuration grid and validity caches depend on the
  // map, not the query, so later queries reuse them (SimpleSetup::clear keeps the planner set up).
  struct MapCtx {
    std::shared_ptr<const CollisionWorld> world;
    std::shared_ptr<og::SimpleSetup> ss;
    ob::SpaceInformationPtr siOmpl, siOmplDiscrete;  // the OMPL rows (HalfOpenSE2)
  };
  std::map<std::string, MapCtx> maps;
  for (const Query& q : queries()) {
    if (!onlyMap.empty() && q.map != onlyMap) continue;
    if (!std::filesystem::exists(q.file) || (q.shared && !std::filesystem::exists(q.footprint))) {
      std::printf("skip %s: data not found (%s)\n", q.map.c_str(), q.file.c_str());
      continue;
    }
    if (std::find(order.begin(), order.end(), q.map) == order.end()) order.push_back(q.map);
    MapCtx& mc = maps[q.file];
    if (!mc.ss) {
      Scene scene = loadScene(q.file);
      if (q.shared) scene.robot.footprint = loadFootprint(q.footprint);
      auto scenePtr = std::make_shared<const Scene>(scene);
      mc.world = std::make_shared<const CollisionWorld>(scene);
      SimpleSetupOptions so;
      so.setStartAndGoal = false;
      mc.ss = makeSimpleSetup(scenePtr, so, mc.world);
      auto astar = std::make_shared<AStar>(mc.ss->getSpaceInformation());
      if (q.shared)
        astar->setResolution(benchmrResolution > 0.0 ? benchmrResolution
                                                     : (q.map == "warehouse" ? 0.2 : 0.1));
      if (q.map.rfind("parking", 0) == 0) {
        // The car leaves its bay backwards (as in tests/ompl/test_smoothing_maps.cpp).
        astar->setLattice("heading");
        astar->setHeadings(32);
      }
      mc.ss->setPlanner(astar);
      const double t0 = now();
      mc.ss->setup();
      std::printf("%s: A* setup (configuration grid) %.2f s\n", q.map.c_str(), now() - t0);
      mc.siOmpl = omplRowsSpace(mc.ss->getSpaceInformation(), scenePtr, mc.world, false);
      mc.siOmplDiscrete = omplRowsSpace(mc.ss->getSpaceInformation(), scenePtr, mc.world, true);
      if (!q.hasPoses) {
        queryStart = *scene.start;
        queryGoal = *scene.goal;
      }
    }
    const Pose2 start = q.hasPoses ? q.start : queryStart, goal = q.hasPoses ? q.goal : queryGoal;
    const auto& world = mc.world;
    auto& ss = mc.ss;
    if (!world->isValid(start) || !world->isValid(goal)) {
      ++skipped[q.map];
      std::printf("skip %s query: start or goal invalid with the footprint\n", q.map.c_str());
      continue;
    }
    const auto& space = ss->getStateSpace();
    ob::ScopedState<> s0(space), s1(space);
    poseToState(*space, start, s0.get());
    poseToState(*space, goal, s1.get());
    ss->clear();
    ss->setStartAndGoalStates(s0, s1, 1e-6);
    const double tPlan = now();
    const ob::PlannerStatus status = ss->solve(30.0);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      ++skipped[q.map];
      std::printf("skip %s query: A* found no path (%s)\n", q.map.c_str(),
                  status.asString().c_str());
      continue;
    }
    const double planS = now() - tPlan;
    const og::PathGeometric rawPath = ss->getSolutionPath();
    const std::vector<Pose2> raw = pathToPoses(rawPath);
    const auto& si = ss->getSpaceInformation();
    const auto& siOmpl = mc.siOmpl;
    const auto& siDiscrete = mc.siOmplDiscrete;
    if (q.map == "warehouse") {
      warehousePaths.push_back(raw);
      warehouseWorld = world;
    }

    for (int m = 0; m < kNumMethods; ++m) {
      // Median of 3 timed runs (OMPL's simplifyMax is randomised: metrics from the first run).
      std::vector<Pose2> out;
      std::vector<double> times;
      for (int rep = 0; rep < 3; ++rep) {
        std::vector<Pose2> result;
        const double t0 = now();
        if (m == 0) {
          result = raw;
        } else if (m == 1 || m == 2) {
          BSplineSmootherOptions o;
          o.shortcut = true;  // as in runPipeline: A*'s staircase vertices would be control points
          o.endTurnThreshold = kPi / 4;  // as in tests/ompl/test_smoothing_maps.cpp
          o.order = m == 1 ? 3 : 4;
          result = BSplineSmoother(o).smooth(raw, *world).path;
        } else {
          const bool discrete = m >= 5;
          og::PathGeometric p = posesToPath(discrete ? siDiscrete : siOmpl, raw);
          og::PathSimplifier simp(discrete ? siDiscrete : siOmpl);
          if (m == 3 || m == 5)
            simp.smoothBSpline(p);
          else
            simp.simplifyMax(p);
          result = pathToPoses(p);
        }
        times.push_back(1e3 * (now() - t0));
        if (rep == 0) out = std::move(result);
      }
      const PathMetrics pm = computePathMetrics(out, world.get());
      perMap[q.map][m].push_back({pm.length, pm.maxCurvature, pm.aol, pm.minClearance,
                                  median(times), collisions(out, *world)});
    }
    std::printf("%s: A* %.2f s, %zu states, %.2f m\n", q.map.c_str(), planS, raw.size(),
                pathLength(raw));
    std::fflush(stdout);
  }

  std::printf(
      "\n| map | method | queries | length [m] | max curvature [1/m] | AOL [rad/m] | "
      "min clearance [m] | time [ms] | colliding paths | colliding poses+motions |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& map : order) {
    for (int m = 0; m < kNumMethods; ++m) {
      const auto& s = perMap[map][m];
      std::vector<double> len, kap, aol, clr, tim;
      int paths = 0, bad = 0;
      for (const auto& x : s) {
        len.push_back(x.length), kap.push_back(x.kappa), aol.push_back(x.aol);
        clr.push_back(x.clearance), tim.push_back(x.timeMs);
        paths += x.collisions > 0, bad += x.collisions;
      }
      char timeCell[32] = "—";
      if (m > 0) std::snprintf(timeCell, sizeof timeCell, "%.2f", median(tim));
      const std::string skip =
          skipped[map] ? " (+" + std::to_string(skipped[map]) + " skipped)" : std::string();
      std::printf("| %s | %s | %zu%s | %.2f | %.3f | %.4f | %.3f | %s | %d / %zu | %d |\n",
                  map.c_str(), kMethods[m], s.size(), skip.c_str(), median(len), median(kap),
                  median(aol), median(clr), timeCell, paths, s.size(), bad);
    }
  }

  if (!warehousePaths.empty()) {
    std::printf(
        "\nwarehouse A* paths: smoothing + full verification, %d runs each; baseline: "
        "re-checking the k = 3 output pose to pose with motionInCollision\n\n",
        timingRuns);
    std::printf(
        "| query | A* path | smoother | wall median [ms] | CPU median [ms] | ratio to "
        "baseline (CPU) | output | FCL queries |\n");
    std::printf("|---|---|---|---:|---:|---:|---|---:|\n");
    for (std::size_t qi = 0; qi < warehousePaths.size(); ++qi) {
      const std::vector<Pose2>& input = warehousePaths[qi];
      // Baseline first: what a naive verification of the same output alone costs.
      BSplineSmootherOptions o3;
      o3.shortcut = true;
      o3.endTurnThreshold = kPi / 4;
      const SmoothingResult ref = BSplineSmoother(o3).smooth(input, *warehouseWorld);
      std::vector<double> bw, bc;
      for (int i = 0; i < timingRuns; ++i) {
        const double c0 = cpuNow(), w0 = now();
        bool any = false;
        for (std::size_t j = 0; j + 1 < ref.path.size(); ++j)
          any = any || warehouseWorld->motionInCollision(ref.path[j], ref.path[j + 1]);
        bw.push_back(1e3 * (now() - w0));
        bc.push_back(1e3 * (cpuNow() - c0));
        if (any) std::printf("warning: baseline found a collision in query %zu\n", qi);
      }
      const double base = median(bc);
      for (int k : {3, 4}) {
        BSplineSmootherOptions o = o3;
        o.order = k;
        const BSplineSmoother smoother(o);
        std::vector<double> wall, cpu;
        SmoothingResult r;
        for (int i = 0; i < timingRuns; ++i) {
          const double c0 = cpuNow(), w0 = now();
          r = smoother.smooth(input, *warehouseWorld);
          wall.push_back(1e3 * (now() - w0));
          cpu.push_back(1e3 * (cpuNow() - c0));
        }
        std::printf(
            "| %zu | %.2f m, %zu states | k=%d, shortcut on | %.2f | %.2f | %.2f | %.2f m, "
            "%zu poses, valid %d, %d repairs, %d fallbacks, kappa_max %.3f | %zu |\n",
            qi, pathLength(input), input.size(), k, median(wall), median(cpu), median(cpu) / base,
            r.length, r.path.size(), r.valid ? 1 : 0, r.repairs, r.fallbackStretches,
            r.maxCurvature, r.clearanceQueries);
      }
      std::printf(
          "| %zu | | baseline: pose-to-pose motionInCollision of the k=3 output | %.2f | "
          "%.2f | 1 | %zu poses | |\n",
          qi, median(bw), base, ref.path.size());
    }
  }
  std::printf("\nload average at end: %s\n", loadavg().c_str());
  return 0;
}
