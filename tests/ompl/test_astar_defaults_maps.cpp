// Issue 11 acceptance: wmrnav::AStar with its DEFAULT settings (lattice, headings and resolution
// automatic) through makeSimpleSetup solves every Bench-MR polygon query (car.svg footprint for
// parking1-3, warehouse_robot.svg for warehouse/warehouse2) and the 6 ROS queries of
// benchmarks/configs/exp3_ros.yaml (0.30 m x 0.30 m), and every raw path passes the exact swept
// check (CollisionWorld::motionInCollision on every segment with the real footprint). The scene
// and query setup is the one of benchmarks/ompl/bench_astar_defaults.cpp (its speed counterpart).
// Skips without the shared maps.
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/RosMapQueries.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
using namespace wmrnav;

namespace {

struct MapQuery {
  std::string name;       ///< gtest-safe label
  std::string relpath;    ///< map under the data dir
  std::string footprint;  ///< SVG under polygon/, or "" for the 0.30 m x 0.30 m rectangle
  Pose2 start, goal;
};

// Readable test names in ctest (gtest would otherwise print the struct's bytes).
void PrintTo(const MapQuery& q, std::ostream* os) { *os << q.name; }

std::vector<MapQuery> allQueries() {
  std::vector<MapQuery> out;
  for (const auto& q : benchmr::polygonQueries()) {
    const std::string map = q.map;
    out.push_back({map + "_" + std::to_string(q.index), "polygon/" + map + ".svg",
                   benchmr::footprintFor(map), q.start, q.goal});
  }
  for (const auto& q : rosmaps::rosQueries())
    out.push_back({"ros_" + std::string(q.map) + "_" + std::to_string(q.index),
                   "ros/" + std::string(q.map) + ".yaml", "", q.start, q.goal});
  return out;
}

class AStarDefaultsMaps : public ::testing::TestWithParam<MapQuery> {};

TEST_P(AStarDefaultsMaps, SolvesAndRawPathPassesExactSweptCheck) {
  const MapQuery& q = GetParam();
  WMRNAV_REQUIRE_DATA(q.relpath);
  if (!q.footprint.empty()) WMRNAV_REQUIRE_DATA("polygon/" + q.footprint);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

  auto scene = std::make_shared<Scene>(loadScene((test::dataDir() / q.relpath).string()));
  scene->robot.footprint =
      q.footprint.empty() ? Polygon::rectangle(rosmaps::kFootprintSide, rosmaps::kFootprintSide)
                          : loadFootprint((test::dataDir() / "polygon" / q.footprint).string());
  scene->start = q.start;
  scene->goal = q.goal;

  auto ss = makeSimpleSetup(scene);
  auto astar = std::make_shared<AStar>(ss->getSpaceInformation());  // defaults untouched
  ss->setPlanner(astar);
  ss->setup();
  // Generous: the planner returns at its solution; the limit only bounds a regression.
  const ob::PlannerStatus st = ss->solve(10.0);
  ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION)
      << q.name << ": " << st.asString() << " (" << astar->lastFailure() << "; "
      << astar->automaticChoices() << ")";

  // The raw planner output, not a simplified copy: SimpleSetup::solve does not simplify.
  const CollisionWorld world(*scene);
  const auto& path = ss->getSolutionPath();
  ASSERT_GE(path.getStateCount(), 2u);
  const auto& space = *ss->getStateSpace();
  EXPECT_FALSE(world.inCollision(stateToPose(space, path.getState(0)))) << "start pose";
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const Pose2 a = stateToPose(space, path.getState(i - 1));
    const Pose2 b = stateToPose(space, path.getState(i));
    EXPECT_FALSE(world.motionInCollision(a, b))
        << q.name << " segment " << i << ": (" << a.x << ", " << a.y << ", " << a.yaw << ") -> ("
        << b.x << ", " << b.y << ", " << b.yaw << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(BenchMrAndRos, AStarDefaultsMaps, ::testing::ValuesIn(allQueries()),
                         [](const ::testing::TestParamInfo<MapQuery>& i) { return i.param.name; });

}  // namespace
