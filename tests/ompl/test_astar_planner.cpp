// wmrnav::AStar as an ompl::base::Planner: generic (lambda checker) and fast (footprint
// checker) validity paths, statuses, time-out, clear(), heuristics, planner data.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <cmath>

#include "Se2Problems.h"
#include "TestData.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace wmrnav;

namespace {

struct Quiet {
  Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
} quiet;

using test::discSetup;

// Every state valid, every segment valid per si->checkMotion, exact ends, yaw along motion.
void expectValidPath(og::SimpleSetup& ss, bool se2 = true) {
  ASSERT_TRUE(ss.haveExactSolutionPath());
  auto& path = ss.getSolutionPath();
  const auto si = ss.getSpaceInformation();
  const auto& space = *si->getStateSpace();
  ASSERT_GE(path.getStateCount(), 2u);
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    EXPECT_TRUE(si->isValid(path.getState(i))) << "state " << i;
    if (i > 0) {
      EXPECT_TRUE(si->checkMotion(path.getState(i - 1), path.getState(i))) << i;
    }
  }
  const ob::State* start = ss.getProblemDefinition()->getStartState(0);
  const ob::State* goal = ss.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
  EXPECT_EQ(space.distance(path.getState(0), start), 0.0);
  EXPECT_LT(space.distance(path.getState(path.getStateCount() - 1), goal), 1e-9);
  if (!se2) return;
  for (std::size_t i = 1; i + 1 < path.getStateCount(); ++i) {
    const Pose2 a = stateToPose(space, path.getState(i - 1)),
                b = stateToPose(space, path.getState(i));
    if (std::hypot(b.x - a.x, b.y - a.y) > 1e-9) {  // a translation: heading along it
      const double dir = std::atan2(b.y - a.y, b.x - a.x);
      EXPECT_NEAR(angleDiff(a.yaw, dir), 0.0, 1e-9) << i;
      EXPECT_NEAR(angleDiff(b.yaw, dir), 0.0, 1e-9) << i;
    }
  }
}

std::shared_ptr<AStar> addAStar(og::SimpleSetup& ss) {
  auto p = std::make_shared<AStar>(ss.getSpaceInformation());
  ss.setPlanner(p);
  return p;
}

}  // namespace

TEST(AStarPlanner, GenericPathWithLambdaChecker) {
  auto ss = discSetup();
  auto astar = addAStar(*ss);
  astar->params().setParam("resolution", "0.1");
  const auto status = ss->solve(10.0);
  EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(astar->usesFastPath());
  expectValidPath(*ss);
  // Around a disc of radius 2 from (1, 1.2) to (9, 9): longer than the straight line.
  EXPECT_GT(astar->lastPathLength(), std::hypot(8.0, 7.8));
  EXPECT_LT(astar->lastPathLength(), 13.5);
  EXPECT_GT(astar->expansions(), 0u);
}

TEST(AStarPlanner, RealVectorSpaceGenericPath) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return !(v[0] > 4.0 && v[0] < 6.0 && v[1] < 8.0);  // a wall with a gap at the top
  });
  ob::ScopedState<> a(space), b(space);
  a[0] = 1.0;
  a[1] = 1.0;
  b[0] = 9.0;
  b[1] = 1.0;
  ss.setStartAndGoalStates(a, b);
  auto astar = addAStar(ss);
  ASSERT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  expectValidPath(ss, false);
  EXPECT_GT(astar->lastPathLength(), 2 * std::hypot(3.0, 7.0) + 1.9);
}

TEST(AStarPlanner, InvalidStartGoalAndUnreachable) {
  {
    auto ss = discSetup();
    ob::ScopedState<ob::SE2StateSpace> s(ss->getStateSpace());
    s->setXY(5.0, 5.0);
    ss->setStartState(s);
    addAStar(*ss);
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_START);
  }
  {
    auto ss = discSetup(5.5, 5.5);
    addAStar(*ss);
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_GOAL);
  }
  {
    // Goal enclosed by a ring: OPEN runs dry.
    auto ring = test::ringSetup();
    og::SimpleSetup& ss = *ring;
    auto astar = addAStar(ss);
    astar->setResolution(0.2);
    EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::ABORT);
    EXPECT_FALSE(ss.haveSolutionPath());
    // Approximate solutions on request: the path ends at the expanded node nearest the goal.
    astar->setApproximateSolutions(true);
    ss.clear();
    EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::APPROXIMATE_SOLUTION);
    ASSERT_TRUE(ss.haveSolutionPath());
    auto& path = ss.getSolutionPath();
    const auto* last = path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
    EXPECT_NEAR(std::hypot(last->getX() - 7.0, last->getY() - 7.0), 1.5, 0.3);
  }
}

TEST(AStarPlanner, FastPathNarrowPassageAndGenericAgree) {
  const auto file = test::projectMap("narrow_passage.yaml");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "missing " << file;
  auto scene = std::make_shared<const Scene>(loadScene(file.string()));
  auto ss = makeSimpleSetup(scene);
  auto astar = addAStar(*ss);
  astar->setResolution(0.1);
  astar->setLattice("cell");  // compared with the generic path below, which has no footprint
  // The two paths must find the same shortest 8-connected path: no clearance cost (the generic
  // path has no distance field) and no any-angle (a line of sight there would be one
  // si->checkMotion per expansion, so the generic path searches 8-connected).
  astar->setAnyAngle(false);
  astar->setClearanceWeight(0.0);
  astar->setClearanceFloor("0");
  ASSERT_EQ(ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(astar->usesFastPath());
  expectValidPath(*ss);
  const double fastLen = astar->lastPathLength();
  // The path goes through the slot (the only way), heading along it.
  int crossings = 0;
  const auto& sol = ss->getSolutionPath();
  for (std::size_t i = 1; i < sol.getStateCount(); ++i) {
    const Pose2 a = stateToPose(*ss->getStateSpace(), sol.getState(i - 1));
    const Pose2 b = stateToPose(*ss->getStateSpace(), sol.getState(i));
    if ((a.x < 10.0) != (b.x < 10.0)) {  // crosses the wall's mid-plane
      ++crossings;
      const double y = a.y + (b.y - a.y) * (10.0 - a.x) / (b.x - a.x);
      EXPECT_NEAR(y, 5.0, 0.21);
      EXPECT_LT(std::abs(std::sin(a.yaw)), 0.21) << a.yaw;
    }
  }
  EXPECT_EQ(crossings, 1);

  // Generic path: the same footprint check behind a user lambda.
  auto world = std::make_shared<const CollisionWorld>(*scene);
  auto gs = makeSimpleSetup(scene, {}, world);
  auto space = gs->getStateSpace();
  gs->setStateValidityChecker(
      [world, space](const ob::State* s) { return world->isValid(stateToPose(*space, s)); });
  auto generic = addAStar(*gs);
  generic->setResolution(0.1);
  generic->setClearanceWeight(0.0);
  generic->setClearanceFloor("0");
  ASSERT_EQ(gs->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(generic->usesFastPath());
  expectValidPath(*gs);
  EXPECT_NEAR(generic->lastPathLength(), fastLen, 1e-6);
}

TEST(AStarPlanner, StopsWhenTheTerminationConditionFires) {
  // Deterministic (no clock): a termination condition that turns true at its n-th poll. The
  // planner must return TIMEOUT soon after, having done no more work than its polling interval
  // allows; how long that takes in seconds is measured by bench_astar_ompl (docs/bench/astar.md).
  auto scene = std::make_shared<Scene>();
  scene->grid = OccupancyGrid(2048, 2048, 0.05);
  scene->bounds = scene->grid->bounds();
  scene->robot.footprint = Polygon::rectangle(0.5, 0.4);
  scene->start = Pose2(1.0, 1.0, 0.0);
  scene->goal = Pose2(101.0, 101.0, 0.0);
  auto ss = makeSimpleSetup(std::shared_ptr<const Scene>(scene));
  auto astar = addAStar(*ss);
  astar->params().setParam("heuristic", "zero");  // Dijkstra: far more work than the polls allow
  ss->setup();
  for (const long fireAt : {1L, 40L, 2000L}) {
    ss->clear();
    long polls = 0;
    const ob::PlannerTerminationCondition ptc([&polls, fireAt] { return ++polls >= fireAt; });
    const auto status = ss->solve(ptc);
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT) << "fire at poll " << fireAt;
    // The configuration grid is built inside solve(), under the ptc (issue 11): the first poll
    // that says stop ends the build or the search; only the unwinding may poll again.
    EXPECT_LE(polls, fireAt + 4) << "fire at poll " << fireAt;
    // The search polls at least every 128 expansions (SearchParams::checkInterval).
    EXPECT_LE(astar->expansions(), 128u * static_cast<std::uint64_t>(polls))
        << "fire at poll " << fireAt;
    EXPECT_NE(astar->lastFailure().find("time limit"), std::string::npos) << astar->lastFailure();
  }
}

TEST(AStarPlanner, ClearThenResolveGivesSamePath) {
  auto ss = discSetup();
  auto astar = addAStar(*ss);
  astar->setResolution(0.1);
  ASSERT_TRUE(ss->solve(10.0));
  const auto first = ss->getSolutionPath();
  const auto exp1 = astar->expansions();
  ss->clear();
  ASSERT_TRUE(ss->solve(10.0));
  const auto& second = ss->getSolutionPath();
  ASSERT_EQ(first.getStateCount(), second.getStateCount());
  for (std::size_t i = 0; i < first.getStateCount(); ++i)
    EXPECT_EQ(ss->getStateSpace()->distance(first.getState(i), second.getState(i)), 0.0);
  EXPECT_EQ(astar->expansions(), exp1);
}

TEST(AStarPlanner, DijkstraSameLengthMoreExpansionsWeightedWithinBound) {
  auto run = [](const std::string& heuristic, double weight, double& len) {
    auto ss = discSetup();
    auto astar = addAStar(*ss);
    astar->setResolution(0.1);
    astar->setHeuristic(heuristic);
    astar->setWeight(weight);
    // Optimality on the 8-connected lattice (any-angle Lazy Theta* is not optimal: its paths
    // depend on the expansion order, so Dijkstra's may differ from A*'s).
    astar->setAnyAngle(false);
    EXPECT_EQ(ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    len = astar->lastPathLength();
    return astar->expansions();
  };
  double la, ld, lw;
  const auto ea = run("octile", 1.0, la);
  const auto ed = run("zero", 1.0, ld);
  const auto ew = run("octile", 2.0, lw);
  EXPECT_NEAR(la, ld, 1e-9);
  EXPECT_GT(ed, ea);
  EXPECT_LE(lw, 2.0 * la + 0.3);  // bound on the lattice part, plus the start/goal links
  EXPECT_LT(ew, ea);
}

TEST(AStarPlanner, PlannerDataCountsMatchExpansions) {
  auto ss = discSetup();
  auto astar = addAStar(*ss);
  astar->setResolution(0.2);
  ASSERT_TRUE(ss->solve(10.0));
  ob::PlannerData data(ss->getSpaceInformation());
  ss->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), astar->expansions() + 1);
  EXPECT_EQ(data.numEdges(), astar->expansions());
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.properties.at("expansions INTEGER"), std::to_string(astar->expansions()));
  // Parameters are declared for Benchmark and the registry.
  EXPECT_TRUE(astar->params().hasParam("connectivity"));
  EXPECT_TRUE(astar->params().setParam("connectivity", "4"));
  EXPECT_EQ(astar->getConnectivity(), 4);
  EXPECT_FALSE(astar->params().setParam("weight", "0.5"));
  EXPECT_EQ(astar->getPlannerProgressProperties().count("expansions INTEGER"), 1u);
}

// Every failure says why (issue 11): invalid start/goal name the reason, no path names the
// expansions and suggests the heading lattice; no "Unknown status".
TEST(AStarPlanner, FailuresSayWhy) {
  auto scene = std::make_shared<Scene>();
  scene->bounds = Bounds(0, 0, 10, 10);
  scene->obstacles.push_back(Polygon::rectangle(0.4, 10.0, 5.0, 5.0));  // a wall x in [4.8, 5.2]
  scene->robot.footprint = Polygon::rectangle(0.5, 0.3);
  scene->start = Pose2(2.0, 5.0, 0.0);
  scene->goal = Pose2(8.0, 5.0, 0.0);
  {
    auto ss = makeSimpleSetup(std::shared_ptr<const Scene>(scene));
    auto astar = addAStar(*ss);
    EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::ABORT);
    EXPECT_NE(astar->lastFailure().find("search exhausted after"), std::string::npos)
        << astar->lastFailure();
  }
  {
    auto s2 = std::make_shared<Scene>(*scene);
    s2->start = Pose2(5.0, 5.0, 0.0);  // inside the wall
    auto ss = makeSimpleSetup(std::shared_ptr<const Scene>(s2));
    auto astar = addAStar(*ss);
    EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::INVALID_START);
    EXPECT_NE(astar->lastFailure().find("hits obstacle 0"), std::string::npos)
        << astar->lastFailure();
  }
}
