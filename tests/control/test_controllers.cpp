#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "SyntheticPaths.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/KanayamaController.h"
#include "wmrnav/control/PurePursuit.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

struct Case {
  const char* path;
  std::function<ReferencePath()> make;
  double maxCrossTrack;  // bound on the maximum cross-track error starting on the path [m]
};

const Case kCases[] = {
    {"straight", [] { return test::straightPath(5.0); }, 0.01},
    {"arc", [] { return test::arcPath(2.0, kPi / 2); }, 0.05},
    {"s_curve", [] { return test::sCurvePath(1.5); }, 0.15},
    {"corner", [] { return test::cornerPath(3.0, 0.5); }, 0.2},
};

class EachController : public ::testing::TestWithParam<std::string> {};

TEST_P(EachController, ReachesGoalOnSyntheticPathsWithBoundedError) {
  const RobotDescription robot;
  for (const Case& c : kCases) {
    auto ctrl = makeController(GetParam(), robot);
    const ReferencePath path = c.make();
    SimOptions o;
    o.timeout = 60.0;
    const TrackingMetrics m = simulate(path, *ctrl, o);
    EXPECT_TRUE(m.success) << GetParam() << " on " << c.path;
    EXPECT_TRUE(m.goalReached) << c.path;
    EXPECT_LE(m.finalPositionError, 0.1) << c.path;
    EXPECT_LE(std::abs(m.finalYawError), 0.1) << c.path;
    EXPECT_LE(m.maxCrossTrack, c.maxCrossTrack) << GetParam() << " on " << c.path;
    // Not slower than half the nominal speed on average.
    EXPECT_LT(m.timeToGoal, 2.0 * path.length() / ctrl->nominalSpeed() + 5.0) << c.path;
  }
}

TEST_P(EachController, RecoversFromALateralOffset) {
  const RobotDescription robot;
  for (const Case& c : kCases) {
    auto ctrl = makeController(GetParam(), robot);
    SimOptions o;
    o.timeout = 60.0;
    o.disturbances.initialOffset = Pose2(0.0, 0.3, 0.0);
    const TrackingMetrics m = simulate(c.make(), *ctrl, o);
    EXPECT_TRUE(m.success) << GetParam() << " on " << c.path;
    EXPECT_LE(m.maxCrossTrack, 0.3 + c.maxCrossTrack + 0.05) << c.path;
  }
}

TEST_P(EachController, CloneIsIndependentAndReproducible) {
  const RobotDescription robot;
  auto a = makeController(GetParam(), robot);
  EXPECT_EQ(a->name(), GetParam());
  const ReferencePath path = test::sCurvePath();
  SimOptions o;
  o.disturbances.wheelSpeedNoise = 0.5;
  o.disturbances.seed = 42;
  const TrackingMetrics m1 = simulate(path, *a, o);
  auto b = a->clone();
  const TrackingMetrics m2 = simulate(path, *b, o);
  EXPECT_EQ(m1.steps, m2.steps);
  EXPECT_EQ(m1.rmsCrossTrack, m2.rmsCrossTrack);
  EXPECT_TRUE(m1.success);
}

INSTANTIATE_TEST_SUITE_P(All, EachController,
                         ::testing::Values("fuzzy", "fuzzy_ff", "pure_pursuit", "kanayama"));

TEST_P(EachController, FollowsAnUnsmoothedLatticePath) {
  // A raw grid path: 0.1 m vertices, a 90 degree corner with an in-place rotation sample, then
  // a 45 degree diagonal; with wheel-acceleration limits.
  std::vector<Pose2> p;
  for (int i = 0; i <= 30; ++i) p.emplace_back(0.1 * i, 0, 0);
  p.emplace_back(3.0, 0, kPi / 2);
  for (int i = 1; i <= 20; ++i) p.emplace_back(3.0, 0.1 * i, kPi / 2);
  p.emplace_back(3.0, 2.0, kPi / 4);
  for (int i = 1; i <= 15; ++i) p.emplace_back(3.0 + 0.1 * i, 2.0 + 0.1 * i, kPi / 4);
  RobotDescription robot;
  robot.maxWheelAccel = 30.0;
  auto c = makeController(GetParam(), robot);
  const SimResult r = simulateTrace(ReferencePath(p), *c, SimOptions());
  EXPECT_TRUE(r.metrics.success) << GetParam();
  EXPECT_LT(r.metrics.maxCrossTrack, 0.25) << GetParam();
  // The applied wheel speeds respect the acceleration limit at every step.
  WheelSpeeds prev{};
  for (const auto& s : r.trace) {
    ASSERT_LE(std::abs(s.applied.uR - prev.uR), 30.0 * 0.02 + 1e-9);
    ASSERT_LE(std::abs(s.applied.uL - prev.uL), 30.0 * 0.02 + 1e-9);
    prev = s.applied;
  }
}

TEST(Controller, FuzzyTurnsAroundWhenStartingBackwards) {
  // Target straight behind the robot: the no-dead-zone rules must turn it round.
  auto c = makeController("fuzzy", RobotDescription());
  SimOptions o;
  o.disturbances.initialOffset = Pose2(0.0, 0.0, kPi);
  const TrackingMetrics m = simulate(test::straightPath(5.0), *c, o);
  EXPECT_TRUE(m.success);
  EXPECT_LT(m.maxCrossTrack, 1.2);
  // The literal Table 2 has the dead zone and drives away (the rule base alone: the turn on the
  // spot the tracker makes first at a start off the path's heading is switched off).
  auto lit = std::make_shared<const CompiledFuzzyEngine>(CompiledFuzzyEngine::fromFllFile(
      FuzzyController::configPath("fuzzy/path_tracker_literal.fll")));
  FuzzyControllerOptions fo;
  fo.tracker.turnInPlaceAngle = 4.0;  // > pi: never
  FuzzyController literal(RobotDescription(), lit, Gains(), fo);
  // With it (the default) even the literal table starts right.
  FuzzyController literalTurning(RobotDescription(), lit);
  EXPECT_TRUE(simulate(test::straightPath(5.0), literalTurning, o).success);
  o.timeout = 30.0;
  const TrackingMetrics ml = simulate(test::straightPath(5.0), literal, o);
  EXPECT_FALSE(ml.success);
  EXPECT_GT(ml.finalPositionError, 5.0);
}

TEST(Controller, PhasesAndErrors) {
  auto c = makeController("pure_pursuit", RobotDescription());
  EXPECT_THROW(c->computeCommand(Pose2(), 0.0), InvalidArgument);  // no path
  c->setPath(test::straightPath(1.0));
  EXPECT_EQ(c->phase(), TrackingPhase::kTracking);
  EXPECT_THROW(c->computeCommand(Pose2(std::nan(""), 0, 0), 0.0), InvalidArgument);
  // At the goal with the wrong yaw: aligns on the spot (left, positive yaw rate), then stops.
  WheelSpeeds w = c->computeCommand(Pose2(1.0, 0.0, -0.5), 0.0);
  EXPECT_EQ(c->phase(), TrackingPhase::kAligning);
  EXPECT_NEAR(w.uR, -w.uL, 1e-12);
  EXPECT_GT(w.uR, 0.0);
  w = c->computeCommand(Pose2(1.0, 0.0, 0.01), 0.02);
  EXPECT_TRUE(c->goalReached());
  EXPECT_EQ(w.uR, 0.0);
  c->reset();
  EXPECT_FALSE(c->goalReached());
  EXPECT_THROW(makeController("dwa", RobotDescription()), InvalidArgument);
  EXPECT_EQ(controllerNames().size(), 4u);  // fuzzy, fuzzy_ff, pure_pursuit, kanayama
}

TEST(Controller, CommandsRespectWheelLimits) {
  RobotDescription robot;
  robot.maxWheelSpeed = 8.0;
  for (const auto& name : controllerNames()) {
    auto c = makeController(name, robot);
    SimOptions o;
    o.disturbances.initialOffset = Pose2(0.0, 0.5, 1.0);
    const SimResult r = simulateTrace(test::sCurvePath(), *c, o);
    ASSERT_FALSE(r.trace.empty());
    for (const auto& s : r.trace) {
      ASSERT_LE(std::abs(s.command.uR), 8.0 + 1e-12) << name;
      ASSERT_LE(std::abs(s.command.uL), 8.0 + 1e-12) << name;
    }
    EXPECT_TRUE(r.metrics.success) << name;
  }
}

}  // namespace

namespace {
// Writes each of `fields` with a distinct value as a parameter file, reads it back through
// `read` and checks that every value landed in the field of its name.
template <class Options, class Read>
void expectNumberFieldsRoundTrip(Read read) {
  Options o;
  std::string yaml;
  double v = 0.5;
  for (const auto& [name, field] : numberFields(o))
    yaml += name + ": " + std::to_string(v += 0.125) + "\n";
  Options back = read(yaml);
  v = 0.5;
  for (const auto& [name, field] : numberFields(back)) EXPECT_DOUBLE_EQ(*field, v += 0.125) << name;
}
}  // namespace

TEST(ControllerFactory, NumberFieldsAreTheParameterFileKeys) {
  expectNumberFieldsRoundTrip<PurePursuitOptions>(
      [](const std::string& y) { return purePursuitOptionsFromYaml(y, "pp.yaml"); });
  expectNumberFieldsRoundTrip<KanayamaOptions>(
      [](const std::string& y) { return kanayamaOptionsFromYaml(y, "kanayama.yaml"); });
  // The written file reads back to the same options (toYaml uses the same names).
  KanayamaOptions k;
  k.Kx = 0.123;
  k.maxLead = 1.5;
  const KanayamaOptions r = kanayamaOptionsFromYaml(toYaml(k), "k.yaml");
  EXPECT_EQ(r.Kx, k.Kx);
  EXPECT_EQ(r.maxLead, k.maxLead);
  EXPECT_THROW(purePursuitOptionsFromYaml("k_x: 1\n", "pp.yaml"), ParseError);
}

}  // namespace wmrnav
