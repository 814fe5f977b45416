#include <gtest/gtest.h>

#include "TempDir.h"
#include "TestData.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/scene/SvgLoader.h"

using namespace wmrnav;

namespace {

std::string svgDoc(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\">\n" + body +
         "\n</svg>\n";
}

/// Expects a ParseError naming `file`, whose position mentions `line` (0 = don't check).
void expectSvgError(const std::string& file, int line, const std::string& fragment) {
  try {
    (void)loadSvgObstacles(file);
    FAIL() << "no exception for " << file;
  } catch (const ParseError& e) {
    const std::string w = e.what();
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(w.find(file), std::string::npos) << w;
    if (line > 0) {
      const std::string p = e.position();
      const bool ok = p == std::to_string(line) ||
                      p.find("(line " + std::to_string(line) + ")") != std::string::npos;
      EXPECT_TRUE(ok) << "position '" << p << "' expected line " << line << ": " << w;
    }
    EXPECT_NE(w.find(fragment), std::string::npos) << w;
  }
}

}  // namespace

TEST(Svg, BenchMrMapsObstacleCountsAndBounds) {
  struct Row {
    const char* file;
    std::size_t n;
    double x0, x1, y0, y1;
  };
  const Row rows[] = {{"parking1.svg", 13, 0.006, 18.653, -14.406, -0.006},
                      {"parking2.svg", 16, 0.006, 19.319, -14.313, -0.006},
                      {"parking3.svg", 18, 0.006, 36.692, -26.688, -0.084},
                      {"warehouse.svg", 88, 0.032, 85.740, -80.439, -0.007},
                      {"warehouse2.svg", 80, 0.033, 124.447, -81.268, -0.031}};
  for (const auto& r : rows) {
    SCOPED_TRACE(r.file);
    const std::string rel = std::string("polygon/") + r.file;
    WMRNAV_REQUIRE_DATA(rel);
    const Scene s = loadScene((test::dataDir() / rel).string());
    EXPECT_EQ(s.obstacles.size(), r.n);
    EXPECT_NEAR(s.bounds.xmin, r.x0, 1e-3);
    EXPECT_NEAR(s.bounds.xmax, r.x1, 1e-3);
    EXPECT_NEAR(s.bounds.ymin, r.y0, 1e-3);
    EXPECT_NEAR(s.bounds.ymax, r.y1, 1e-3);
    EXPECT_TRUE(s.robot.isPoint());
    EXPECT_FALSE(s.hasGrid());
    EXPECT_EQ(s.invalidReason(), "");
    for (const auto& o : s.obstacles) {
      EXPECT_TRUE(o.isConvex());
      EXPECT_TRUE(o.isCounterClockwise());
      EXPECT_EQ(o.invalidReason(), "");
    }
    // Hulls contain every raw vertex of their path.
    const auto paths = readSvgPaths((test::dataDir() / rel).string());
    ASSERT_EQ(paths.size(), r.n);
    for (std::size_t i = 0; i < paths.size(); ++i)
      for (const auto& v : paths[i].vertices) EXPECT_TRUE(s.obstacles[i].contains(v));
  }
}

TEST(Svg, FootprintExtentsMatchBenchMr) {
  struct Row {
    const char* file;
    double x0, x1, y0, y1;
  };
  const Row rows[] = {{"car.svg", -2.2944, 1.9589, -1.1063, 1.3276},
                      {"warehouse_robot.svg", -1.7812, 1.9973, -1.9674, 1.6395}};
  for (const auto& r : rows) {
    SCOPED_TRACE(r.file);
    const std::string rel = std::string("polygon/") + r.file;
    WMRNAV_REQUIRE_DATA(rel);
    const Polygon fp = loadFootprint((test::dataDir() / rel).string());
    const Bounds b = fp.bounds();
    EXPECT_NEAR(b.xmin, r.x0, 1e-3);
    EXPECT_NEAR(b.xmax, r.x1, 1e-3);
    EXPECT_NEAR(b.ymin, r.y0, 1e-3);
    EXPECT_NEAR(b.ymax, r.y1, 1e-3);
    EXPECT_TRUE(fp.isCounterClockwise());
    EXPECT_EQ(fp.invalidReason(), "");
    for (std::size_t i = 0; i < fp.size(); ++i)
      EXPECT_GT((fp[i] - fp[(i + 1) % fp.size()]).norm(), 0.0);
    // Centred on the vertex mean of the raw path (duplicates included).
    const auto raw = readSvgPaths((test::dataDir() / rel).string()).front().vertices;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& v : raw) mean += v;
    mean /= static_cast<double>(raw.size());
    for (std::size_t i = 0; i < fp.size(); ++i) {
      bool found = false;
      for (const auto& v : raw) found = found || (v - mean - fp[i]).norm() < 1e-12;
      EXPECT_TRUE(found) << "vertex " << i;
    }
    // The vertex mean, not the bbox centre, is the reference point: they differ here.
    EXPECT_GT(std::abs(0.5 * (b.xmin + b.xmax)), 0.05);
  }
}

TEST(Svg, PathCommandsTransformsAndNesting) {
  test::TempDir tmp;
  // Relative m then implicit relative line-tos, H/V/h/v, commas as spaces, nested translates.
  const auto f = tmp.write(
      "cmds.svg",
      svgDoc("<g transform=\"translate(10,20)\"><g transform=\"translate(1 2)\">\n"
             "<path id=\"a\" d=\"m 1,1 2,0 0,2 -2,0 z\"/></g></g>\n"
             "<path id=\"b\" d=\"M0 0 H4 V3 h-4 v-3 Z\"/>\n"
             "<path id=\"c\" d=\"M0,0L1,0L1,1\"/>\n"
             "<svg:path xmlns:svg=\"http://www.w3.org/2000/svg\" d=\"M-1-1l.5.5-.5.5z\"/>"));
  const auto paths = readSvgPaths(f);
  ASSERT_EQ(paths.size(), 4u);
  ASSERT_EQ(paths[0].vertices.size(), 4u);
  // Page (1,1) + translate (11, 22) -> (12, 23) -> world (12, -23).
  EXPECT_EQ(paths[0].vertices[0], Eigen::Vector2d(12, -23));
  EXPECT_EQ(paths[0].vertices[1], Eigen::Vector2d(14, -23));
  EXPECT_EQ(paths[0].vertices[2], Eigen::Vector2d(14, -25));
  EXPECT_EQ(paths[0].vertices[3], Eigen::Vector2d(12, -25));
  EXPECT_EQ(paths[0].id, "a");
  EXPECT_EQ(paths[0].line, 4);
  ASSERT_EQ(paths[1].vertices.size(), 5u);
  EXPECT_EQ(paths[1].vertices[2], Eigen::Vector2d(4, -3));
  EXPECT_EQ(paths[1].vertices[4], Eigen::Vector2d(0, 0));
  EXPECT_EQ(paths[1].line, 5);
  EXPECT_EQ(paths[3].vertices[1], Eigen::Vector2d(-0.5, 0.5));
  EXPECT_EQ(paths[3].vertices[2], Eigen::Vector2d(-1, 0));
  const auto obs = loadSvgObstacles(f);
  ASSERT_EQ(obs.size(), 4u);
  EXPECT_NEAR(obs[1].area(), 12.0, 1e-12);
  EXPECT_NEAR(obs[0].area(), 4.0, 1e-12);
}

TEST(Svg, BadInputGivesParseErrorWithElementAndLine) {
  test::TempDir tmp;
  expectSvgError(
      tmp.write("curve.svg", svgDoc("<g>\n<path id=\"p7\" d=\"M0 0 C 1 1 2 2 3 3\"/></g>")), 4,
      "curve");
  expectSvgError(
      tmp.write("rot.svg",
                svgDoc("\n<g transform=\"rotate(30)\">\n<path d=\"M0 0 1 0 1 1\"/></g>")),
      4, "transform");
  expectSvgError(
      tmp.write("scale.svg",
                svgDoc("<path transform=\"translate(1,1) scale(2)\" d=\"M0 0 1 0 1 1\"/>")),
      3, "transform");
  expectSvgError(tmp.write("num.svg", svgDoc("\n\n<path d=\"M0 0 L 1 x\"/>")), 5, "number");
  expectSvgError(tmp.write("nod.svg", svgDoc("<path id=\"q\"/>")), 3, "'d'");
  expectSvgError(tmp.write("flat.svg", svgDoc("<path d=\"M0 0 L1 1 L2 2\"/>")), 3, "degenerate");
  expectSvgError(
      tmp.write("trunc.svg", "<?xml version=\"1.0\"?>\n<svg>\n<g>\n<path d=\"M0 0 1 0 1 1\"/>\n"),
      0, "XML");
  expectSvgError(tmp.write("garbled.svg", "<?xml version=\"1.0\"?>\n<svg>\n<g <<>>\n</svg>"), 3,
                 "XML");
  expectSvgError(tmp.write("nosvg.svg", "<?xml version=\"1.0\"?>\n<html/>\n"), 2, "SVG");
  expectSvgError(tmp.write("nan.svg", svgDoc("<path d=\"M0 0 L 1e999 0 L1 1\"/>")), 3, "number");
  expectSvgError((tmp.path() / "missing.svg").string(), 0, "cannot open");
  // A footprint whose single path is a bow tie.
  const auto bow = tmp.write("bow.svg", svgDoc("<path d=\"M0 0 L2 2 L2 0 L0 3 Z\"/>"));
  try {
    (void)loadFootprint(bow);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("self-intersect"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)loadScene(tmp.write("empty.svg", svgDoc(""))), ParseError);
  // Very deep nesting: no stack overflow, the path is still found.
  std::string deep;
  for (int i = 0; i < 20000; ++i) deep += "<g>";
  deep += "<path d=\"M0 0 L1 0 L0 1 z\"/>";
  for (int i = 0; i < 20000; ++i) deep += "</g>";
  EXPECT_EQ(loadSvgObstacles(tmp.write("deep.svg", svgDoc(deep))).size(), 1u);
}
