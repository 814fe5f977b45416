#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wmrnav/core/Error.h"
#include "wmrnav/robot/DiffDrive.h"

namespace wmrnav {
namespace {

RobotDescription robot() {
  RobotDescription r;
  r.wheelRadius = 0.05;
  r.halfAxle = 0.2;
  r.maxWheelSpeed = 20.0;
  return r;
}

TEST(DiffDrive, StraightLineMatchesClosedForm) {
  const DiffDrive dd(robot());
  const Pose2 p0(1.0, -2.0, 0.7);
  const WheelSpeeds w{10.0, 10.0};  // v = 0.5 m/s
  for (Integrator m : {Integrator::kExactArc, Integrator::kRk4}) {
    const Pose2 p = dd.integrate(p0, w, 4.0, 200, m);
    EXPECT_NEAR(p.x, 1.0 + 2.0 * std::cos(0.7), 1e-12);
    EXPECT_NEAR(p.y, -2.0 + 2.0 * std::sin(0.7), 1e-12);
    EXPECT_NEAR(p.yaw, 0.7, 1e-14);
  }
}

TEST(DiffDrive, PureRotationStaysInPlaceAndTurnsCcwWhenRightFaster) {
  const DiffDrive dd(robot());
  const Pose2 p0(0.3, 0.4, 0.0);
  const WheelSpeeds w{4.0, -4.0};  // omega = r/(2L) * 8 = 1 rad/s, CCW (REP-103)
  EXPECT_NEAR(dd.toTwist(w).omega, 1.0, 1e-15);
  EXPECT_NEAR(dd.toTwist(w).v, 0.0, 1e-15);
  for (Integrator m : {Integrator::kExactArc, Integrator::kRk4}) {
    const Pose2 p = dd.integrate(p0, w, 1.5, 75, m);
    EXPECT_NEAR(p.x, 0.3, 1e-14);
    EXPECT_NEAR(p.y, 0.4, 1e-14);
    EXPECT_NEAR(p.yaw, 1.5, 1e-12);
  }
  // Half a turn and a bit: yaw wraps into (-pi, pi].
  const Pose2 q = dd.integrate(p0, w, 4.0, 10);
  EXPECT_NEAR(q.yaw, 4.0 - 2.0 * kPi, 1e-12);
}

TEST(DiffDrive, ConstantCurvatureArcMatchesClosedForm) {
  const DiffDrive dd(robot());
  const Twist tw{0.4, 0.8};  // radius 0.5 m, turning left
  const WheelSpeeds w = dd.toWheels(tw);
  EXPECT_NEAR(w.uR, (0.4 + 0.8 * 0.2) / 0.05, 1e-12);
  EXPECT_NEAR(w.uL, (0.4 - 0.8 * 0.2) / 0.05, 1e-12);
  const Pose2 p0(0.0, 0.0, 0.3);
  const double R = tw.v / tw.omega;
  for (double T : {0.5, 2.0, 7.0}) {
    const double th = 0.3 + tw.omega * T;
    // Centre of the circle is R to the left of the start pose.
    const double cx = -R * std::sin(0.3), cy = R * std::cos(0.3);
    const double ex = cx + R * std::sin(th), ey = cy - R * std::cos(th);
    const Pose2 a = dd.integrate(p0, w, T, 1);  // one exact step over the whole arc
    EXPECT_NEAR(a.x, ex, 1e-12);
    EXPECT_NEAR(a.y, ey, 1e-12);
    EXPECT_NEAR(angleDiff(a.yaw, wrapAngle(th)), 0.0, 1e-12);
    const Pose2 b = dd.integrate(p0, w, T, static_cast<int>(T * 50), Integrator::kRk4);
    EXPECT_NEAR(b.x, ex, 1e-8);
    EXPECT_NEAR(b.y, ey, 1e-8);
    EXPECT_NEAR(angleDiff(b.yaw, wrapAngle(th)), 0.0, 1e-12);
  }
}

TEST(DiffDrive, Rk4AgreesWithExactArcAndConvergesAtFourthOrder) {
  const DiffDrive dd(robot());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int i = 0; i < 100; ++i) {
    const WheelSpeeds w{u(rng), u(rng)};
    const Pose2 p0(u(rng) * 0.1, u(rng) * 0.1, u(rng) * 0.15);
    const Pose2 e = dd.stepExact(p0, w, 0.02);
    const Pose2 k = dd.stepRk4(p0, w, 0.02);
    // |v| <= 1 m/s, |omega| <= 5 rad/s over 20 ms: local error ~ v dt (omega dt)^4 / 120.
    EXPECT_NEAR(k.x, e.x, 1e-9);
    EXPECT_NEAR(k.y, e.y, 1e-9);
    EXPECT_NEAR(angleDiff(k.yaw, e.yaw), 0.0, 1e-14);
  }
  // Halving the step cuts the global error by ~16.
  const WheelSpeeds w{18.0, 2.0};
  const Pose2 exact = dd.stepExact(Pose2(), w, 3.0);
  auto err = [&](int n) {
    const Pose2 p = dd.integrate(Pose2(), w, 3.0, n, Integrator::kRk4);
    return std::hypot(p.x - exact.x, p.y - exact.y);
  };
  const double e1 = err(20), e2 = err(40);
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

TEST(DiffDrive, TwistWheelRoundTrip) {
  const DiffDrive dd(robot());
  const Twist t{0.37, -1.2};
  const Twist back = dd.toTwist(dd.toWheels(t));
  EXPECT_NEAR(back.v, t.v, 1e-15);
  EXPECT_NEAR(back.omega, t.omega, 1e-15);
}

TEST(DiffDrive, SaturationKeepsCurvatureExactly) {
  const DiffDrive dd(robot());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> v(-3.0, 3.0), om(-15.0, 15.0);
  int saturated = 0;
  for (int i = 0; i < 1000; ++i) {
    const Twist t{v(rng), om(rng)};
    const WheelSpeeds raw = dd.toWheels(t);
    const WheelSpeeds s = dd.saturate(raw);
    EXPECT_LE(std::abs(s.uR), 20.0 * (1 + 1e-15));
    EXPECT_LE(std::abs(s.uL), 20.0 * (1 + 1e-15));
    if (std::max(std::abs(raw.uR), std::abs(raw.uL)) > 20.0) {
      ++saturated;
      EXPECT_NEAR(std::max(std::abs(s.uR), std::abs(s.uL)), 20.0, 1e-12);
    }
    // Same ratio of wheel speeds => same curvature omega/v, to rounding.
    const Twist st = dd.toTwist(s);
    EXPECT_NEAR(st.omega * t.v, t.omega * st.v, 1e-12 * (1 + std::abs(t.omega * st.v)));
    EXPECT_GE(st.v * t.v, 0.0);
    EXPECT_GE(st.omega * t.omega, 0.0);
  }
  EXPECT_GT(saturated, 100);
  const WheelSpeeds bad = dd.saturate({std::nan(""), 1.0});
  EXPECT_EQ(bad.uR, 0.0);
  EXPECT_EQ(bad.uL, 0.0);
}

// RobotDescription::curvatureAt: at that curvature and speed the outer wheel runs exactly at its
// limit (eq. 21), below it both wheels are within, above it the faster one exceeds it.
TEST(DiffDrive, CurvatureAtSpeedPutsTheOuterWheelAtItsLimit) {
  const RobotDescription r = robot();  // r 0.05 m, L 0.2 m, u_max 20 rad/s: top speed 1 m/s
  EXPECT_DOUBLE_EQ(r.curvatureAt(0.5), (1.0 / 0.5 - 1.0) / 0.2);  // 5 1/m
  EXPECT_EQ(r.curvatureAt(1.0), 0.0);
  EXPECT_EQ(r.curvatureAt(2.0), 0.0);
  EXPECT_TRUE(std::isinf(r.curvatureAt(0.0)));
  const DiffDrive dd(r);
  for (double v : {0.1, 0.37, 0.8}) {
    const double k = r.curvatureAt(v);
    for (double sign : {1.0, -1.0}) {
      const WheelSpeeds at = dd.toWheels({v, sign * k * v});
      EXPECT_NEAR(std::max(std::abs(at.uR), std::abs(at.uL)), r.maxWheelSpeed, 1e-12) << v;
      const WheelSpeeds below = dd.toWheels({v, sign * 0.99 * k * v});
      EXPECT_LT(std::max(std::abs(below.uR), std::abs(below.uL)), r.maxWheelSpeed);
      const WheelSpeeds above = dd.toWheels({v, sign * 1.01 * k * v});
      EXPECT_GT(std::max(std::abs(above.uR), std::abs(above.uL)), r.maxWheelSpeed);
    }
  }
  EXPECT_TRUE(std::isinf(r.maxCurvature));  // a differential drive turns on the spot
}

TEST(DiffDrive, AccelerationLimitPerStep) {
  RobotDescription r = robot();
  r.maxWheelAccel = 10.0;
  const DiffDrive dd(r);
  const WheelSpeeds prev{1.0, 1.0};
  const WheelSpeeds out = dd.limitAcceleration(prev, {11.0, 6.0}, 0.1);  // allowed change 1.0
  EXPECT_NEAR(out.uR, 2.0, 1e-12);
  EXPECT_NEAR(out.uL, 1.5, 1e-12);
  const WheelSpeeds small = dd.limitAcceleration(prev, {1.5, 0.6}, 0.1);
  EXPECT_EQ(small.uR, 1.5);
  EXPECT_EQ(small.uL, 0.6);
  EXPECT_THROW(dd.limitAcceleration(prev, prev, 0.0), InvalidArgument);
  const DiffDrive unlimited(robot());
  EXPECT_EQ(unlimited.limitAcceleration(prev, {19.0, -19.0}, 0.02).uR, 19.0);
}

TEST(DiffDrive, RejectsInvalidRobot) {
  RobotDescription r = robot();
  r.wheelRadius = 0.0;
  EXPECT_THROW(DiffDrive{r}, InvalidArgument);
  const DiffDrive dd(robot());
  EXPECT_THROW(dd.integrate(Pose2(), {}, 1.0, 0), InvalidArgument);
}

}  // namespace
}  // namespace wmrnav
