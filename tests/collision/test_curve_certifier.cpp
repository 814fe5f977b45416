// CurveCertifier: a curve that clears an obstacle is certified with dense, free samples; one
// that grazes it (within kGrazeClearance), crosses it, leaves the bounds or has a cusp is not.
#include <gtest/gtest.h>

#include <cmath>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/collision/CurveCertifier.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/geometry/BSpline.h"

namespace wmrnav {
namespace {

using P = Eigen::Vector2d;

// A 0.4 x 0.2 m robot; one box obstacle with its top face at y = 1.
Scene boxScene() {
  Scene s;
  s.bounds = Bounds(0, -2, 10, 4);
  s.obstacles = {Polygon::rectangle(2.0, 2.0, 5.0, 0.0)};  // x in [4, 6], y in [-1, 1]
  s.robot.footprint = Polygon::rectangle(0.4, 0.2);        // half widths 0.2 x 0.1
  return s;
}

// Straight order-3 curve along y = yc from x = 1 to x = 9 (collinear control points).
BSpline straightAt(double yc) {
  return BSpline(3, {P(1, yc), P(3, yc), P(5, yc), P(7, yc), P(9, yc)});
}

TEST(CurveCertifier, CurveClearingTheObstacleIsCertified) {
  const CollisionWorld w(boxScene());
  const double step = 0.05;
  const CurveCertifier cert(w, step);
  // Footprint's lower edge at y = 1.3 - 0.1 = 1.2: clearance 0.2 m above the box.
  const BSpline s = straightAt(1.3);
  const auto c = cert.certify(s);
  ASSERT_TRUE(c.free);
  EXPECT_GT(c.queries, 0u);
  ASSERT_GE(c.samples.size(), 2u);
  EXPECT_NEAR(c.samples.front().x, 1.0, 1e-12);
  EXPECT_NEAR(c.samples.front().y, 1.3, 1e-12);
  EXPECT_NEAR(c.samples.back().x, 9.0, 1e-12);
  EXPECT_NEAR(c.samples.back().y, 1.3, 1e-12);
  // 8 m at <= 5 cm per sample: at least 160 steps.
  EXPECT_GE(c.samples.size(), 161u);
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    const Pose2& p = c.samples[i];
    EXPECT_NEAR(p.y, 1.3, 1e-12);
    EXPECT_NEAR(p.yaw, 0.0, 1e-12);  // tangent heading of a curve driven forwards
    // Nearest the box the footprint's lower edge is 0.2 m above its top face.
    EXPECT_GE(w.clearance(p), 0.2 - 1e-9);
    if (i > 0) {
      EXPECT_GT(p.x, c.samples[i - 1].x);
      EXPECT_LE(p.x - c.samples[i - 1].x, step + 1e-12);
      EXPECT_FALSE(w.motionInCollision(c.samples[i - 1], p));
    }
  }
  // Driven backwards the yaw is the tangent + pi, the geometry the same.
  const auto back = CurveCertifier(w, step, kPi).certify(s);
  ASSERT_TRUE(back.free);
  EXPECT_NEAR(std::abs(back.samples[1].yaw), kPi, 1e-12);
}

TEST(CurveCertifier, CurveGrazingTheObstacleIsRejected) {
  const CollisionWorld w(boxScene());
  const CurveCertifier cert(w, 0.05);
  // Clearance 1 mm (< kGrazeClearance = 2 mm) over the box top: rejected, though not touching.
  const double graze = 1e-3;
  ASSERT_LT(graze, CurveCertifier::kGrazeClearance);
  const BSpline s = straightAt(1.1 + graze);
  EXPECT_NEAR(w.clearance(Pose2(5.0, 1.1 + graze, 0.0)), graze, 1e-9);
  EXPECT_FALSE(w.inCollision(Pose2(5.0, 1.1 + graze, 0.0)));
  const auto c = cert.certify(s);
  EXPECT_FALSE(c.free);
  EXPECT_TRUE(c.samples.empty());
  EXPECT_GT(c.queries, 0u);
  // 5 mm away it passes: the threshold is 2 mm, not more.
  EXPECT_TRUE(cert.certify(straightAt(1.1 + 5e-3)).free);
  // Through the box: rejected.
  EXPECT_FALSE(cert.certify(straightAt(0.5)).free);
}

TEST(CurveCertifier, SpansAreCertifiedOneByOne) {
  const CollisionWorld w(boxScene());
  const CurveCertifier cert(w, 0.05);
  // Dips from y = 3 down through the box top and back up: the first span (x in [1, ~3.7])
  // stays clear, the middle one runs into the box.
  const BSpline s(3, {P(1, 3), P(3, 3), P(5, -0.5), P(7, 3), P(9, 3)});
  ASSERT_EQ(s.order(), 3);
  const auto first = cert.certifySpan(s, 2);
  EXPECT_TRUE(first.free);
  EXPECT_NEAR(first.samples.front().x, 1.0, 1e-12);
  EXPECT_FALSE(cert.certifySpan(s, 3).free);
  EXPECT_FALSE(cert.certify(s).free);
}

TEST(CurveCertifier, ControlPointOutsideTheBoundsOrCuspIsRejected) {
  const CollisionWorld w(boxScene());
  const CurveCertifier cert(w, 0.05);
  // The curve itself (and the footprint) stays below y = 3.85 < 4, but its convex hull
  // (control point at y = 4.5) does not: the span is not proven inside the bounds.
  EXPECT_FALSE(cert.certify(BSpline(3, {P(1, 3), P(3, 4.5), P(5, 3)})).free);
  // Reversal on the spot along the x axis: P' vanishes, the heading is undefined.
  EXPECT_FALSE(cert.certify(BSpline(3, {P(1, 3), P(3, 3), P(1, 3)})).free);
}

}  // namespace
}  // namespace wmrnav
