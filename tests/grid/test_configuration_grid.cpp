// ConfigurationGrid: the Free/Blocked classes must agree with the exact footprint checks, the
// cached moves/rotations with CollisionWorld, and the distance transforms with brute force.
#include <gtest/gtest.h>

#include <random>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/grid/ConfigurationGrid.h"
#include "wmrnav/grid/GridBitmap.h"

using namespace wmrnav;

namespace {

Scene polygonScene() {
  Scene s;
  s.bounds = Bounds(0.0, 0.0, 6.0, 4.0);
  s.obstacles.push_back(Polygon::rectangle(1.0, 2.0, 3.0, 1.0));
  s.obstacles.push_back(Polygon({{4.5, 2.5}, {5.5, 3.0}, {4.8, 3.6}}));
  s.robot.footprint = Polygon::rectangle(0.6, 0.3);
  return s;
}

}  // namespace

TEST(ConfigurationGrid, ClassesAgreeWithExactFootprintChecks) {
  const Scene scene = polygonScene();
  auto world = std::make_shared<const CollisionWorld>(scene);
  const Lattice lat = Lattice::over(scene.bounds, 0.1);
  ASSERT_EQ(lat.width, 60);
  ASSERT_EQ(lat.height, 40);
  ConfigurationGrid cg(scene, world, lat);
  EXPECT_GT(cg.count(ConfigurationGrid::CellClass::Free), 0u);
  EXPECT_GT(cg.count(ConfigurationGrid::CellClass::Blocked), 0u);
  EXPECT_GT(cg.count(ConfigurationGrid::CellClass::Uncertain), 0u);
  EXPECT_FALSE(cg.exact());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> yaw(-kPi, kPi), off(-0.0707, 0.0707);
  for (int y = 0; y < lat.height; ++y)
    for (int x = 0; x < lat.width; ++x) {
      const auto c = cg.cellClass(x, y);
      const Eigen::Vector2d p = lat.centre(x, y);
      for (int k = 0; k < 4; ++k) {
        const Pose2 pose(p.x() + off(rng), p.y() + off(rng), yaw(rng));
        if (c == ConfigurationGrid::CellClass::Free) {
          EXPECT_FALSE(world->inCollision(pose)) << x << "," << y;
        }
        if (c == ConfigurationGrid::CellClass::Blocked) {
          EXPECT_TRUE(world->inCollision({p.x(), p.y(), pose.yaw})) << x << "," << y;
        }
      }
    }
  EXPECT_EQ(cg.blockedBitmap().size(), lat.cellCount());
}

TEST(ConfigurationGrid, CachedMovesAndRotationsMatchCollisionWorld) {
  const Scene scene = polygonScene();
  auto world = std::make_shared<const CollisionWorld>(scene);
  ConfigurationGrid cg(scene, world, Lattice::over(scene.bounds, 0.1));
  const Lattice& lat = cg.lattice();
  int tested = 0;
  for (int y = 1; y + 1 < lat.height; y += 3)
    for (int x = 1; x + 1 < lat.width; x += 3)
      for (int d = 0; d < 8; ++d) {
        const int nx = x + (d == 0 || d == 1 || d == 7) - (d == 3 || d == 4 || d == 5);
        const int ny = y + (d == 1 || d == 2 || d == 3) - (d == 5 || d == 6 || d == 7);
        const bool exact = !world->motionInCollision(cg.pose(x, y, d), cg.pose(nx, ny, d));
        EXPECT_EQ(cg.moveFree(x, y, d), exact) << x << "," << y << " dir " << d;
        EXPECT_EQ(cg.moveFree(x, y, d), exact);  // cached answer
        const int to = (d + 3) & 7;
        const bool rot = !world->motionInCollision(cg.pose(x, y, d), cg.pose(x, y, to));
        if (cg.cellClass(x, y) != ConfigurationGrid::CellClass::Blocked) {
          EXPECT_EQ(cg.rotationFree(x, y, d, to), rot) << x << "," << y << " " << d;
        }
        ++tested;
      }
  EXPECT_GT(tested, 1000);
  EXPECT_GT(cg.collisionChecks(), 0u);
}

TEST(ConfigurationGrid, PointRobotOnAlignedGridIsExact) {
  Scene s;
  s.grid = OccupancyGrid(20, 10, 0.5, {1.0, -2.0});
  s.grid->set(3, 4, CellState::Occupied);
  s.grid->set(7, 2, CellState::Unknown);
  s.bounds = s.grid->bounds();
  auto world = std::make_shared<const CollisionWorld>(s);
  ConfigurationGrid cg(s, world, Lattice::over(s.bounds, 0.5));
  EXPECT_TRUE(cg.exact());
  EXPECT_EQ(cg.blockedBitmap(), blockedBitmap(*s.grid));
  // Unaligned lattice: conservative but never wrong, and grid cells still block.
  ConfigurationGrid fine(s, world, Lattice::over(s.bounds, 0.2));
  EXPECT_FALSE(fine.exact());
  const Lattice& l = fine.lattice();
  for (int y = 0; y < l.height; ++y)
    for (int x = 0; x < l.width; ++x) {
      const Eigen::Vector2d c = l.centre(x, y);
      const bool coll = world->inCollision({c.x(), c.y(), 0.0});
      const auto k = fine.cellClass(x, y);
      if (k == ConfigurationGrid::CellClass::Free) {
        EXPECT_FALSE(coll);
      }
      if (k == ConfigurationGrid::CellClass::Blocked) {
        EXPECT_TRUE(coll);
      }
    }
}

TEST(Lattice, OverBounds) {
  const Lattice l = Lattice::over(Bounds(0, 0, 20, 10), 0.05);
  EXPECT_EQ(l.width, 400);
  EXPECT_EQ(l.height, 200);
  EXPECT_NEAR(l.centre(0, 0).x(), 0.025, 1e-12);
  int x, y;
  l.cellOf(19.999, 0.07, x, y);
  EXPECT_EQ(x, 399);
  EXPECT_EQ(y, 1);
  EXPECT_THROW(Lattice::over(Bounds(), 0.1), InvalidArgument);
  EXPECT_THROW(Lattice::over(Bounds(0, 0, 1, 1), 0.0), InvalidArgument);
}

// Issue 15: a footprint (or margin) far larger than the map overflowed the int padding and
// crashed (SIGSEGV), and 1e5 m asked for an 8 TB raster. Now the pad is bounded: nothing is
// classified Free (nothing can be proven free), Blocked stays exact, no crash, small memory.
TEST(ConfigurationGrid, Issue15HugeFootprintNoOverflow) {
  // Footprints beyond the coordinate limit (1e6 m) are refused by CollisionWorld already
  // (test_hardening); up to it the padding (1e7 cells at 0.1 m) must not overflow.
  for (double size : {1e5, 1e6, 1.99e6}) {
    SCOPED_TRACE(size);
    Scene scene;
    scene.bounds = Bounds(0, 0, 10, 10);
    scene.obstacles.push_back(Polygon::rectangle(1.0, 1.0, 5.0, 5.0));
    scene.robot.footprint = Polygon::rectangle(size, size);
    auto world = std::make_shared<const CollisionWorld>(scene);
    const Lattice lat = Lattice::over(scene.bounds, 0.1);
    ConfigurationGrid cg(scene, world, lat);
    EXPECT_EQ(cg.count(ConfigurationGrid::CellClass::Free), 0u);
    EXPECT_GT(cg.count(ConfigurationGrid::CellClass::Blocked), 0u);
    EXPECT_FALSE(cg.moveFree(0, 0, 0));  // the exact check: the footprint covers the obstacle
  }
}

// Issue 15: lattice sizes are checked against a documented ceiling before anything is allocated.
TEST(ConfigurationGrid, Issue15LatticeCeiling) {
  EXPECT_THROW(Lattice::over(Bounds(0, 0, 1e5, 1e5), 0.01), InvalidArgument);
  EXPECT_NO_THROW(Lattice::over(Bounds(0, 0, 100, 100), 0.05));
  try {
    Lattice::over(Bounds(0, 0, 1e5, 1e5), 0.01);
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("ceiling"), std::string::npos) << e.what();
  }
}

// The cancellable build (issue 11: map-scaling work under the termination condition).
TEST(ConfigurationGrid, BuildStopsWhenTerminated) {
  Scene scene;
  scene.grid = OccupancyGrid(512, 512, 0.05);
  scene.bounds = scene.grid->bounds();
  scene.robot.footprint = Polygon::rectangle(0.5, 0.4);
  auto world = std::make_shared<const CollisionWorld>(scene);
  const Lattice lat = Lattice::over(scene.bounds, 0.05);
  int polls = 0;
  EXPECT_THROW(ConfigurationGrid(scene, world, lat, [&] { return ++polls > 3; }),
               ConfigurationGrid::Cancelled);
  EXPECT_EQ(polls, 4);
  EXPECT_NO_THROW(ConfigurationGrid(scene, world, lat, [] { return false; }));
}
