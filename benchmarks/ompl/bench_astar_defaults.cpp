// Issue 11 acceptance: wmrnav::AStar with its DEFAULT settings (lattice, headings, resolution
// automatic) against wmrnav::Simplified(geometric::RRTConnect) on the 21 Bench-MR polygon queries
// (car.svg for parking, warehouse_robot.svg for warehouse/warehouse2) and the 6 ROS queries of
// benchmarks/configs/exp3_ros.yaml (0.30 m x 0.30 m). Every run is cold: a fresh SimpleSetup
// and planner per run, and the time is this thread's CPU time of setup() + solve() (map-derived
// data included). Every raw path is checked with the exact swept check (CollisionWorld).
//
//   bench_astar_defaults [--runs N] [--time T] [--only SUBSTR]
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
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/PlannerRegistry.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/RosMapQueries.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
using namespace wmrnav;

namespace {

struct Query {
  std::string label, group;
  std::shared_ptr<const Scene> scene;
};

struct Run {
  bool solved = false, swept = false;
  double ms = 0.0, length = 0.0, buildMs = 0.0;
  std::uint64_t expansions = 0, exactChecks = 0;
};

Run runOnce(const Query& q, const std::string& planner, double timeLimit) {
  auto ss = makeSimpleSetup(q.scene);
  ob::PlannerPtr p = planner == "AStar" ? std::make_shared<AStar>(ss->getSpaceInformation())
                                        : PlannerRegistry::instance().create(
                                              planner, ss->getSpaceInformation(), {});
  ss->setPlanner(p);
  Run r;
  const double t0 = bench::threadCpu();
  ss->setup();
  const auto st = ss->solve(timeLimit);
  r.ms = 1e3 * (bench::threadCpu() - t0);
  r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
  if (auto* a = dynamic_cast<AStar*>(p.get())) {
    r.buildMs = 1e3 * a->lastMapBuildSeconds();
    r.expansions = a->expansions();
    r.exactChecks = a->exactChecks();
  }
  if (!r.solved) return r;
  const CollisionWorld world(*q.scene);
  const auto& path = ss->getSolutionPath();
  r.swept = true;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const Pose2 b = stateToPose(*ss->getStateSpace(), path.getState(i));
    if (i == 0) {
      r.swept = r.swept && !world.inCollision(b);
      continue;
    }
    const Pose2 a = stateToPose(*ss->getStateSpace(), path.getState(i - 1));
    r.swept = r.swept && !world.motionInCollision(a, b);
    r.length += std::hypot(b.x - a.x, b.y - a.y);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  bench::QueryArgs args;
  args.timeLimit = 10.0;
  if (!bench::parseQueryArgs(argc, argv, args)) return 2;
  const int runs = args.runs;
  const double timeLimit = args.timeLimit;
  const std::string only = args.only;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto data = bench::dataDir();
  if (!std::filesystem::exists(data / "polygon" / "car.svg")) {
    std::fprintf(stderr, "shared data not found under %s\n", data.string().c_str());
    return 1;
  }
  std::vector<Query> queries;
  for (const auto& q : benchmr::polygonQueries()) {
    auto s = std::make_shared<Scene>(
        loadScene((data / "polygon" / (std::string(q.map) + ".svg")).string()));
    s->robot.footprint = loadFootprint((data / "polygon" / benchmr::footprintFor(q.map)).string());
    s->start = q.start;
    s->goal = q.goal;
    const std::string map = q.map;
    queries.push_back({map + "#" + std::to_string(q.index),
                       map.rfind("parking", 0) == 0 ? "parking" : "warehouse", s});
  }
  for (const auto& r : rosmaps::rosQueries())
    queries.push_back(
        {bench::rosQueryLabel(r), std::string("ros_") + r.map, bench::rosQueryScene(data, r)});
  const std::string rrt = "wmrnav::Simplified(geometric::RRTConnect)";
  std::printf("runs %d per planner and query (cold), time limit %g s, thread CPU of setup+solve\n",
              runs, timeLimit);
  std::printf(
      "| query | A* choices | A* median ms | A* max ms | of which map build ms | expansions | "
      "exact "
      "checks | A* solved | swept ok | RRTConnect median ms | RRTConnect solved | A* length | "
      "RRTConnect length |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  double sumA = 0.0, sumR = 0.0;
  int allSolved = 0, allSwept = 0, n = 0;
  for (const Query& q : queries) {
    if (!only.empty() && q.label.find(only) == std::string::npos) continue;
    std::vector<double> ta, tr, la, lr;
    int sa = 0, sw = 0, sr = 0;
    std::string choices;
    Run last;
    for (int i = 0; i < runs; ++i) {
      const Run a = runOnce(q, "AStar", timeLimit);
      last = a;
      ta.push_back(a.ms);
      sumA += a.ms;
      sa += a.solved;
      sw += a.swept;
      if (a.solved) la.push_back(a.length);
      const Run r = runOnce(q, rrt, timeLimit);
      tr.push_back(r.ms);
      sumR += r.ms;
      sr += r.solved;
      if (r.solved) lr.push_back(r.length);
    }
    {
      auto ss = makeSimpleSetup(q.scene);
      auto p = std::make_shared<AStar>(ss->getSpaceInformation());
      ss->setPlanner(p);
      ss->setup();
      choices = p->automaticChoices();
    }
    ++n;
    allSolved += sa == runs;
    allSwept += sw == runs;
    std::printf(
        "| %s | %s | %.1f | %.1f | %.1f | %llu | %llu | %d/%d | %d/%d | %.1f | %d/%d | %.2f | %.2f "
        "|\n",
        q.label.c_str(), choices.c_str(), bench::median(ta),
        *std::max_element(ta.begin(), ta.end()), last.buildMs,
        static_cast<unsigned long long>(last.expansions),
        static_cast<unsigned long long>(last.exactChecks), sa, runs, sw, runs, bench::median(tr),
        sr, runs, bench::median(la), bench::median(lr));
    std::fflush(stdout);
  }
  std::printf("\nqueries %d, A* solved in every run: %d, every raw path swept-checked: %d\n", n,
              allSolved, allSwept);
  std::printf("sum of CPU times: A* %.1f ms, Simplified(RRTConnect) %.1f ms (ratio %.2f)\n", sumA,
              sumR, sumR > 0 ? sumA / sumR : 0.0);
  return 0;
}
