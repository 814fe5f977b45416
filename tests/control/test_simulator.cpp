#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "SyntheticPaths.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/PurePursuit.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

Scene openScene(std::vector<Polygon> obstacles = {}) {
  Scene s;
  s.bounds = Bounds(-2.0, -3.0, 8.0, 3.0);
  s.robot.footprint = Polygon::rectangle(0.5, 0.4);
  s.obstacles = std::move(obstacles);
  return s;
}

TEST(Simulator, IdealWheelSpeedsOnAStraightLineAreVOverR) {
  auto c = makeController("kanayama", RobotDescription());
  SimOptions o;
  o.nominalSpeed = 0.4;
  const SimResult r = simulateTrace(test::straightPath(3.0), *c, o);
  ASSERT_TRUE(r.metrics.success);
  int tracking = 0;
  for (const auto& s : r.trace) {
    if (s.ideal.uR == 0.0) continue;  // after the tracking phase
    ++tracking;
    EXPECT_DOUBLE_EQ(s.ideal.uR, 0.4 / 0.05);
    EXPECT_DOUBLE_EQ(s.ideal.uL, 0.4 / 0.05);
  }
  EXPECT_GT(tracking, 100);
  // On the straight, Kanayama starting on the path never leaves it.
  EXPECT_LT(r.metrics.maxCrossTrack, 1e-9);
  EXPECT_LT(r.metrics.rmsHeadingError, 1e-9);
}

TEST(Simulator, IdealWheelSpeedsOnAnArcFollowCurvature) {
  auto c = makeController("kanayama", RobotDescription());
  SimOptions o;
  o.nominalSpeed = 0.5;
  const SimResult r = simulateTrace(test::arcPath(2.0, kPi / 2), *c, o);
  ASSERT_TRUE(r.metrics.success);
  const double kappa = 0.5, L = 0.2, rw = 0.05;
  for (std::size_t i = 10; i + 10 < r.trace.size(); ++i) {
    const auto& s = r.trace[i];
    if (s.ideal.uR == 0.0) continue;
    EXPECT_NEAR(s.ideal.uR, 0.5 * (1 + kappa * L) / rw, 1e-2);
    EXPECT_NEAR(s.ideal.uL, 0.5 * (1 - kappa * L) / rw, 1e-2);
  }
}

TEST(Simulator, MetricsAreConsistentWithTheTrace) {
  auto c = makeController("pure_pursuit", RobotDescription());
  const ReferencePath path = test::sCurvePath();
  const SimResult r = simulateTrace(path, *c, SimOptions());
  const TrackingMetrics& m = r.metrics;
  ASSERT_TRUE(m.success);
  ASSERT_EQ(static_cast<int>(r.trace.size()), m.steps);
  EXPECT_NEAR(m.timeToGoal, m.steps * 0.02, 1e-9);
  double effort = 0.0, ct2 = 0.0, maxCt = 0.0;
  for (const auto& s : r.trace) {
    effort += (s.applied.uR * s.applied.uR + s.applied.uL * s.applied.uL) * 0.02;
    ct2 += s.crossTrack * s.crossTrack;
    maxCt = std::max(maxCt, std::abs(s.crossTrack));
  }
  EXPECT_NEAR(m.controlEffort, effort, 1e-9 * effort);
  EXPECT_NEAR(m.rmsCrossTrack, std::sqrt(ct2 / m.steps), 1e-12);
  EXPECT_EQ(m.maxCrossTrack, maxCt);
  EXPECT_NEAR(m.pathLength, path.length(), 0.15);
  EXPECT_GT(m.rmsJerk, 0.0);
  EXPECT_TRUE(std::isfinite(m.rmsWheelSpeedError));
  // The summary-only entry point gives the same numbers.
  auto c2 = makeController("pure_pursuit", RobotDescription());
  const TrackingMetrics m2 = simulate(path, *c2);
  EXPECT_EQ(m2.steps, m.steps);
  EXPECT_EQ(m2.rmsCrossTrack, m.rmsCrossTrack);
}

TEST(Simulator, DetectsACollisionWithAWallAcrossThePath) {
  const Scene scene = openScene({Polygon::rectangle(0.2, 2.0, 2.6, 0.0)});  // x in [2.5, 2.7]
  const CollisionWorld world(scene);
  auto c = makeController("pure_pursuit", scene.robot);
  const SimResult r = simulateTrace(test::straightPath(5.0), *c, SimOptions(), &world);
  EXPECT_TRUE(r.metrics.collided);
  EXPECT_FALSE(r.metrics.success);
  EXPECT_FALSE(r.metrics.goalReached);
  // The 0.5 m long footprint touches the wall when its centre reaches x = 2.25.
  EXPECT_NEAR(r.finalPose.x, 2.25, 0.02);
  EXPECT_NEAR(r.metrics.collisionTime, r.metrics.steps * 0.02, 1e-9);
}

TEST(Simulator, SkippedChecksAgreeWithCheckingEveryStep) {
  // An obstacle 5 cm beside the path, others farther: the clearance-based skipping must flag
  // exactly what checking every step with motionInCollision flags.
  Scene scene =
      openScene({Polygon::rectangle(0.3, 0.25, 0.75, -0.375),
                 Polygon::rectangle(0.4, 0.4, 3.6, 0.6), Polygon::rectangle(0.3, 0.3, 2.2, 2.2)});
  scene.bounds = Bounds(-2.0, -3.0, 8.0, 5.0);
  const CollisionWorld world(scene);
  int collided = 0, free = 0;
  for (double offset : {-0.5, -0.3, 0.0, 0.3}) {
    // Built-in parameters (not the shipped tuned file): the offsets are chosen for them.
    auto c = std::make_unique<PurePursuit>(scene.robot);
    SimOptions o;
    o.stopOnCollision = false;
    o.disturbances.initialOffset = Pose2(0.0, offset, 0.0);
    const SimResult r = simulateTrace(test::sCurvePath(), *c, o, &world);
    bool brute = world.inCollision(r.trace.front().pose);
    for (std::size_t i = 0; i + 1 < r.trace.size() && !brute; ++i)
      brute = world.motionInCollision(r.trace[i].pose, r.trace[i + 1].pose);
    if (!brute && !r.trace.empty())
      brute = world.motionInCollision(r.trace.back().pose, r.finalPose);
    EXPECT_EQ(r.metrics.collided, brute) << "offset " << offset;
    EXPECT_FALSE(r.metrics.leftBounds);
    (r.metrics.collided ? collided : free)++;
  }
  EXPECT_GT(collided, 0);  // both outcomes exercised
  EXPECT_GT(free, 0);
}

TEST(Simulator, ParallelRunsMatchSequentialOnes) {
  const Scene scene = openScene({Polygon::rectangle(0.3, 0.3, 2.2, 1.0)});
  const CollisionWorld world(scene);
  const ReferencePath path = test::cornerPath();
  auto run = [&](int i) {
    FuzzyController c(scene.robot, FuzzyController::defaultEngine());
    SimOptions o;
    o.disturbances.seed = 100 + i;
    o.disturbances.wheelSpeedNoise = 0.3;
    return simulate(world, path, c, o);
  };
  constexpr int kRuns = 8;
  std::vector<TrackingMetrics> seq(kRuns), par(kRuns);
  for (int i = 0; i < kRuns; ++i) seq[i] = run(i);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = t; i < kRuns; i += 4) par[i] = run(i);
    });
  for (auto& th : threads) th.join();
  for (int i = 0; i < kRuns; ++i) {
    EXPECT_EQ(seq[i].steps, par[i].steps) << i;
    EXPECT_EQ(seq[i].rmsCrossTrack, par[i].rmsCrossTrack) << i;
    EXPECT_EQ(seq[i].success, par[i].success) << i;
  }
  EXPECT_NE(seq[0].rmsCrossTrack, seq[1].rmsCrossTrack);  // seeds matter
}

TEST(Simulator, DisturbancesTimeoutAndValidation) {
  const ReferencePath path = test::straightPath(3.0);
  auto c = makeController("fuzzy", RobotDescription());
  SimOptions o;
  o.disturbances.slip = 0.3;
  const TrackingMetrics slow = simulate(path, *c, o);
  const TrackingMetrics nominal = simulate(path, *c, SimOptions());
  EXPECT_TRUE(slow.success);
  EXPECT_GT(slow.timeToGoal, nominal.timeToGoal * 1.2);

  o = SimOptions();
  o.disturbances.initialPositionStd = 0.1;
  o.disturbances.initialYawStd = 0.2;
  o.disturbances.seed = 9;
  const SimResult a = simulateTrace(path, *c, o), b = simulateTrace(path, *c, o);
  EXPECT_EQ(a.trace.front().pose.x, b.trace.front().pose.x);
  EXPECT_NE(a.trace.front().pose.y, 0.0);

  o = SimOptions();
  o.timeout = 1.0;
  const TrackingMetrics t = simulate(path, *c, o);
  EXPECT_TRUE(t.timedOut);
  EXPECT_FALSE(t.success);
  EXPECT_EQ(t.steps, 50);
  EXPECT_TRUE(std::isnan(t.timeToGoal));

  o = SimOptions();
  o.rate = 0.0;
  EXPECT_THROW(simulate(path, *c, o), InvalidArgument);
  o = SimOptions();
  o.disturbances.slip = 1.0;
  EXPECT_THROW(simulate(path, *c, o), InvalidArgument);
}

TEST(Simulator, Rk4PlantGivesTheSameRun) {
  auto c = makeController("pure_pursuit", RobotDescription());
  SimOptions o;
  const TrackingMetrics exact = simulate(test::arcPath(), *c, o);
  o.integrator = Integrator::kRk4;
  const TrackingMetrics rk4 = simulate(test::arcPath(), *c, o);
  EXPECT_EQ(exact.steps, rk4.steps);
  EXPECT_NEAR(exact.rmsCrossTrack, rk4.rmsCrossTrack, 1e-6);
}

}  // namespace
}  // namespace wmrnav
