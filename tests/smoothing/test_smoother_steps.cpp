// The smoother's steps alone: direction of travel (geometry/Path.h), the cusp splitter and the
// vertex reduction / shortcut, each against hand-made inputs with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/geometry/Path.h"
#include "wmrnav/smoothing/GearSplitter.h"
#include "wmrnav/smoothing/VertexReduction.h"

namespace wmrnav {
namespace {

// Forwards 2 m along +x, a turn on the spot to yaw +y, then 2 m backwards along -y (the
// displacement points against the yaw).
const std::vector<Pose2> kCusp = {{0, 0, 0},       {1, 0, 0},        {2, 0, 0},
                                  {2, 0, kPi / 2}, {2, -1, kPi / 2}, {2, -2, kPi / 2}};

TEST(TravelDirections, ForwardTurnBackward) {
  EXPECT_EQ(travelDirections(kCusp),
            (std::vector<int>{kForward, kForward, kTurnOnSpot, kBackward, kBackward}));
  const Path p = Path::fromPoses(kCusp);
  EXPECT_EQ(p.directions.size(), p.poses.size() - 1);
  EXPECT_TRUE(p.reverses());
  EXPECT_TRUE(travelDirections({}).empty());
  EXPECT_TRUE(travelDirections({{1, 1, 0}}).empty());
}

TEST(TravelDirections, SidewaysYawMeansEverythingForwards) {
  // A geometric planner's interpolated yaw (45 deg off the motion): the yaw says nothing about
  // the direction of travel, so no segment counts as backwards.
  const std::vector<Pose2> sideways = {{0, 0, 0.8}, {1, 0, 0.8}, {1, 0, 1.0}, {0, 0, 1.0}};
  EXPECT_EQ(travelDirections(sideways), (std::vector<int>{kForward, kTurnOnSpot, kForward}));
  EXPECT_FALSE(Path::fromPoses(sideways).reverses());
  // Within kGearTolerance of the yaw counts as along it (the chord of an arc).
  EXPECT_EQ(travelDirections({{0, 0, 0.3}, {1, 0, -0.3}}), (std::vector<int>{kForward}));
}

TEST(GearSplitter, OneStretchPerGearMeetingAtTheCusp) {
  const auto st = splitAtCusps(kCusp, 2.0 * kPi / 3.0);
  ASSERT_EQ(st.size(), 3u);
  EXPECT_EQ(st[0].lo, 0u);
  EXPECT_EQ(st[0].hi, 2u);
  EXPECT_EQ(st[0].gear, kForward);
  EXPECT_EQ(st[1].lo, 2u);  // the input's own turn on the spot at the cusp
  EXPECT_EQ(st[1].hi, 3u);
  EXPECT_EQ(st[1].gear, kTurnOnSpot);
  EXPECT_EQ(st[2].lo, 3u);
  EXPECT_EQ(st[2].hi, 5u);
  EXPECT_EQ(st[2].gear, kBackward);
  // No cusp: one forward stretch over everything.
  const std::vector<Pose2> straight = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}};
  const auto one = splitAtCusps(straight, 2.0 * kPi / 3.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].lo, 0u);
  EXPECT_EQ(one[0].hi, 2u);
  EXPECT_EQ(one[0].gear, kForward);
}

TEST(GearSplitter, WideTurnOnTheSpotAtTheStartStaysOne) {
  const std::vector<Pose2> p = {{0, 0, kPi}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const auto wide = splitAtCusps(p, kPi / 4);
  ASSERT_EQ(wide.size(), 2u);
  EXPECT_EQ(wide[0].gear, kTurnOnSpot);
  EXPECT_EQ(wide[0].hi, 1u);
  EXPECT_EQ(wide[1].lo, 1u);
  // Above the threshold nothing is split off: the curve absorbs the turn.
  EXPECT_EQ(splitAtCusps(p, 4.0).size(), 1u);
}

TEST(VertexReduction, CollinearRunsAndShortcut) {
  // A staircase inside an empty room: collinear removal keeps the corners, the shortcut then
  // joins start and goal directly.
  const std::vector<Pose2> stair = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0},
                                    {3, 1, 0}, {4, 1, 0}, {4, 2, 0}};
  const auto v = removeCollinear(stair, 1e-9);
  EXPECT_EQ(v, (std::vector<std::size_t>{0, 2, 3, 5, 6}));
  Scene room;
  room.bounds = Bounds(-1, -1, 6, 4);
  room.robot.footprint = Polygon::rectangle(0.4, 0.3);
  const CollisionWorld empty(room);
  EXPECT_EQ(shortcutVertices(stair, v, empty, 0.0, 0.02), (std::vector<std::size_t>{0, 6}));
  // A block above the path's middle step cuts the direct chord: the shortcut goes round it
  // (start -> vertex 5 -> goal), and every chord it keeps has its clearance.
  room.obstacles = {Polygon({{2.6, 1.3}, {3.4, 1.3}, {3.4, 4.0}, {2.6, 4.0}})};
  const CollisionWorld walled(room);
  const auto sc = shortcutVertices(stair, v, walled, 0.0, 0.02);
  EXPECT_EQ(sc, (std::vector<std::size_t>{0, 5, 6}));
  for (std::size_t i = 0; i + 1 < sc.size(); ++i) {
    const double h =
        std::atan2(stair[sc[i + 1]].y - stair[sc[i]].y, stair[sc[i + 1]].x - stair[sc[i]].x);
    EXPECT_GE(walled.sweptHullClearance(Pose2(stair[sc[i]].x, stair[sc[i]].y, h),
                                        Pose2(stair[sc[i + 1]].x, stair[sc[i + 1]].y, h), 0.02),
              0.02)
        << i;
  }
}

// A heading lattice's false cusp: forwards along +x, turn round, one move backwards (still
// along +x), turn round again, on forwards. The positions have no cusp, so the run is driven
// forwards; a real cusp (the motion reverses), a run at the very start and a run whose forward
// footprint would collide stay as they are.
TEST(GearSplitter, FalseCuspsAreDrivenForwards) {
  Scene room;
  room.bounds = Bounds(-2, -2, 6, 4);
  room.robot.footprint = Polygon::rectangle(0.4, 0.3);
  const CollisionWorld empty(room);
  std::vector<Pose2> p = {{0, 0, 0},   {1, 0, 0},        {1, 0, kPi / 2}, {1, 0, kPi},
                          {2, 0, kPi}, {2, 0, -kPi / 2}, {2, 0, 0.3},     {3, 0.31, 0.3}};
  ASSERT_EQ(travelDirections(p)[3], kBackward);
  EXPECT_EQ(driveFalseCuspsForwards(p, empty), 1);
  for (int g : travelDirections(p)) EXPECT_NE(g, kBackward);
  // The turns round are gone: start, the run driven forwards, the direct turn, on.
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[1].position(), Eigen::Vector2d(1, 0));
  EXPECT_NEAR(p[1].yaw, 0.0, 1e-12);
  EXPECT_EQ(p[2].position(), Eigen::Vector2d(2, 0));
  EXPECT_NEAR(angleDiff(p[2].yaw, 0.0), 0.0, 1e-12);
  EXPECT_EQ(p[3].position(), Eigen::Vector2d(2, 0));
  EXPECT_NEAR(p[3].yaw, 0.3, 1e-12);
  EXPECT_EQ(p.back().position(), Eigen::Vector2d(3, 0.31));

  // A real cusp: backwards the way it came (the motion reverses), then on forwards.
  std::vector<Pose2> real = {{0, 0, 0},   {1, 0, 0},       {1, 0, 0.1},
                             {0, 0, 0.1}, {0, 0, kPi / 2}, {0, 1, kPi / 2}};
  const std::vector<Pose2> realIn = real;
  EXPECT_EQ(driveFalseCuspsForwards(real, empty), 0);
  EXPECT_EQ(real.size(), realIn.size());
  // Backwards at the very start (the start yaw asks for it).
  std::vector<Pose2> first = {{1, 0, kPi}, {2, 0, kPi}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_EQ(driveFalseCuspsForwards(first, empty), 0);

  // A footprint reaching 0.9 m ahead of its reference point and a block just past the run:
  // driven backwards the run keeps the footprint behind, forwards it would hit the block.
  room.robot.footprint = Polygon({{-0.1, -0.2}, {0.9, -0.2}, {0.9, 0.2}, {-0.1, 0.2}});
  room.obstacles = {Polygon({{2.5, -0.1}, {3.0, -0.1}, {3.0, 0.1}, {2.5, 0.1}})};
  const CollisionWorld block(room);
  std::vector<Pose2> q = {{0, 0, 0},   {1, 0, 0},    {1, 0, kPi / 2}, {1, 0, kPi},
                          {2, 0, kPi}, {2, 0, 1.42}, {2.3, 2, 1.42}};
  for (std::size_t i = 0; i + 1 < q.size(); ++i)
    ASSERT_FALSE(block.motionInCollision(q[i], q[i + 1])) << i;  // the input is free
  ASSERT_FALSE(block.isValid(Pose2(2, 0, 0)));                   // its forward version is not
  const std::vector<Pose2> qIn = q;
  EXPECT_EQ(driveFalseCuspsForwards(q, block), 0);
  ASSERT_EQ(q.size(), qIn.size());
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(q[i].yaw, qIn[i].yaw) << i;
}

}  // namespace
}  // namespace wmrnav
