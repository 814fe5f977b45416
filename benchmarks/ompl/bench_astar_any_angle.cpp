// Issue 12 (any-angle): the planning-time cost of wmrnav::AStar's any_angle on the cell lattice,
// against any_angle off, cold (a fresh SimpleSetup and planner per run: map-derived data rebuilt
// inside solve), thread CPU time of setup() + solve(), both settings alternating in one process.
// Queries: the shipped scenes (their robots, lattice forced to "cell") and the 6 ROS queries of
// benchmarks/configs/exp3_ros.yaml (0.30 m x 0.30 m: the automatic lattice is "cell").
// Every raw path is checked with the exact swept check (CollisionWorld). No clearance cost.
//
//   bench_astar_any_angle [--runs N] [--time T] [--only SUBSTR]
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "BenchData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/RosMapQueries.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
using namespace wmrnav;

namespace {

struct Query {
  std::string label;
  std::shared_ptr<const Scene> scene;
};

struct Run {
  bool solved = false, swept = false;
  double ms = 0.0, length = 0.0;
  std::uint64_t expansions = 0, exactChecks = 0;
};

Run runOnce(const Query& q, bool anyAngle, double timeLimit) {
  auto ss = makeSimpleSetup(q.scene);
  auto p = std::make_shared<AStar>(ss->getSpaceInformation());
  p->setLattice("cell");
  p->setAnyAngle(anyAngle);
  // The line of sight's cost alone: no clearance cost (issue 12's length criterion is at
  // clearance_weight 0; its time with the cost: bench_astar_clearance).
  p->setClearanceWeight(0.0);
  p->setClearanceFloor("0");
  ss->setPlanner(p);
  Run r;
  const double t0 = bench::threadCpu();
  ss->setup();
  const auto st = ss->solve(timeLimit);
  r.ms = 1e3 * (bench::threadCpu() - t0);
  r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
  r.expansions = p->expansions();
  r.exactChecks = p->exactChecks();
  if (!r.solved) return r;
  const CollisionWorld world(*q.scene);
  const auto& path = ss->getSolutionPath();
  r.swept = true;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const Pose2 a = stateToPose(*ss->getStateSpace(), path.getState(i - 1));
    const Pose2 b = stateToPose(*ss->getStateSpace(), path.getState(i));
    r.swept = r.swept && !world.motionInCollision(a, b);
    r.length += std::hypot(b.x - a.x, b.y - a.y);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  bench::QueryArgs args;
  args.timeLimit = 30.0;
  if (!bench::parseQueryArgs(argc, argv, args)) return 2;
  const int runs = args.runs;
  const double timeLimit = args.timeLimit;
  const std::string only = args.only;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  std::vector<Query> queries;
  for (const char* m : {"default", "office", "narrow_passage"})
    queries.push_back({m, std::make_shared<Scene>(loadScene(
                              bench::projectMap((std::string(m) + ".yaml").c_str()).string()))});
  const auto data = bench::dataDir();
  if (std::filesystem::exists(data / "ros" / "warehouse.yaml")) {
    for (const auto& r : rosmaps::rosQueries())
      queries.push_back({bench::rosQueryLabel(r), bench::rosQueryScene(data, r)});
  } else {
    std::fprintf(stderr, "shared data not found under %s: ROS queries skipped\n",
                 data.string().c_str());
  }
  std::printf(
      "runs %d per setting and query (cold, alternating), time limit %g s, thread CPU of "
      "setup+solve, lattice cell\n",
      runs, timeLimit);
  std::printf(
      "| query | off median ms | on median ms | on / off | off expansions | on expansions | on "
      "exact checks | off length m | on length m | solved (off, on) | swept ok (on) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<double> ratios;
  for (const Query& q : queries) {
    if (!only.empty() && q.label.find(only) == std::string::npos) continue;
    std::vector<double> toff, ton;
    Run off, on;
    int soff = 0, son = 0, sw = 0;
    for (int i = 0; i < runs; ++i) {
      off = runOnce(q, false, timeLimit);
      on = runOnce(q, true, timeLimit);
      toff.push_back(off.ms);
      ton.push_back(on.ms);
      soff += off.solved;
      son += on.solved;
      sw += on.swept;
    }
    const double mo = bench::median(toff), mn = bench::median(ton);
    ratios.push_back(mn / mo);
    std::printf(
        "| %s | %.1f | %.1f | %.2f | %llu | %llu | %llu | %.3f | %.3f | %d/%d, %d/%d | %d/%d |\n",
        q.label.c_str(), mo, mn, mn / mo, (unsigned long long)off.expansions,
        (unsigned long long)on.expansions, (unsigned long long)on.exactChecks, off.length,
        on.length, soff, runs, son, runs, sw, runs);
    std::fflush(stdout);
  }
  std::printf("median on / off over queries: %.2f\n", bench::median(ratios));
  return 0;
}
