// Keep clearance (issue 12): a path planned away from the walls stays away from them after
// shortcutting and smoothing (BSplineSmootherOptions::keepClearance), and pathClearance, the
// measure it keeps, against geometry with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "IndependentCheck.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/collision/PathClearance.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace wmrnav {
namespace {

using test::box;
using test::polyLength;

/// Z-shaped corridor 1.6 m wide: east along y = 0, north along x = 6, east along y = 6. A
/// shortest-path spline hugs the two inner corners (4.2 ... , 0.8) and (6.8, 5.2).
Scene zCorridor() {
  Scene s;
  s.name = "z-corridor";
  s.bounds = Bounds(-0.5, -1.5, 12.5, 7.5);
  s.obstacles = {box(-0.5, 0.8, 5.2, 7.5),     // west block (inner corner (5.2, 0.8))
                 box(-0.5, -1.5, 12.5, -0.8),  // south wall
                 box(6.8, -0.8, 12.5, 5.2),    // east block (inner corner (6.8, 5.2))
                 box(-0.5, 6.8, 12.5, 7.5)};   // north wall
  s.robot.footprint = Polygon::rectangle(0.6, 0.4);
  return s;
}

/// The middle of the corridor as a planner that keeps clearance would return it: straight legs
/// (heading along each), turns on the spot at the corners.
const std::vector<Pose2> kMiddle = {{0.5, 0, 0},     {6, 0, 0}, {6, 0, kPi / 2},
                                    {6, 6, kPi / 2}, {6, 6, 0}, {11.5, 6, 0}};

/// The same middle line as a lattice staircase (cell 0.5 m): what shortcutting removes.
std::vector<Pose2> staircase() {
  std::vector<Pose2> p;
  for (double x = 0.5; x < 6.0 - 1e-9; x += 0.5) p.push_back({x, 0, 0});
  p.push_back({6, 0, 0});
  p.push_back({6, 0, kPi / 2});
  for (double y = 0.5; y < 6.0 + 1e-9; y += 0.5) p.push_back({6, y, kPi / 2});
  p.push_back({6, 6, 0});
  for (double x = 6.5; x < 11.5 + 1e-9; x += 0.5) p.push_back({x, 6, 0});
  return p;
}

/// Minimum FCL clearance over the path sampled every millimetre of travel (linear x, y, yaw).
double sampledClearance(const std::vector<Pose2>& path, const CollisionWorld& world) {
  const double R = world.circumscribedRadius();
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Pose2 &a = path[i], &b = path[i + 1];
    const double move = std::hypot(b.x - a.x, b.y - a.y) + R * std::abs(angleDiff(b.yaw, a.yaw));
    const int n = std::max(1, static_cast<int>(std::ceil(move / 1e-3)));
    for (int j = 0; j <= n; ++j)
      best = std::min(best, world.clearance(interpolate(a, b, double(j) / n)));
  }
  return best;
}

TEST(PathClearance, KnownGeometry) {
  Scene s;
  s.bounds = Bounds(-5, -5, 5, 5);
  s.obstacles = {box(-5, 1.0, 5, 2.0)};              // wall above y = 1
  s.robot.footprint = Polygon::rectangle(0.6, 0.4);  // half extents 0.3 x 0.2
  const CollisionWorld world(s);
  // Translation along the wall at y = 0: 1 - 0.2 exactly (one swept-hull query).
  EXPECT_NEAR(pathClearance({{-2, 0, 0}, {2, 0, 0}}, world, 10.0), 0.8, 1e-9);
  // Towards the wall, heading up: the front edge ends 1 - 0.5 - 0.3 = 0.2 away.
  EXPECT_NEAR(pathClearance({{0, -1, kPi / 2}, {0, 0.5, kPi / 2}}, world, 10.0), 0.2, 1e-9);
  // Turning on the spot at y = 0.2 from yaw 0 to pi / 2: the corner sweeps up to R =
  // hypot(0.3, 0.2) above the centre, the closest pose is at atan(0.3 / 0.2)... within the
  // documented tolerance: 1 - 0.2 - R.
  const double R = std::hypot(0.3, 0.2);
  const double turn = pathClearance({{0, 0.2, 0}, {0, 0.2, kPi / 2}}, world, 10.0);
  EXPECT_LE(turn, 0.8 - R + 1e-9);
  EXPECT_GE(turn, 0.8 - R - kPathClearanceStep / 2 - 1e-9);
  // Capped, and zero when touching.
  EXPECT_DOUBLE_EQ(pathClearance({{-2, 0, 0}, {2, 0, 0}}, world, 0.5), 0.5);
  EXPECT_EQ(pathClearance({{0, 0, 0}, {0, 0.9, 0}}, world, 10.0), 0.0);
  EXPECT_THROW(pathClearance({{0, 0, 0}, {NAN, 0, 0}}, world, 1.0), InvalidArgument);
}

// The acceptance of the default: smoothing keeps >= keepClearance x the input's clearance.
TEST(KeepClearance, SmoothedCorridorPathKeepsTheRawClearance) {
  const Scene scene = zCorridor();
  const CollisionWorld world(scene);
  for (const bool shortcut : {false, true}) {
    SCOPED_TRACE(shortcut ? "staircase, shortcut" : "corner vertices");
    const std::vector<Pose2> raw = shortcut ? staircase() : kMiddle;
    const double c = sampledClearance(raw, world);
    ASSERT_GT(c, 0.2);  // the corners' turns on the spot: 0.8 - hypot(0.3, 0.2) = 0.44
    BSplineSmootherOptions o;
    o.shortcut = shortcut;
    ASSERT_DOUBLE_EQ(o.keepClearance, 0.9);  // the default
    const SmoothingResult on = BSplineSmoother(o).smooth(raw, world);
    ASSERT_TRUE(on.valid);
    // Measured up to what the cap can use (queries capped at cap / keepClearance).
    EXPECT_NEAR(on.inputClearance, std::min(c, o.keepClearanceCap / o.keepClearance),
                kPathClearanceStep);
    EXPECT_NEAR(on.clearanceMargin, std::min(0.9 * on.inputClearance, o.keepClearanceCap), 1e-12);
    EXPECT_FALSE(on.pieces.empty());               // smoothed, not merely the input returned
    EXPECT_LT(on.length, polyLength(raw) - 0.05);  // and it still cuts the corners
    EXPECT_GE(sampledClearance(on.path, world), std::min(0.9 * c, 0.3) - 1e-3);
    EXPECT_EQ(test::firstCollision(on.path, scene.robot.footprint, scene.obstacles, 1e-3), -1);

    // Off: the curve is free to approach the corners (as before issue 12).
    o.keepClearance = 0.0;
    const SmoothingResult off = BSplineSmoother(o).smooth(raw, world);
    ASSERT_TRUE(off.valid);
    EXPECT_TRUE(std::isnan(off.inputClearance));
    EXPECT_EQ(off.clearanceMargin, 0.0);
    EXPECT_LT(sampledClearance(off.path, world), 0.9 * c - 0.05);
    EXPECT_LT(off.length, on.length);
    // A zero cap is the same margin 0: the very same path.
    o.keepClearance = 0.9;
    o.keepClearanceCap = 0.0;
    const SmoothingResult capped = BSplineSmoother(o).smooth(raw, world);
    ASSERT_EQ(capped.path.size(), off.path.size());
    for (std::size_t i = 0; i < off.path.size(); ++i) {
      EXPECT_EQ(capped.path[i].x, off.path[i].x);
      EXPECT_EQ(capped.path[i].y, off.path[i].y);
      EXPECT_EQ(capped.path[i].yaw, off.path[i].yaw);
    }
  }
}

TEST(KeepClearance, CapLimitsTheKeptClearance) {
  const Scene scene = zCorridor();
  const CollisionWorld world(scene);
  BSplineSmootherOptions o;
  o.keepClearanceCap = 0.1;
  const SmoothingResult r = BSplineSmoother(o).smooth(kMiddle, world);
  ASSERT_TRUE(r.valid);
  EXPECT_DOUBLE_EQ(r.clearanceMargin, 0.1);
  EXPECT_GE(sampledClearance(r.path, world), 0.1 - 1e-3);
  o.keepClearance = 1.5;
  EXPECT_THROW(BSplineSmoother{o}, InvalidArgument);
  o.keepClearance = 0.9;
  o.keepClearanceCap = -1;
  EXPECT_THROW(BSplineSmoother{o}, InvalidArgument);
}

}  // namespace
}  // namespace wmrnav
