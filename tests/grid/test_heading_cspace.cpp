// HeadingCSpace soundness against the independent exact reference (tests/collision/Reference.h:
// polygon intersection / SAT, no FCL) on real maps: per scene >= 10,000 random (cell, heading)
// poses and >= 10,000 random lattice edges (moves and turns). A layer verdict Free must never
// meet a reference collision (poses: at the pose; edges: at dense samples along the motion, and
// CollisionWorld::motionInCollision must agree that it is free); Blocked must always be a
// reference collision. Half the samples are drawn near obstacle boundaries (where the layers
// are tested hardest), half uniformly. The uncertain fractions are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "../collision/Reference.h"
#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/collision/ConvexDecomposition.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/grid/HeadingCSpace.h"
#include "wmrnav/scene/SceneLoader.h"

namespace wmrnav {
namespace {

using Class = HeadingCSpace::Class;

/// The exact reference for one scene, polygons and grid, touching counts: Reference.h's exact
/// polygon intersection (crossing or touching edges, or containment) of the placed footprint
/// with every obstacle polygon, blocked grid cell square and, when unknown counts as occupied,
/// cell square beyond the grid that its bounding box meets. Collision only (no clearance).
class Reference {
 public:
  explicit Reference(const Scene& scene) {
    for (const auto& o : scene.obstacles) {
      Polygon p = o;
      p.normalise();
      obs_.push_back(p.vertices());
      boxes_.push_back(ref::boxOf(obs_.back()));
    }
    if (scene.grid) grid_.emplace(*scene.grid);
    if (!scene.robot.footprint.empty()) {
      Polygon f = scene.robot.footprint;
      f.normalise();
      robot_ = f.vertices();
    }
  }
  bool collides(const Pose2& p) const {
    const std::vector<ref::P> placed =
        robot_.empty() ? std::vector<ref::P>{p.position()} : ref::placePoints(robot_, p);
    const Bounds b = ref::boxOf(placed);
    auto hit = [&](const std::vector<ref::P>& o) {
      if (placed.size() == 1) {
        if (ref::contains(o, placed[0])) return true;
        for (std::size_t k = 0; k < o.size(); ++k)
          if (ref::pointSegment(placed[0], o[k], o[(k + 1) % o.size()]) == 0.0) return true;
        return false;
      }
      return ref::intersects(placed, o);
    };
    for (std::size_t i = 0; i < obs_.size(); ++i)
      if (ref::boxDistance(b, boxes_[i]) == 0.0 && hit(obs_[i])) return true;
    if (grid_) {
      const OccupancyGrid& g = grid_->grid();
      const auto [x0, y0] = g.worldToCell(b.xmin, b.ymin);
      const auto [x1, y1] = g.worldToCell(b.xmax, b.ymax);
      // Squares touching the box's edge from outside count too (touching).
      for (int cy = y0 - 1; cy <= y1 + 1; ++cy)
        for (int cx = x0 - 1; cx <= x1 + 1; ++cx) {
          if (!grid_->blocked(cx, cy)) continue;
          const auto sq = ref::cellSquare(g, cx, cy);
          const Bounds cb(sq[0].x(), sq[0].y(), sq[2].x(), sq[2].y());
          if (ref::boxDistance(b, cb) == 0.0 && hit(sq)) return true;
        }
    }
    return false;
  }

 private:
  struct Grid {
    explicit Grid(const OccupancyGrid& g) : g_(g), r_(g) {}
    const OccupancyGrid& grid() const { return g_; }
    bool blocked(int cx, int cy) const { return r_.blocked(cx, cy); }
    const OccupancyGrid& g_;
    ref::GridReference r_;
  };
  std::vector<std::vector<ref::P>> obs_;
  std::vector<Bounds> boxes_;
  std::optional<Grid> grid_;
  std::vector<ref::P> robot_;
};

/// World points on obstacle boundaries (polygon edges, blocked grid cells next to free ones).
std::vector<Eigen::Vector2d> boundaryPoints(const Scene& scene, std::mt19937_64& rng, int n) {
  std::vector<Eigen::Vector2d> out;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (!scene.obstacles.empty())
    for (int i = 0; i < n; ++i) {
      const Polygon& p = scene.obstacles[rng() % scene.obstacles.size()];
      const std::size_t k = rng() % p.size();
      const double t = u(rng);
      out.push_back((1 - t) * p[k] + t * p[(k + 1) % p.size()]);
    }
  if (scene.grid) {
    const OccupancyGrid& g = *scene.grid;
    std::vector<std::pair<int, int>> edge;
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x)
        if (g.blocked(x, y) &&
            ((x + 1 < g.width() && !g.blocked(x + 1, y)) || (x > 0 && !g.blocked(x - 1, y)) ||
             (y + 1 < g.height() && !g.blocked(x, y + 1)) || (y > 0 && !g.blocked(x, y - 1))))
          edge.push_back({x, y});
    if (!edge.empty())
      for (int i = 0; i < n; ++i) {
        const auto [x, y] = edge[rng() % edge.size()];
        out.push_back(g.cellCenter(x, y));
      }
  }
  return out;
}

struct Stats {
  long poses = 0, poseUncertain = 0, poseFree = 0, poseBlocked = 0;
  long edges = 0, edgeUncertain = 0, edgeFree = 0, edgeBlocked = 0;
  long moves = 0, turns = 0;
};

/// The soundness check of one scene (see the file comment). `exact` additionally requires no
/// Uncertain verdict at all (point robot on an aligned grid).
Stats checkScene(const std::string& name, const Scene& scene, double resolution, int headings,
                 int nPoses, int nEdges, std::uint64_t seed, bool exact = false,
                 int subdivision = 0) {
  auto world = std::make_shared<const CollisionWorld>(scene);
  const Lattice lat = Lattice::over(scene.bounds, resolution);
  HeadingCSpace::Options opt;
  opt.rasterSubdivision = subdivision;
  HeadingCSpace cs(scene, world, lat, headings, opt);
  EXPECT_TRUE(cs.build());
  EXPECT_EQ(cs.exact(), exact);
  const HeadingSet& hs = cs.headings();
  const Reference reference(scene);
  std::mt19937_64 rng(seed);
  const std::vector<Eigen::Vector2d> near = boundaryPoints(scene, rng, 4096);
  const double reach = world->circumscribedRadius() + 2.0 * resolution;
  std::uniform_real_distribution<double> off(-reach, reach);
  auto sampleCell = [&](int& x, int& y) {
    if (!near.empty() && (rng() & 1)) {
      const Eigen::Vector2d p = near[rng() % near.size()] + Eigen::Vector2d(off(rng), off(rng));
      lat.cellOf(p.x(), p.y(), x, y);
      x = std::clamp(x, 0, lat.width - 1);
      y = std::clamp(y, 0, lat.height - 1);
    } else {
      x = static_cast<int>(rng() % lat.width);
      y = static_cast<int>(rng() % lat.height);
    }
  };
  auto pose = [&](int x, int y, double yaw) {
    const Eigen::Vector2d c = lat.centre(x, y);
    return Pose2(c.x(), c.y(), yaw);
  };
  Stats st;
  int failures = 0;
  // Deeply blocked samples say little: redraw a Blocked sample up to 3 times.
  constexpr int kDraws = 4;
  for (int i = 0; i < nPoses && failures < 5; ++i) {
    int x = 0, y = 0, h = 0;
    Class c = Class::Blocked;
    for (int d = 0; d < kDraws && c == Class::Blocked; ++d) {
      sampleCell(x, y);
      h = static_cast<int>(rng() % hs.size());
      c = cs.poseClass(x, y, h);
    }
    ++st.poses;
    if (c == Class::Uncertain) {
      ++st.poseUncertain;
      continue;
    }
    const bool hit = reference.collides(pose(x, y, hs.yaw(h)));
    (c == Class::Free ? st.poseFree : st.poseBlocked)++;
    if ((c == Class::Free) == hit) {
      ++failures;
      ADD_FAILURE() << name << ": pose (" << x << ", " << y << ", h " << h << ") class " << int(c)
                    << " but the reference says collides = " << hit;
    }
  }
  // Dense samples: at most `step` of footprint travel apart (R dtheta for turns).
  const double step = std::min(0.03, resolution / 3.0);
  const double R = world->circumscribedRadius();
  while (st.edges < nEdges && failures < 5) {
    int x = 0, y = 0, h = 0;
    bool turn = false;
    Class c = Class::Blocked;
    for (int d = 0; d < kDraws && c == Class::Blocked; ++d) {
      sampleCell(x, y);
      h = static_cast<int>(rng() % hs.size());
      turn = (rng() & 1) != 0;
      if (!turn && !lat.inside(x + hs.dx(h), y + hs.dy(h))) {
        EXPECT_EQ(cs.moveClass(x, y, h), Class::Blocked);  // leaves the lattice
        --d;
        continue;
      }
      c = turn ? cs.turnClass(x, y, h) : cs.moveClass(x, y, h);
    }
    const Pose2 a = pose(x, y, hs.yaw(h));
    const Pose2 b =
        turn ? pose(x, y, hs.yaw(hs.next(h))) : pose(x + hs.dx(h), y + hs.dy(h), hs.yaw(h));
    (turn ? st.turns : st.moves)++;
    ++st.edges;
    if (c == Class::Uncertain) {
      ++st.edgeUncertain;
      continue;
    }
    const double travel = std::hypot(b.x - a.x, b.y - a.y) + R * std::abs(angleDiff(b.yaw, a.yaw));
    const int n = std::max(1, static_cast<int>(std::ceil(travel / step)));
    bool hit = false;
    for (int j = 0; j <= n && !hit; ++j) hit = reference.collides(interpolate(a, b, double(j) / n));
    if (c == Class::Free) {
      ++st.edgeFree;
      const bool exactHit = world->motionInCollision(a, b);
      if (hit || exactHit) {
        ++failures;
        ADD_FAILURE() << name << ": " << (turn ? "turn" : "move") << " (" << x << ", " << y
                      << ", h " << h << ") Free but the reference collides = " << hit
                      << ", motionInCollision = " << exactHit;
      }
    } else {
      ++st.edgeBlocked;
      if (!hit) {
        ++failures;
        ADD_FAILURE() << name << ": " << (turn ? "turn" : "move") << " (" << x << ", " << y
                      << ", h " << h << ") Blocked but no reference collision";
      }
    }
  }
  EXPECT_EQ(failures, 0);
  if (exact) {
    EXPECT_EQ(st.poseUncertain, 0);
    EXPECT_EQ(st.edgeUncertain, 0);
  }
  EXPECT_GT(st.poseFree, 0);
  EXPECT_GT(st.poseBlocked + st.poseUncertain, 0);
  std::printf(
      "[ %-14s ] %dx%d lattice %.3f m, k=%d, H=%d, build %.1f ms: poses %ld (free %.1f%%, "
      "blocked %.1f%%, uncertain %.2f%%), edges %ld (%ld moves, %ld turns; free %.1f%%, "
      "blocked %.1f%%, uncertain %.2f%%)\n",
      name.c_str(), lat.width, lat.height, resolution, cs.rasterSubdivision(), headings,
      1e3 * cs.buildSeconds(), st.poses, 100.0 * st.poseFree / st.poses,
      100.0 * st.poseBlocked / st.poses, 100.0 * st.poseUncertain / st.poses, st.edges, st.moves,
      st.turns, 100.0 * st.edgeFree / st.edges, 100.0 * st.edgeBlocked / st.edges,
      100.0 * st.edgeUncertain / st.edges);
  ::testing::Test::RecordProperty(name + "_pose_uncertain_fraction",
                                  std::to_string(double(st.poseUncertain) / st.poses));
  ::testing::Test::RecordProperty(name + "_edge_uncertain_fraction",
                                  std::to_string(double(st.edgeUncertain) / st.edges));
  return st;
}

constexpr int kPoses = 10000, kEdges = 10000;

/// The exact verdicts (poseFree / moveFree / turnFree: layers, then the exact grid classifier on
/// grid-only scenes, then FCL) against CollisionWorld on >= n random poses and n random edges,
/// half near obstacle boundaries, every class included: they must be identical (the grid
/// classifier decides only where the exact checker's verdict is certain), and a free verdict must
/// also be free for the SAT reference at dense samples. Returns the grid decisions.
std::uint64_t checkExactVerdicts(const std::string& name, const Scene& scene, double resolution,
                                 int headings, int n, std::uint64_t seed) {
  auto world = std::make_shared<const CollisionWorld>(scene);
  const Lattice lat = Lattice::over(scene.bounds, resolution);
  HeadingCSpace cs(scene, world, lat, headings);
  EXPECT_TRUE(cs.build());
  const HeadingSet& hs = cs.headings();
  const Reference reference(scene);
  std::mt19937_64 rng(seed);
  const std::vector<Eigen::Vector2d> near = boundaryPoints(scene, rng, 4096);
  const double reach = world->circumscribedRadius() + 2.0 * resolution;
  std::uniform_real_distribution<double> off(-reach, reach);
  auto pose = [&](int x, int y, int h) {
    const Eigen::Vector2d c = lat.centre(x, y);
    return Pose2(c.x(), c.y(), hs.yaw(h));
  };
  const double step = std::min(0.03, resolution / 3.0);
  const double R = world->circumscribedRadius();
  int failures = 0;
  long uncertain = 0, counted = 0;
  // 3 n samples of every class, then only samples the layers leave uncertain (those the grid
  // classifier or FCL decide) until n / 2 of them were checked.
  for (long i = 0; (counted < 3L * n || uncertain < n / 2) && i < 40L * n && failures < 5; ++i) {
    int x, y;
    if (!near.empty() && (rng() & 1)) {
      const Eigen::Vector2d p = near[rng() % near.size()] + Eigen::Vector2d(off(rng), off(rng));
      lat.cellOf(p.x(), p.y(), x, y);
      x = std::clamp(x, 0, lat.width - 1);
      y = std::clamp(y, 0, lat.height - 1);
    } else {
      x = static_cast<int>(rng() % lat.width);
      y = static_cast<int>(rng() % lat.height);
    }
    const int h = static_cast<int>(rng() % hs.size());
    const int kind = i % 3;  // pose, move, turn
    const Pose2 a = pose(x, y, h);
    Pose2 b = a;
    if (kind == 1 && !lat.inside(x + hs.dx(h), y + hs.dy(h))) continue;
    const Class c = kind == 0   ? cs.poseClass(x, y, h)
                    : kind == 1 ? cs.moveClass(x, y, h)
                                : cs.turnClass(x, y, h);
    if (counted >= 3L * n && c != Class::Uncertain) continue;
    ++counted;
    uncertain += c == Class::Uncertain;
    bool verdict, exact;
    if (kind == 0) {
      verdict = cs.poseFree(x, y, h);
      exact = !world->inCollision(a);
    } else if (kind == 1) {
      b = pose(x + hs.dx(h), y + hs.dy(h), h);
      verdict = cs.moveFree(x, y, h);
      exact = !world->motionInCollision(a, b);
    } else {
      b = pose(x, y, hs.next(h));
      verdict = cs.turnFree(x, y, h);
      exact = !world->motionInCollision(a, b);
    }
    bool refHit = false;
    if (verdict) {
      const double travel =
          std::hypot(b.x - a.x, b.y - a.y) + R * std::abs(angleDiff(b.yaw, a.yaw));
      const int m = std::max(1, static_cast<int>(std::ceil(travel / step)));
      for (int j = 0; j <= m && !refHit; ++j)
        refHit = reference.collides(interpolate(a, b, double(j) / m));
    }
    if (verdict != exact || refHit) {
      ++failures;
      ADD_FAILURE() << name << ": "
                    << (kind == 0   ? "pose"
                        : kind == 1 ? "move"
                                    : "turn")
                    << " (" << x << ", " << y << ", h " << h << ") verdict free = " << verdict
                    << ", CollisionWorld free = " << exact << ", reference hit = " << refHit;
    }
  }
  EXPECT_EQ(failures, 0);
  std::printf(
      "[ %-14s ] exact verdicts: %ld checked, %ld uncertain for the layers: %llu decided "
      "by the grid classifier, %llu by FCL\n",
      name.c_str(), counted, uncertain, static_cast<unsigned long long>(cs.gridDecisions()),
      static_cast<unsigned long long>(cs.exactChecks()));
  return cs.gridDecisions();
}

// ---- scenes ---------------------------------------------------------------------------------

struct MapCase {
  std::string name;
  std::string map;  // maps/<map> (shipped) or dataDir()/<map>
  bool shared = false;
  std::string footprint;  // dataDir() SVG, "rect30" = 0.30 x 0.30 m, "" = the scene's
  double resolution = 0.1;
  int headings = 16;
};
void PrintTo(const MapCase& m, std::ostream* os) { *os << m.name; }

class HeadingCSpaceMaps : public ::testing::TestWithParam<MapCase> {};

TEST_P(HeadingCSpaceMaps, LayersAreSoundAgainstTheReference) {
  const MapCase& mc = GetParam();
  Scene scene;
  if (mc.shared) {
    WMRNAV_REQUIRE_DATA(mc.map);
    scene = loadScene((test::dataDir() / mc.map).string());
  } else {
    const auto path = test::projectMap(mc.map);
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "not found: " << path;
    scene = loadScene(path.string());
  }
  if (mc.footprint == "rect30") {
    scene.robot.footprint = Polygon::rectangle(0.30, 0.30);
  } else if (!mc.footprint.empty()) {
    WMRNAV_REQUIRE_DATA(mc.footprint);
    scene.robot.footprint = loadFootprint((test::dataDir() / mc.footprint).string());
  }
  checkScene(mc.name, scene, mc.resolution, mc.headings, kPoses, kEdges, 7);
}

std::vector<MapCase> maps() {
  return {
      {"default", "default.yaml", false, "", 0.1, 16},
      {"office", "office.yaml", false, "", 0.1, 32},
      {"narrow_passage", "narrow_passage.yaml", false, "", 0.05, 8},
      {"parking1", "polygon/parking1.svg", true, "polygon/car.svg", 0.1, 16},
      {"parking2", "polygon/parking2.svg", true, "polygon/car.svg", 0.1, 32},
      {"parking3", "polygon/parking3.svg", true, "polygon/car.svg", 0.1, 16},
      {"warehouse", "polygon/warehouse.svg", true, "polygon/warehouse_robot.svg", 0.1, 32},
      {"warehouse2", "polygon/warehouse2.svg", true, "polygon/warehouse_robot.svg", 0.2, 16},
      {"ros_warehouse", "ros/warehouse.yaml", true, "rect30", 0.05, 16},
      {"ros_depot", "ros/depot.yaml", true, "rect30", 0.05, 32},
      {"ros_tb3_sandbox", "ros/tb3_sandbox.yaml", true, "rect30", 0.05, 8},
  };
}

class HeadingCSpaceGridMaps : public ::testing::TestWithParam<MapCase> {};

TEST_P(HeadingCSpaceGridMaps, ExactVerdictsAreCollisionWorlds) {
  const MapCase& mc = GetParam();
  WMRNAV_REQUIRE_DATA(mc.map);
  Scene scene = loadScene((test::dataDir() / mc.map).string());
  scene.robot.footprint = Polygon::rectangle(0.30, 0.30);
  EXPECT_GT(checkExactVerdicts(mc.name, scene, mc.resolution, mc.headings, kPoses, 21), 0u);
  // A coarser lattice (the cell lattice's automatic 0.075 m) and a non-convex footprint.
  scene.robot.footprint =
      Polygon({{-0.3, -0.2}, {0.3, -0.2}, {0.3, 0.05}, {0.0, 0.05}, {0.0, 0.2}, {-0.3, 0.2}});
  EXPECT_GT(checkExactVerdicts(mc.name + " L", scene, 0.075, 8, kPoses / 2, 22), 0u);
}

TEST(HeadingCSpace, GridClassifierWithUnknownCellsFreeOrOccupied) {
  for (bool unknownOccupied : {true, false}) {
    Scene s;
    s.grid = OccupancyGrid(60, 45, 0.05, {-0.7, 0.3});
    std::mt19937 rng(unknownOccupied ? 4 : 5);
    for (int i = 0; i < 250; ++i) s.grid->set(rng() % 60, rng() % 45, CellState::Occupied);
    for (int i = 0; i < 250; ++i) s.grid->set(rng() % 60, rng() % 45, CellState::Unknown);
    s.grid->setUnknownIsOccupied(unknownOccupied);
    s.bounds = s.grid->bounds();
    s.robot.footprint = Polygon::rectangle(0.24, 0.16);
    const std::string name = unknownOccupied ? "unknown=occ" : "unknown=free";
    EXPECT_GT(checkExactVerdicts(name, s, 0.07, 16, 5000, 23), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Maps, HeadingCSpaceMaps, ::testing::ValuesIn(maps()),
                         [](const ::testing::TestParamInfo<MapCase>& i) { return i.param.name; });

std::vector<MapCase> gridMaps() {
  std::vector<MapCase> out;
  for (const MapCase& m : maps())
    if (m.map.rfind("ros/", 0) == 0) out.push_back(m);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Maps, HeadingCSpaceGridMaps, ::testing::ValuesIn(gridMaps()),
                         [](const ::testing::TestParamInfo<MapCase>& i) { return i.param.name; });

TEST(HeadingCSpace, PointRobotOnMovingAiMapIsExact) {
  WMRNAV_REQUIRE_DATA("movingai/den312d.map");
  const Scene scene = loadScene((test::dataDir() / "movingai/den312d.map").string());
  ASSERT_TRUE(scene.grid);
  ASSERT_TRUE(scene.robot.footprint.empty());
  for (int h : {8, 16, 32})
    checkScene("den312d H" + std::to_string(h), scene, scene.grid->resolution(), h, kPoses, kEdges,
               11 + h, true);
}

// ---- synthetic scene: subdivisions, resumable build, caches, memory ceiling ------------------

Scene smallScene() {
  Scene s;
  s.bounds = Bounds(0.0, 0.0, 8.0, 6.0);
  s.obstacles.push_back(Polygon::rectangle(1.0, 2.0, 3.0, 2.0));
  s.obstacles.push_back(Polygon({{5.0, 3.5}, {6.5, 4.0}, {5.4, 5.1}}));
  s.obstacles.push_back(Polygon(
      {{1.0, 4.0}, {2.5, 4.0}, {2.5, 5.5}, {2.0, 5.5}, {2.0, 4.5}, {1.0, 4.5}}));  // non-convex L
  // Non-convex footprint (an L), reference point inside.
  s.robot.footprint =
      Polygon({{-0.3, -0.2}, {0.5, -0.2}, {0.5, 0.05}, {0.0, 0.05}, {0.0, 0.25}, {-0.3, 0.25}});
  return s;
}

TEST(HeadingCSpace, SyntheticSceneAllHeadingCountsAndSubdivisions) {
  const Scene s = smallScene();
  for (int h : {8, 16, 32})
    for (int k : {1, 2, 3})
      checkScene("small H" + std::to_string(h) + " k" + std::to_string(k), s, 0.1, h, 3000, 3000,
                 100 + h + k, false, k);
}

TEST(HeadingCSpace, PointRobotOnUnalignedLatticeIsSound) {
  Scene s;
  s.grid = OccupancyGrid(40, 30, 0.25, {-1.0, 0.5});
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) s.grid->set(rng() % 40, rng() % 30, CellState::Occupied);
  s.bounds = s.grid->bounds();
  checkScene("point unaligned", s, 0.1, 16, 5000, 5000, 5, false);
  checkScene("point aligned", s, 0.25, 32, 5000, 5000, 6, true);
}

TEST(HeadingCSpace, BuildInterruptedByTerminateResumes) {
  WMRNAV_REQUIRE_DATA("ros/warehouse.yaml");
  Scene scene = loadScene((test::dataDir() / "ros/warehouse.yaml").string());
  scene.robot.footprint = Polygon::rectangle(0.30, 0.30);
  auto world = std::make_shared<const CollisionWorld>(scene);
  const Lattice lat = Lattice::over(scene.bounds, 0.05);
  HeadingCSpace whole(scene, world, lat, 16);
  ASSERT_TRUE(whole.build());
  HeadingCSpace parts(scene, world, lat, 16);
  int calls = 0, rounds = 0;
  // Terminate after every few polls: many rounds, each resuming where the last stopped.
  while (!parts.build([&]() { return (++calls % 3) == 0; })) {
    EXPECT_FALSE(parts.built());
    ASSERT_LT(++rounds, 100000);
  }
  EXPECT_GT(rounds, 5);
  EXPECT_TRUE(parts.built());
  EXPECT_TRUE(parts.build());  // no-op once built
  std::mt19937_64 rng(9);
  for (int i = 0; i < 20000; ++i) {
    const int x = rng() % lat.width, y = rng() % lat.height, h = rng() % 16;
    ASSERT_EQ(whole.poseClass(x, y, h), parts.poseClass(x, y, h));
    ASSERT_EQ(whole.moveClass(x, y, h), parts.moveClass(x, y, h));
    ASSERT_EQ(whole.turnClass(x, y, h), parts.turnClass(x, y, h));
  }
  // Terminate at once: returns immediately without progress, then completes.
  HeadingCSpace stopped(scene, world, lat, 16);
  EXPECT_FALSE(stopped.build([] { return true; }));
  EXPECT_TRUE(stopped.build());
}

TEST(HeadingCSpace, ClearCachesResetsChecksAndRecomputesIdentically) {
  const Scene s = smallScene();
  auto world = std::make_shared<const CollisionWorld>(s);
  const Lattice lat = Lattice::over(s.bounds, 0.1);
  HeadingCSpace cs(s, world, lat, 16);
  ASSERT_TRUE(cs.build());
  EXPECT_EQ(cs.exactChecks(), 0u);
  auto sweep = [&](std::vector<int>& out) {
    out.clear();
    for (int y = 0; y < lat.height; y += 2)
      for (int x = 0; x < lat.width; x += 2)
        for (int h = 0; h < 16; h += 3)
          out.push_back(cs.poseFree(x, y, h) | cs.moveFree(x, y, h) << 1 |
                        cs.turnFree(x, y, h) << 2);
  };
  std::vector<int> first, again, cached;
  sweep(first);
  const std::uint64_t n = cs.exactChecks();
  EXPECT_GT(n, 0u);
  sweep(cached);  // all cached: no new exact check
  EXPECT_EQ(cs.exactChecks(), n);
  EXPECT_EQ(cached, first);
  cs.clearCaches();
  EXPECT_EQ(cs.exactChecks(), 0u);
  sweep(again);
  EXPECT_EQ(cs.exactChecks(), n);  // the same exact checks run again
  EXPECT_EQ(again, first);
  // And the verdicts are CollisionWorld's: poses, moves and turns (every class).
  const HeadingSet& hs = cs.headings();
  auto pose = [&](int x, int y, int h) {
    const Eigen::Vector2d c = lat.centre(x, y);
    return Pose2(c.x(), c.y(), hs.yaw(h));
  };
  int uncertainEdges = 0;
  for (int y = 1; y < lat.height; y += 5)
    for (int x = 1; x < lat.width; x += 5)
      for (int h = 0; h < 16; ++h) {
        ASSERT_EQ(cs.poseFree(x, y, h), !world->inCollision(pose(x, y, h))) << x << "," << y;
        uncertainEdges += cs.turnClass(x, y, h) == HeadingCSpace::Class::Uncertain;
        ASSERT_EQ(cs.turnFree(x, y, h),
                  !world->motionInCollision(pose(x, y, h), pose(x, y, hs.next(h))))
            << x << "," << y << " turn " << h;
        const int nx = x + hs.dx(h), ny = y + hs.dy(h);
        if (!lat.inside(nx, ny)) {
          EXPECT_FALSE(cs.moveFree(x, y, h));
          continue;
        }
        uncertainEdges += cs.moveClass(x, y, h) == HeadingCSpace::Class::Uncertain;
        ASSERT_EQ(cs.moveFree(x, y, h), !world->motionInCollision(pose(x, y, h), pose(nx, ny, h)))
            << x << "," << y << " move " << h;
      }
  EXPECT_GT(uncertainEdges, 0);  // the exact path was exercised
}

TEST(HeadingCSpace, RefusesTablesAboveMaxBytesAndBadArguments) {
  const Scene s = smallScene();
  auto world = std::make_shared<const CollisionWorld>(s);
  const Lattice lat = Lattice::over(s.bounds, 0.1);
  try {
    HeadingCSpace cs(s, world, lat, 32, std::size_t(100000));
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("maxBytes"), std::string::npos) << e.what();
  }
  // The automatic subdivision gives way to the ceiling; an explicit one does not.
  HeadingCSpace autoK(s, world, lat, 32);
  EXPECT_EQ(autoK.rasterSubdivision(), 4);
  HeadingCSpace capped(s, world, lat, 32, std::size_t(500000));
  EXPECT_LT(capped.rasterSubdivision(), 4);
  ASSERT_TRUE(capped.build());
  EXPECT_LE(capped.memoryBytes(), std::size_t(500000));
  HeadingCSpace::Options k4;
  k4.maxBytes = 500000;
  k4.rasterSubdivision = 4;
  EXPECT_THROW(HeadingCSpace(s, world, lat, 32, k4), InvalidArgument);
  HeadingCSpace ok(s, world, lat, 32, std::size_t(64) << 20);
  ASSERT_TRUE(ok.build());
  EXPECT_LE(ok.memoryBytes(), std::size_t(64) << 20);
  EXPECT_THROW(HeadingCSpace(s, world, lat, 12), InvalidArgument);
  EXPECT_THROW(HeadingCSpace(s, nullptr, lat, 16), InvalidArgument);
  EXPECT_THROW(HeadingCSpace(s, world, Lattice{}, 16), InvalidArgument);
  HeadingCSpace unbuilt(s, world, lat, 16);
  EXPECT_THROW(unbuilt.poseClass(0, 0, 0), InvalidArgument);
}

}  // namespace
}  // namespace wmrnav
