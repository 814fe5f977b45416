// The smoother on Bench-MR's warehouse with its robot (shared data; skipped when absent): the
// benchmark's ~100 m path, checked independently (SAT at 1 mm against the obstacle polygons).
#include <gtest/gtest.h>

#include <cmath>

#include "IndependentCheck.h"
#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace wmrnav {
namespace {

TEST(SmootherWarehouse, BenchmarkPathIsSmoothAndFree) {
  WMRNAV_REQUIRE_DATA("polygon/warehouse.svg");
  WMRNAV_REQUIRE_DATA("polygon/warehouse_robot.svg");
  Scene scene = loadScene((test::dataDir() / "polygon/warehouse.svg").string());
  scene.robot.footprint = loadFootprint((test::dataDir() / "polygon/warehouse_robot.svg").string());
  const CollisionWorld world(scene);
  const std::vector<Pose2> raw = {
      {7.5, -10, -kPi / 2}, {8.0, -66, -kPi / 2}, {25.8, -66, 0}, {25.8, -40, kPi / 2}};
  double rawLength = 0;
  for (std::size_t i = 0; i + 1 < raw.size(); ++i)
    rawLength += std::hypot(raw[i + 1].x - raw[i].x, raw[i + 1].y - raw[i].y);
  // The SVG obstacles are convex hulls; the check uses the footprint's hull (a superset).
  const Polygon hull = scene.robot.footprint.convexHull();
  for (int order : {3, 4}) {
    BSplineSmootherOptions o;
    o.order = order;
    const SmoothingResult r = BSplineSmoother(o).smooth(raw, world);
    ASSERT_TRUE(r.valid) << order;
    EXPECT_EQ(r.fallbackStretches, 0) << order;
    ASSERT_FALSE(r.spline.empty());
    EXPECT_LE(r.length, rawLength);
    EXPECT_EQ(r.path.front().x, raw.front().x);
    EXPECT_EQ(r.path.back().y, raw.back().y);
    EXPECT_NEAR(angleDiff(r.path.front().yaw, raw.front().yaw), 0.0, 1e-9);
    EXPECT_NEAR(angleDiff(r.path.back().yaw, raw.back().yaw), 0.0, 1e-9);
    Pose2 at;
    EXPECT_EQ(test::firstCollision(r.path, hull, scene.obstacles, 1e-3, &at), -1)
        << "k " << order << " at " << at.x << ", " << at.y << ", " << at.yaw;
  }
}

}  // namespace
}  // namespace wmrnav
