// Issue 12 (length with clearance_weight 0, any-angle on): the cell lattice's any-angle path is
// taut from the start and into the goal, and the B-spline smoother (wmrnav::Smoothed, as the
// benchmarks run it) does not make a taut path longer.
//
// The finding: the search's sources are the cells around the start (the start is off the
// lattice), so Lazy Theta*'s path began with a stub to the source's centre and bent there, and
// ended through a goal link the same way. On Bench-MR parking1 #0 (the car, 0.6 m cells) the
// stub was 0.6 m and its kink stayed in the smoothed curve: A* + B-spline 10.555 m against
// InformedRRT*'s 10.449 m (1.010); with the ends pulled taut the raw path is 10.511 m and so is
// the smoothed one. On narrow_passage the stub curled the curve's start (166 1/m).
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "../smoothing/IndependentCheck.h"
#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/SmoothedPlanner.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/RosMapQueries.h"
#include "wmrnav/scene/SceneLoader.h"

using namespace wmrnav;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

double length(const std::vector<Pose2>& p) {
  double L = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i)
    L += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return L;
}

/// The translating segments' lengths, in order (turns on the spot skipped).
std::vector<double> legs(const std::vector<Pose2>& p) {
  std::vector<double> out;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double l = std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
    if (l > 1e-9) out.push_back(l);
  }
  return out;
}

struct Planned {
  std::vector<Pose2> path;
  double resolution = 0.0;
};

/// wmrnav::AStar on the cell lattice, any-angle on, shortest paths (clearance_weight 0, no
/// floor), as benchmarks/configs/issue12_anyangle_exp*.yaml's AStarBSplineCell; wrapped in
/// wmrnav::Smoothed when `smoothed`. Goal threshold 0.01 as the Bench-MR configs.
Planned plan(const std::shared_ptr<const Scene>& scene, bool smoothed) {
  auto world = std::make_shared<const CollisionWorld>(*scene);
  SimpleSetupOptions so;
  so.goalThreshold = 0.01;
  auto ss = makeSimpleSetup(scene, so, world);
  auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
  astar->setLattice("cell");
  astar->setAnyAngle(true);
  astar->setClearanceWeight(0.0);
  astar->setClearanceFloor("0");
  if (smoothed)
    ss->setPlanner(std::make_shared<SmoothedPlanner>(ss->getSpaceInformation(), astar));
  else
    ss->setPlanner(astar);
  Planned out;
  if (ss->solve(10.0) != ob::PlannerStatus::EXACT_SOLUTION) {
    ADD_FAILURE() << scene->name << ": no exact solution: " << astar->lastFailure();
    return out;
  }
  EXPECT_TRUE(ss->getSolutionPath().check()) << scene->name << ": path fails si->checkMotion";
  EXPECT_EQ(astar->automaticChoices().find("8-connected used"), std::string::npos)
      << astar->automaticChoices();
  if (smoothed) {
    const auto* sp = dynamic_cast<const SmoothedPlanner*>(ss->getPlanner().get());
    EXPECT_TRUE(sp && sp->lastPostProcessApplied()) << scene->name << ": smoothing not applied";
  }
  out.path = pathToPoses(ss->getSolutionPath());
  out.resolution = astar->lastResolution();
  return out;
}

struct Case {
  std::string name;
  std::shared_ptr<const Scene> scene;
};

/// narrow_passage (shipped) and Bench-MR parking1 #0 with the car (shared; absent: not listed).
std::vector<Case> cases() {
  std::vector<Case> out;
  out.push_back({"narrow_passage", std::make_shared<const Scene>(loadScene(
                                       test::projectMap("narrow_passage.yaml").string()))});
  const auto map = test::dataDir() / "polygon/parking1.svg";
  const auto car = test::dataDir() / "polygon/car.svg";
  if (std::filesystem::exists(map) && std::filesystem::exists(car)) {
    Scene s = loadScene(map.string());
    s.robot.footprint = loadFootprint(car.string());
    s.start = Pose2(1.34, -7.01, 0.0);  // shared/maps/BENCHMR.md, parking1 query 0
    s.goal = Pose2(9.06, -12.46, -1.58);
    out.push_back({"parking1_q0", std::make_shared<const Scene>(s)});
  } else {
    std::printf("[ skipped ] parking1_q0: shared data not found: %s\n", map.c_str());
  }
  // Two ROS queries of exp3 (scene/RosMapQueries.h) with its 0.30 m x 0.30 m robot, where the
  // curve honouring the end yaws measured 1.8 % and 2.3 % longer than the taut raw path.
  for (const auto& q : rosmaps::rosQueries()) {
    const bool depot1 = std::string(q.map) == "depot" && q.index == 1;
    const bool tb3 = std::string(q.map) == "tb3_sandbox" && q.index == 0;
    if (!depot1 && !tb3) continue;
    const std::string name = std::string("ros_") + q.map + "_q" + std::to_string(q.index);
    const auto file = test::dataDir() / "ros" / (std::string(q.map) + ".yaml");
    if (!std::filesystem::exists(file)) {
      std::printf("[ skipped ] %s: shared data not found: %s\n", name.c_str(), file.c_str());
      continue;
    }
    Scene s = loadScene(file.string());
    s.robot.footprint = Polygon::rectangle(rosmaps::kFootprintSide, rosmaps::kFootprintSide);
    s.start = q.start;
    s.goal = q.goal;
    out.push_back({name, std::make_shared<const Scene>(s)});
  }
  return out;
}

}  // namespace

// The raw any-angle path leaves the start and enters the goal along a taut segment: no stub to
// a cell centre next to it (the 3 x 3 cells around it: at most 1.5 cell diagonals) at either end.
// Every motion passes the exact swept check.
TEST(SmoothedAnyAngle, CellPathEndsArePulledTautNotStubbedToTheNearestCell) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Planned raw = plan(c.scene, false);
    ASSERT_GE(raw.path.size(), 2u);
    const CollisionWorld world(*c.scene);
    for (std::size_t i = 1; i < raw.path.size(); ++i)
      EXPECT_FALSE(world.motionInCollision(raw.path[i - 1], raw.path[i])) << "motion " << i;
    const std::vector<double> l = legs(raw.path);
    ASSERT_GE(l.size(), 2u);
    // A source is one of the 3 x 3 cells around the start: at most 1.5 cell diagonals away.
    const double stub = 1.5 * std::sqrt(2.0) * raw.resolution * (1.0 + 1e-9);
    EXPECT_GT(l.front(), stub) << "first leg " << l.front() << " m: a stub to the source cell";
    EXPECT_GT(l.back(), stub) << "last leg " << l.back() << " m: a stub from the goal link";
    std::printf("[ %-18s ] raw %.4f m, %zu legs (first %.3f m, last %.3f m), cell %.3f m\n",
                c.name.c_str(), length(raw.path), l.size(), l.front(), l.back(), raw.resolution);
  }
}

// The smoothed path (wmrnav::Smoothed(wmrnav::AStar), as the benchmark) is no longer than the
// taut raw path (0.1 % slack), exactly at the start and goal, and collision-free by an
// independent dense check (exact SAT of the footprint against the obstacle polygons every
// millimetre, no FCL; on the ROS maps' occupancy grids the exact swept check). Before
// SmoothedPlanner kept the input's end turns on the spot (bspline_end_turn_threshold 0), the
// curve honoured the end yaws and was 0.18 % (narrow_passage) to 2.3 % (tb3_sandbox #0) longer.
TEST(SmoothedAnyAngle, TautAnyAnglePathSmoothsNoLongerAndCollisionFree) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Planned raw = plan(c.scene, false);
    const Planned sm = plan(c.scene, true);
    ASSERT_GE(raw.path.size(), 2u);
    ASSERT_GE(sm.path.size(), 2u);
    const double lr = length(raw.path), ls = length(sm.path);
    EXPECT_LE(ls, lr * 1.001) << "raw " << lr << " m, smoothed " << ls << " m";
    EXPECT_GT(sm.path.size(), raw.path.size()) << "the smoother's dense output";
    EXPECT_NEAR(sm.path.front().x, c.scene->start->x, 1e-12);
    EXPECT_NEAR(sm.path.front().y, c.scene->start->y, 1e-12);
    EXPECT_NEAR(sm.path.back().x, c.scene->goal->x, 1e-12);
    EXPECT_NEAR(sm.path.back().y, c.scene->goal->y, 1e-12);
    EXPECT_NEAR(angleDiff(sm.path.back().yaw, c.scene->goal->yaw), 0.0, 1e-9);
    if (c.scene->hasGrid()) {  // occupancy grid: the exact swept check of every motion
      const CollisionWorld world(*c.scene);
      for (std::size_t i = 1; i < sm.path.size(); ++i)
        EXPECT_FALSE(world.motionInCollision(sm.path[i - 1], sm.path[i])) << "motion " << i;
    } else {
      Pose2 at;
      const long hit = test::firstCollision(sm.path, c.scene->robot.footprint.convexHull(),
                                            c.scene->obstacles, 1e-3, &at);
      EXPECT_EQ(hit, -1) << "collides at " << at.x << ", " << at.y << ", " << at.yaw;
    }
    std::printf("[ %-18s ] raw %.4f m -> smoothed %.4f m (%+.2f %%)\n", c.name.c_str(), lr, ls,
                100.0 * (ls / lr - 1.0));
  }
}

// bspline_end_turn_threshold's automatic default follows what the inner planner was asked for:
// the shortest path (clearance cost off, or no such parameter) keeps end turns on the spot as
// turns; with A*'s clearance cost on, the curve honours end yaws within 2 pi / 3, as the pipeline
// (a rectangle turning on the spot in a tight bay sweeps its corners near the walls: Bench-MR
// warehouse #4 kept 0.051 m instead of the curve's 0.173 m). A set value always wins.
TEST(SmoothedEndTurns, AutomaticThresholdFollowsTheInnerClearanceCost) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto scene = std::make_shared<const Scene>(loadScene(test::projectMap("default.yaml").string()));
  auto ss = makeSimpleSetup(scene, {}, std::make_shared<const CollisionWorld>(*scene));
  const auto si = ss->getSpaceInformation();
  const double curve = BSplineSmootherOptions{}.endTurnThreshold;
  ASSERT_NEAR(curve, 2.0 * kPi / 3.0, 1e-12);

  auto astar = std::make_shared<AStar>(si);
  SmoothedPlanner sp(si, astar);
  EXPECT_DOUBLE_EQ(sp.endTurnThreshold(), curve) << "defaults: clearance cost on";
  ASSERT_TRUE(sp.params().setParam("clearance_weight", "0"));
  EXPECT_DOUBLE_EQ(sp.endTurnThreshold(), 0.0) << "clearance_weight 0: shortest path";
  std::string v;
  ASSERT_TRUE(sp.params().getParam("bspline_end_turn_threshold", v));
  EXPECT_DOUBLE_EQ(std::stod(v), 0.0) << "the parameter reports the value in use";
  ASSERT_TRUE(sp.params().setParam("bspline_end_turn_threshold", "1.5"));
  ASSERT_TRUE(sp.params().setParam("clearance_weight", "0.5"));
  EXPECT_DOUBLE_EQ(sp.endTurnThreshold(), 1.5) << "a set value wins";
  EXPECT_FALSE(sp.params().setParam("bspline_end_turn_threshold", "-1"));

  // OMPL's planners have no clearance cost: shortest paths.
  SmoothedPlanner rrt(si, std::make_shared<og::RRTConnect>(si));
  EXPECT_DOUBLE_EQ(rrt.endTurnThreshold(), 0.0);
}
