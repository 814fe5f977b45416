// CollisionWorld basics: touching, bounds, grid edges, point robots, errors, threads.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "SceneFixtures.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Error.h"

namespace wmrnav::test {
namespace {

TEST(CollisionWorld, TouchingCountsAsCollision) {
  Scene s;
  s.bounds = Bounds(-5, -5, 5, 5);
  s.obstacles = {Polygon::rectangle(1.0, 1.0, 1.0, 0.0)};  // x in [0.5, 1.5]
  s.robot.footprint = Polygon::rectangle(1.0, 1.0);        // x in [-0.5, 0.5] at the origin
  const CollisionWorld w(s);
  EXPECT_TRUE(w.inCollision({0, 0, 0}));
  EXPECT_EQ(w.clearance({0, 0, 0}), 0.0);
  EXPECT_FALSE(w.inCollision({-1e-6, 0, 0}));
  EXPECT_NEAR(w.clearance({-1e-6, 0, 0}), 1e-6, 1e-12);
  EXPECT_NEAR(w.clearance({-2.0, 0, 0}), 2.0, 1e-12);
  EXPECT_NEAR(w.clearance({-2.0, 0, 0}, 0.5), 0.5, 0.0);  // upper-bounded variant
  EXPECT_NEAR(w.clearance({-2.0, 0, 0}, 5.0), 2.0, 1e-12);
  // Corner to corner: robot turned 45 degrees, its corner touches the obstacle's face.
  const double h = std::sqrt(0.5);
  EXPECT_TRUE(w.inCollision({0.5 - h, 0, kPi / 4}));
  EXPECT_TRUE(w.inCollision({0.5 - h - 1e-10, 0, kPi / 4}));  // within kContactEpsilon
  EXPECT_FALSE(w.inCollision({0.5 - h - 1e-8, 0, kPi / 4}));
  EXPECT_NEAR(w.clearance({0.5 - h - 1e-4, 0, kPi / 4}), 1e-4, 1e-12);
  EXPECT_EQ(w.obstacleShapeCount(), 1u);
  EXPECT_EQ(w.footprintPieceCount(), 1u);
}

TEST(CollisionWorld, EmptySceneAndBounds) {
  Scene s;
  s.bounds = Bounds(0, 0, 10, 10);
  s.robot.footprint = Polygon::rectangle(2.0, 1.0);
  const CollisionWorld w(s);
  EXPECT_FALSE(w.inCollision({-100, 3, 1}));
  EXPECT_TRUE(std::isinf(w.clearance({5, 5, 0})));
  EXPECT_FALSE(w.motionInCollision({1, 1, 0}, {9, 9, 3}));
  // Polygon maps: only the reference point must stay in bounds; the footprint may stick out.
  EXPECT_TRUE(w.isValid({0.0, 5.0, 0.0}));
  EXPECT_TRUE(w.isValid({10.0, 10.0, 0.0}));
  EXPECT_FALSE(w.isValid({10.001, 5.0, 0.0}));
  EXPECT_NEAR(w.circumscribedRadius(), std::hypot(1.0, 0.5), 1e-12);
  EXPECT_NEAR(w.inscribedRadius(), 0.5, 1e-12);
}

TEST(CollisionWorld, RejectsBadInput) {
  Scene s;
  s.bounds = Bounds(0, 0, 10, 10);
  s.obstacles = {Polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}})};  // bow tie
  EXPECT_THROW(CollisionWorld{s}, GeometryError);
  s.obstacles.clear();
  s.robot.footprint = Polygon({{0, 0}, {1, 0}});
  EXPECT_THROW(CollisionWorld{s}, GeometryError);
  s.robot.footprint = Polygon::rectangle(1, 1);
  const CollisionWorld w(s);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(w.inCollision({nan, 0, 0}), InvalidArgument);
  EXPECT_THROW(w.clearance({0, std::numeric_limits<double>::infinity(), 0}), InvalidArgument);
  EXPECT_THROW(w.motionInCollision({0, 0, 0}, {0, 0, nan}), InvalidArgument);
  EXPECT_THROW(w.isValid({0, 0, nan}), InvalidArgument);
}

TEST(CollisionWorld, NonConvexObstacleAndFootprint) {
  // U-shaped obstacle: the robot fits in its notch without touching.
  Scene s;
  s.bounds = Bounds(-5, -5, 5, 5);
  s.obstacles = {Polygon(
      {{-1, -1}, {1, -1}, {1, 1}, {0.5, 1}, {0.5, -0.5}, {-0.5, -0.5}, {-0.5, 1}, {-1, 1}})};
  s.robot.footprint = Polygon(lFootprint().outline);
  const CollisionWorld w(s);
  EXPECT_GE(w.obstacleShapeCount(), 3u);
  EXPECT_EQ(w.footprintPieceCount(), 2u);
  s.robot.footprint = Polygon::rectangle(0.8, 0.8);
  const CollisionWorld w2(s);
  EXPECT_FALSE(w2.inCollision({0, 0.3, 0}));
  EXPECT_NEAR(w2.clearance({0, 0.3, 0}), 0.1, 1e-12);
  EXPECT_TRUE(w2.inCollision({0, 0.3, 0.5}));                    // corners reach x = 0.543 > 0.5
  EXPECT_TRUE(w2.motionInCollision({0, 0.3, 0}, {0, -1.5, 0}));  // down through the floor
  EXPECT_FALSE(w2.motionInCollision({0, 0.3, 0}, {0, 3.0, 0}));  // up out of the notch
}

TEST(CollisionWorld, PointRobotOnGrid) {
  // MovingAI style: resolution 1, origin 0; cell (x, y) covers [x, x+1) x [y, y+1).
  OccupancyGrid g(5, 4, 1.0);
  g.set(2, 1, CellState::Occupied);
  g.set(4, 3, CellState::Unknown);
  Scene s;
  s.bounds = g.bounds();
  s.grid = g;
  const CollisionWorld w(s);
  EXPECT_TRUE(w.inCollision({2.5, 1.5, 0}));
  EXPECT_FALSE(w.inCollision({1.5, 1.5, 0}));
  EXPECT_TRUE(w.inCollision({2.0, 1.5, 0}));  // on the blocked cell's edge: touching
  EXPECT_TRUE(w.inCollision({4.5, 3.5, 0}));  // unknown = blocked
  EXPECT_NEAR(w.clearance({1.25, 1.5, 0}), 0.75, 1e-12);
  EXPECT_NEAR(w.clearance({0.25, 3.5, 0}), 0.25, 1e-12);  // nearest is the map edge
  // Beyond the map is blocked by default, and so is its edge.
  EXPECT_TRUE(w.inCollision({-0.5, 1.5, 0}));
  EXPECT_TRUE(w.inCollision({0.0, 1.5, 0}));
  EXPECT_TRUE(w.inCollision({100.0, -50.0, 0}));
  EXPECT_FALSE(w.isValid({-0.5, 1.5, 0}));
  EXPECT_TRUE(w.motionInCollision({0.5, 0.5, 0}, {4.5, 0.5, 0}) == false);
  EXPECT_TRUE(w.motionInCollision({0.5, 1.5, 0}, {4.5, 1.5, 0}));   // through cell (2, 1)
  EXPECT_TRUE(w.motionInCollision({0.5, 0.5, 0}, {-0.5, 0.5, 0}));  // off the map

  g.setUnknownIsOccupied(false);
  s.grid = g;
  const CollisionWorld open(s);
  EXPECT_FALSE(open.inCollision({4.5, 3.5, 0}));
  EXPECT_FALSE(open.inCollision({-0.5, 1.5, 0}));
  EXPECT_FALSE(open.inCollision({100.0, -50.0, 0}));
  EXPECT_NEAR(open.clearance({0.25, 3.5, 0}), std::hypot(1.75, 1.5), 1e-12);
  EXPECT_FALSE(open.isValid({-0.5, 1.5, 0}));  // still outside the planning bounds
}

TEST(CollisionWorld, FootprintAtGridEdge) {
  OccupancyGrid g(20, 20, 0.1, {-1.0, -1.0});  // all free, [-1, 1]^2
  Scene s;
  s.bounds = g.bounds();
  s.grid = g;
  s.robot.footprint = Polygon::rectangle(0.5, 0.4);
  const CollisionWorld w(s);
  EXPECT_FALSE(w.inCollision({0.7, 0.0, 0.0}));
  EXPECT_NEAR(w.clearance({0.7, 0.0, 0.0}), 0.05, 1e-12);
  EXPECT_TRUE(w.inCollision({0.75, 0.0, 0.0}));  // touches the edge
  EXPECT_TRUE(w.inCollision({0.7, 0.0, 0.5}));   // turned, a corner sticks out
  EXPECT_TRUE(w.motionInCollision({0.0, 0.0, 0.0}, {0.0, 0.0, kPi / 2}) == false);
  EXPECT_TRUE(w.motionInCollision({0.7, 0.0, 0.0}, {0.7, 0.0, kPi}));
}

TEST(CollisionWorld, ThreadsGiveIdenticalResults) {
  const RefScene rs = polygonScene(41, lFootprint());
  const RefScene gs = gridScene(42, true, rectFootprint(0.5, 0.4, 0.0, 0.0));
  for (const Scene* scene : {&rs.scene, &gs.scene}) {
    const CollisionWorld w(*scene);
    std::mt19937_64 rng(43);
    std::uniform_real_distribution<double> ux(scene->bounds.xmin, scene->bounds.xmax),
        uy(scene->bounds.ymin, scene->bounds.ymax), ut(-kPi, kPi);
    std::vector<Pose2> poses;
    for (int i = 0; i < 3000; ++i) poses.emplace_back(ux(rng), uy(rng), ut(rng));
    struct Out {
      std::vector<char> hit, motion;
      std::vector<double> clear;
    };
    auto run = [&](Out& o) {
      for (std::size_t i = 0; i < poses.size(); ++i) {
        o.hit.push_back(w.inCollision(poses[i]));
        o.clear.push_back(w.clearance(poses[i]));
        const Pose2& next = poses[(i + 1) % poses.size()];
        const Pose2 b =
            interpolate(poses[i], next,
                        0.3 / std::max(0.3, std::hypot(next.x - poses[i].x, next.y - poses[i].y)));
        o.motion.push_back(w.motionInCollision(poses[i], b));
      }
    };
    Out serial, t1, t2;
    run(serial);
    std::thread a([&] { run(t1); }), b([&] { run(t2); });
    a.join();
    b.join();
    EXPECT_EQ(serial.hit, t1.hit);
    EXPECT_EQ(serial.hit, t2.hit);
    EXPECT_EQ(serial.clear, t1.clear);
    EXPECT_EQ(serial.clear, t2.clear);
    EXPECT_EQ(serial.motion, t1.motion);
    EXPECT_EQ(serial.motion, t2.motion);
  }
}

TEST(CollisionWorld, MoveKeepsWorking) {
  Scene s;
  s.bounds = Bounds(-5, -5, 5, 5);
  s.obstacles = {Polygon::rectangle(1.0, 1.0, 2.0, 0.0)};
  CollisionWorld a(s);
  CollisionWorld b(std::move(a));
  EXPECT_TRUE(b.inCollision({2.0, 0.0, 0.0}));
  EXPECT_NEAR(b.clearance({0.0, 0.0, 0.0}), 1.5, 1e-12);
}

}  // namespace
}  // namespace wmrnav::test
