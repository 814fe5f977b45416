// The OMPL control layer: eq. (21) propagation, fuzzy steering for oc::RRT, and tracked runs as
// oc::PathControl.
#include <gtest/gtest.h>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "TestData.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/ompl/ControlSetup.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace wmrnav;

namespace {
Scene openScene() {
  Scene s;
  s.name = "open";
  s.bounds = Bounds(0, 0, 10, 10);
  s.robot.footprint = Polygon::rectangle(0.5, 0.4);
  s.start = Pose2(1, 1, 0);
  s.goal = Pose2(8, 8, kPi / 2);
  return s;
}
}  // namespace

TEST(DiffDriveStatePropagator, MatchesExactArc) {
  auto scene = std::make_shared<const Scene>(openScene());
  auto ss = makeControlSetup(scene);
  const auto& si = ss->getSpaceInformation();
  ob::ScopedState<ob::SE2StateSpace> s(si->getStateSpace()), r(si->getStateSpace());
  s->setXY(2, 3);
  s->setYaw(0.4);
  oc::Control* c = si->allocControl();
  auto* u = c->as<oc::RealVectorControlSpace::ControlType>();
  u->values[0] = 8.0;  // u_R
  u->values[1] = 4.0;  // u_L
  si->propagate(s.get(), c, 10, r.get());
  // Closed form: v = r/2 (uR + uL) = 0.3 m/s, w = r/(2L)(uR - uL) = 0.5 rad/s, t = 0.5 s.
  const double v = 0.3, w = 0.5, t = 10 * si->getPropagationStepSize(), th = 0.4;
  EXPECT_NEAR(r->getX(), 2 + v / w * (std::sin(th + w * t) - std::sin(th)), 1e-12);
  EXPECT_NEAR(r->getY(), 3 - v / w * (std::cos(th + w * t) - std::cos(th)), 1e-12);
  EXPECT_NEAR(r->getYaw(), th + w * t, 1e-12);
  si->freeControl(c);
}

TEST(FuzzySteeringSampler, MovesTowardTarget) {
  auto scene = std::make_shared<const Scene>(openScene());
  auto ss = makeControlSetup(scene);
  const auto& si = ss->getSpaceInformation();
  FuzzySteeringSampler sampler(si.get(), scene->robot);
  ob::ScopedState<ob::SE2StateSpace> from(si->getStateSpace()), to(si->getStateSpace());
  from->setXY(2, 2);
  from->setYaw(0);
  for (const auto& target : {Pose2(4, 2, 0), Pose2(3, 4, kPi / 2), Pose2(1, 2, kPi)}) {
    poseToState(*si->getStateSpace(), target, to.get());
    const double before = si->distance(from.get(), to.get());
    ob::ScopedState<ob::SE2StateSpace> reached(to);
    oc::Control* c = si->allocControl();
    const unsigned int steps = sampler.sampleTo(c, from.get(), reached.get());
    EXPECT_GT(steps, 0u);
    EXPECT_LT(si->distance(reached.get(), to.get()), before) << target.x << "," << target.y;
    // The reported end state is the propagation of the returned control.
    ob::ScopedState<ob::SE2StateSpace> check(si->getStateSpace());
    si->propagate(from.get(), c, steps, check.get());
    EXPECT_LT(si->distance(check.get(), reached.get()), 1e-12);
    si->freeControl(c);
  }
}

TEST(FuzzySteeringSampler, OcRrtSolvesShippedScene) {
  const auto file = test::projectMap("default.yaml");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "scene not found: " << file;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(3);
  auto scene = std::make_shared<const Scene>(loadScene(file.string()));
  auto ss = makeControlSetup(scene);
  const auto& si = ss->getSpaceInformation();
  si->setDirectedControlSamplerAllocator(FuzzySteeringSampler::allocator(scene->robot));
  auto rrt = std::make_shared<oc::RRT>(si);
  rrt->setGoalBias(0.1);
  ss->setPlanner(rrt);
  ASSERT_EQ(ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss->getSolutionPath().check());
}

TEST(ToPathControl, TrackedRunPassesCheck) {
  auto scene = std::make_shared<const Scene>(openScene());
  auto ss = makeControlSetup(scene);
  const auto& si = ss->getSpaceInformation();
  si->setPropagationStepSize(0.02);
  // An S-shaped reference through open space.
  std::vector<Pose2> poses;
  for (int i = 0; i <= 400; ++i) {
    const double x = 1.0 + 7.0 * i / 400.0;
    const double y = 5.0 + 1.5 * std::sin((x - 1.0) / 7.0 * 2 * kPi);
    const double dy = 1.5 * std::cos((x - 1.0) / 7.0 * 2 * kPi) * 2 * kPi / 7.0;
    poses.emplace_back(x, y, std::atan2(dy, 1.0));
  }
  ReferencePath path(poses);
  FuzzyController flc(scene->robot, FuzzyController::defaultEngine());
  CollisionWorld world(*scene);
  SimOptions opt;
  opt.rate = 50.0;
  const SimResult run = simulateTrace(path, flc, opt, &world);
  ASSERT_TRUE(run.metrics.success);
  const oc::PathControl pc = toPathControl(si, run, 1.0 / opt.rate);
  EXPECT_EQ(pc.getControlCount(), run.trace.size());
  EXPECT_TRUE(pc.check());
  // The re-propagated end agrees with the simulator's end (same exact-arc integration).
  const Pose2 end = stateToPose(*si->getStateSpace(), pc.getState(pc.getStateCount() - 1));
  EXPECT_NEAR(end.x, run.finalPose.x, 1e-6);
  EXPECT_NEAR(end.y, run.finalPose.y, 1e-6);
}
