// Issue 11, the OMPL contract on large maps: solve(t) returns within t + 5 ms on every map,
// including the 2048^2 test map and the ROS warehouse (map-derived data is built inside solve()
// under its termination condition). Deterministic part: a termination condition that fires after
// N evaluations stops the planner at once (TIMEOUT, at most one more evaluation, at most 16 more
// exact collision checks), whether it fires during the configuration-space build or the search.
// Wall-clock part: generous bounds only (a shared CI machine); the measured overrun is reported
// by bench_astar_ompl (overrun/..., docs/bench/astar.md).
#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>
#include <string>

#include "TestData.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
using namespace wmrnav;

namespace {

std::shared_ptr<Scene> bigGridScene() {
  auto scene = std::make_shared<Scene>();
  scene->grid = OccupancyGrid(2048, 2048, 0.05);
  scene->bounds = scene->grid->bounds();
  scene->robot.footprint = Polygon::rectangle(0.5, 0.4);
  scene->start = Pose2(1.0, 1.0, 0.0);
  scene->goal = Pose2(101.0, 101.0, 0.0);
  return scene;
}

std::shared_ptr<Scene> rosWarehouseScene() {
  auto scene =
      std::make_shared<Scene>(loadScene((test::dataDir() / "ros/warehouse.yaml").string()));
  scene->robot.footprint = Polygon::rectangle(0.30, 0.30);
  scene->start = Pose2(-12.0, -20.0, 1.5708);  // benchmarks/configs/exp3_ros.yaml, query 0
  scene->goal = Pose2(12.0, 15.0, 0.0);
  return scene;
}

struct Case {
  std::string name;
  std::string lattice;    // "" = defaults
  std::string heuristic;  // "" = default
};

void runFiresAfterN(const std::shared_ptr<Scene>& scene, const Case& c) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto ss = makeSimpleSetup(std::shared_ptr<const Scene>(scene));
  auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
  if (!c.lattice.empty()) ASSERT_TRUE(astar->params().setParam("lattice", c.lattice));
  if (!c.heuristic.empty()) ASSERT_TRUE(astar->params().setParam("heuristic", c.heuristic));
  ss->setPlanner(astar);
  ss->setup();
  for (unsigned n : {1u, 5u, 40u}) {
    SCOPED_TRACE(c.name + ", fires at evaluation " + std::to_string(n));
    ss->clear();
    unsigned calls = 0, callsAfter = 0;
    std::uint64_t checksAtFire = 0;
    const ob::PlannerTerminationCondition ptc([&] {
      ++calls;
      if (calls == n) checksAtFire = astar->exactChecks();
      if (calls > n) ++callsAfter;
      return calls >= n;
    });
    const ob::PlannerStatus st = astar->solve(ptc);
    EXPECT_EQ(st, ob::PlannerStatus::TIMEOUT) << astar->lastFailure();
    EXPECT_GE(calls, n);
    EXPECT_LE(callsAfter, 1u);
    EXPECT_LE(astar->exactChecks(), checksAtFire + 16);
    EXPECT_NE(astar->lastFailure().find("time limit"), std::string::npos) << astar->lastFailure();
  }
}

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Wall clock includes preemption on a loaded machine: best of 3, generous bound (t + 45 ms);
// the thread's CPU time within the same bound every time.
void runWallClock(const std::shared_ptr<Scene>& scene, const Case& c, double t) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto ss = makeSimpleSetup(std::shared_ptr<const Scene>(scene));
  auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
  if (!c.lattice.empty()) ASSERT_TRUE(astar->params().setParam("lattice", c.lattice));
  if (!c.heuristic.empty()) ASSERT_TRUE(astar->params().setParam("heuristic", c.heuristic));
  ss->setPlanner(astar);
  ss->setup();
  double bestWall = 1e9;
  for (int attempt = 0; attempt < 3; ++attempt) {
    ss->clear();
    const double c0 = cpuSeconds();
    const auto w0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus st = ss->solve(t);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const double cpu = cpuSeconds() - c0;
    EXPECT_EQ(st, ob::PlannerStatus::TIMEOUT) << c.name << ": " << astar->lastFailure();
    EXPECT_LT(cpu, t + 0.045) << c.name;
    bestWall = std::min(bestWall, wall);
  }
  EXPECT_LT(bestWall, t + 0.045) << c.name;
}

}  // namespace

TEST(AStarOverrun, BigGridStopsWhenTheConditionFires) {
  const auto scene = bigGridScene();
  // Dijkstra (zero heuristic): far more work than the conditions allow, on both lattices.
  runFiresAfterN(scene, {"2048^2 cell lattice", "cell", "zero"});
  runFiresAfterN(scene, {"2048^2 heading lattice", "heading", "zero"});
}

TEST(AStarOverrun, RosWarehouseStopsWhenTheConditionFires) {
  WMRNAV_REQUIRE_DATA("ros/warehouse.yaml");
  runFiresAfterN(rosWarehouseScene(), {"ROS warehouse, defaults", "", ""});
  runFiresAfterN(rosWarehouseScene(), {"ROS warehouse, heading lattice", "heading", ""});
}

TEST(AStarOverrun, WallClockOnTheLargeMaps) {
  runWallClock(bigGridScene(), {"2048^2 defaults, Dijkstra", "", "zero"}, 0.002);
  WMRNAV_REQUIRE_DATA("ros/warehouse.yaml");
  runWallClock(rosWarehouseScene(), {"ROS warehouse, defaults", "", ""}, 0.005);
}
