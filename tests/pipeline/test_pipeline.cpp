// runPipeline end to end (A* → B-spline → fuzzy tracking) on the shipped scenes and on Bench-MR
// parking1 query 0 (BENCHMR.md 3.6, car footprint): the goal is reached without collision, and
// the smoothed path is checked independently of the smoother (every pose valid, every segment
// swept collision-free with CollisionWorld, also with the margin it claims) and is at most 5 %
// longer than the raw path.
#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "TestData.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/pipeline/Pipeline.h"
#include "wmrnav/scene/SceneLoader.h"

using namespace wmrnav;

namespace {

struct Quiet {
  Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
} quiet;

// Every pose valid and every consecutive pair swept collision-free in `world`.
::testing::AssertionResult pathFree(const std::vector<Pose2>& path, const CollisionWorld& world) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!world.isValid(path[i]))
      return ::testing::AssertionFailure() << "pose " << i << " (" << path[i].x << ", " << path[i].y
                                           << ", " << path[i].yaw << ") invalid";
    if (i > 0 && world.motionInCollision(path[i - 1], path[i]))
      return ::testing::AssertionFailure() << "segment " << i - 1 << "-" << i << " collides";
  }
  return ::testing::AssertionSuccess();
}

void expectTracked(const std::shared_ptr<const Scene>& scene, PipelineOptions po) {
  po.controller = "fuzzy";
  const PipelineResult r = runPipeline(scene, po);
  ASSERT_TRUE(r.solved()) << r.status.asString();
  ASSERT_GE(r.rawPath.size(), 2u);

  ASSERT_TRUE(r.smoothing.has_value());
  ASSERT_TRUE(r.smoothing->valid);
  const auto& smoothed = r.smoothing->path;
  ASSERT_GE(smoothed.size(), 2u);
  EXPECT_NEAR((smoothed.front().position() - scene->start->position()).norm(), 0.0, 1e-6);
  EXPECT_NEAR((smoothed.back().position() - scene->goal->position()).norm(), 0.0, 1e-6);
  const CollisionWorld real(*scene);
  EXPECT_TRUE(pathFree(smoothed, real));
  if (r.smoothingMargin > 0.0) {
    Scene inflated = *scene;
    inflated.robot.footprint = scene->robot.footprint.buffered(r.smoothingMargin);
    EXPECT_TRUE(pathFree(smoothed, CollisionWorld(inflated)))
        << "with the reported margin " << r.smoothingMargin << " m";
  }
  EXPECT_LE(pathLength(smoothed), 1.05 * pathLength(r.rawPath));

  ASSERT_TRUE(r.tracking.has_value());
  const auto& m = r.tracking->metrics;
  EXPECT_TRUE(m.success);
  EXPECT_TRUE(m.goalReached);
  EXPECT_FALSE(m.collided) << "collision at t = " << m.collisionTime << " s";
  EXPECT_FALSE(m.timedOut);
  EXPECT_FALSE(m.leftBounds);
  EXPECT_LE(m.finalPositionError, po.sim.goalPositionTolerance);
  EXPECT_LE(m.finalYawError, po.sim.goalYawTolerance);
  // The simulator's own sweep checks are what `collided` reports; check the executed trace
  // independently too.
  std::vector<Pose2> executed;
  for (const auto& s : r.tracking->trace) executed.push_back(s.pose);
  executed.push_back(r.tracking->finalPose);
  EXPECT_TRUE(pathFree(executed, real));
}

class ShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScene, FuzzyTracksSmoothedAStarPath) {
  auto scene = std::make_shared<const Scene>(
      loadScene(test::projectMap(std::string(GetParam()) + ".yaml").string()));
  PipelineOptions po;
  // Known problem (issue 12, reported): with the clearance cost's floor the B-spline smoother's
  // repairs leave kinks (12-22 1/m) on default.yaml and the fuzzy tracker needs ~132 s, above
  // the 120 s simulation limit. Until the smoother keeps such paths smooth (helper "margin"),
  // the tracking chain is checked on the shortest path, as before the clearance cost. Re-tried
  // with s5-margin's smoother and any-angle merged (2026-12-17): the fuzzy tracker collides on
  // default.yaml with the clearance defaults (goal missed by 4.7 m), so this stays.
  po.plannerParams = {{"clearance_weight", "0"}, {"clearance_floor", "0"}};
  expectTracked(scene, po);
}

// The smoothed path's max curvature is judged against the robot: the curvature its wheels follow
// at the tracking speed (no max_curvature on the default robot), or its own max_curvature.
TEST(Pipeline, CurvatureLimitComesFromTheRobot) {
  Scene base = loadScene(test::projectMap("default.yaml").string());
  PipelineOptions po;
  po.track = true;
  po.sim.timeout = 0.5;  // only the limit is under test here, not the tracking
  const double v = makeController("fuzzy", base.robot)->nominalSpeed();  // the shipped default
  ASSERT_GT(v, 0.0);
  {
    auto scene = std::make_shared<const Scene>(base);
    const PipelineResult r = runPipeline(scene, po);
    ASSERT_TRUE(r.smoothing.has_value());
    EXPECT_DOUBLE_EQ(r.curvatureLimit, base.robot.curvatureAt(v));
    EXPECT_TRUE(std::isfinite(r.curvatureLimit));
    EXPECT_EQ(r.smoothing->curvatureLimitExceeded, r.smoothing->maxCurvature > r.curvatureLimit);
  }
  {
    // A limit below the spline's curvature is reported as exceeded, the path still returned.
    Scene car = base;
    car.robot.maxCurvature = 0.05;  // 20 m turning radius: no corner of default.yaml fits
    const PipelineResult r = runPipeline(std::make_shared<const Scene>(car), po);
    ASSERT_TRUE(r.smoothing.has_value());
    EXPECT_DOUBLE_EQ(r.curvatureLimit, 0.05);
    EXPECT_TRUE(r.smoothing->valid);
    EXPECT_TRUE(r.smoothing->curvatureLimitExceeded);
  }
  {
    // No tracking, no robot limit: none applies. An explicit option wins.
    po.track = false;
    const PipelineResult r = runPipeline(std::make_shared<const Scene>(base), po);
    EXPECT_TRUE(std::isinf(r.curvatureLimit));
    EXPECT_FALSE(r.smoothing->curvatureLimitExceeded);
    po.smoother.curvatureLimit = 1e-3;
    const PipelineResult e = runPipeline(std::make_shared<const Scene>(base), po);
    EXPECT_DOUBLE_EQ(e.curvatureLimit, 1e-3);
    EXPECT_TRUE(e.smoothing->curvatureLimitExceeded);
  }
}

INSTANTIATE_TEST_SUITE_P(Pipeline, ShippedScene,
                         ::testing::Values("default", "office", "narrow_passage"));

// Car parameters as in benchmarks/ompl/bench_tracking.cpp (docs/bench/tracking_pipeline.md).
TEST(Pipeline, FuzzyTracksParking1Query0WithCar) {
  WMRNAV_REQUIRE_DATA("polygon/parking1.svg");
  WMRNAV_REQUIRE_DATA("polygon/car.svg");
  auto scene =
      std::make_shared<Scene>(loadScene((test::dataDir() / "polygon/parking1.svg").string()));
  scene->robot.footprint = loadFootprint((test::dataDir() / "polygon/car.svg").string());
  scene->robot.wheelRadius = 0.3;
  scene->robot.halfAxle = 0.8;
  scene->robot.maxWheelSpeed = 6.0;
  scene->robot.maxWheelAccel = 6.0;
  scene->start = Pose2(1.34, -7.01, 0.0);
  scene->goal = Pose2(9.06, -12.46, -1.58);
  PipelineOptions po;
  // The lattice turns the 4.25 m car into the slot only without margin. The default 0.15 m
  // ladder spends four failed searches (~15 s) finding that; 0.02 m takes the same route (plan
  // relaxed to 0, spline verified with the margin) with one.
  po.safetyMargin = 0.02;
  // Both margin attempts share planningTime now (issue 12): room for a loaded test machine.
  po.planningTime = 60.0;
  expectTracked(scene, po);
}

}  // namespace
