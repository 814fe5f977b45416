// Swept-motion checks: thin obstacles between valid poses, near misses, rotations in place,
// and agreement with dense sampling.
#include <gtest/gtest.h>

#include <random>

#include "SceneFixtures.h"
#include "wmrnav/collision/CollisionWorld.h"

namespace wmrnav::test {
namespace {

Scene sceneWith(std::vector<Polygon> obstacles, Polygon footprint) {
  Scene s;
  s.bounds = Bounds(-20, -20, 20, 20);
  s.obstacles = std::move(obstacles);
  s.robot.footprint = std::move(footprint);
  return s;
}

// A thin obstacle centred on the reference point's path is always hit (the reference point lies
// inside the footprint), however far apart the end poses are.
void thinObstacleTrials(double lx, double ly, const Polygon& footprint, int trials,
                        std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int tested = 0;
  for (int i = 0; i < trials; ++i) {
    const Pose2 a(-3 + 6 * u(rng), -3 + 6 * u(rng), -kPi + 2 * kPi * u(rng));
    const double dir = 2 * kPi * u(rng), len = 1.5 + 3.0 * u(rng);
    const Pose2 b(a.x + len * std::cos(dir), a.y + len * std::sin(dir), -kPi + 2 * kPi * u(rng));
    const Pose2 mid = interpolate(a, b, 0.25 + 0.5 * u(rng));
    const Scene scene =
        sceneWith({Polygon(rotatedRect({mid.x, mid.y}, lx, ly, 2 * kPi * u(rng)))}, footprint);
    const CollisionWorld world(scene);
    if (world.inCollision(a) || world.inCollision(b)) continue;  // ends must be valid
    ++tested;
    EXPECT_TRUE(world.motionInCollision(a, b))
        << "missed obstacle at (" << mid.x << ", " << mid.y << ") between (" << a.x << ", " << a.y
        << ", " << a.yaw << ") and (" << b.x << ", " << b.y << ", " << b.yaw << ")";
    EXPECT_TRUE(world.motionInCollision(b, a));
  }
  EXPECT_GT(tested, trials / 4);
}

TEST(CollisionMotion, ThinWallsBetweenValidPosesAreDetected) {
  thinObstacleTrials(0.001, 1.0, Polygon::rectangle(0.4, 0.3, 0.05, 0.0), 400, 1);
  thinObstacleTrials(0.001, 1.0, Polygon(lFootprint().outline), 400, 2);
}

TEST(CollisionMotion, TinySquaresBetweenValidPosesAreDetected) {
  thinObstacleTrials(0.001, 0.001, Polygon::rectangle(0.4, 0.3), 400, 3);
}

TEST(CollisionMotion, PointRobotThroughThinWall) {
  const Scene scene = sceneWith({Polygon(rotatedRect({0.0, 0.0}, 1e-4, 2.0, 0.3))}, Polygon());
  const CollisionWorld world(scene);
  EXPECT_TRUE(world.motionInCollision({-5, 0.1, 0}, {5, -0.1, 2.0}));
  EXPECT_FALSE(world.motionInCollision({-5, 3, 0}, {5, 3, 0}));
}

TEST(CollisionMotion, NearMissesAreFree) {
  // Robot 1.0 x 0.5 heading +x slides along a wall parallel to its side.
  const Polygon fp = Polygon::rectangle(1.0, 0.5);
  for (double margin : {1e-3, 1e-2, 0.1}) {
    const double y0 = 0.25 + margin;  // wall's lower face
    const CollisionWorld world(sceneWith({Polygon::rectangle(6.0, 0.001, 0.0, y0 + 0.0005)}, fp));
    EXPECT_FALSE(world.motionInCollision({-5, 0, 0}, {5, 0, 0})) << "margin " << margin;
    EXPECT_NEAR(world.clearance({0, 0, 0}), margin, 1e-9);
    // Shifted into the wall by a fraction of the margin: must collide.
    EXPECT_TRUE(world.motionInCollision({-5, margin * 1.01, 0}, {5, margin * 1.01, 0}));
  }
  // Passing a tiny square corner-first with 1 mm to spare.
  const CollisionWorld world(sceneWith({Polygon::rectangle(0.01, 0.01, 0.0, 0.256)}, fp));
  EXPECT_FALSE(world.motionInCollision({-3, 0, 0}, {3, 0, 0}));
  EXPECT_TRUE(world.motionInCollision({-3, 0.002, 0}, {3, 0.002, 0}));
}

TEST(CollisionMotion, GrazingTooCloseToResolveIsConservative) {
  // 2 m along a wall 1e-7 m away. As a pure translation it is decided exactly (one swept-hull
  // query): free. With a turn of 1e-9 rad on the way it takes conservative advancement, which
  // would need ~2e7 steps: the iteration cap ends it and reports a collision (conservatively).
  const Polygon fp = Polygon::rectangle(1.0, 0.5);
  const CollisionWorld world(
      sceneWith({Polygon::rectangle(6.0, 0.01, 0.0, 0.25 + 1e-7 + 0.005)}, fp));
  EXPECT_FALSE(world.inCollision({-1, 0, 0}));
  EXPECT_FALSE(world.inCollision({1, 0, 0}));
  EXPECT_FALSE(world.motionInCollision({-1, 0, 0}, {1, 0, 0}));
  EXPECT_TRUE(world.motionInCollision({-1, 0, 0}, {1, 0, 1e-9}));
  // The same translation 1e-10 m from the wall (below the contact epsilon) touches it.
  const CollisionWorld touching(
      sceneWith({Polygon::rectangle(6.0, 0.01, 0.0, 0.25 + 1e-10 + 0.005)}, fp));
  EXPECT_TRUE(touching.motionInCollision({-1, 0, 0}, {1, 0, 0}));
  // Zero-length motion of a valid pose is free.
  EXPECT_FALSE(world.motionInCollision({-1, 0, 0.0}, {-1, 0, 0.0}));
}

// sweptHullClearance: equals clearance() for one pose; for a translation it is the exact
// clearance of the swept area (the minimum over dense samples, up to the sample spacing's
// effect); for a turning motion it exceeds no sampled pose's clearance by more than the
// vertices' sagitta R dtheta^2 / 8 (what the smoother's second-order certificate adds).
TEST(CollisionMotion, SweptHullClearanceAgreesWithDenseSampling) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Polygon fp({{-0.3, -0.2}, {0.4, -0.25}, {0.5, 0.0}, {0.4, 0.25}, {-0.3, 0.2}});
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Polygon> obs;
    for (int i = 0; i < 6; ++i)
      obs.push_back(Polygon(rotatedRect({-4 + 8 * u(rng), -4 + 8 * u(rng)}, 0.2 + u(rng),
                                        0.2 + u(rng), 2 * kPi * u(rng))));
    const CollisionWorld world(sceneWith(obs, fp));
    const Pose2 a(-3 + 6 * u(rng), -3 + 6 * u(rng), -kPi + 2 * kPi * u(rng));
    EXPECT_NEAR(world.sweptHullClearance(a, a, 50.0), world.clearance(a, 50.0), 1e-12);
    const double dir = 2 * kPi * u(rng), len = 0.2 + 2.0 * u(rng);
    Pose2 b(a.x + len * std::cos(dir), a.y + len * std::sin(dir), a.yaw);
    const double h = world.sweptHullClearance(a, b, 50.0);
    double dense = 50.0;
    const int n = 2000;
    for (int i = 0; i <= n; ++i)
      dense = std::min(dense, world.clearance(interpolate(a, b, double(i) / n), 50.0));
    EXPECT_LE(h, dense + 1e-12);
    // Between samples a footprint point moves len / n: the true minimum is at most that lower.
    EXPECT_GE(h, dense - len / n - 1e-12) << trial;
    EXPECT_EQ(world.motionInCollision(a, b), h == 0.0);
    // Turning by up to 0.1 rad: each vertex leaves its chord by at most the sagitta
    // R dtheta^2 / 8, so no pose in between is more than that closer than the hull.
    b.yaw = a.yaw + 0.2 * (u(rng) - 0.5);
    const double ht = world.sweptHullClearance(a, b, 50.0);
    const double sagitta = world.circumscribedRadius() * std::pow(angleDiff(b.yaw, a.yaw), 2) / 8.0;
    for (int i = 0; i <= 200; ++i)
      EXPECT_LE(ht, world.clearance(interpolate(a, b, i / 200.0), 50.0) + sagitta + 1e-12);
    checked += dense > 0.0;
  }
  EXPECT_GT(checked, 10);
}

TEST(CollisionMotion, RotationInPlaceSweepsCorners) {
  // 1.0 x 0.5 rectangle about its centre: corners at radius R = hypot(0.5, 0.25), reached at
  // yaw = atan2(0.25, 0.5) by the corner (0.5, -0.25) when turning counter-clockwise.
  const Polygon fp = Polygon::rectangle(1.0, 0.5);
  const double R = std::hypot(0.5, 0.25);
  auto wallAt = [&](double x) {
    return sceneWith({Polygon::rectangle(0.001, 4.0, x + 0.0005, 0.0)}, fp);
  };
  {
    const CollisionWorld world(wallAt(R - 1e-3));  // inside the swept disc
    ASSERT_FALSE(world.inCollision({0, 0, 0}));
    ASSERT_FALSE(world.inCollision({0, 0, kPi / 2}));
    EXPECT_TRUE(world.motionInCollision({0, 0, 0}, {0, 0, kPi / 2}));
    EXPECT_TRUE(world.motionInCollision({0, 0, kPi / 2}, {0, 0, 0}));
    EXPECT_NEAR(world.circumscribedRadius(), R, 1e-12);
  }
  {
    const CollisionWorld world(wallAt(R + 1e-3));  // just outside
    EXPECT_FALSE(world.motionInCollision({0, 0, 0}, {0, 0, kPi / 2}));
    EXPECT_FALSE(world.motionInCollision({0, 0, -3.0}, {0, 0, 3.0}));  // short way round via pi
  }
  {
    // Shortest-angle yaw: from -3.0 to 3.0 turns through pi (0.28 rad), not through 0.
    const CollisionWorld world(wallAt(R - 1e-3));
    EXPECT_FALSE(world.motionInCollision({0, 0, -3.0}, {0, 0, 3.0}));
    EXPECT_TRUE(world.motionInCollision({0, 0, -0.5}, {0, 0, 0.5}));
  }
}

TEST(CollisionMotion, NeverMissesWhatDenseSamplingFinds) {
  const RefScene rs = polygonScene(31, lFootprint());
  const CollisionWorld world(rs.scene);
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> ux(0, 20), uy(0, 15), ut(-kPi, kPi), ul(0.2, 3.0);
  int hits = 0, frees = 0;
  for (int i = 0; i < 400; ++i) {
    const Pose2 a(ux(rng), uy(rng), ut(rng));
    const double d = ut(rng), len = ul(rng);
    const Pose2 b(a.x + len * std::cos(d), a.y + len * std::sin(d), ut(rng));
    constexpr int kSamples = 1000;
    bool sampledHit = false;
    double minClear = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= kSamples && !sampledHit; ++k) {
      const Pose2 p = interpolate(a, b, static_cast<double>(k) / kSamples);
      sampledHit = world.inCollision(p);
      minClear = std::min(minClear, world.clearance(p));
    }
    const bool swept = world.motionInCollision(a, b);
    if (sampledHit) {
      EXPECT_TRUE(swept) << "sampling found a collision the sweep missed";
      ++hits;
    } else {
      // A collision between samples needs the footprint to come within one sample step.
      const double step = (std::hypot(b.x - a.x, b.y - a.y) +
                           world.circumscribedRadius() * std::abs(angleDiff(b.yaw, a.yaw))) /
                          kSamples;
      if (swept) {
        EXPECT_LE(minClear, step) << "sweep reported a collision far from any obstacle";
      } else {
        ++frees;
      }
    }
  }
  EXPECT_GT(hits, 50);
  EXPECT_GT(frees, 50);
}

}  // namespace
}  // namespace wmrnav::test
