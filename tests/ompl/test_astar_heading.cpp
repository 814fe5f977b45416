// wmrnav::AStar with lattice = "heading": (cell, heading) search with backward moves on the
// Bench-MR parking queries, a scene that needs reversing, agreement with the cell lattice in the
// open, parameters, time-out, generic validity path and planner data.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "Se2Problems.h"
#include "TestData.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace wmrnav;

namespace {

struct Quiet {
  Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
} quiet;

std::shared_ptr<AStar> headingAStar(og::SimpleSetup& ss, double res) {
  auto p = std::make_shared<AStar>(ss.getSpaceInformation());
  EXPECT_TRUE(p->params().setParam("lattice", "heading"));
  p->setResolution(res);
  ss.setPlanner(p);
  return p;
}

/// Checks the returned path the way a consumer would: every state valid, every segment valid
/// per si->checkMotion, exact start and goal, each translation along (or, backward, against)
/// the yaw of both its states. Returns the number of backward segments.
int checkPath(og::SimpleSetup& ss, const Pose2& start, const Pose2& goal) {
  EXPECT_TRUE(ss.haveExactSolutionPath());
  if (!ss.haveExactSolutionPath()) return -1;
  const auto& path = ss.getSolutionPath();
  const auto si = ss.getSpaceInformation();
  const auto& space = *si->getStateSpace();
  EXPECT_GE(path.getStateCount(), 2u);
  int backward = 0;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    EXPECT_TRUE(si->isValid(path.getState(i))) << "state " << i;
    if (i == 0) continue;
    EXPECT_TRUE(si->checkMotion(path.getState(i - 1), path.getState(i))) << "segment " << i;
    const Pose2 a = stateToPose(space, path.getState(i - 1)),
                b = stateToPose(space, path.getState(i));
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len < 1e-9) continue;  // a rotation in place
    EXPECT_NEAR(angleDiff(a.yaw, b.yaw), 0.0, 1e-9) << "translation " << i << " turns";
    const double along = (std::cos(a.yaw) * dx + std::sin(a.yaw) * dy) / len;
    EXPECT_NEAR(std::abs(along), 1.0, 1e-9) << "translation " << i << " not along the yaw";
    if (along < 0.0) ++backward;
  }
  const Pose2 first = stateToPose(space, path.getState(0));
  const Pose2 last = stateToPose(space, path.getState(path.getStateCount() - 1));
  EXPECT_NEAR(first.x, start.x, 1e-12);
  EXPECT_NEAR(first.y, start.y, 1e-12);
  EXPECT_NEAR(angleDiff(first.yaw, start.yaw), 0.0, 1e-12);
  EXPECT_NEAR(last.x, goal.x, 1e-9);
  EXPECT_NEAR(last.y, goal.y, 1e-9);
  EXPECT_NEAR(angleDiff(last.yaw, goal.yaw), 0.0, 1e-9);
  return backward;
}

std::shared_ptr<const Scene> parkingScene(const benchmr::Query& q) {
  const auto poly = test::dataDir() / "polygon";
  auto scene = std::make_shared<Scene>(loadScene((poly / (std::string(q.map) + ".svg")).string()));
  scene->robot.footprint = loadFootprint((poly / benchmr::footprintFor(q.map)).string());
  scene->start = q.start;
  scene->goal = q.goal;
  return scene;
}

double cpuMs(const timespec& a, const timespec& b) {
  return 1e3 * (b.tv_sec - a.tv_sec) + 1e-6 * (b.tv_nsec - a.tv_nsec);
}

// A 12 m x 6 m room with a dead-end corridor (inner width 0.7 m, x in [6, 11]) too narrow for
// the 1.0 m x 0.5 m robot to turn in (its half diagonal is 0.56 m). The robot starts inside,
// facing the dead end: the only way out is backwards.
std::shared_ptr<const Scene> deadEndScene() {
  auto s = std::make_shared<Scene>();
  s->name = "dead_end";
  s->bounds = Bounds(0, 0, 12, 6);
  s->obstacles.push_back(Polygon::rectangle(5.5, 0.2, 8.75, 2.55));  // y in [2.45, 2.65]
  s->obstacles.push_back(Polygon::rectangle(5.5, 0.2, 8.75, 3.45));  // y in [3.35, 3.55]
  s->obstacles.push_back(Polygon::rectangle(0.2, 1.1, 11.1, 3.0));   // the dead end
  s->robot.footprint = Polygon::rectangle(1.0, 0.5);
  s->start = Pose2(9.0, 3.0, 0.0);
  s->goal = Pose2(2.0, 1.0, kPi / 2);
  return s;
}

}  // namespace

// (a), (f): every parking query the throw-away BFS over (cell, heading) found reachable is
// solved, including parking2 #3 / #4, whose start has no free 3 x 3 connection (INVALID_START
// before). parking3 #4 (a parallel spot the car can only leave by driving arcs) stays
// unreachable on this lattice and must end with ABORT, not INVALID_START.
TEST(AStarHeading, SolvesTheParkingQueries) {
  WMRNAV_REQUIRE_DATA("polygon/car.svg");
  for (const auto& q : benchmr::polygonQueries()) {
    const std::string label = std::string(q.map) + "#" + std::to_string(q.index);
    if (label.rfind("parking", 0) != 0) continue;
    SCOPED_TRACE(label);
    auto ss = makeSimpleSetup(parkingScene(q));
    auto astar = headingAStar(*ss, 0.1);
    timespec c0{}, c1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    const ob::PlannerStatus st = ss->solve(60.0);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    std::printf("  %-11s status %-2d length %7.3f m backward %zu expansions %8llu  %6.0f ms CPU\n",
                label.c_str(), int(ob::PlannerStatus::StatusType(st)), astar->lastPathLength(),
                astar->lastBackwardMoves(), static_cast<unsigned long long>(astar->expansions()),
                cpuMs(c0, c1));
    EXPECT_TRUE(astar->usesFastPath());
    EXPECT_NE(st, ob::PlannerStatus::INVALID_START);
    // parking3#4 needs 32 headings (the automatic choice for the car since issue 11).
    EXPECT_EQ(astar->effectiveHeadings(), 32);
    ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION);
    const int backward = checkPath(*ss, q.start, q.goal);
    EXPECT_EQ(backward, static_cast<int>(astar->lastBackwardMoves()));
    EXPECT_GE(astar->lastPathLength(), std::hypot(q.goal.x - q.start.x, q.goal.y - q.start.y));
  }
}

// (f) separately: the two queries whose start used to be INVALID_START.
TEST(AStarHeading, ParkingStartsInABayConnect) {
  WMRNAV_REQUIRE_DATA("polygon/car.svg");
  for (const auto& q : benchmr::polygonQueries()) {
    if (std::string(q.map) != "parking2" || (q.index != 3 && q.index != 4)) continue;
    auto ss = makeSimpleSetup(parkingScene(q));
    auto astar = headingAStar(*ss, 0.1);
    const auto st = ss->solve(60.0);
    EXPECT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << q.index;
    checkPath(*ss, q.start, q.goal);
  }
}

// parking3 #4 starts in a parallel spot where the car can only turn about -0.2..+0.3 rad: the
// 16-heading turn steps (26.6 / 18.4 deg) are too coarse, 32 headings (8-14 deg) get it out.
TEST(AStarHeading, ThirtyTwoHeadingsLeaveTheParallelSpot) {
  WMRNAV_REQUIRE_DATA("polygon/car.svg");
  const auto& q = benchmr::polygonQueries()[14];
  ASSERT_EQ(std::string(q.map) + "#" + std::to_string(q.index), "parking3#4");
  auto ss = makeSimpleSetup(parkingScene(q));
  auto astar = headingAStar(*ss, 0.1);
  EXPECT_TRUE(astar->params().setParam("headings", "32"));
  ASSERT_EQ(ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GE(checkPath(*ss, q.start, q.goal), 1);  // backs and forths out of the spot
  EXPECT_GE(astar->lastPathLength(), std::hypot(q.goal.x - q.start.x, q.goal.y - q.start.y));
}

// max_expansions and approximate solutions on a goal enclosed by a ring.
TEST(AStarHeading, ExpansionLimitAndApproximate) {
  auto ring = test::ringSetup();
  og::SimpleSetup& ss = *ring;
  auto astar = headingAStar(ss, 0.2);
  astar->setHeadings(8);
  EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::ABORT);
  EXPECT_FALSE(ss.haveSolutionPath());
  const auto all = astar->expansions();
  EXPECT_GT(all, 1000u);
  ss.clear();
  astar->setMaxExpansions(100);
  EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::ABORT);
  EXPECT_EQ(astar->expansions(), 100u);
  astar->setMaxExpansions(0);
  astar->setApproximateSolutions(true);
  ss.clear();
  EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::APPROXIMATE_SOLUTION);
  ASSERT_TRUE(ss.haveSolutionPath());
  auto& path = ss.getSolutionPath();
  const auto* last = path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
  EXPECT_NEAR(std::hypot(last->getX() - 7.0, last->getY() - 7.0), 1.5, 0.3);
}

// (b): the dead end needs a backward move; the cell lattice and the heading lattice without
// reverse cannot leave it.
TEST(AStarHeading, DeadEndNeedsReversing) {
  const auto scene = deadEndScene();
  {
    auto ss = makeSimpleSetup(scene);
    auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
    astar->setResolution(0.1);
    astar->setLattice("cell");  // the default (auto) is the heading lattice for this robot
    ss->setPlanner(astar);
    EXPECT_NE(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(ss->haveExactSolutionPath());
  }
  {
    auto ss = makeSimpleSetup(scene);
    auto astar = headingAStar(*ss, 0.1);
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    const int backward = checkPath(*ss, *scene->start, *scene->goal);
    EXPECT_GE(backward, 1);
    EXPECT_GE(astar->lastBackwardMoves(), 1u);
    // It leaves the corridor backwards: the first translation points against the yaw.
    EXPECT_GE(astar->lastPathLength(), std::hypot(7.0, 2.0));
  }
  {
    auto ss = makeSimpleSetup(scene);
    auto astar = headingAStar(*ss, 0.1);
    EXPECT_TRUE(astar->params().setParam("reverse", "0"));
    const auto st = ss->solve(10.0);
    EXPECT_EQ(st, ob::PlannerStatus::ABORT);
    EXPECT_FALSE(ss->haveSolutionPath());
  }
  {
    // A higher reverse cost still has to reverse, and pays for it.
    auto ss = makeSimpleSetup(scene);
    auto astar = headingAStar(*ss, 0.1);
    astar->setReverseCost(2.0);
    ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GE(checkPath(*ss, *scene->start, *scene->goal), 1);
  }
}

// (c): in the open the heading lattice with 8 headings contains every path of the cell lattice
// (same moves, rotations free), so it is never longer. It can be shorter because its start/goal
// connections also run straight along the start's / goal's heading line for up to 3 m, at any
// angle (each saves at most 8.2 % of its length against an octile path, <= 0.25 m), and because
// the cell lattice leaves the goal connection out of A*'s ordering (<= ~1.5 cells).
TEST(AStarHeading, OpenSceneAgreesWithCellLattice) {
  auto s = std::make_shared<Scene>();
  s->bounds = Bounds(0, 0, 10, 8);
  s->robot.footprint = Polygon::rectangle(0.5, 0.4);
  s->start = Pose2(1.0, 1.2, 0.3);
  s->goal = Pose2(8.7, 6.1, -1.0);
  const std::shared_ptr<const Scene> scene = s;
  auto run = [&](const std::string& lattice, int headings, double& len) {
    auto ss = makeSimpleSetup(scene);
    auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
    astar->setResolution(0.1);
    astar->setLattice(lattice);
    astar->setHeadings(headings);
    astar->setAnyAngle(false);  // the 8-connected cell lattice against 8 headings
    ss->setPlanner(astar);
    EXPECT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    len = astar->lastPathLength();
    if (lattice == "heading") {
      EXPECT_EQ(checkPath(*ss, *scene->start, *scene->goal), 0);  // no reason to reverse here
    }
  };
  double cell, h8, h16;
  run("cell", 8, cell);
  run("heading", 8, h8);
  run("heading", 16, h16);
  const double straight = std::hypot(7.7, 4.9);
  EXPECT_GE(h8, straight);
  EXPECT_GE(h16, straight);
  EXPECT_LE(h8, cell + 1e-9);
  EXPECT_GE(h8, cell - 2 * 0.25 - 0.15);
  EXPECT_LE(h16, h8 + 1e-9);
  // The 16-grid distance is within 1 % of the straight line; the octile one within 8.2 %.
  EXPECT_LT(h16, straight * 1.02 + 0.3);
}

// (d): the parameters through the ParamSet, bad values rejected.
TEST(AStarHeading, Parameters) {
  auto ss = makeSimpleSetup(deadEndScene());
  AStar astar(ss->getSpaceInformation());
  auto& p = astar.params();
  for (const char* k : {"lattice", "headings", "reverse", "reverse_cost", "turn_cost"})
    EXPECT_TRUE(p.hasParam(k)) << k;
  EXPECT_EQ(astar.getLattice(), "auto");
  EXPECT_EQ(astar.getHeadings(), 0);  // automatic
  EXPECT_TRUE(p.setParam("lattice", "cell"));
  EXPECT_FALSE(p.setParam("lattice", "hex"));
  EXPECT_TRUE(p.setParam("lattice", "auto"));
  {
    auto autoPlanner = std::make_shared<AStar>(ss->getSpaceInformation());
    ss->setPlanner(autoPlanner);
    ss->setup();
    EXPECT_EQ(autoPlanner->effectiveLattice(), "heading");  // 1.0 x 0.5 m: not close to a disc
    EXPECT_EQ(autoPlanner->effectiveHeadings(), 32);  // circumscribed / inscribed 2.2: elongated
    EXPECT_NE(autoPlanner->automaticChoices().find("(auto)"), std::string::npos);
  }
  EXPECT_TRUE(astar.getReverse());
  EXPECT_EQ(astar.getReverseCost(), 1.0);
  EXPECT_EQ(astar.getTurnCost(), 0.0);
  EXPECT_TRUE(p.setParam("lattice", "heading"));
  EXPECT_EQ(astar.getLattice(), "heading");
  EXPECT_FALSE(p.setParam("lattice", "cells"));
  EXPECT_EQ(astar.getLattice(), "heading");
  EXPECT_TRUE(p.setParam("headings", "8"));
  EXPECT_EQ(astar.getHeadings(), 8);
  EXPECT_FALSE(p.setParam("headings", "12"));
  EXPECT_EQ(astar.getHeadings(), 8);
  EXPECT_TRUE(p.setParam("reverse", "0"));
  EXPECT_FALSE(astar.getReverse());
  EXPECT_TRUE(p.setParam("reverse_cost", "1.5"));
  EXPECT_EQ(astar.getReverseCost(), 1.5);
  EXPECT_FALSE(p.setParam("reverse_cost", "0.9"));
  EXPECT_EQ(astar.getReverseCost(), 1.5);
  EXPECT_TRUE(p.setParam("turn_cost", "0.25"));
  EXPECT_EQ(astar.getTurnCost(), 0.25);
  EXPECT_FALSE(p.setParam("turn_cost", "-0.1"));
  EXPECT_EQ(astar.getTurnCost(), 0.25);
  EXPECT_THROW(astar.setHeadings(4), std::invalid_argument);
  EXPECT_THROW(astar.setReverseCost(std::nan("")), std::invalid_argument);
  EXPECT_THROW(astar.setTurnCost(INFINITY), std::invalid_argument);
  EXPECT_THROW(astar.setLattice(""), std::invalid_argument);
}

// A turn cost makes rotations expensive: the path may get longer but never turns more.
TEST(AStarHeading, TurnCostTradesLengthForRotation) {
  // Length against rotation alone: without the clearance cost (it trades length for clearance).
  auto ss0 = makeSimpleSetup(deadEndScene());
  auto a0 = headingAStar(*ss0, 0.1);
  a0->setClearanceWeight(0.0);
  a0->setClearanceFloor("0");
  ASSERT_EQ(ss0->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  auto ss1 = makeSimpleSetup(deadEndScene());
  auto a1 = headingAStar(*ss1, 0.1);
  a1->setClearanceWeight(0.0);
  a1->setClearanceFloor("0");
  a1->setTurnCost(2.0);
  ASSERT_EQ(ss1->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  auto rotation = [](og::SimpleSetup& ss) {
    double r = 0.0;
    const auto& path = ss.getSolutionPath();
    const auto& space = *ss.getStateSpace();
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
      r += std::abs(angleDiff(stateToPose(space, path.getState(i)).yaw,
                              stateToPose(space, path.getState(i - 1)).yaw));
    return r;
  };
  EXPECT_GE(a1->lastPathLength(), a0->lastPathLength() - 1e-9);
  EXPECT_LE(rotation(*ss1), rotation(*ss0) + 1e-9);
}

// (e): a 1 ms limit on a big map returns TIMEOUT, quickly (loose bound: the machine is shared).
TEST(AStarHeading, TimeoutHonoured) {
  auto scene = std::make_shared<Scene>();
  scene->grid = OccupancyGrid(2048, 2048, 0.05);
  scene->bounds = scene->grid->bounds();
  scene->robot.footprint = Polygon::rectangle(0.5, 0.4);
  scene->start = Pose2(1.0, 1.0, 0.0);
  scene->goal = Pose2(101.0, 101.0, 0.0);
  auto ss = makeSimpleSetup(std::shared_ptr<const Scene>(scene));
  auto astar = headingAStar(*ss, 0.05);
  astar->setHeuristic("zero");  // Dijkstra over 67 M states: far more than 1 ms of work
  ss->setup();
  double best = 1e9;
  for (int attempt = 0; attempt < 3; ++attempt) {
    ss->clear();
    timespec c0{}, c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    const auto status = ss->solve(0.001);
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_NE(astar->lastFailure().find("time limit"), std::string::npos) << astar->lastFailure();
    best = std::min(best, cpuMs(c0, c1));
  }
  EXPECT_LT(best, 50.0);
}

// The generic validity path (a user lambda) finds a valid path too, and planner data lists the
// expanded (cell, heading) states.
TEST(AStarHeading, GenericPathAndPlannerData) {
  auto disc = test::discSetup();
  og::SimpleSetup& ss = *disc;
  const auto& space = ss.getStateSpace();
  auto astar = headingAStar(ss, 0.2);
  ASSERT_EQ(ss.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(astar->usesFastPath());
  checkPath(ss, Pose2(1.0, 1.2, 2.0), Pose2(9.0, 9.0, -1.0));
  EXPECT_GT(astar->lastPathLength(), std::hypot(8.0, 7.8));
  ob::PlannerData data(ss.getSpaceInformation());
  ss.getPlannerData(data);
  EXPECT_EQ(data.numVertices(), astar->expansions() + 1);
  EXPECT_EQ(data.numEdges(), astar->expansions());
  EXPECT_EQ(data.numStartVertices(), 1u);
  // clear() + solve gives the same path.
  const auto first = ss.getSolutionPath();
  ss.clear();
  ASSERT_EQ(ss.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& second = ss.getSolutionPath();
  ASSERT_EQ(first.getStateCount(), second.getStateCount());
  for (std::size_t i = 0; i < first.getStateCount(); ++i)
    EXPECT_EQ(space->distance(first.getState(i), second.getState(i)), 0.0);
}

// On a 2-D RealVector space "heading" is the cell search.
TEST(AStarHeading, RealVectorSameAsCell) {
  auto run = [](bool heading) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State* s) {
      const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return !(v[0] > 4.0 && v[0] < 6.0 && v[1] < 8.0);
    });
    ob::ScopedState<> a(space), g(space);
    a[0] = 1.0;
    a[1] = 1.0;
    g[0] = 9.0;
    g[1] = 1.0;
    ss.setStartAndGoalStates(a, g);
    auto astar = std::make_shared<AStar>(ss.getSpaceInformation());
    if (heading) astar->setLattice("heading");
    ss.setPlanner(astar);
    EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    return std::make_pair(astar->lastPathLength(), astar->expansions());
  };
  const auto c = run(false), h = run(true);
  EXPECT_EQ(c.first, h.first);
  EXPECT_EQ(c.second, h.second);
}

// Issue 11, the OMPL contract: clear() forgets everything a query produced (search state, the
// configuration space and its cached exact verdicts), so the solve after clear() does exactly the
// same work as the first one: same expansions, same number of exact collision checks. Without
// clear() the second solve reuses the cached verdicts (fewer or equal exact checks).
TEST(AStarHeading, SolveAfterClearDoesTheSameWork) {
  WMRNAV_REQUIRE_DATA("polygon/car.svg");
  for (const char* lattice : {"heading", "cell"}) {
    SCOPED_TRACE(lattice);
    const auto& q = benchmr::polygonQueries()[10];  // parking3 #0
    auto ss = makeSimpleSetup(parkingScene(q));
    auto astar = headingAStar(*ss, 0.1);
    ASSERT_TRUE(astar->params().setParam("lattice", lattice));
    // The car on the cell lattice exhausts it (twice: above the clearance floor, then without
    // it); with any-angle every expansion also runs an exact line-of-sight check of the car,
    // which under ASan outlasts the 60 s limit. The contract under test is clear()'s, so the
    // 8-connected cell lattice is used here.
    if (std::string(lattice) == "cell") ASSERT_TRUE(astar->params().setParam("any_angle", "0"));
    const ob::PlannerStatus::StatusType first = ss->solve(60.0);
    const std::uint64_t e1 = astar->expansions(), x1 = astar->exactChecks();
    EXPECT_GT(x1, 0u);
    for (int run = 0; run < 2; ++run) {
      ss->clear();
      EXPECT_EQ(ob::PlannerStatus::StatusType(ss->solve(60.0)), first);
      EXPECT_EQ(astar->expansions(), e1);
      EXPECT_EQ(astar->exactChecks(), x1);
    }
  }
}
