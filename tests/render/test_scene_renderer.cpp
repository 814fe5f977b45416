#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "TestData.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/render/SceneRenderer.h"
#include "wmrnav/scene/SceneLoader.h"

namespace wmrnav {
namespace {

struct Rgb {
  int r, g, b;
};

// A PNG read back from disk; pixels are opaque (the renderer paints a white background).
class Png {
 public:
  explicit Png(const std::string& path) : s_(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(s_); }
  bool ok() const { return cairo_surface_status(s_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s_); }
  int height() const { return cairo_image_surface_get_height(s_); }
  Rgb at(int x, int y) const {
    const unsigned char* d = cairo_image_surface_get_data(s_);
    const auto v = *reinterpret_cast<const std::uint32_t*>(
        d + static_cast<std::size_t>(y) * cairo_image_surface_get_stride(s_) + 4 * x);
    return {int((v >> 16) & 0xFF), int((v >> 8) & 0xFF), int(v & 0xFF)};
  }
  Rgb at(const Eigen::Vector2d& p) const {
    return at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
  }

 private:
  cairo_surface_t* s_;
};

int to255(double v) { return static_cast<int>(std::lround(v * 255.0)); }

void expectColour(const Rgb& got, const Colour& want, int tol, const char* what) {
  EXPECT_NEAR(got.r, to255(want.r), tol) << what;
  EXPECT_NEAR(got.g, to255(want.g), tol) << what;
  EXPECT_NEAR(got.b, to255(want.b), tol) << what;
}

bool isWhite(const Rgb& c) { return c.r == 255 && c.g == 255 && c.b == 255; }
bool isDark(const Rgb& c) { return c.r < 90 && c.g < 90 && c.b < 90; }

std::string tmpPng(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "wmrnav_render_test";
  std::filesystem::create_directories(dir);
  return (dir / (name + ".png")).string();
}

// 10 m x 5 m, one obstacle near the top right, one near the bottom left.
Scene polygonScene() {
  Scene s;
  s.name = "synthetic";
  s.bounds = Bounds(0.0, 0.0, 10.0, 5.0);
  s.obstacles.push_back(Polygon::rectangle(2.0, 1.5, 7.0, 3.75));
  s.obstacles.push_back(Polygon::rectangle(1.0, 1.0, 1.5, 1.0));
  s.robot.footprint = Polygon::rectangle(0.6, 0.4);
  s.start = Pose2(0.8, 3.5, 0.0);
  s.goal = Pose2(9.0, 1.0, M_PI / 2);
  return s;
}

TEST(SceneRenderer, ObstaclesDarkFreeWhiteAndRequestedSize) {
  RenderOptions o;
  o.maxSide = 600;
  SceneRenderer r(polygonScene(), o);
  EXPECT_EQ(r.width(), 600);  // wide scene: the width is the longest side
  EXPECT_LT(r.height(), 600);
  EXPECT_GT(r.height(), 200);
  const auto path = tmpPng("polygons");
  r.writePng(path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), r.width());
  EXPECT_EQ(png.height(), r.height());
  EXPECT_TRUE(isDark(png.at(r.toPixel({7.0, 3.75}))));
  EXPECT_TRUE(isDark(png.at(r.toPixel({1.5, 1.0}))));
  EXPECT_TRUE(isWhite(png.at(r.toPixel({4.0, 2.5}))));
  EXPECT_TRUE(isWhite(png.at(r.toPixel({9.0, 4.5}))));
  // The scale in x and y is the same and the scene fills the plot width.
  const auto a = r.toPixel({0.0, 0.0}), b = r.toPixel({10.0, 5.0});
  EXPECT_NEAR((b.x() - a.x()) / 10.0, r.pixelsPerMetre(), 1e-9);
  EXPECT_NEAR((a.y() - b.y()) / 5.0, r.pixelsPerMetre(), 1e-9);
  const auto w = r.toWorld(r.toPixel({3.3, 4.4}));
  EXPECT_NEAR(w.x(), 3.3, 1e-12);
  EXPECT_NEAR(w.y(), 4.4, 1e-12);
}

TEST(SceneRenderer, YAxisPointsUp) {
  RenderOptions o;
  o.maxSide = 500;
  SceneRenderer r(polygonScene(), o);
  const auto path = tmpPng("yup");
  r.writePng(path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  // Scan whole image columns, independent of toPixel's y: the top-right obstacle's dark run
  // lies in the upper half of the image, the bottom-left one's in the lower half.
  auto meanDarkRow = [&](double worldX) {
    const int x = static_cast<int>(r.toPixel({worldX, 0.0}).x());
    double sum = 0.0;
    int n = 0;
    for (int y = 0; y < png.height(); ++y)
      if (isDark(png.at(x, y)) && png.at(x, y).r < 80) sum += y, ++n;
    EXPECT_GT(n, 10);
    return sum / std::max(n, 1);
  };
  const double top = meanDarkRow(7.0), bottom = meanDarkRow(1.5);
  EXPECT_LT(top, 0.5 * png.height());
  EXPECT_GT(bottom, 0.5 * png.height());
}

TEST(SceneRenderer, PathPixelsHavePathColour) {
  RenderOptions o;
  o.maxSide = 600;
  SceneRenderer r(polygonScene(), o);
  r.drawPath(std::vector<Eigen::Vector2d>{{0.5, 2.5}, {9.5, 2.5}}, palette::kPath, 5.0);
  r.drawPath(std::vector<Pose2>{{4.0, 0.3, 0.0}, {4.0, 4.7, 0.0}}, palette::kSmoothed, 5.0, true);
  const auto path = tmpPng("path");
  r.writePng(path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  // Away from the crossing, on the line's centre.
  expectColour(png.at(r.toPixel({2.5, 2.5})), palette::kPath, 2, "solid path");
  expectColour(png.at(r.toPixel({6.0, 2.5})), palette::kPath, 2, "solid path");
  EXPECT_TRUE(isWhite(png.at(r.toPixel({2.5, 2.0}))));
  // The dashed line has both paint and gaps along its length.
  int painted = 0, gaps = 0;
  const auto p0 = r.toPixel({4.0, 0.5}), p1 = r.toPixel({4.0, 2.0});
  for (int y = static_cast<int>(p1.y()); y <= static_cast<int>(p0.y()); ++y) {
    const auto c = png.at(static_cast<int>(p0.x()), y);
    if (isWhite(c)) ++gaps;
    if (std::abs(c.r - to255(palette::kSmoothed.r)) <= 2 &&
        std::abs(c.g - to255(palette::kSmoothed.g)) <= 2)
      ++painted;
  }
  EXPECT_GT(painted, 5);
  EXPECT_GT(gaps, 5);
}

TEST(SceneRenderer, GridCellsByStateWithRowsFlipped) {
  Scene s;
  s.name = "grid";
  OccupancyGrid g(20, 10, 0.5, {-2.0, 1.0});
  for (int cx = 0; cx < 20; ++cx) g.set(cx, 9, CellState::Occupied);  // top row
  for (int cy = 0; cy < 3; ++cy)
    for (int cx = 15; cx < 20; ++cx) g.set(cx, cy, CellState::Unknown);  // bottom-right
  s.bounds = g.bounds();
  s.grid = g;
  RenderOptions o;
  o.maxSide = 400;
  SceneRenderer r(s, o);
  EXPECT_EQ(r.width(), 400);
  const auto path = tmpPng("grid");
  r.writePng(path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  expectColour(png.at(r.toPixel(g.cellCenter(3, 9))), palette::kOccupied, 1, "occupied");
  expectColour(png.at(r.toPixel(g.cellCenter(17, 1))), palette::kUnknown, 1, "unknown");
  expectColour(png.at(r.toPixel(g.cellCenter(5, 4))), palette::kFree, 0, "free");
  expectColour(png.at(r.toPixel(g.cellCenter(3, 0))), palette::kFree, 0, "bottom row free");
  // Cell row 9 (top of the world) is near the top of the image.
  EXPECT_LT(r.toPixel(g.cellCenter(3, 9)).y(), 0.3 * png.height());
}

TEST(SceneRenderer, OneCellWallsSurviveDownscaling) {
  // 1 cm cells drawn at about 1/3 px each: a one-cell wall must still show.
  Scene s;
  OccupancyGrid g(1000, 500, 0.01);
  for (int cy = 0; cy < 500; ++cy) g.set(500, cy, CellState::Occupied);
  s.bounds = g.bounds();
  s.grid = g;
  RenderOptions o;
  o.maxSide = 400;
  SceneRenderer r(s, o);
  ASSERT_LT(r.pixelsPerMetre() * 0.01, 0.5);
  const auto path = tmpPng("thinwall");
  r.writePng(path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  for (double y : {0.5, 2.5, 4.5}) {
    const auto p = r.toPixel({5.005, y});
    int dark = 0, white = 0;
    for (int dx = -4; dx <= 4; ++dx) {
      const Rgb c = png.at(static_cast<int>(p.x()) + dx, static_cast<int>(p.y()));
      dark += isDark(c);
      white += isWhite(c);
    }
    EXPECT_GE(dark, 1) << "y = " << y;
    EXPECT_LE(dark, 2) << "y = " << y;
    EXPECT_GE(white, 6) << "y = " << y;
  }
}

TEST(SceneRenderer, RosMapPixelsMatchCellStates) {
  WMRNAV_REQUIRE_DATA("ros/warehouse.yaml");
  const Scene s = loadScene((test::dataDir() / "ros/warehouse.yaml").string());
  const OccupancyGrid& g = *s.grid;
  SceneRenderer r(s);
  const auto path = tmpPng("ros_warehouse");
  r.writePng(path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  // Cells in the middle of a uniform 9 x 9 patch: whatever the block reduction, the pixel over
  // them shows that state.
  auto uniform = [&](int cx, int cy) {
    const CellState st = g.at(cx, cy);
    for (int dy = -4; dy <= 4; ++dy)
      for (int dx = -4; dx <= 4; ++dx)
        if (!g.inside(cx + dx, cy + dy) || g.at(cx + dx, cy + dy) != st) return false;
    return true;
  };
  int checked[3] = {0, 0, 0};
  for (int cy = 4; cy < g.height() - 4; cy += 7)
    for (int cx = 4; cx < g.width() - 4; cx += 7) {
      if (!uniform(cx, cy)) continue;
      const CellState st = g.at(cx, cy);
      const Colour want = st == CellState::Free       ? palette::kFree
                          : st == CellState::Occupied ? palette::kOccupied
                                                      : palette::kUnknown;
      const Rgb got = png.at(r.toPixel(g.cellCenter(cx, cy)));
      ASSERT_NEAR(got.r, to255(want.r), 1) << cx << "," << cy;
      ASSERT_NEAR(got.g, to255(want.g), 1) << cx << "," << cy;
      ++checked[static_cast<int>(st)];
    }
  EXPECT_GT(checked[0], 100);  // free
  EXPECT_GT(checked[2], 100);  // unknown (rack interiors)
}

TEST(SceneRenderer, ExactSizeAndTallScenes) {
  RenderOptions exact;
  exact.width = 800;
  exact.height = 300;
  SceneRenderer a(polygonScene(), exact);
  const auto pa = tmpPng("exact");
  a.writePng(pa);
  Png png(pa);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 800);
  EXPECT_EQ(png.height(), 300);
  EXPECT_TRUE(isDark(png.at(a.toPixel({7.0, 3.75}))));

  Scene tall;
  tall.bounds = Bounds(0.0, 0.0, 2.0, 8.0);
  RenderOptions o;
  o.maxSide = 500;
  SceneRenderer b(tall, o);
  EXPECT_EQ(b.height(), 500);
  EXPECT_LT(b.width(), 300);
}

TEST(SceneRenderer, CellsHaveUniformAlphaAndFootprintsAreDrawn) {
  RenderOptions o;
  o.maxSide = 600;
  SceneRenderer r(polygonScene(), o);
  // Two overlapping 1 m cells: the overlap is no darker than either cell alone.
  r.drawCells({{3.0, 2.0}, {3.5, 2.0}}, 1.0, palette::kExpanded, 0.3);
  r.drawFootprint(Polygon::rectangle(1.0, 0.6), Pose2(5.5, 1.0, 0.0), palette::kFootprint, 0.5);
  r.drawSweptOutline(Polygon::rectangle(0.4, 0.4),
                     {{1.0, 4.5, 0.0}, {2.0, 4.5, 0.0}, {3.0, 4.5, 0.0}, {4.0, 4.5, 0.0}},
                     palette::kTracked, 2, 0.3);
  r.drawArrow(Pose2(8.0, 2.0, M_PI / 2), palette::kGoal, 1.0, 3.0);
  r.drawLegend({{"path", palette::kPath, LegendEntry::Style::Line},
                {"cells", palette::kExpanded, LegendEntry::Style::Fill}});
  const auto path = tmpPng("overlays");
  r.writePng(path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  const Rgb only = png.at(r.toPixel({2.7, 2.0})), both = png.at(r.toPixel({3.25, 2.0}));
  EXPECT_FALSE(isWhite(only));
  EXPECT_NEAR(only.r, both.r, 1);
  EXPECT_NEAR(only.g, both.g, 1);
  EXPECT_NEAR(only.b, both.b, 1);
  // 30 % of the cell colour over white.
  EXPECT_NEAR(only.r, to255(0.7 + 0.3 * palette::kExpanded.r), 2);
  // Footprint: blended inside, untouched just outside its 1 m x 0.6 m extent.
  const Rgb inside = png.at(r.toPixel({5.7, 1.1}));
  EXPECT_NEAR(inside.b, to255(0.5 + 0.5 * palette::kFootprint.b), 2);
  EXPECT_NEAR(inside.r, to255(0.5 + 0.5 * palette::kFootprint.r), 2);
  EXPECT_TRUE(isWhite(png.at(r.toPixel({5.5, 1.5}))));
  // Swept area: union of the poses 0, 2 and the last (3) filled once.
  const Rgb swept0 = png.at(r.toPixel({1.0, 4.5})), swept3 = png.at(r.toPixel({4.0, 4.5}));
  EXPECT_FALSE(isWhite(swept0));
  EXPECT_NEAR(swept0.g, swept3.g, 1);
  EXPECT_TRUE(isWhite(png.at(r.toPixel({2.0, 4.5}))));  // pose 1 skipped (every = 2)
  // The arrow points up (+y): coloured above the pose, white below it.
  expectColour(png.at(r.toPixel({8.0, 2.5})), palette::kGoal, 2, "arrow shaft");
  EXPECT_TRUE(isWhite(png.at(r.toPixel({8.0, 1.5}))));
}

TEST(SceneRenderer, StartGoalDrawsFootprints) {
  RenderOptions o;
  o.maxSide = 600;
  Scene s = polygonScene();
  SceneRenderer r(s, o);
  r.drawStartGoal();
  const auto path = tmpPng("startgoal");
  r.writePng(path);
  Png png(path);
  ASSERT_TRUE(png.ok());
  // Inside the start footprint, behind the reference point (the arrow goes forward).
  const Rgb st = png.at(r.toPixel({0.6, 3.4}));
  EXPECT_FALSE(isWhite(st));
  EXPECT_GT(st.g, st.r);  // greenish
  const Rgb gl = png.at(r.toPixel({9.1, 0.85}));
  EXPECT_FALSE(isWhite(gl));
  EXPECT_GT(gl.r, gl.b);  // vermilion
}

TEST(SceneRenderer, ErrorsAreTyped) {
  Scene empty;
  EXPECT_THROW(SceneRenderer{empty}, InvalidArgument);
  RenderOptions bad;
  bad.maxSide = 0;
  EXPECT_THROW(SceneRenderer(polygonScene(), bad), InvalidArgument);
  Scene nan = polygonScene();
  nan.bounds.xmax = std::nan("");
  nan.obstacles.clear();
  EXPECT_THROW(SceneRenderer{nan}, InvalidArgument);

  RenderOptions o;
  o.maxSide = 200;
  SceneRenderer r(polygonScene(), o);
  const std::string where = "/nonexistent_dir_wmrnav/x.png";
  try {
    r.writePng(where);
    FAIL() << "writePng into a missing directory succeeded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wmrnav

namespace {
// cairo's font caches are process-wide: released once after all tests (leak checkers).
class ReleaseRenderCaches : public ::testing::Environment {
 public:
  void TearDown() override { wmrnav::releaseRenderCaches(); }
};
const auto* const kReleaseRenderCaches =
    ::testing::AddGlobalTestEnvironment(new ReleaseRenderCaches);
}  // namespace
