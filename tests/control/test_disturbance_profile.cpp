#include <gtest/gtest.h>

#include <cmath>

#include "TestData.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/robot/DisturbanceProfile.h"

using namespace wmrnav;

namespace {
std::string realisticFile() { return FuzzyController::configPath("robots/realistic.yaml"); }

ReferencePath curve() {
  std::vector<Pose2> poses;
  for (int i = 0; i <= 300; ++i) {
    const double a = i * 0.01;  // quarter-ish circle of radius 2
    poses.push_back({2.0 * std::sin(a), 2.0 * (1.0 - std::cos(a)), a});
  }
  return ReferencePath(poses);
}

SimResult run(const DisturbanceProfile& p) {
  SimOptions o;
  o.disturbances.apply(p);
  o.timeout = 30.0;
  // Built-in gains, independent of the shipped (tuned) parameter file.
  auto c = std::make_unique<KanayamaController>(RobotDescription());
  return simulateTrace(curve(), *c, o);
}
}  // namespace

TEST(DisturbanceProfile, ParsesTheShippedRealisticProfileAndRejectsBadInput) {
  const DisturbanceProfile r = DisturbanceProfile::named("realistic", realisticFile());
  EXPECT_EQ(r.name, "realistic");
  EXPECT_FALSE(r.isIdeal());
  EXPECT_GT(r.motorTimeConstant, 0.0);
  EXPECT_LT(r.wheelSpeedLimitFactor, 1.0);
  EXPECT_TRUE(DisturbanceProfile::named("ideal", realisticFile()).isIdeal());
  EXPECT_THROW(DisturbanceProfile::fromYamlString("slip_mean: 0.7\n"), ParseError);
  EXPECT_THROW(DisturbanceProfile::fromYamlString("wheel_speed_limit_factor: 0\n"), ParseError);
  try {
    DisturbanceProfile::fromYamlString("seed: 1\nmotor_lag: 0.1\n", "p.yaml");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("p.yaml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("motor_lag"), std::string::npos) << e.what();
  }
}

TEST(DisturbanceProfile, ReproduciblePerSeedAndDifferentAcrossSeeds) {
  DisturbanceProfile p = DisturbanceProfile::named("realistic", realisticFile());
  const SimResult a = run(p), b = run(p);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    EXPECT_EQ(a.trace[i].pose.x, b.trace[i].pose.x);
    EXPECT_EQ(a.trace[i].applied.uR, b.trace[i].applied.uR);
  }
  p.seed = 2;
  const SimResult c = run(p);
  EXPECT_NE(a.finalPose.x, c.finalPose.x);
  EXPECT_TRUE(a.metrics.success) << a.metrics.finalPositionError;
}

TEST(DisturbanceProfile, MotorLagAndLimitsShapeTheAppliedWheelSpeeds) {
  DisturbanceProfile p;  // only a lag: deterministic
  p.motorTimeConstant = 0.2;
  const SimResult lag = run(p), ideal = run(DisturbanceProfile::ideal());
  // First step: the lag passes 1 - exp(-dt / tau) of the setpoint.
  ASSERT_GT(lag.trace.size(), 2U);
  const double alpha = 1.0 - std::exp(-(1.0 / 50.0) / 0.2);
  const double setpoint = ideal.trace[0].applied.uR;  // ideal: applied = limited command
  EXPECT_NEAR(lag.trace[0].applied.uR, alpha * setpoint, 1e-9 * std::abs(setpoint) + 1e-12);
  DisturbanceProfile s;
  s.wheelSpeedLimitFactor = 0.5;
  const SimResult sat = run(s);
  const double limit = 0.5 * RobotDescription().maxWheelSpeed;
  for (const auto& q : sat.trace) {
    EXPECT_LE(std::abs(q.applied.uR), limit + 1e-9);
    EXPECT_LE(std::abs(q.applied.uL), limit + 1e-9);
  }
  // The ideal profile changes nothing: same as no disturbances at all.
  SimOptions o;
  o.timeout = 30.0;
  auto c = std::make_unique<KanayamaController>(RobotDescription());
  const SimResult none = simulateTrace(curve(), *c, o);
  EXPECT_EQ(none.finalPose.x, ideal.finalPose.x);
  EXPECT_EQ(none.metrics.steps, ideal.metrics.steps);
}

TEST(Simulator, AbortsHopelessRunsOnCrossTrackAndStall) {
  // A robot that starts 1 m off the path exceeds a 0.5 m abort bound at once.
  SimOptions o;
  o.timeout = 30.0;
  o.abortCrossTrack = 0.5;
  o.start = Pose2{0.0, 1.0, 0.0};
  auto c = std::make_unique<KanayamaController>(RobotDescription());
  const SimResult r = simulateTrace(curve(), *c, o);
  EXPECT_TRUE(r.metrics.aborted);
  EXPECT_FALSE(r.metrics.success);
  EXPECT_FALSE(r.metrics.timedOut);
  EXPECT_LT(r.metrics.steps, 5);
  // A pure pursuit that is far too slow makes no progress: stall abort after ~2 s, not 30 s.
  PurePursuitOptions slow;
  slow.desiredSpeed = 0.01;
  slow.regulatedMinSpeed = 0.005;
  PurePursuit pp(RobotDescription(), slow);
  SimOptions s;
  s.timeout = 30.0;
  s.abortStallTime = 2.0;
  const SimResult st = simulateTrace(curve(), pp, s);
  EXPECT_TRUE(st.metrics.aborted);
  EXPECT_LT(st.metrics.steps, 50 * 10);
}
