// Gear-aware tracking: paths with cusps (reversing) and rotations in place, as the reversing A*
// lattice plans them for parking, split into legs; every controller follows them; docking when a
// tracker passes the goal off the position tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticPaths.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/Simulator.h"

namespace wmrnav {
namespace {

// Backs up 1.5 m along -x (heading +x: reversing), bends while reversing, then drives forwards.
std::vector<Pose2> reverseThenForward() {
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  for (int i = 1; i <= 75; ++i) p.emplace_back(-0.02 * i, 0.0, 0.0);  // reverse, heading 0
  // reverse along an arc: the robot's heading turns while it backs up (centre at (-1.5, 1))
  for (int i = 1; i <= 50; ++i) {
    const double a = 0.5 * i / 50.0;                           // rad
    p.emplace_back(-1.5 - std::sin(a), 1.0 - std::cos(a), a);  // heading a, travel a + pi
  }
  // cusp: forwards along the last heading
  const Pose2 c = p.back();
  for (int i = 1; i <= 75; ++i)
    p.emplace_back(c.x + 0.02 * i * std::cos(c.yaw), c.y + 0.02 * i * std::sin(c.yaw), c.yaw);
  return p;
}

TEST(Gears, ForwardPathIsOneLegSharingThePath) {
  auto path = std::make_shared<const ReferencePath>(test::straightPath(3.0));
  const auto legs = splitAtCusps(path);
  ASSERT_EQ(legs.size(), 1u);
  EXPECT_EQ(legs[0].path.get(), path.get());
  EXPECT_EQ(legs[0].gear, 1);
  // A smooth arc within the robot's reach (kappa 2 < 10 1/m) is no corner.
  EXPECT_EQ(splitAtCusps(std::make_shared<const ReferencePath>(test::arcPath(0.5, kPi))).size(),
            1u);
}

TEST(Gears, CuspSplitsIntoReverseAndForwardLegs) {
  auto path = std::make_shared<const ReferencePath>(reverseThenForward());
  const auto legs = splitAtCusps(path);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].gear, -1);
  EXPECT_EQ(legs[1].gear, 1);
  EXPECT_DOUBLE_EQ(legs[0].s0, 0.0);
  EXPECT_NEAR(legs[1].s0, legs[0].path->length(), 1e-12);
  EXPECT_NEAR(legs[0].path->length() + legs[1].path->length(), path->length(), 1e-12);
  // The reverse leg's poses are the virtual forward vehicle's: yaw + pi, pointing along travel.
  EXPECT_NEAR(std::abs(angleDiff(legs[0].path->sample(0.5).yaw, kPi)), 0.0, 1e-9);
  // Both legs meet at the cusp.
  EXPECT_NEAR(legs[0].path->back().x, legs[1].path->front().x, 1e-12);
  EXPECT_NEAR(legs[0].path->back().y, legs[1].path->front().y, 1e-12);
}

TEST(Gears, RotationInPlaceIsACorner) {
  // 1 m along +x, turn on the spot to +y (a lattice rotation, merged into one sample), 1 m on.
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  test::appendLine(p, 1.0);
  p.emplace_back(1.0, 0.0, kPi / 2);
  test::appendLine(p, 1.0);
  auto path = std::make_shared<const ReferencePath>(p);
  const auto legs = splitAtCusps(path);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].gear, 1);
  EXPECT_EQ(legs[1].gear, 1);
  EXPECT_NEAR(legs[0].path->back().yaw, 0.0, 1e-9);
  EXPECT_NEAR(legs[1].path->front().yaw, kPi / 2, 1e-9);
}

TEST(Gears, EveryControllerReversesThroughACusp) {
  const ReferencePath path(reverseThenForward());
  for (const std::string& name : controllerNames()) {
    SCOPED_TRACE(name);
    auto c = makeController(name, RobotDescription());
    const SimResult r = simulateTrace(path, *c, SimOptions());
    EXPECT_TRUE(r.metrics.success);
    EXPECT_FALSE(r.metrics.collided);
    // It backs up on the first leg (v < 0) and ends at the goal.
    bool reversed = false;
    for (const auto& s : r.trace)
      if (s.t > 0.5 && s.t < 2.0 && s.applied.uR + s.applied.uL < -1.0) reversed = true;
    EXPECT_TRUE(reversed);
    EXPECT_LT(r.metrics.finalPositionError, 0.1);
  }
}

TEST(Gears, ReversingIsExactlyTheMirroredForwardRun) {
  // The same positions driven backwards (heading against travel) and forwards (heading along):
  // the virtual forward vehicle makes both runs the same, metric for metric.
  std::vector<Pose2> back{Pose2(0, 0, 0)}, fwd{Pose2(0, 0, kPi)};
  for (int i = 1; i <= 75; ++i) {
    back.emplace_back(-0.02 * i, 0.0, 0.0);
    fwd.emplace_back(-0.02 * i, 0.0, kPi);
  }
  for (int i = 1; i <= 50; ++i) {
    const double a = 0.5 * i / 50.0;
    back.emplace_back(-1.5 - std::sin(a), 1.0 - std::cos(a), a);
    fwd.emplace_back(-1.5 - std::sin(a), 1.0 - std::cos(a), wrapAngle(a + kPi));
  }
  const ReferencePath pb(back), pf(fwd);
  ASSERT_EQ(splitAtCusps(std::make_shared<const ReferencePath>(pb)).front().gear, -1);
  for (const std::string& name : controllerNames()) {
    SCOPED_TRACE(name);
    auto cb = makeController(name, RobotDescription());
    auto cf = makeController(name, RobotDescription());
    SimOptions o;
    o.timeout = 60.0;
    const TrackingMetrics mb = simulate(pb, *cb, o), mf = simulate(pf, *cf, o);
    EXPECT_TRUE(mf.success);
    EXPECT_EQ(mb.success, mf.success);
    EXPECT_EQ(mb.steps, mf.steps);
    EXPECT_NEAR(mb.rmsCrossTrack, mf.rmsCrossTrack, 1e-9);
    EXPECT_NEAR(mb.maxCrossTrack, mf.maxCrossTrack, 1e-9);
    EXPECT_NEAR(mb.finalPositionError, mf.finalPositionError, 1e-9);
  }
}

TEST(Gears, EveryControllerTurnsOnTheSpotAtARotationInPlace) {
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  test::appendLine(p, 1.0);
  p.emplace_back(1.0, 0.0, kPi / 2);
  test::appendLine(p, 1.0);
  const ReferencePath path(p);
  for (const std::string& name : controllerNames()) {
    SCOPED_TRACE(name);
    auto c = makeController(name, RobotDescription());
    const TrackingMetrics m = simulate(path, *c, SimOptions());
    EXPECT_TRUE(m.success);
    EXPECT_LT(m.maxCrossTrack, 0.05);  // no swing wide at the corner
  }
}

TEST(Gears, DocksWhenPastTheGoalOffTolerance) {
  // Start beside the end of a straight path, past its perpendicular, 0.15 m to the left: the
  // tracking phase is over at once, the position is not; the robot docks, then aligns.
  const ReferencePath path = test::straightPath(1.0);
  auto c = makeController("pure_pursuit", RobotDescription());
  SimOptions o;
  o.start = Pose2(1.02, 0.15, 0.0);
  const SimResult r = simulateTrace(path, *c, o);
  EXPECT_TRUE(r.metrics.success);
  EXPECT_LE(r.metrics.finalPositionError, 0.05 + 1e-9);
  EXPECT_LE(std::abs(r.metrics.finalYawError), 0.05 + 1e-9);
}

}  // namespace
}  // namespace wmrnav
