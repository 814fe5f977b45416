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
#include "wmrnav/core/Angle.h"
#include "wmrnav/geometry/Path.h"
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

class ShippedScene : public ::testing::TestWithParam<const char*> {
 protected:
  std::shared_ptr<const Scene> scene() const {
    return std::make_shared<const Scene>(
        loadScene(test::projectMap(std::string(GetParam()) + ".yaml").string()));
  }
};

// Issue 12's features, set explicitly until they are the planner's defaults (helper "anyangle"
// flips them; the values are the ones docs/clearance.md gives for opting in).
PipelineOptions clearanceOn() {
  PipelineOptions po;
  po.controller = "fuzzy";
  po.plannerParams = {{"clearance_weight", "0.5"}, {"clearance_floor", "auto"}, {"any_angle", "1"}};
  return po;
}

// The shortest path, as before issue 12: the reference the clearance-shaped path is judged by.
PipelineOptions clearanceOff() {
  PipelineOptions po;
  po.controller = "fuzzy";
  po.plannerParams = {{"clearance_weight", "0"}, {"clearance_floor", "0"}, {"any_angle", "0"}};
  return po;
}

// Turning on the spot [rad] summed over the path, and its cusps (changes of the direction of
// travel): what the tracker has to do besides following a curve.
struct SpotTurns {
  double turning = 0.0;
  int cusps = 0;
};
SpotTurns spotTurns(const std::vector<Pose2>& path) {
  SpotTurns st;
  const std::vector<int> g = travelDirections(path);
  int last = kTurnOnSpot;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g[i] == kTurnOnSpot) {
      st.turning += std::abs(angleDiff(path[i + 1].yaw, path[i].yaw));
      continue;
    }
    if (last != kTurnOnSpot && g[i] != last) ++st.cusps;
    last = g[i];
  }
  return st;
}

// With the planner's defaults (issue 12's features on once helper "anyangle"'s flip lands) and
// with the features set on explicitly (the same then; before the flip, the defaults are off).
TEST_P(ShippedScene, FuzzyTracksSmoothedAStarPath) { expectTracked(scene(), PipelineOptions{}); }
TEST_P(ShippedScene, FuzzyTracksClearanceShapedPath) { expectTracked(scene(), clearanceOn()); }

// The clearance-shaped path costs the tracker no more than ~1.2x the shortest path's simulated
// time (it is a little longer and keeps away from walls; issue 12 must not make the robot
// slow), and its spline is no more curved than the shortest path's. Before the smoother drove
// false cusps forwards, default.yaml took 134.7 s against 73.2 s (1.84x): the heading
// lattice's path turned round, reversed one move and turned round again five times.
TEST_P(ShippedScene, ClearancePathTracksAboutAsFastAsTheShortest) {
  const auto sc = scene();
  const PipelineResult on = runPipeline(sc, clearanceOn());
  const PipelineResult off = runPipeline(sc, clearanceOff());
  ASSERT_TRUE(on.tracking && off.tracking && on.smoothing && off.smoothing);
  ASSERT_TRUE(on.tracking->metrics.goalReached);
  ASSERT_TRUE(off.tracking->metrics.goalReached);
  const double tOn = on.tracking->metrics.timeToGoal, tOff = off.tracking->metrics.timeToGoal;
  EXPECT_LE(tOn, 1.2 * tOff) << "clearance on " << tOn << " s, off " << tOff << " s";
  EXPECT_LE(on.smoothing->maxCurvature, off.smoothing->maxCurvature * (1.0 + 1e-9))
      << "clearance on " << on.smoothing->maxCurvature << " 1/m, off "
      << off.smoothing->maxCurvature << " 1/m";
}

// The kink measure of a clearance-shaped path: the shipped scenes' raw paths have no real cusp
// (wherever the lattice reverses, the positions turn by less than 90 deg), so the smoothed path
// has none either, and it turns on the spot at most by what a fallback stretch needs: bounded
// by pi / 2 in all (narrow_passage's one fallback turns 1.46 rad; default and office none). On
// main before the fix, default.yaml's smoothed path had 10 cusps and 27.5 rad of turning on the
// spot, office 4 and 10.4 rad.
TEST_P(ShippedScene, ClearanceShapedPathSmoothsWithoutCusps) {
  PipelineOptions po = clearanceOn();
  po.track = false;
  const PipelineResult r = runPipeline(scene(), po);
  ASSERT_TRUE(r.smoothing && r.smoothing->valid);
  const SpotTurns raw = spotTurns(r.rawPath), smoothed = spotTurns(r.smoothing->path);
  EXPECT_EQ(smoothed.cusps, 0) << "the raw path has " << raw.cusps << " (none real)";
  EXPECT_EQ(r.smoothing->reverseStretches, 0);
  EXPECT_LE(smoothed.turning, 0.5 * kPi) << "raw path: " << raw.turning << " rad";
  EXPECT_EQ(r.smoothing->falseCuspsDrivenForwards * 2, raw.cusps);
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
