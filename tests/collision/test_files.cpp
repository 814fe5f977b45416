// CollisionWorld against the reference on the shipped scenes and the shared maps.
#include <gtest/gtest.h>

#include <random>

#include "Reference.h"
#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/collision/ConvexDecomposition.h"
#include "wmrnav/scene/SceneLoader.h"

namespace wmrnav::test {
namespace {

constexpr double kNear = 1e-9;
constexpr double kClearTol = 1e-6;
constexpr double kGridRadiusCap = 2.0;  // grid reference searches this far at most

// Reference regions for a loaded polygon. Verdicts and clearances use the exact outline; the
// convex pieces (from the library) only decide whether a pose counts as within kNear of contact.
ref::Region regionOf(const Polygon& poly) {
  ref::Region r;
  Polygon p = poly;
  p.normalise();
  r.outline = p.vertices();
  for (const auto& piece : convexDecomposition(p)) r.pieces.push_back(piece.vertices());
  return r;
}

struct Counts {
  int collisions = 0, free = 0;
};

// Box of the grid's free cells (ROS maps are mostly unknown around the mapped area).
Bounds freeCellBox(const OccupancyGrid& g) {
  Bounds b;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.at(x, y) == CellState::Free) {
        const auto c = g.cellCenter(x, y);
        b.expand(c.x(), c.y());
      }
  return b;
}

Counts compareScene(const Scene& scene, double margin, int n, std::uint64_t seed,
                    std::optional<Bounds> sampleBox = std::nullopt) {
  const CollisionWorld world(scene);
  std::vector<ref::Region> obstacles;
  for (const auto& o : scene.obstacles) obstacles.push_back(regionOf(o));
  const ref::PolygonReference polyRef(obstacles);
  std::optional<ref::GridReference> gridRef;
  if (scene.grid) gridRef.emplace(*scene.grid);
  ref::Region robot;
  if (scene.robot.footprint.empty())
    robot.outline = {ref::P(0, 0)};
  else
    robot = regionOf(scene.robot.footprint);

  const Bounds b = sampleBox ? *sampleBox : scene.bounds;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(b.xmin - margin, b.xmax + margin),
      uy(b.ymin - margin, b.ymax + margin), ut(-kPi, kPi);
  Counts counts;
  int failures = 0;
  for (int i = 0; i < n && failures < 5; ++i) {
    const Pose2 pose(ux(rng), uy(rng), ut(rng));
    const ref::Region placed = ref::placeRegion(robot, pose);
    const bool hit = world.inCollision(pose);
    const double c = world.clearance(pose);
    ref::Verdict v = polyRef.evaluate(placed, kNear);
    if (gridRef) {
      const double radius = std::min(c, kGridRadiusCap) + kClearTol;
      const ref::Verdict g = gridRef->evaluate(placed, radius, kNear);
      v.collides = v.collides || g.collides;
      v.nearContact = v.nearContact || g.nearContact;
      v.clearance = std::min(v.clearance, g.clearance);
    }
    (hit ? counts.collisions : counts.free)++;
    if (v.nearContact) continue;
    const bool clearOk =
        c < kGridRadiusCap || !gridRef
            ? (std::isinf(c) ? std::isinf(v.clearance) : std::abs(c - v.clearance) <= kClearTol)
            : v.clearance >= kGridRadiusCap - kClearTol && !(v.clearance < c - kClearTol);
    if (hit != v.collides || !clearOk) {
      ++failures;
      ADD_FAILURE() << scene.name << " pose (" << pose.x << ", " << pose.y << ", " << pose.yaw
                    << "): world " << hit << " / " << c << ", reference " << v.collides << " / "
                    << v.clearance;
    }
  }
  EXPECT_EQ(failures, 0);
  return counts;
}

TEST(CollisionFiles, WarehouseSvgWithWarehouseRobot) {
  WMRNAV_REQUIRE_DATA("polygon/warehouse.svg");
  WMRNAV_REQUIRE_DATA("polygon/warehouse_robot.svg");
  Scene scene = loadScene((dataDir() / "polygon/warehouse.svg").string());
  scene.robot.footprint = loadFootprint((dataDir() / "polygon/warehouse_robot.svg").string());
  ASSERT_EQ(scene.obstacles.size(), 88u);
  const Counts c = compareScene(scene, 2.0, 10000, 101);
  EXPECT_GT(c.collisions, 1000);
  EXPECT_GT(c.free, 1000);
}

TEST(CollisionFiles, RosMapWithRectangleRobot) {
  WMRNAV_REQUIRE_DATA("ros/map.yaml");
  Scene scene = loadScene((dataDir() / "ros/map.yaml").string());
  ASSERT_TRUE(scene.hasGrid());
  scene.robot.footprint = Polygon::rectangle(0.5, 0.4);
  const Counts c = compareScene(scene, 0.5, 10000, 102, freeCellBox(*scene.grid));
  EXPECT_GT(c.collisions, 500);
  EXPECT_GT(c.free, 500);
}

class ShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScene, MatchesReference) {
  const auto path = projectMap(GetParam());
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "not found: " << path;
  const Scene scene = loadScene(path.string());
  const Counts c = compareScene(scene, 0.5, 10000, 103);
  EXPECT_GT(c.collisions, 200);
  EXPECT_GT(c.free, 1000);
}

INSTANTIATE_TEST_SUITE_P(Maps, ShippedScene,
                         ::testing::Values("default.yaml", "office.yaml", "narrow_passage.yaml"));

}  // namespace
}  // namespace wmrnav::test
