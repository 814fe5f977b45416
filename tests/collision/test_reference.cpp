// CollisionWorld against the independent reference (Reference.h) on random poses.
#include <gtest/gtest.h>

#include <random>

#include "SceneFixtures.h"
#include "wmrnav/collision/CollisionWorld.h"

namespace wmrnav::test {
namespace {

constexpr double kNear = 1e-9;      // verdicts may differ this close to contact
constexpr double kClearTol = 1e-6;  // clearance agreement

struct Tally {
  int poses = 0, collisions = 0, near = 0;
};

// Compares verdicts and clearances on n random poses drawn in `sample` (x, y) and yaw.
Tally compare(const RefScene& rs, const Bounds& sample, int n, std::uint64_t seed) {
  const CollisionWorld world(rs.scene);
  const ref::PolygonReference reference(rs.obstacles);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(sample.xmin, sample.xmax), uy(sample.ymin, sample.ymax),
      ut(-kPi, kPi);
  Tally t;
  int verdictFailures = 0, clearanceFailures = 0;
  for (int i = 0; i < n; ++i) {
    const Pose2 pose(ux(rng), uy(rng), ut(rng));
    const ref::Verdict v = reference.evaluate(ref::placeRegion(rs.footprint, pose), kNear);
    const bool hit = world.inCollision(pose);
    const double c = world.clearance(pose);
    ++t.poses;
    t.collisions += v.collides;
    t.near += v.nearContact;
    if (!v.nearContact && hit != v.collides && ++verdictFailures <= 5)
      ADD_FAILURE() << "verdict differs at (" << pose.x << ", " << pose.y << ", " << pose.yaw
                    << "): world " << hit << ", reference " << v.collides
                    << " (reference clearance " << v.clearance << ")";
    const bool clearOk =
        std::isinf(v.clearance) ? std::isinf(c) : std::abs(c - v.clearance) <= kClearTol;
    if (!clearOk && !v.nearContact && ++clearanceFailures <= 5)
      ADD_FAILURE() << "clearance differs at (" << pose.x << ", " << pose.y << ", " << pose.yaw
                    << "): world " << c << ", reference " << v.clearance;
    // The two world queries agree with each other.
    if (!v.nearContact) {
      EXPECT_EQ(hit, c == 0.0) << "clearance " << c;
    }
  }
  EXPECT_EQ(verdictFailures, 0);
  EXPECT_EQ(clearanceFailures, 0);
  return t;
}

Bounds grown(const Bounds& b, double m) {
  return Bounds(b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m);
}

TEST(CollisionReference, PolygonSceneNonConvexFootprint) {
  const RefScene rs = polygonScene(7, lFootprint());
  const Tally t = compare(rs, grown(rs.scene.bounds, 1.0), 10000, 11);
  // Both outcomes must be well represented for the comparison to mean anything.
  EXPECT_GT(t.collisions, 1000);
  EXPECT_LT(t.collisions, 9000);
}

TEST(CollisionReference, PolygonSceneRectangleFootprint) {
  const RefScene rs = polygonScene(8, rectFootprint(0.9, 0.5, 0.15, -0.05));
  const Tally t = compare(rs, grown(rs.scene.bounds, 1.0), 10000, 12);
  EXPECT_GT(t.collisions, 1000);
  EXPECT_LT(t.collisions, 9000);
}

TEST(CollisionReference, PolygonScenePointRobot) {
  const RefScene rs = polygonScene(9, pointFootprint());
  const Tally t = compare(rs, rs.scene.bounds, 10000, 13);
  EXPECT_GT(t.collisions, 300);
}

TEST(CollisionReference, GridSceneRectangleFootprint) {
  const RefScene rs = gridScene(21, true, rectFootprint(0.5, 0.4, 0.05, 0.0));
  const Tally t = compare(rs, grown(rs.scene.bounds, 1.0), 10000, 22);
  EXPECT_GT(t.collisions, 1000);
  EXPECT_LT(t.collisions, 9500);
}

TEST(CollisionReference, GridSceneNonConvexFootprintUnknownFree) {
  const RefScene rs = gridScene(23, false, lFootprint());
  const Tally t = compare(rs, grown(rs.scene.bounds, 1.0), 10000, 24);
  EXPECT_GT(t.collisions, 1000);
  EXPECT_LT(t.collisions, 9500);
}

TEST(CollisionReference, GridScenePointRobot) {
  const RefScene rs = gridScene(25, true, pointFootprint());
  const Tally t = compare(rs, grown(rs.scene.bounds, 0.5), 10000, 26);
  EXPECT_GT(t.collisions, 1000);
}

}  // namespace
}  // namespace wmrnav::test
