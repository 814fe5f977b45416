// Kalman tracker (estimation, association, growing prediction uncertainty), moving-obstacle
// ground truth and the fuzzy speed governor.
#include <gtest/gtest.h>

#include <random>

#include "wmrnav/navigation/KnownMap.h"
#include "wmrnav/navigation/MovingObstacles.h"
#include "wmrnav/navigation/ObstacleTracker.h"
#include "wmrnav/navigation/SpeedGovernor.h"

namespace wmrnav {
namespace {

TEST(ObstacleTracker, EstimatesVelocityOfTwoCrossingObstacles) {
  ObstacleTracker tr;
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 0.03);
  const Eigen::Vector2d v1(0.8, 0.0), v2(0.0, -0.5);
  for (int k = 0; k <= 50; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector2d p1 = Eigen::Vector2d(0, 0) + v1 * t, p2 = Eigen::Vector2d(2, 3) + v2 * t;
    std::vector<SensorReturn> scan(2);
    scan[0].position = p1 + Eigen::Vector2d(n(rng), n(rng));
    scan[1].position = p2 + Eigen::Vector2d(n(rng), n(rng));
    scan[0].radius = scan[1].radius = 0.3;
    if (k % 2) std::swap(scan[0], scan[1]);  // order of returns carries no identity
    tr.update(t, scan);
  }
  // Each obstacle has a track with its velocity (a fresh track whose first prediction missed
  // the gate can leave a duplicate on the same obstacle; both then converge).
  ASSERT_GE(tr.tracks().size(), 2u);
  for (const Track& t : tr.tracks()) {
    EXPECT_TRUE(t.confirmed);
    const Eigen::Vector2d v = t.position().x() < 3.0 ? v2 : v1;
    EXPECT_LT((t.velocity() - v).norm(), 0.15) << t.velocity().transpose();
    const Prediction a = tr.predict(t, 0.0), b = tr.predict(t, 1.0), c = tr.predict(t, 3.0);
    EXPECT_LT(a.sigma(), b.sigma());
    EXPECT_LT(b.sigma(), c.sigma());
    EXPECT_LT((b.mean - (t.position() + t.velocity())).norm(), 1e-12);
  }
}

TEST(ObstacleTracker, DropsTracksThatAreNoLongerSeen) {
  ObstacleTracker tr;
  SensorReturn r;
  r.position = {1, 1};
  tr.update(0.0, {r});
  tr.update(0.1, {r});
  ASSERT_EQ(tr.tracks().size(), 1u);
  tr.update(0.5, {});
  EXPECT_EQ(tr.tracks().size(), 1u);
  tr.update(1.2, {});
  EXPECT_TRUE(tr.tracks().empty());
}

// Out of the sensor's view a track coasts for maxCoastHidden (and beyond while keep() holds);
// in view but unseen it is dropped after maxCoast.
TEST(ObstacleTracker, CoastsOutOfViewAndKeepsWhatIsNear) {
  const auto seen = [](ObstacleTracker& tr) {
    SensorReturn r;
    r.position = {1, 1};
    tr.update(0.0, {r});
    tr.update(0.1, {r});
  };
  const auto hidden = [](const Eigen::Vector2d&) { return false; };
  const auto near = [](const Eigen::Vector2d&) { return true; };
  ObstacleTracker a;
  seen(a);
  a.update(3.0, {}, hidden);
  EXPECT_EQ(a.tracks().size(), 1u);  // 2.9 s < maxCoastHidden = 3.5 s
  a.update(3.7, {}, hidden);
  EXPECT_TRUE(a.tracks().empty());
  ObstacleTracker b;
  seen(b);
  b.update(3.0, {}, hidden, near);
  b.update(6.0, {}, hidden, near);
  EXPECT_EQ(b.tracks().size(), 1u);  // kept: near the robot
  // Its coasting uncertainty has grown, its reachable disc is bounded by its speed bound.
  const Track& t = b.tracks().front();
  EXPECT_GT(b.predict(t, 0.0).sigma(), 0.5);
  EXPECT_NEAR(b.reachRadius(t, 1.0), 2.0 * t.updateSigma + t.speedBound * (6.0 - 0.1 + 1.0), 1e-12);
  // In view but not seen: dropped after maxCoast even with keep().
  b.update(6.5, {}, near, near);
  b.update(7.2, {}, near, near);
  EXPECT_TRUE(b.tracks().empty());
}

// The observed manoeuvre acceleration: ~0 for a steady obstacle, large once it brakes and
// turns back (here smoothly, 0.8 m/s^2, so that the track keeps its association; an instant
// reversal leaves the chi-square gate and restarts the track, see docs/results/navigation.md),
// and it widens the prediction by 0.5 a tau^2.
TEST(ObstacleTracker, ManoeuvreTermGrowsWhenTheObstacleTurnsBack) {
  ObstacleTracker tr;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.03);
  double y = 0.0, v = 0.6, peak = 0.0;
  const double dt = 0.1;
  for (int k = 0; k <= 100; ++k) {
    const double t = k * dt;
    if (k > 0) {
      if (t > 6.0 && v > -0.6) v = std::max(-0.6, v - 0.8 * dt);
      y += v * dt;
    }
    SensorReturn r;
    r.position = Eigen::Vector2d(0.0, y) + Eigen::Vector2d(n(rng), n(rng));
    r.radius = 0.35;
    tr.update(t, {r});
    if (!tr.tracks().empty()) peak = std::max(peak, tr.tracks().front().accel);
    if (k == 59) {
      ASSERT_EQ(tr.tracks().size(), 1u);
      EXPECT_LT(tr.tracks().front().accel, 0.2) << "steady";
      EXPECT_NEAR(tr.predict(tr.tracks().front(), 1.0).manoeuvre, 0.5 * tr.tracks().front().accel,
                  1e-12);
    }
  }
  ASSERT_EQ(tr.tracks().size(), 1u) << "the track must follow the obstacle through the turn";
  const Track& t = tr.tracks().front();
  EXPECT_LT(t.velocity().y(), -0.3);
  // Measured, not exact: the Kalman lag and the 2-sigma allowance make it underestimate the
  // true 0.8 m/s^2; it then decays (e-folding 4 s).
  EXPECT_GT(peak, 0.25);
  EXPECT_LT(peak, 0.8);
  EXPECT_GT(t.accel, 0.0);
  EXPECT_LT(t.accel, peak);
  EXPECT_NEAR(tr.predict(t, 2.0).manoeuvre, 0.5 * t.accel * 4.0, 1e-12);
}

TEST(MovingObstacles, WaypointsAndConstantVelocity) {
  MovingObstacleSpec a;
  a.motion = MovingObstacleSpec::Motion::kWaypoints;
  a.times = {1.0, 3.0};
  a.points = {{0, 0}, {2, 0}};
  a.local = Polygon::rectangle(1, 1);
  Eigen::Vector2d v;
  EXPECT_NEAR(MovingObstacles::poseAt(a, 0.0, &v).x, 0.0, 1e-12);
  EXPECT_NEAR(MovingObstacles::poseAt(a, 2.0, &v).x, 1.0, 1e-12);
  EXPECT_NEAR(v.x(), 1.0, 1e-12);
  EXPECT_NEAR(MovingObstacles::poseAt(a, 9.0, &v).x, 2.0, 1e-12);
  EXPECT_NEAR(v.norm(), 0.0, 1e-12);
  MovingObstacleSpec b;
  b.motion = MovingObstacleSpec::Motion::kConstantVelocity;
  b.start = {1, 2};
  b.velocity = {0, -1};
  const Pose2 p = MovingObstacles::poseAt(b, 2.5);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, -0.5, 1e-12);
}

TEST(MovingObstacles, RandomWalkStaysInRegionAndIsSeeded) {
  MovingObstacleSpec w;
  w.motion = MovingObstacleSpec::Motion::kRandomWalk;
  w.start = {5, 5};
  w.region = Bounds(3, 3, 7, 7);
  w.speed = 1.0;
  w.radius = 0.2;
  w.local = Polygon::rectangle(0.4, 0.4);
  MovingObstacles a({w}, 4), b({w}, 4), c({w}, 5);
  const Eigen::Vector2d robot(5.0, 5.0);
  for (int k = 0; k < 500; ++k) {
    a.step(0.05, {100, 100});
    b.step(0.05, {100, 100});
    c.step(0.05, robot);
    EXPECT_TRUE(w.region.contains(a.pose(0).x, a.pose(0).y));
    EXPECT_EQ(a.pose(0).x, b.pose(0).x);
    if (k > 20) {
      EXPECT_GE((c.pose(0).position() - robot).norm(), w.keepOut + w.radius - 0.05);
    }
  }
}

TEST(SpeedGovernor, StopsWhenCloseAndClosingGoesWhenFar) {
  const SpeedGovernor g;
  EXPECT_NEAR(g.scale(0.0, 1.0), 0.0, 1e-9);
  EXPECT_NEAR(g.scale(0.02, 0.0), 0.0, 1e-9);
  EXPECT_LT(g.scale(0.1, 0.0), 0.3);
  EXPECT_NEAR(g.scale(2.0, 0.0), 1.0, 1e-9);
  EXPECT_NEAR(g.scale(5.0, 3.0), 1.0, 1e-9);        // clamped to the ranges
  EXPECT_LT(g.scale(0.4, 1.0), g.scale(0.4, 0.0));  // closing fast slows more
  double prev = -1.0;
  for (double gap = 0.0; gap <= 1.2; gap += 0.05) {  // monotone in the gap (centroid ripple 0.01)
    const double s = g.scale(gap, 0.5);
    EXPECT_GE(s, prev - 0.01) << gap;
    prev = s;
  }
}

TEST(KnownMap, InflatesExactlyAndReportsChanges) {
  Scene s;
  s.bounds = Bounds(0, 0, 4, 4);
  s.obstacles.push_back(Polygon::rectangle(1, 1, 2, 2));
  KnownMap m(s, 0.1, 0.3);
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      const Eigen::Vector2d c = m.centre(x, y);
      const double d = s.obstacles[0].contains(c) ? 0.0 : s.obstacles[0].boundaryDistance(c);
      EXPECT_EQ(m.isBlocked(x, y), d < 0.3) << c.transpose();
    }
  const auto changed = m.setTemporaryDiscs({{Eigen::Vector2d(0.5, 0.5), 0.2}});
  EXPECT_FALSE(changed.empty());
  for (const auto& c : changed) EXPECT_TRUE(m.isBlocked(c.x, c.y));
  const auto back = m.setTemporaryDiscs({});
  EXPECT_EQ(back.size(), changed.size());
  EXPECT_FALSE(m.isBlocked(m.cellOf({0.5, 0.5}).x, m.cellOf({0.5, 0.5}).y));
}

}  // namespace
}  // namespace wmrnav
