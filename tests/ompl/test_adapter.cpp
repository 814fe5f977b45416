// The OMPL adapter: footprint validity, exact motion validation, and makeSimpleSetup with stock
// OMPL planners on real scenes.
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <atomic>

#include "TestData.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/FootprintMotionValidator.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace wmrnav;

namespace {

// 10 m x 6 m room, a wall at x in [4.9, 5.1] with a 1.2 m gap at the top.
Scene wallScene() {
  Scene s;
  s.name = "wall";
  s.bounds = Bounds(0, 0, 10, 6);
  s.obstacles.push_back(Polygon::rectangle(0.2, 4.8, 5.0, 2.4));
  s.robot.footprint = Polygon::rectangle(0.5, 0.4);
  s.start = Pose2(1.0, 1.0, 0.0);
  s.goal = Pose2(9.0, 1.0, 0.0);
  return s;
}

void expectPathValid(const og::SimpleSetup& ss) {
  const auto& si = ss.getSpaceInformation();
  const auto& path = const_cast<og::SimpleSetup&>(ss).getSolutionPath();
  ASSERT_GE(path.getStateCount(), 2u);
  for (std::size_t i = 0; i < path.getStateCount(); ++i) EXPECT_TRUE(si->isValid(path.getState(i)));
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << "segment " << i;
}

}  // namespace

TEST(FootprintValidityChecker, SE2AndRealVectorStates) {
  auto scene = std::make_shared<const Scene>(wallScene());
  auto ss = makeSimpleSetup(scene);
  const auto& si = ss->getSpaceInformation();
  ob::ScopedState<ob::SE2StateSpace> s(si->getStateSpace());
  s->setXY(1.0, 1.0);
  s->setYaw(0.3);
  EXPECT_TRUE(si->isValid(s.get()));
  s->setXY(5.0, 1.0);  // inside the wall
  EXPECT_FALSE(si->isValid(s.get()));
  s->setXY(4.6, 1.0);  // footprint front (x + 0.25) still clear of the wall face at 4.9
  s->setYaw(0.0);
  EXPECT_TRUE(si->isValid(s.get()));
  EXPECT_NEAR(si->getStateValidityChecker()->clearance(s.get()), 4.9 - 4.85, 1e-6);
  s->setYaw(kPi / 2);  // turned sideways the half-width 0.2 leaves 0.1 m
  EXPECT_NEAR(si->getStateValidityChecker()->clearance(s.get()), 4.9 - 4.8, 1e-6);
  s->setXY(-0.1, 1.0);  // reference point out of bounds
  EXPECT_FALSE(si->isValid(s.get()));

  SimpleSetupOptions rv;
  rv.realVector = true;
  auto ss2 = makeSimpleSetup(scene, rv);
  ob::ScopedState<ob::RealVectorStateSpace> p(ss2->getStateSpace());
  p[0] = 5.0;
  p[1] = 5.5;  // in the gap
  EXPECT_TRUE(ss2->getSpaceInformation()->isValid(p.get()));
  p[1] = 1.0;
  EXPECT_FALSE(ss2->getSpaceInformation()->isValid(p.get()));
  EXPECT_EQ(footprintChecker(*ss2->getSpaceInformation()) != nullptr, true);
}

TEST(FootprintValidityChecker, RejectsOtherStateSpaces) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  space->setBounds(0, 1);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  EXPECT_THROW(FootprintValidityChecker(si, std::make_shared<const Scene>(wallScene())),
               InvalidArgument);
}

TEST(FootprintMotionValidator, DetectsThinWallBetweenValidStates) {
  Scene sc = wallScene();
  sc.obstacles.clear();
  sc.obstacles.push_back(Polygon::rectangle(0.001, 2.0, 5.0, 3.0));  // 1 mm thick
  auto ss = makeSimpleSetup(std::make_shared<const Scene>(sc));
  const auto& si = ss->getSpaceInformation();
  ob::ScopedState<ob::SE2StateSpace> a(si->getStateSpace()), b(si->getStateSpace());
  a->setXY(2.0, 3.0);
  a->setYaw(0.0);
  b->setXY(8.0, 3.0);
  b->setYaw(0.0);
  ASSERT_TRUE(si->isValid(a.get()));
  ASSERT_TRUE(si->isValid(b.get()));
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));

  std::pair<ob::State*, double> last(si->allocState(), 0.0);
  EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
  // The footprint front (x + 0.25) reaches the wall face at x = 4.9995 at fraction ~0.458.
  const double expected = (4.9995 - 0.25 - 2.0) / 6.0;
  EXPECT_NEAR(last.second, expected, 1e-4);
  EXPECT_TRUE(si->isValid(last.first));
  si->freeState(last.first);

  b->setXY(2.0, 5.0);  // parallel to the wall: free
  EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
}

TEST(MakeSimpleSetup, RejectsInconsistentScene) {
  Scene s = wallScene();
  s.bounds = Bounds();
  EXPECT_THROW(makeSimpleSetup(s), InvalidArgument);
}

class StockPlanners : public ::testing::TestWithParam<std::string> {};

TEST_P(StockPlanners, SolveShippedScenes) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(42);  // once per process, before any sampler exists
  // The narrow passage (a 0.42 m slot, 1 m long, for a 0.6 x 0.3 m footprint: a thin tube in SE2)
  // is the case uniform sampling is known to be bad at; RRT* and PRM do not reliably find it in
  // seconds (docs/BENCHMARKS.md), so here only RRTConnect has to. A* solves it exactly.
  std::vector<std::string> names = {"default.yaml", "office.yaml"};
  if (GetParam() == "RRTConnect") names.push_back("narrow_passage.yaml");
  for (const auto& name : names) {
    const auto file = test::projectMap(name);
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "scene not found: " << file;
    auto scene = std::make_shared<const Scene>(loadScene(file.string()));
    auto ss = makeSimpleSetup(scene);
    const auto& si = ss->getSpaceInformation();
    ob::PlannerPtr planner;
    if (GetParam() == "RRTConnect")
      planner = std::make_shared<og::RRTConnect>(si);
    else if (GetParam() == "RRTstar")
      planner = std::make_shared<og::RRTstar>(si);
    else
      planner = std::make_shared<og::PRM>(si);
    ss->setPlanner(planner);
    // Stop at the first exact solution (RRT* and PRM would use their whole budget): a wall-clock
    // budget that is generous on an idle machine is not on a loaded CI runner, so the time limit
    // here is only a guard against a hang.
    const double limit = name == "narrow_passage.yaml" ? 60.0 : 30.0;
    // RRT* reports solutions to the problem definition only when solve() returns, so its first
    // solution is seen through the intermediate-solution callback.
    std::atomic<bool> found{false};
    ss->getProblemDefinition()->setIntermediateSolutionCallback(
        [&found](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
          found = true;
        });
    const auto pdef = ss->getProblemDefinition();
    const auto status = ss->solve(ob::plannerOrTerminationCondition(
        ob::timedPlannerTerminationCondition(limit),
        ob::PlannerTerminationCondition([&] { return found.load() || pdef->hasExactSolution(); })));
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << GetParam() << " on " << name;
    if (status == ob::PlannerStatus::EXACT_SOLUTION) expectPathValid(*ss);
  }
}

INSTANTIATE_TEST_SUITE_P(Ompl, StockPlanners, ::testing::Values("RRTConnect", "RRTstar", "PRM"));

TEST(MakeSimpleSetup, SolvesWallSceneWithRRTConnect) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(7);
  auto ss = makeSimpleSetup(wallScene());
  ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
  ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
  expectPathValid(*ss);
  // The path must pass through the gap above the wall (y > 4.8 at x = 5).
  auto path = ss->getSolutionPath();
  path.interpolate(400);
  bool throughGap = false;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* s = path.getState(i)->as<ob::SE2StateSpace::StateType>();
    if (std::abs(s->getX() - 5.0) < 0.2 && s->getY() > 4.8) throughGap = true;
  }
  EXPECT_TRUE(throughGap);
}
