#include <gtest/gtest.h>

#include <cmath>

#include "TempDir.h"
#include "TestData.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/scene/YamlSceneLoader.h"

using namespace wmrnav;

namespace {

/// Separating-axis overlap of two convex polygons; touching counts as overlap.
bool convexOverlap(const Polygon& a, const Polygon& b) {
  for (const Polygon* p : {&a, &b}) {
    for (std::size_t i = 0; i < p->size(); ++i) {
      const Eigen::Vector2d e = (*p)[(i + 1) % p->size()] - (*p)[i];
      const Eigen::Vector2d n(-e.y(), e.x());
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const auto& v : a.vertices())
        amin = std::min(amin, n.dot(v)), amax = std::max(amax, n.dot(v));
      for (const auto& v : b.vertices())
        bmin = std::min(bmin, n.dot(v)), bmax = std::max(bmax, n.dot(v));
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

bool footprintFree(const Scene& s, const Pose2& p) {
  const Polygon fp = s.robot.footprint.transformed(p);
  for (const auto& v : fp.vertices())
    if (!s.bounds.contains(v.x(), v.y())) return false;
  for (const auto& o : s.obstacles) {
    if (o.isConvex()) {
      if (convexOverlap(fp, o)) return false;
    } else {
      for (const auto& v : fp.vertices())
        if (o.contains(v)) return false;
      for (const auto& v : o.vertices())
        if (fp.contains(v)) return false;
    }
  }
  return true;
}

template <class F>
ParseError expectError(F&& f, const std::string& file, const std::string& pos,
                       const std::string& fragment) {
  try {
    f();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    if (!pos.empty()) {
      EXPECT_EQ(e.position().substr(0, pos.size()), pos) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "no ParseError for " << file << " (wanted '" << fragment << "')";
  return ParseError(file, "", "");
}

const std::string kRobot =
    "robot:\n  footprint: {rectangle: [0.5, 0.4]}\n  wheel_radius: 0.05\n  half_axle: 0.2\n"
    "  max_wheel_speed: 20\n";

}  // namespace

TEST(ShippedScenes, LoadValidateAndHaveFreeStartAndGoal) {
  for (const char* name : {"default.yaml", "office.yaml", "narrow_passage.yaml"}) {
    SCOPED_TRACE(name);
    const Scene s = loadScene(test::projectMap(name).string());
    EXPECT_EQ(s.invalidReason(), "");
    EXPECT_FALSE(s.obstacles.empty());
    EXPECT_FALSE(s.robot.isPoint());
    EXPECT_DOUBLE_EQ(s.robot.wheelRadius, 0.05);
    EXPECT_DOUBLE_EQ(s.robot.halfAxle, 0.2);
    EXPECT_DOUBLE_EQ(s.robot.maxWheelSpeed, 20.0);
    EXPECT_DOUBLE_EQ(s.robot.maxWheelAccel, 40.0);
    ASSERT_TRUE(s.start && s.goal);
    EXPECT_TRUE(footprintFree(s, *s.start));
    EXPECT_TRUE(footprintFree(s, *s.goal));
    for (const auto& o : s.obstacles) EXPECT_TRUE(o.isCounterClockwise());
  }
  const Scene d = loadScene(test::projectMap("default.yaml").string());
  EXPECT_EQ(d.name, "default");
  EXPECT_DOUBLE_EQ(d.bounds.width(), 20.0);
  EXPECT_DOUBLE_EQ(d.bounds.height(), 15.0);
  const Bounds fb = d.robot.footprint.bounds();
  EXPECT_DOUBLE_EQ(fb.xmax - fb.xmin, 0.5);  // length along x
  EXPECT_DOUBLE_EQ(fb.ymax - fb.ymin, 0.4);
  const Scene o = loadScene(test::projectMap("office.yaml").string());
  EXPECT_GE(o.bounds.width(), 24.0);
  EXPECT_GE(o.bounds.height(), 19.0);
}

TEST(ShippedScenes, NarrowPassageAdmitsOnlyAlignedFootprint) {
  const Scene s = loadScene(test::projectMap("narrow_passage.yaml").string());
  const Bounds fb = s.robot.footprint.bounds();
  EXPECT_DOUBLE_EQ(fb.xmax - fb.xmin, 0.6);
  EXPECT_DOUBLE_EQ(fb.ymax - fb.ymin, 0.3);
  // Find the slot: the free gap in the wall column.
  ASSERT_EQ(s.obstacles.size(), 2u);
  const Bounds lo = s.obstacles[0].bounds(), hi = s.obstacles[1].bounds();
  const double slotWidth = hi.ymin - lo.ymax, slotLength = lo.xmax - lo.xmin;
  EXPECT_NEAR(slotWidth, 0.42, 1e-12);
  EXPECT_GE(slotLength, 0.8);
  EXPECT_LT(slotWidth, 2.0 * s.robot.footprint.circumscribedRadius());
  // The walls span the whole height: no way around.
  EXPECT_LE(lo.ymin, s.bounds.ymin);
  EXPECT_GE(hi.ymax, s.bounds.ymax);
  const double yc = 0.5 * (lo.ymax + hi.ymin), xc = 0.5 * (lo.xmin + lo.xmax);
  EXPECT_TRUE(footprintFree(s, {xc, yc, 0.0}));
  EXPECT_TRUE(footprintFree(s, {xc, yc, M_PI}));
  EXPECT_TRUE(footprintFree(s, {xc, yc, 0.15}));
  EXPECT_FALSE(footprintFree(s, {xc, yc, 0.3}));
  EXPECT_FALSE(footprintFree(s, {xc, yc, M_PI / 2}));
  EXPECT_FALSE(footprintFree(s, {xc, yc + 0.1, 0.0}));
  // Start and goal on opposite sides.
  EXPECT_LT(s.start->x, lo.xmin);
  EXPECT_GT(s.goal->x, lo.xmax);
}

TEST(YamlScene, AllFeaturesAndDefaults) {
  test::TempDir tmp;
  tmp.write("fp.yaml", "footprint: [[0.3, -0.2], [0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2]]\n");
  const auto f =
      tmp.write("s.yaml",
                "bounds: [-1, -2, 10, 8]\n"
                "obstacles:\n"
                "  - [[1, 1], [1, 2], [2, 2], [2, 1]]\n"  // clockwise: normalised to CCW
                "  - {rectangle: {center: [5, 5], size: [2, 1], yaw: 1.5707963267948966}}\n"
                "robot:\n  footprint: {file: fp.yaml}\n  max_wheel_speed: 10\n"
                "  max_curvature: 0.25\n"
                "start: [0, 0, 3.5]\ngoal: [9, 7]\n");
  const Scene s = loadScene(f);
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.sourcePath, f);
  EXPECT_DOUBLE_EQ(s.bounds.xmin, -1);
  EXPECT_DOUBLE_EQ(s.bounds.ymax, 8);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_TRUE(s.obstacles[0].isCounterClockwise());
  EXPECT_DOUBLE_EQ(s.obstacles[0].area(), 1.0);
  const Bounds rb = s.obstacles[1].bounds();  // rotated 90 deg: 1 wide in x, 2 tall in y
  EXPECT_NEAR(rb.xmin, 4.5, 1e-12);
  EXPECT_NEAR(rb.ymax, 6.0, 1e-12);
  EXPECT_EQ(s.robot.footprint.size(), 4u);
  EXPECT_DOUBLE_EQ(s.robot.footprint.area(), 0.24);
  EXPECT_DOUBLE_EQ(s.robot.maxWheelSpeed, 10.0);
  EXPECT_DOUBLE_EQ(s.robot.wheelRadius, 0.05);  // defaults
  EXPECT_TRUE(std::isinf(s.robot.maxWheelAccel));
  EXPECT_DOUBLE_EQ(s.robot.maxCurvature, 0.25);
  EXPECT_NEAR(s.start->yaw, 3.5 - 2 * M_PI, 1e-12);  // wrapped to (-pi, pi]
  EXPECT_DOUBLE_EQ(s.goal->yaw, 0.0);
  // Minimal: bounds only, point robot.
  const Scene m = loadYamlScene(tmp.write("m.yml", "name: tiny\nbounds: [0, 0, 1, 1]\n"));
  EXPECT_EQ(m.name, "tiny");
  EXPECT_TRUE(m.robot.isPoint());
  EXPECT_FALSE(m.start.has_value());
  // loadFootprint, YAML bare list and rectangle.
  EXPECT_EQ(loadFootprint(tmp.write("l.yaml", "[[0, 0], [1, 0], [0, 1]]\n")).size(), 3u);
  EXPECT_DOUBLE_EQ(loadFootprint(tmp.write("r.yaml", "footprint: {rectangle: [2, 3]}\n")).area(),
                   6.0);
}

TEST(YamlScene, BaseMapsFromOtherFormats) {
  test::TempDir tmp;
  tmp.write("maps/g.map", "type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n");
  tmp.write("maps/r.pgm", std::string("P5\n2 2\n255\n\x00\xff\xff\x00", 15));
  tmp.write("maps/r.yaml", "image: r.pgm\nresolution: 0.5\norigin: [-1, -1, 0]\n");
  tmp.write("maps/o.svg",
            "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M1 1 L3 1 L3 2 Z\"/></svg>");
  tmp.write("maps/i.pgm", std::string("P5\n4 1\n255\n\x00\x80\xc0\xff", 15));
  const Scene a = loadScene(tmp.write("a.yaml", "map: maps/g.map\nstart: [0.5, 0.5, 0]\n"));
  ASSERT_TRUE(a.hasGrid());
  EXPECT_EQ(a.grid->count(CellState::Occupied), 1u);
  EXPECT_DOUBLE_EQ(a.bounds.xmax, 3.0);
  const Scene b = loadScene(tmp.write(
      "b.yaml",
      "map: maps/r.yaml\nmap_options: {unknown_is_occupied: false}\n"
      "bounds: [-1, -1, 0, 0]\nobstacles: [[[-0.5, -0.5], [-0.4, -0.5], [-0.4, -0.4]]]\n"));
  ASSERT_TRUE(b.hasGrid());
  EXPECT_FALSE(b.grid->unknownIsOccupied());
  EXPECT_EQ(b.grid->at(0, 1), CellState::Occupied);  // top-left pixel 0
  EXPECT_DOUBLE_EQ(b.bounds.xmax, 0.0);              // override
  EXPECT_EQ(b.obstacles.size(), 1u);
  const Scene c = loadScene(tmp.write("c.yaml", "map: maps/o.svg\n" + kRobot));
  ASSERT_EQ(c.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(c.bounds.ymin, -2.0);
  EXPECT_FALSE(c.robot.isPoint());
  const Scene d = loadScene(
      tmp.write("d.yaml", "map: maps/i.pgm\nmap_options: {resolution: 0.25, threshold: 0.6}\n"));
  ASSERT_TRUE(d.hasGrid());
  EXPECT_DOUBLE_EQ(d.grid->resolution(), 0.25);
  EXPECT_EQ(d.grid->count(CellState::Occupied), 2u);  // 0 and 128 (<= 0.6*255 = 153)
  EXPECT_DOUBLE_EQ(d.bounds.xmax, 1.0);
}

TEST(YamlScene, BadInputGivesParseErrorWithLineAndColumn) {
  test::TempDir tmp;
  const auto load = [](const std::string& p) { return [p] { (void)loadScene(p); }; };
  std::string f;
  f = tmp.write("unk.yaml", "bounds: [0, 0, 1, 1]\nobstacels: []\n");
  expectError(load(f), f, "2:1", "unknown key 'obstacels'");
  f = tmp.write("unkr.yaml", "bounds: [0, 0, 1, 1]\nrobot:\n  wheel_radus: 0.1\n");
  expectError(load(f), f, "3:3", "wheel_radus");
  f = tmp.write("dup.yaml", "bounds: [0, 0, 1, 1]\nbounds: [0, 0, 2, 2]\n");
  expectError(load(f), f, "2:1", "duplicate");
  f = tmp.write("nan.yaml", "bounds: [0, 0, .nan, 1]\n");
  expectError(load(f), f, "1:16", "finite");
  f = tmp.write("inf.yaml", "bounds: [0, 0, 1, 1]\nstart: [0.5, -.inf, 0]\n");
  expectError(load(f), f, "2:14", "finite");
  f = tmp.write("inf2.yaml", "bounds: [0, 0, 1, 1]\nrobot: {wheel_radius: .Inf}\n");
  expectError(load(f), f, "2:23", "finite");
  f = tmp.write("txt.yaml", "bounds: [0, 0, one, 1]\n");
  expectError(load(f), f, "1:16", "expected a number");
  f = tmp.write("bow.yaml",
                "bounds: [0, 0, 5, 5]\nobstacles:\n  - [[0, 0], [2, 2], [2, 0], [0, 3]]\n");
  expectError(load(f), f, "3:5", "self-intersect");
  f = tmp.write("bowfp.yaml",
                "bounds: [0, 0, 5, 5]\nrobot:\n  footprint: [[0, 0], [2, 2], [2, 0], [0, 3]]\n");
  expectError(load(f), f, "3:14", "self-intersect");
  f = tmp.write("two.yaml", "bounds: [0, 0, 5, 5]\nobstacles:\n  - [[0, 0], [2, 2]]\n");
  expectError(load(f), f, "3:5", "at least 3");
  f = tmp.write("nob.yaml", "name: x\nobstacles: []\n");
  expectError(load(f), f, "1:1", "bounds is required");
  f = tmp.write("badb.yaml", "bounds: [0, 0, -1, 1]\n");
  expectError(load(f), f, "1:9", "xmin < xmax");
  f = tmp.write("rect.yaml", "bounds: [0, 0, 5, 5]\nobstacles:\n  - {rectangle: {size: [1, 1]}}\n");
  expectError(load(f), f, "3:17", "center is required");
  f = tmp.write(
      "rect2.yaml",
      "bounds: [0, 0, 5, 5]\nobstacles:\n  - {rectangle: {center: [1, 1], size: [0, 1]}}\n");
  expectError(load(f), f, "3:40", "> 0");
  f = tmp.write("rb.yaml", "bounds: [0, 0, 5, 5]\nrobot:\n  half_axle: -0.2\n");
  expectError(load(f), f, "3:3", "half_axle");
  f = tmp.write("out.yaml", "bounds: [0, 0, 5, 5]\ngoal: [6, 1, 0]\n");
  expectError(load(f), f, "2:7", "outside");
  f = tmp.write("pose.yaml", "bounds: [0, 0, 5, 5]\nstart: [1, 1, 0, 4]\n");
  expectError(load(f), f, "2:8", "2 to 3");
  f = tmp.write("trunc.yaml", "bounds: [0, 0, 5, 5]\nobstacles:\n  - [[0, 0], [1, 0], [1");
  expectError(load(f), f, "", "YAML syntax");
  f = tmp.write("garbled.yaml", "bounds: [0, 0, 5, 5]\n\tkey: : ][\n");
  expectError(load(f), f, "2:", "YAML syntax");
  f = tmp.write("list.yaml", "- 1\n- 2\n");
  expectError(load(f), f, "1:1", "scene mapping");
  f = tmp.write("empty.yaml", "");
  expectError(load(f), f, "", "scene mapping");
  f = tmp.write("mapmissing.yaml", "map: nothere.map\n");
  expectError(load(f), f, "1:6", "not found");
  f = tmp.write("nested.yaml", "map: unk.yaml\n");
  expectError(load(f), f, "1:6", "not a ROS map");
  f = tmp.write("mo.yaml", "bounds: [0, 0, 1, 1]\nmap_options: {threshold: 0.5}\n");
  expectError(load(f), f, "2:14", "without map");
  f = tmp.write("fpk.yaml", "bounds: [0, 0, 1, 1]\nrobot: {footprint: {circle: 0.3}}\n");
  expectError(load(f), f, "2:21", "unknown key 'circle'");
  // Errors inside a referenced footprint file name that file.
  const std::string fp = tmp.write("badfp.yaml", "footprint: [[0, 0], [1, 0]]\n");
  f = tmp.write("usefp.yaml", "bounds: [0, 0, 1, 1]\nrobot: {footprint: {file: badfp.yaml}}\n");
  expectError(load(f), fp, "1:12", "at least 3");
  const std::string fpt = tmp.write("fp.txt", "x");
  expectError([fpt] { (void)loadFootprint(fpt); }, fpt, "", ".svg");
}
