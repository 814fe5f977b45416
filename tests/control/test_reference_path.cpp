#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticPaths.h"
#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

TEST(ReferencePath, ArcLengthAndCurvatureOfExactShapes) {
  const ReferencePath line = test::straightPath(5.0);
  EXPECT_NEAR(line.length(), 5.0, 1e-12);
  EXPECT_NEAR(line.curvature(2.5), 0.0, 1e-12);
  const ReferencePath arc = test::arcPath(2.0, kPi / 2);
  EXPECT_NEAR(arc.length(), kPi, 1e-4);  // chords of a circle: relative error ~ (ds/R)^2 / 24
  for (double s : {0.0, 0.5, 1.5, 3.0}) EXPECT_NEAR(arc.curvature(s), 0.5, 1e-4);
  const ReferencePath right = [] {
    std::vector<Pose2> p{Pose2(0, 0, 0)};
    test::appendArc(p, -1.0, 1.0);
    return ReferencePath(p);
  }();
  EXPECT_NEAR(right.curvature(0.5), -1.0, 1e-3);
  EXPECT_NEAR(right.maxAbsCurvature(0.0, 1.0), 1.0, 1e-3);
}

TEST(ReferencePath, SampleAndExtension) {
  const ReferencePath line = test::straightPath(2.0);
  const Pose2 m = line.sample(1.234);
  EXPECT_NEAR(m.x, 1.234, 1e-12);
  EXPECT_NEAR(line.sample(7.0).x, 2.0, 1e-12);  // clamped
  const Pose2 e = line.sampleExtended(2.5);     // straight past the goal
  EXPECT_NEAR(e.x, 2.5, 1e-12);
  EXPECT_NEAR(e.y, 0.0, 1e-12);
  const ReferencePath arc = test::arcPath(1.0, kPi / 2);  // ends at (1, 1) heading +y
  const Pose2 f = arc.sampleExtended(arc.length() + 0.5);
  EXPECT_NEAR(f.x, 1.0, 1e-3);
  EXPECT_NEAR(f.y, 1.5, 1e-3);
  EXPECT_NEAR(f.yaw, kPi / 2, 1e-9);
}

TEST(ReferencePath, ProjectionSignAndDistance) {
  const ReferencePath line = test::straightPath(4.0);
  const auto l = line.project(Eigen::Vector2d(1.5, 0.3));
  EXPECT_NEAR(l.s, 1.5, 1e-12);
  EXPECT_NEAR(l.lateral, 0.3, 1e-12);  // left of the path: positive
  const auto r = line.project(Eigen::Vector2d(2.5, -0.2));
  EXPECT_NEAR(r.lateral, -0.2, 1e-12);
  EXPECT_NEAR(r.distance, 0.2, 1e-12);
  const auto beyond = line.project(Eigen::Vector2d(5.0, 0.0));
  EXPECT_NEAR(beyond.s, 4.0, 1e-12);
  const ReferencePath arc = test::arcPath(2.0, kPi);  // centre (0, 2)
  const auto a = arc.project(Eigen::Vector2d(0.0, 2.0) + 1.5 * Eigen::Vector2d(1, -1).normalized());
  EXPECT_NEAR(a.lateral, 0.5, 1e-3);  // inside the left turn
  // Foot points on chords seen from off the curve shift along by up to ~ds * |lateral| / R.
  EXPECT_NEAR(a.s, 2.0 * kPi / 4, 3e-3);
}

TEST(ReferencePath, WindowedProjectionFollowsProgressOnAHairpin) {
  // Two parallel legs 0.4 m apart: the global projection jumps to the nearer leg, the windowed
  // one stays on the leg the robot is on.
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  test::appendLine(p, 3.0);
  test::appendArc(p, 1.0 / 0.2, 0.2 * kPi);
  test::appendLine(p, 3.0);
  const ReferencePath hairpin(p);
  const Eigen::Vector2d q(1.0, 0.25);  // closer to the return leg (y = 0.4)
  EXPECT_GT(hairpin.project(q).s, 3.0);
  const auto w = hairpin.project(q, 0.9, 1.0);
  EXPECT_NEAR(w.s, 1.0, 1e-12);
  EXPECT_NEAR(w.lateral, 0.25, 1e-12);
}

TEST(ReferencePath, FromPointsAndValidation) {
  const ReferencePath p =
      ReferencePath::fromPoints({{0, 0}, {1, 0}, {1, 0}, {1, 1}}, /*finalYaw=*/0.3);
  EXPECT_EQ(p.size(), 3u);  // duplicate merged
  EXPECT_NEAR(p.front().yaw, 0.0, 1e-12);
  EXPECT_NEAR(p.poses()[1].yaw, kPi / 4, 1e-12);
  EXPECT_NEAR(p.back().yaw, 0.3, 1e-12);
  EXPECT_NEAR(p.length(), 2.0, 1e-12);
  EXPECT_THROW(ReferencePath({Pose2(1, 1, 0)}), InvalidArgument);
  EXPECT_THROW(ReferencePath({Pose2(1, 1, 0), Pose2(1, 1, 1)}), InvalidArgument);
  EXPECT_THROW(ReferencePath({Pose2(0, 0, 0), Pose2(std::nan(""), 1, 0)}), InvalidArgument);
}

}  // namespace
}  // namespace wmrnav
