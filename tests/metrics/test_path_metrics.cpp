// Bench-MR path metrics on hand-made paths with closed-form values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/metrics/PathMetrics.h"

namespace wmrnav {
namespace {

std::vector<Pose2> arc(double R, double a0, double a1, int n) {
  std::vector<Pose2> p;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    p.emplace_back(R * std::cos(a), R * std::sin(a), wrapAngle(a + kPi / 2));
  }
  return p;
}

TEST(PathMetrics, InterpolateFollowsOmplAllocation) {
  // Segments of length 1 and 3, 9 states: OMPL puts round(9 * 1/4) + 1 - 2 = 1 state on the
  // first segment and the remaining 5 on the last.
  const std::vector<Pose2> p = {{0, 0, 0}, {1, 0, 0}, {1, 3, kPi / 2}};
  const auto q = interpolatePath(p, 9);
  ASSERT_EQ(q.size(), 9u);
  EXPECT_DOUBLE_EQ(q[1].x, 0.5);
  EXPECT_DOUBLE_EQ(q[1].y, 0.0);
  EXPECT_DOUBLE_EQ(q[2].x, 1.0);
  EXPECT_DOUBLE_EQ(q[2].y, 0.0);
  for (int j = 1; j <= 5; ++j) {
    EXPECT_DOUBLE_EQ(q[2 + j].x, 1.0);
    EXPECT_NEAR(q[2 + j].y, 3.0 * j / 6.0, 1e-15);
  }
  EXPECT_DOUBLE_EQ(q.back().y, 3.0);
  // Vertices kept, length unchanged.
  EXPECT_NEAR(pathLength(q), 4.0, 1e-12);
  // Already long enough: unchanged.
  EXPECT_EQ(interpolatePath(q, 5).size(), 9u);
  EXPECT_EQ(interpolatePath(p, 500).size(), 500u);
  // Degenerate inputs.
  EXPECT_TRUE(interpolatePath({}, 500).empty());
  EXPECT_EQ(interpolatePath({{1, 2, 0}}, 500).size(), 1u);
  const auto z = interpolatePath({{1, 2, 0}, {1, 2, 0}, {1, 2, 0}}, 10);
  EXPECT_EQ(z.size(), 10u);
}

TEST(PathMetrics, StraightLineHasNoCurvatureNoTurns) {
  for (double yaw : {0.0, 0.7, kPi / 2}) {
    const std::vector<Pose2> p = {{1, 2, yaw},
                                  {1 + 10 * std::cos(yaw), 2 + 10 * std::sin(yaw), yaw}};
    const PathMetrics m = computePathMetrics(p);
    EXPECT_EQ(m.states, 500u);
    EXPECT_NEAR(m.length, 10.0, 1e-9);
    EXPECT_NEAR(m.maxCurvature, 0.0, 1e-6);
    EXPECT_FALSE(std::isnan(m.normalizedCurvature));  // Bench-MR's horizontal NaN quirk avoided
    EXPECT_NEAR(m.normalizedCurvature, 0.0, 1e-6);
    EXPECT_NEAR(m.aol, 0.0, 1e-9);
    EXPECT_EQ(m.cusps, 0);
    EXPECT_TRUE(std::isnan(m.minClearance));
    EXPECT_FALSE(m.collides);
  }
  // Exactly horizontal: everything exactly 0.
  const PathMetrics h = computePathMetrics({{0, 0, 0}, {10, 0, 0}});
  EXPECT_EQ(h.maxCurvature, 0.0);
  EXPECT_EQ(h.normalizedCurvature, 0.0);
  EXPECT_EQ(h.aol, 0.0);
  EXPECT_NEAR(h.smoothness, 0.0, 1e-9);  // rounding of interpolated states, as in OMPL
}

TEST(PathMetrics, CircleArcCurvatureIsOneOverR) {
  for (double R : {0.5, 2.0, 7.0}) {
    const double sweep = 3.0;
    const auto p = arc(R, 0.2, 0.2 + sweep, 2000);
    // Every triple lies on the circle, so 1/R is exact up to rounding.
    EXPECT_NEAR(maxCurvature(p), 1.0 / R, 1e-6 / R) << R;
    // Triples cover the arc except the one-step gaps between them and an incomplete tail
    // (< 2 spacings); chords are slightly shorter than arcs.
    const double L = R * sweep, step = L / 1999, sp = 0.3;
    const double nc = normalizedCurvature(p);
    EXPECT_LE(nc, sweep);
    EXPECT_GT(nc, 0.98 * (L - 2.1 * sp - L / (2 * sp) * step) / R) << R;
    // AOL of an arc sampled at n points: n - 2 turns of delta over n - 1 chords.
    const double delta = sweep / 1999;
    EXPECT_NEAR(angleOverLength(p), 1998 * delta / (1999 * 2 * R * std::sin(delta / 2)), 1e-9);
    EXPECT_TRUE(cuspIndices(p).empty());
  }
}

TEST(PathMetrics, CurvatureTriplesAreSpacedAndNonOverlapping) {
  // Points 0.25 apart on a line, spacing 0.3: triples (0,2,4), (5,7,9), (10,12,14). A kink at a
  // point outside every triple (1, 3, 6, ...) is invisible; one at a triple point is not.
  std::vector<Pose2> p;
  for (int i = 0; i < 15; ++i) p.emplace_back(0.25 * i, 0.0, 0.0);
  EXPECT_EQ(maxCurvature(p), 0.0);
  for (int i : {1, 3, 6, 8, 11, 13}) {
    auto q = p;
    q[i].y = 0.05;
    EXPECT_EQ(maxCurvature(q), 0.0) << i;
    EXPECT_EQ(normalizedCurvature(q), 0.0) << i;
  }
  for (int i : {0, 2, 4, 5, 7, 9, 10, 12, 14}) {
    auto q = p;
    q[i].y = 0.05;
    EXPECT_GT(maxCurvature(q), 0.0) << i;
  }
  // The triple through 0, 2, 4 with the middle raised by h: circle through three points.
  auto q = p;
  q[2].y = 0.05;
  const double a = std::hypot(0.5, 0.05);
  const double k = 2.0 * (1.0 * 0.05) / (a * a * 1.0);  // 2 |cross| / (|ab| |bc| |ac|)
  EXPECT_NEAR(maxCurvature(q), k, 1e-12);
  EXPECT_NEAR(normalizedCurvature(q), k * 2 * a, 1e-12);
  EXPECT_NEAR(normalizedCurvature(q, 0.3, 0.2), 0.2 * 2 * a, 1e-12);  // capped
  // An incomplete last triple (10, 12, -) is not evaluated.
  std::vector<Pose2> r(p.begin(), p.begin() + 13);
  r[12].y = 0.05;
  EXPECT_EQ(maxCurvature(r), 0.0);
  // Fewer than 3 states, and empty.
  EXPECT_EQ(maxCurvature({{0, 0, 0}, {1, 1, 0}}), 0.0);
  EXPECT_EQ(maxCurvature({}), std::numeric_limits<double>::infinity());
}

TEST(PathMetrics, RightAngleCorner) {
  const std::vector<Pose2> p = {{0, 0, 0}, {3, 0, 0}, {3, 4, kPi / 2}};
  const PathMetrics m = computePathMetrics(p);
  EXPECT_NEAR(m.length, 7.0, 1e-12);
  EXPECT_NEAR(m.aol, (kPi / 2) / 7.0, 1e-9);
  // 90 deg is beyond Bench-MR's 60 deg cusp threshold.
  EXPECT_EQ(m.cusps, 1);
}

TEST(PathMetrics, CuspThresholdIsSixtyDegrees) {
  // 90 deg turn counts as a cusp under Bench-MR's 60 deg threshold; 45 deg does not.
  const std::vector<Pose2> right = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}};
  EXPECT_EQ(cuspIndices(right), std::vector<std::size_t>{1});
  const std::vector<Pose2> diag = {{0, 0, 0}, {3, 0, 0}, {5, 2, 0}};
  EXPECT_TRUE(cuspIndices(diag).empty());
  // A reversal: cusp at the turning point, AOL gains ~pi.
  const std::vector<Pose2> back = {{0, 0, 0}, {2, 0, 0}, {1, 0.1, 0}};
  const PathMetrics m = computePathMetrics(back);
  EXPECT_EQ(m.cusps, 1);
  ASSERT_EQ(m.cuspIndices.size(), 1u);
  EXPECT_EQ(m.states, 500u);
  EXPECT_DOUBLE_EQ(interpolatePath(back)[m.cuspIndices[0]].x, 2.0);
  const double turn = kPi - std::atan2(0.1, 1.0);
  EXPECT_NEAR(m.aol, turn / (2.0 + std::hypot(1.0, 0.1)), 1e-9);
  // Repeated points are skipped, not counted as turns.
  const std::vector<Pose2> dup = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_TRUE(cuspIndices(dup).empty());
  EXPECT_EQ(angleOverLength(dup), 0.0);
}

TEST(PathMetrics, SmoothnessMatchesOmplFormula) {
  // 3-4-5 triangle: interior angle pi/2, so (2 (pi/2) / 7)^2.
  const std::vector<Pose2> p = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}};
  EXPECT_NEAR(smoothness(p), std::pow(kPi / 7.0, 2), 1e-12);
  // Straight and reversal triples are skipped (arccos argument not strictly inside (-1, 1)).
  EXPECT_EQ(smoothness({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), 0.0);
  EXPECT_EQ(smoothness({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}), 0.0);
}

TEST(PathMetrics, AolZeroForZeroLength) {
  EXPECT_EQ(angleOverLength({{1, 1, 0}, {1, 1, 0}}), 0.0);
  EXPECT_EQ(angleOverLength({}), 0.0);
}

TEST(PathMetrics, BadInputThrows) {
  EXPECT_THROW(computePathMetrics({{0, 0, 0}, {std::nan(""), 0, 0}}), InvalidArgument);
  PathMetricsOptions o;
  o.curvatureSpacing = 0.0;
  EXPECT_THROW(computePathMetrics({{0, 0, 0}, {1, 0, 0}}, nullptr, o), InvalidArgument);
  o = {};
  o.cuspAngle = -1;
  EXPECT_THROW(computePathMetrics({{0, 0, 0}, {1, 0, 0}}, nullptr, o), InvalidArgument);
  EXPECT_THROW(maxCurvature({{0, 0, 0}}, -0.3), InvalidArgument);
}

// Distance between two axis-aligned rectangles [x0,x1]x[y0,y1] (0 when they overlap).
double rectDistance(double ax0, double ax1, double ay0, double ay1, double bx0, double bx1,
                    double by0, double by1) {
  const double dx = std::max({0.0, bx0 - ax1, ax0 - bx1});
  const double dy = std::max({0.0, by0 - ay1, ay0 - by1});
  return std::hypot(dx, dy);
}

TEST(PathMetrics, ClearanceOnProgrammaticScene) {
  Scene s;
  s.bounds = Bounds(-1, -3, 11, 3);
  s.obstacles.push_back(Polygon::rectangle(2.0, 1.0, 5.0, 1.5));  // [4,6] x [1,2]
  s.robot.footprint = Polygon::rectangle(0.6, 0.4);               // [-0.3,0.3] x [-0.2,0.2]
  const CollisionWorld world(s);
  // Straight run along y = 0, yaw 0: the footprint stays axis-aligned, so each state's
  // clearance is a rectangle-rectangle distance.
  const std::vector<Pose2> p = {{0, 0, 0}, {10, 0, 0}};
  const PathMetrics m = computePathMetrics(p, &world);
  ASSERT_EQ(m.states, 500u);
  const auto q = interpolatePath(p);
  std::vector<double> ref;
  for (const Pose2& x : q) ref.push_back(rectDistance(x.x - 0.3, x.x + 0.3, -0.2, 0.2, 4, 6, 1, 2));
  double mean = 0;
  for (double r : ref) mean += r;
  mean /= ref.size();
  std::sort(ref.begin(), ref.end());
  EXPECT_NEAR(m.minClearance, 0.8, 1e-9);  // obstacle bottom y = 1 minus footprint top 0.2
  EXPECT_NEAR(m.maxClearance, std::hypot(4.0 - 0.3, 0.8), 1e-9);  // at x = 0, corner to corner
  EXPECT_NEAR(m.meanClearance, mean, 1e-9);
  EXPECT_NEAR(m.medianClearance, 0.5 * (ref[249] + ref[250]), 1e-9);
  EXPECT_FALSE(m.collides);

  // A path through the obstacle collides and has zero minimum clearance.
  const PathMetrics c = computePathMetrics({{0, 1.5, 0}, {10, 1.5, 0}}, &world);
  EXPECT_TRUE(c.collides);
  EXPECT_EQ(c.minClearance, 0.0);
}

}  // namespace
}  // namespace wmrnav
