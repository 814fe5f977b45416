// wmrnav::AStar's `margin` parameter: lattice moves and turns keep the footprint grown by it
// clear of obstacles (the configuration space is built for the grown footprint), a margin
// that does not fit gives no path, and a checker that cannot grow the footprint is refused.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <memory>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/collision/PathClearance.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"

namespace ob = ompl::base;
using namespace wmrnav;

namespace {

Polygon box(double x0, double y0, double x1, double y1) {
  return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

/// A 3 m wide hall (walls along both sides) with a pillar in the middle of the straight line from
/// start to goal: the shortest path grazes the pillar's corners.
std::shared_ptr<Scene> pillarHall() {
  auto s = std::make_shared<Scene>();
  s->name = "pillar-hall";
  s->bounds = Bounds(0, -1.5, 10, 1.5);
  s->obstacles = {box(4.5, -0.5, 5.5, 0.5), box(-1, 1.5, 11, 2.5), box(-1, -2.5, 11, -1.5)};
  s->robot.footprint = Polygon::rectangle(0.4, 0.3);
  s->start = Pose2(1.0, 0.0, 0.0);
  s->goal = Pose2(9.0, 0.0, 0.0);
  return s;
}

struct Solved {
  ob::PlannerStatus status;
  double clearance = -1.0;  // exact clearance of the path (real footprint), -1 without
  std::string failure;
};

Solved solve(const std::shared_ptr<Scene>& scene, double margin) {
  auto ss = makeSimpleSetup(scene);
  auto a = std::make_shared<AStar>(ss->getSpaceInformation());
  // Plain shortest paths (the clearance cost, where present, would keep away on its own).
  a->params().setParam("clearance_weight", "0");
  a->params().setParam("clearance_floor", "0");
  EXPECT_TRUE(a->params().setParam("margin", std::to_string(margin)));
  ss->setPlanner(a);
  Solved r;
  r.status = ss->solve(10.0);
  r.failure = a->lastFailure();
  if (r.status == ob::PlannerStatus::EXACT_SOLUTION)
    r.clearance = pathClearance(pathToPoses(ss->getSolutionPath()), CollisionWorld(*scene), 10.0);
  return r;
}

TEST(AStarMargin, PathKeepsTheMargin) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto scene = pillarHall();
  const Solved plain = solve(scene, 0.0);
  ASSERT_EQ(plain.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_LT(plain.clearance, 0.1);  // shortest: around the pillar's corners
  for (const double m : {0.1, 0.2}) {
    const Solved r = solve(scene, m);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << m << ": " << r.failure;
    // Start and goal are 1 m from everything; the lattice part keeps the grown footprint free.
    EXPECT_GE(r.clearance, m - 1e-6) << m;
  }
}

TEST(AStarMargin, TooLargeAMarginHasNoPath) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const auto scene = pillarHall();
  // Beside the pillar 1 m of room on each side: a 0.3 m wide robot grown by 0.6 m cannot pass.
  const Solved r = solve(scene, 0.6);
  // The lattice has no path (OPEN exhausted): ABORT, as AStar::solve documents.
  EXPECT_EQ(r.status, ob::PlannerStatus::ABORT) << r.status.asString() << " " << r.failure;
  auto ss = makeSimpleSetup(scene);
  auto a = std::make_shared<AStar>(ss->getSpaceInformation());
  EXPECT_FALSE(a->params().setParam("margin", "-0.1"));
  EXPECT_DOUBLE_EQ(a->getMargin(), 0.0);
}

TEST(AStarMargin, GenericCheckerIsRefusedNotIgnored) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0);
  b.setHigh(10);
  space->setBounds(b);
  ompl::geometric::SimpleSetup ss(space);
  ss.setStateValidityChecker([](const ob::State*) { return true; });
  ob::ScopedState<ob::SE2StateSpace> s(space), g(space);
  s->setXY(1, 1);
  s->setYaw(0);
  g->setXY(9, 9);
  g->setYaw(0);
  ss.setStartAndGoalStates(s, g);
  auto a = std::make_shared<AStar>(ss.getSpaceInformation());
  a->setMargin(0.2);
  ss.setPlanner(a);
  EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::ABORT);
  EXPECT_NE(a->lastFailure().find("margin"), std::string::npos) << a->lastFailure();
  a->setMargin(0.0);
  EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
}

}  // namespace
