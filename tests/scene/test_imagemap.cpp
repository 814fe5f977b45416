#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "PngWriter.h"
#include "TempDir.h"
#include "TestData.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/scene/ImageMapLoader.h"
#include "wmrnav/scene/RasterImage.h"
#include "wmrnav/scene/SceneLoader.h"

using namespace wmrnav;

namespace {

double occupiedFraction(const OccupancyGrid& g) {
  return static_cast<double>(g.count(CellState::Occupied)) / static_cast<double>(g.cellCount());
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(ImageMap, BenchMrImagesSizeAndOccupiedFractions) {
  struct Row {
    const char* file;
    int w, h;
    double f05, f098;
  };
  const Row rows[] = {{"image/intel-lab.png", 579, 581, 0.063, 0.432},
                      {"image/freiburg.png", 911, 368, 0.062, 0.598}};
  for (const auto& r : rows) {
    SCOPED_TRACE(r.file);
    WMRNAV_REQUIRE_DATA(r.file);
    const std::string p = (test::dataDir() / r.file).string();
    const OccupancyGrid a = loadImageMap(p, 1.0, 0.5);
    EXPECT_EQ(a.width(), r.w);
    EXPECT_EQ(a.height(), r.h);
    EXPECT_NEAR(occupiedFraction(a), r.f05, 0.005);
    EXPECT_EQ(a.count(CellState::Unknown), 0u);
    LoadOptions o;
    o.imageThreshold = 0.98;
    o.imageResolution = 0.05;
    const Scene s = loadScene(p, o);
    ASSERT_TRUE(s.hasGrid());
    EXPECT_NEAR(occupiedFraction(*s.grid), r.f098, 0.005);
    EXPECT_DOUBLE_EQ(s.grid->resolution(), 0.05);
    EXPECT_NEAR(s.bounds.xmax, r.w * 0.05, 1e-9);
    EXPECT_NEAR(s.bounds.ymax, r.h * 0.05, 1e-9);
  }
}

TEST(ImageMap, SyntheticRgbLumaThresholdAndFlip) {
  test::TempDir tmp;
  // 2 x 2 RGB. Luma = (77 R + 150 G + 29 B) >> 8 (stb's 1-channel conversion).
  //   top-left (255,255,255) -> 255; top-right (200, 0, 0) -> 60;
  //   bottom-left (0, 255, 0) -> 149; bottom-right (128,128,128) -> 128.
  const std::string f = tmp.write(
      "rgb.png", test::encodePng(2, 2, 8, 2, {255, 255, 255, 200, 0, 0, 0, 255, 0, 128, 128, 128}));
  const RasterImage luma = readLuma(f);
  ASSERT_EQ(luma.channels, 1);
  EXPECT_EQ(luma.at(0, 0), 255);
  EXPECT_EQ(luma.at(1, 0), (77 * 200) >> 8);
  EXPECT_EQ(luma.at(0, 1), (150 * 255) >> 8);
  EXPECT_EQ(luma.at(1, 1), (77 * 128 + 150 * 128 + 29 * 128) >> 8);
  // Threshold 128/255: 128 is occupied (<=), 149 free. Row 0 (top) is cy = 1.
  const OccupancyGrid g = loadImageMap(f, 0.5, 128.0 / 255.0);
  EXPECT_EQ(g.at(0, 1), CellState::Free);
  EXPECT_EQ(g.at(1, 1), CellState::Occupied);
  EXPECT_EQ(g.at(0, 0), CellState::Free);
  EXPECT_EQ(g.at(1, 0), CellState::Occupied);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.5);
  // Just below 128/255 it becomes free.
  EXPECT_EQ(loadImageMap(f, 1.0, 127.9 / 255.0).at(1, 0), CellState::Free);
  // An 8-bit grey PGM image through loadScene, same thresholding.
  const std::string pgm = tmp.write("g.pgm", std::string("P5\n2 1\n255\n\x80\x81", 13));
  const Scene s = loadScene(pgm, LoadOptions{1.0, 128.0 / 255.0, true});
  EXPECT_EQ(s.grid->at(0, 0), CellState::Occupied);
  EXPECT_EQ(s.grid->at(1, 0), CellState::Free);
}

TEST(ImageMap, SixteenBitAndAlphaPngs) {
  test::TempDir tmp;
  // 16-bit grey: stb keeps the high byte. 0x8000 -> 128, 0x80FF -> 128, 0x7FFF -> 127.
  const std::string g16 =
      tmp.write("g16.png", test::encodePng(3, 1, 16, 0, {0x8000, 0x80FF, 0x7FFF}));
  const RasterImage r = readLuma(g16);
  EXPECT_EQ(r.at(0, 0), 128);
  EXPECT_EQ(r.at(1, 0), 128);
  EXPECT_EQ(r.at(2, 0), 127);
  const OccupancyGrid g = loadImageMap(g16, 1.0, 127.0 / 255.0);
  EXPECT_EQ(g.at(0, 0), CellState::Free);
  EXPECT_EQ(g.at(2, 0), CellState::Occupied);
  // RGBA: alpha is dropped by the luma conversion.
  const std::string rgba = tmp.write("a.png", test::encodePng(1, 1, 8, 6, {10, 20, 30, 0}));
  EXPECT_EQ(readLuma(rgba).at(0, 0), (77 * 10 + 150 * 20 + 29 * 30) >> 8);
}

TEST(ImageMap, BadPngGivesParseError) {
  test::TempDir tmp;
  const auto expectBad = [](const std::string& f) {
    try {
      (void)loadImageMap(f);
      FAIL() << "no exception for " << f;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), f);
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos);
    }
  };
  expectBad(tmp.write("garbled.png", "\x89PNG\r\n\x1a\nthis is not a png at all"));
  expectBad(tmp.write("empty.png", ""));
  expectBad((tmp.path() / "missing.png").string());
  if (std::filesystem::exists(test::dataDir() / "image/intel-lab.png")) {
    const std::string real = slurp(test::dataDir() / "image/intel-lab.png");
    expectBad(tmp.write("trunc.png", real.substr(0, real.size() / 3)));
    expectBad(tmp.write("head.png", real.substr(0, 40)));
  }
  // Unsupported extension through loadScene names the file and the supported formats.
  const std::string bmp = tmp.write("x.bmp", "BM");
  try {
    (void)loadScene(bmp);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(bmp), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(".svg"), std::string::npos);
  }
}
