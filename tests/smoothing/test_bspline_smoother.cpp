// BSplineSmoother on scenes built so that naive smoothing fails: repair, fallback, continuity,
// length, start/goal, all checked against an independent SAT collision check at 1 mm steps.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "IndependentCheck.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/smoothing/BSplineSmoother.h"
#include "wmrnav/smoothing/VertexReduction.h"

namespace wmrnav {
namespace {

using test::box;
using test::polyLength;

constexpr double kCheckStep = 1e-3;  // independent check resolution [m of footprint travel]

/// L-shaped corridor, 1.2 m wide: east along y = 0 from x = 0, then north along x = 9.4. The
/// inner corner (8.8, 0.6) is what a naive spline through the three vertices cuts.
Scene lCorridor() {
  Scene s;
  s.name = "l-corridor";
  s.bounds = Bounds(-0.5, -1.0, 10.5, 10.5);
  s.obstacles = {box(-0.5, 0.6, 8.8, 10.5),     // inner block
                 box(-0.5, -1.0, 10.5, -0.6),   // south wall
                 box(10.0, -0.6, 10.5, 10.5)};  // east wall
  s.robot.footprint = Polygon::rectangle(0.6, 0.4);
  return s;
}
const std::vector<Pose2> kLPath = {{0.5, 0.0, 0.0}, {9.4, 0.0, 0.0}, {9.4, 9.8, kPi / 2}};

/// Every output requirement that does not depend on the scenario.
void expectSound(const SmoothingResult& r, const std::vector<Pose2>& raw, const Scene& scene,
                 const BSplineSmootherOptions& o) {
  ASSERT_TRUE(r.valid);
  ASSERT_GE(r.path.size(), 2u);
  // Start and goal: positions exact, yaw honoured.
  EXPECT_EQ(r.path.front().x, raw.front().x);
  EXPECT_EQ(r.path.front().y, raw.front().y);
  EXPECT_EQ(r.path.back().x, raw.back().x);
  EXPECT_EQ(r.path.back().y, raw.back().y);
  EXPECT_NEAR(angleDiff(r.path.front().yaw, raw.front().yaw), 0.0, 1e-9);
  EXPECT_NEAR(angleDiff(r.path.back().yaw, raw.back().yaw), 0.0, 1e-9);
  // Dense: consecutive positions at most sampleStep apart.
  double worst = 0;
  for (std::size_t i = 1; i < r.path.size(); ++i)
    worst =
        std::max(worst, std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y));
  EXPECT_LE(worst, o.sampleStep + 1e-12);
  for (const Pose2& p : r.path) {
    EXPECT_TRUE(scene.bounds.contains(p.x, p.y));
    EXPECT_GT(p.yaw, -kPi);
    EXPECT_LE(p.yaw, kPi);
  }
  // No repeated poses (zero-length motions).
  int repeated = 0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const Pose2 &a = r.path[i], &b = r.path[i + 1];
    repeated += a.x == b.x && a.y == b.y && a.yaw == b.yaw;
  }
  EXPECT_EQ(repeated, 0);
  // Independent check of the returned path (consecutive poses joined linearly, as a consumer
  // such as OMPL's motion validator reads it).
  Pose2 at;
  EXPECT_EQ(test::firstCollision(r.path, scene.robot.footprint, scene.obstacles, kCheckStep, &at),
            -1)
      << "collides at " << at.x << ", " << at.y << ", " << at.yaw;
  // And of each spline piece itself at 1 mm arc-length steps, yaw = tangent (+ pi backwards).
  ASSERT_EQ(r.pieceDirections.size(), r.pieces.size());
  for (std::size_t i = 0; i < r.pieces.size(); ++i) {
    const BSpline& s = r.pieces[i];
    const double flip = r.pieceDirections[i] < 0 ? kPi : 0.0;
    std::vector<Pose2> curve;
    for (double d = 0; d < s.length(); d += kCheckStep) {
      const double t = s.parameterAtLength(d);
      const auto p = s.evaluate(t);
      curve.emplace_back(p.x(), p.y(), wrapAngle(s.heading(t) + flip));
    }
    EXPECT_EQ(test::firstCollision(curve, scene.robot.footprint, scene.obstacles, 1.0), -1);
  }
  EXPECT_LE(r.length, 1.05 * polyLength(raw));
}

/// The input's own motions (linear x, y, yaw) are free: the scenario is a fair one.
bool inputFree(const std::vector<Pose2>& raw, const CollisionWorld& world) {
  for (std::size_t i = 0; i + 1 < raw.size(); ++i)
    if (world.motionInCollision(raw[i], raw[i + 1])) return false;
  return true;
}

/// Displacement a -> b along a's yaw (< 0: driven backwards).
double alongYaw(const Pose2& a, const Pose2& b) {
  return (b.x - a.x) * std::cos(a.yaw) + (b.y - a.y) * std::sin(a.yaw);
}

/// C^{k-2}: derivatives 0..k-2 agree from both sides at every interior knot.
int expectContinuity(const BSpline& s) {
  const auto& t = s.knots();
  const int k = s.order();
  int checked = 0;
  for (int i = k; i < s.numControlPoints(); ++i) {
    if (t[i] == t[i - 1]) continue;
    for (int d = 0; d <= std::min(2, k - 2); ++d) {
      const auto l = s.derivative(t[i], d, true), r = s.derivative(t[i], d, false);
      EXPECT_LE((l - r).norm(), 1e-9 * (1.0 + r.norm())) << "knot " << t[i] << " d " << d;
    }
    ++checked;
  }
  return checked;
}

class SmootherOrder : public ::testing::TestWithParam<int> {};

TEST_P(SmootherOrder, LCorridorCornerIsRepaired) {
  const Scene scene = lCorridor();
  const CollisionWorld world(scene);
  // The input is valid (translations along the legs, turn on the spot at the corner).
  for (std::size_t i = 0; i + 1 < kLPath.size(); ++i) {
    Pose2 a = kLPath[i], b = kLPath[i + 1];
    a.yaw = b.yaw = std::atan2(b.y - a.y, b.x - a.x);
    ASSERT_FALSE(world.motionInCollision(a, b));
  }
  ASSERT_FALSE(world.motionInCollision({9.4, 0, 0}, {9.4, 0, kPi / 2}));

  BSplineSmootherOptions o;
  o.order = GetParam();
  // The naive spline (no repairs allowed, no fallback needed to see it) cuts the corner: the
  // independent check finds the collision on the unrepaired curve.
  {
    // The smoother's initial control points: vertices plus the start/goal heading points.
    const std::vector<Eigen::Vector2d> cps = {{0.5, 0}, {1.5, 0}, {9.4, 0}, {9.4, 8.8}, {9.4, 9.8}};
    const BSpline naive(o.order, cps);
    std::vector<Pose2> curve;
    for (double d = 0; d < naive.length(); d += 0.01) {
      const double t = naive.parameterAtLength(d);
      curve.emplace_back(naive.evaluate(t).x(), naive.evaluate(t).y(), naive.heading(t));
    }
    EXPECT_NE(test::firstCollision(curve, scene.robot.footprint, scene.obstacles, 1.0), -1);
  }

  const SmoothingResult r = BSplineSmoother(o).smooth(kLPath, world);
  expectSound(r, kLPath, scene, o);
  EXPECT_GT(r.repairs, 0);
  EXPECT_EQ(r.fallbackStretches, 0);
  ASSERT_FALSE(r.spline.empty());
  EXPECT_EQ(r.spline.order(), o.order);
  EXPECT_EQ(r.pieces.size(), 1u);
  EXPECT_GT(expectContinuity(r.spline), 0);
  EXPECT_LT(r.length, polyLength(kLPath));  // the corner is cut, within the corridor
  EXPECT_GT(r.maxCurvature, 0.0);
  EXPECT_FALSE(r.curvatureLimitExceeded);
  EXPECT_GE(r.timeSeconds, 0.0);
  // The start/goal headings are the control polygon's end legs.
  EXPECT_NEAR(r.spline.heading(r.spline.tMin()), 0.0, 1e-12);
  EXPECT_NEAR(r.spline.heading(r.spline.tMax()), kPi / 2, 1e-12);
}

TEST_P(SmootherOrder, NoRepairNeededInTheOpen) {
  Scene scene;
  scene.bounds = Bounds(-20, -20, 20, 20);
  scene.obstacles = {box(15, 15, 16, 16)};
  scene.robot.footprint = Polygon::rectangle(0.6, 0.4);
  const CollisionWorld world(scene);
  const std::vector<Pose2> raw = {{0, 0, 0}, {5, 0, 0}, {5, 5, 0}, {10, 5, 0}, {10, 10, 0}};
  BSplineSmootherOptions o;
  o.order = GetParam();
  const SmoothingResult r = BSplineSmoother(o).smooth(raw, world);
  // Goal yaw 0 is honoured although the last leg points north.
  expectSound(r, raw, scene, o);
  EXPECT_EQ(r.repairs, 0);
  EXPECT_EQ(r.fallbackStretches, 0);
  EXPECT_GT(expectContinuity(r.spline), 0);
  // Wide corners: far less curvature than a tight repair.
  EXPECT_LT(r.maxCurvature, 5.0);
  // Curvature limit reporting.
  o.curvatureLimit = 0.5 * r.maxCurvature;
  const SmoothingResult lim = BSplineSmoother(o).smooth(raw, world);
  EXPECT_TRUE(lim.curvatureLimitExceeded);
  EXPECT_TRUE(lim.valid);
}

TEST_P(SmootherOrder, SpotTurnFallbackWhenRepairIsNotAllowed) {
  const Scene scene = lCorridor();
  const CollisionWorld world(scene);
  BSplineSmootherOptions o;
  o.order = GetParam();
  o.maxRepairIterations = 0;
  const SmoothingResult r = BSplineSmoother(o).smooth(kLPath, world);
  expectSound(r, kLPath, scene, o);
  EXPECT_EQ(r.repairs, 0);
  EXPECT_EQ(r.fallbackStretches, 1);
  EXPECT_TRUE(r.spline.empty());
  ASSERT_EQ(r.pieces.size(), 2u);  // into the corner, out of it
  for (const auto& s : r.pieces) expectContinuity(s);
  // The turn on the spot at the corner is in the path: two poses at (9.4, 0).
  int atCorner = 0;
  for (const Pose2& p : r.path) atCorner += (p.x == 9.4 && p.y == 0.0);
  EXPECT_EQ(atCorner, 2);
}

/// A dead-end slot 0.5 m wide (the 0.6 x 0.4 robot needs 0.72 to turn): the input drives in
/// forwards and backs out. No tangent-following curve can reverse in there (the heading would
/// have to flip by pi), and a turn on the spot does not fit: the smoother splits at the cusp
/// and smooths the way out as a stretch driven backwards.
TEST_P(SmootherOrder, DeadEndSlotIsLeftBackwards) {
  Scene scene;
  scene.bounds = Bounds(0, -3, 8.5, 3);
  scene.robot.footprint = Polygon::rectangle(0.6, 0.4);
  const double h = 0.25;  // slot half-width
  scene.obstacles = {box(6, h, 8.5, 3), box(6, -3, 8.5, -h), box(8, -h, 8.5, h)};
  const CollisionWorld world(scene);
  const std::vector<Pose2> raw = {
      {1, 0, 0}, {7.5, 0, 0}, {3, 0, 0}, {3, 0, kPi / 2}, {3, 2.5, kPi / 2}};
  ASSERT_TRUE(inputFree(raw, world));
  ASSERT_TRUE(world.motionInCollision({7.5, 0, 0}, {7.5, 0, kPi / 2}));
  BSplineSmootherOptions o;
  o.order = GetParam();
  const SmoothingResult r = BSplineSmoother(o).smooth(raw, world);
  expectSound(r, raw, scene, o);
  // In (forwards), out (backwards), the input's turn on the spot at (3, 0), away (forwards).
  EXPECT_EQ(r.gearStretches, 3);
  EXPECT_EQ(r.reverseStretches, 1);
  EXPECT_EQ(r.fallbackStretches, 0);
  EXPECT_EQ(r.pieceDirections, (std::vector<int>{1, -1, 1}));
  // The slot's deepest point is reached with yaw 0, as in the input, and left with yaw 0.
  int deep = 0;
  for (const Pose2& p : r.path) deep += (p.x == 7.5 && p.y == 0 && p.yaw == 0);
  EXPECT_EQ(deep, 1);
  // Between the cusps the robot moves against its yaw; elsewhere along it.
  int backwards = 0;
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const Pose2 &a = r.path[i], &b = r.path[i + 1];
    const double along = alongYaw(a, b);
    const bool out = std::abs(a.y) < 1e-9 && std::abs(b.y) < 1e-9 && b.x < a.x;
    if (out) {
      EXPECT_LT(along, 0.0) << i;
      ++backwards;
    }
  }
  EXPECT_GT(backwards, 50);  // 4.5 m at <= 5 cm
}

/// A stretch driven backwards round a corner, with a footprint whose reference point is off
/// its centre (so yaw and yaw + pi occupy different areas): the piece is smoothed with
/// yaw = tangent + pi, verified with that yaw, and honours the input's start and goal yaw.
TEST_P(SmootherOrder, ReverseStretchIsSmoothedWithFlippedYaw) {
  Scene scene;
  scene.bounds = Bounds(-1, -6, 8, 2);
  scene.robot.footprint = Polygon::rectangle(0.6, 0.4, 0.25, 0.0);  // reference at the rear
  scene.obstacles = {box(-1, -6, 1.2, -0.5)};                       // the inner corner
  const CollisionWorld world(scene);
  // Backwards west along y = 0 (yaw 0), turn on the spot at (2, 0), backwards south (yaw pi/2).
  const std::vector<Pose2> raw = {{6, 0, 0}, {2, 0, 0}, {2, 0, kPi / 2}, {2, -5, kPi / 2}};
  ASSERT_TRUE(inputFree(raw, world));
  BSplineSmootherOptions o;
  o.order = GetParam();
  const SmoothingResult r = BSplineSmoother(o).smooth(raw, world);
  expectSound(r, raw, scene, o);
  EXPECT_EQ(r.gearStretches, 1);
  EXPECT_EQ(r.reverseStretches, 1);
  EXPECT_EQ(r.fallbackStretches, 0);
  ASSERT_EQ(r.pieces.size(), 1u);
  EXPECT_EQ(r.pieceDirections, (std::vector<int>{-1}));
  expectContinuity(r.pieces[0]);
  // Shorter than the input (the corner is rounded) and every motion against the yaw.
  EXPECT_LT(r.length, polyLength(raw));
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    const Pose2 &a = r.path[i], &b = r.path[i + 1];
    EXPECT_LT(alongYaw(a, b), 0.0) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Orders, SmootherOrder, ::testing::Values(3, 4),
                         [](const auto& info) { return "k" + std::to_string(info.param); });

// A geometric SE2 planner's path: yaw interpolated independently of the motion (the first leg
// "backwards", the second sideways). Its yaw says nothing about the direction of travel, so no
// cusp is made of it: one forward stretch from start to goal, as for a path of positions.
TEST(BSplineSmoother, YawUnrelatedToTheMotionMakesNoCusps) {
  Scene scene;
  scene.bounds = Bounds(-1, -1, 8, 8);
  scene.robot.footprint = Polygon::rectangle(0.6, 0.4);
  const CollisionWorld world(scene);
  const std::vector<Pose2> raw = {{0, 0, kPi}, {5, 0, kPi}, {5, 5, 0.0}};
  const SmoothingResult r = BSplineSmoother().smooth(raw, world);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.gearStretches, 1);
  EXPECT_EQ(r.reverseStretches, 0);
  EXPECT_EQ(r.pieceDirections, (std::vector<int>{1}));
  // The same first leg alone is a consistent path: driven backwards.
  const SmoothingResult back = BSplineSmoother().smooth({{0, 0, kPi}, {5, 0, kPi}}, world);
  ASSERT_TRUE(back.valid);
  EXPECT_EQ(back.reverseStretches, 1);
  for (std::size_t i = 0; i + 1 < back.path.size(); ++i)
    EXPECT_NEAR(angleDiff(back.path[i].yaw, kPi), 0.0, 1e-9);
}

TEST(BSplineSmoother, CollidingInputIsReturnedInvalid) {
  const Scene scene = lCorridor();
  const CollisionWorld world(scene);
  // Straight through the inner block: nothing to smooth to, nothing valid to fall back on.
  const std::vector<Pose2> raw = {{0.5, 0, 0}, {5, 5, 0}, {9.4, 9.8, kPi / 2}};
  const SmoothingResult r = BSplineSmoother().smooth(raw, world);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.path.size(), raw.size());
}

TEST(BSplineSmoother, CollinearRunsAreRemoved) {
  std::vector<Pose2> raw;
  for (int i = 0; i <= 10; ++i) raw.emplace_back(0.1 * i, 0, 0);    // run along x
  for (int i = 1; i <= 10; ++i) raw.emplace_back(1.0, 0.1 * i, 0);  // run along y
  raw.emplace_back(1.0, 1.0, 0);                                    // duplicate goal
  const auto idx = removeCollinear(raw, 1e-9);
  ASSERT_EQ(idx.size(), 3u);
  EXPECT_EQ(idx[0], 0u);
  EXPECT_EQ(idx[1], 10u);
  EXPECT_EQ(idx[2], raw.size() - 1);
  // Long runs (a fine-grid A* path): still 3 vertices.
  std::vector<Pose2> fine;
  for (int i = 0; i <= 20000; ++i) fine.emplace_back(0.001 * i, 0.002 * i, 0);
  for (int i = 1; i <= 20000; ++i) fine.emplace_back(20.0 - 0.001 * i, 40.0, 0);
  EXPECT_EQ(removeCollinear(fine, 1e-6).size(), 3u);
  // A reversal is not a collinear run.
  const auto rev = removeCollinear({{0, 0, 0}, {2, 0, 0}, {1, 0, 0}}, 1e-9);
  EXPECT_EQ(rev.size(), 3u);
  // Tolerance: a 1 mm bump survives 1e-4, not 1e-2.
  const std::vector<Pose2> bump = {{0, 0, 0}, {1, 0.001, 0}, {2, 0, 0}};
  EXPECT_EQ(removeCollinear(bump, 1e-4).size(), 3u);
  EXPECT_EQ(removeCollinear(bump, 1e-2).size(), 2u);
}

TEST(BSplineSmoother, StraightPathAndShortcut) {
  const Scene scene = lCorridor();
  const CollisionWorld world(scene);
  BSplineSmootherOptions o;
  o.honourGoalYaw = false;
  const std::vector<Pose2> raw = {{0.5, 0, 0}, {3, 0, 0}, {6, 0, 0}};
  const SmoothingResult r = BSplineSmoother(o).smooth(raw, world);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.vertices, 2u);
  EXPECT_NEAR(r.length, 5.5, 1e-9);
  EXPECT_EQ(r.repairs, 0);
  for (const Pose2& p : r.path) {
    EXPECT_NEAR(p.y, 0.0, 1e-12);
    EXPECT_NEAR(p.yaw, 0.0, 1e-12);
  }
  // A detour in the open corridor section is shortcut away.
  o.shortcut = true;
  const std::vector<Pose2> detour = {{0.5, 0, 0}, {3, 0.3, 0}, {6, 0, 0}};
  const SmoothingResult s = BSplineSmoother(o).smooth(detour, world);
  ASSERT_TRUE(s.valid);
  EXPECT_EQ(s.vertices, 2u);
  EXPECT_NEAR(s.length, 5.5, 1e-9);
}

TEST(BSplineSmoother, BadInputThrows) {
  const Scene scene = lCorridor();
  const CollisionWorld world(scene);
  EXPECT_THROW(BSplineSmoother().smooth({}, world), InvalidArgument);
  EXPECT_THROW(BSplineSmoother().smooth({{0, 0, 0}, {NAN, 0, 0}}, world), InvalidArgument);
  BSplineSmootherOptions o;
  o.order = 2;
  EXPECT_THROW(BSplineSmoother{o}, InvalidArgument);
  o = {};
  o.sampleStep = 0.1;
  EXPECT_THROW(BSplineSmoother{o}, InvalidArgument);
  o = {};
  o.repairShrink = 1.0;
  EXPECT_THROW(BSplineSmoother{o}, InvalidArgument);
  // A single pose comes back as is.
  const SmoothingResult one = BSplineSmoother().smooth({{1, 0, 0.3}}, world);
  EXPECT_TRUE(one.valid);
  ASSERT_EQ(one.path.size(), 1u);
  EXPECT_EQ(one.path[0].yaw, 0.3);
}

}  // namespace
}  // namespace wmrnav
