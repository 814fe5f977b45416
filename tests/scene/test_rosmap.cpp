#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "PngWriter.h"
#include "TempDir.h"
#include "TestData.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/scene/RosMapLoader.h"
#include "wmrnav/scene/SceneLoader.h"

namespace fs = std::filesystem;
using namespace wmrnav;

namespace {

/// Independent P5 reader for the shared maps (no comments after the maxval line there).
struct RawPgm {
  int w = 0, h = 0;
  std::vector<unsigned char> px;
};

RawPgm rawPgm(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  RawPgm r;
  std::string magic, tok;
  in >> magic;
  std::vector<int> nums;
  while (nums.size() < 3 && in >> tok) {
    if (tok[0] == '#') {
      std::getline(in, tok);
      continue;
    }
    nums.push_back(std::stoi(tok));
  }
  in.get();  // the single whitespace byte before the raster
  r.w = nums[0];
  r.h = nums[1];
  r.px.resize(static_cast<std::size_t>(r.w) * r.h);
  in.read(reinterpret_cast<char*>(r.px.data()), static_cast<std::streamsize>(r.px.size()));
  return r;
}

CellState classify(unsigned char v, double occ, double free, bool negate) {
  const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
  if (p > occ) return CellState::Occupied;
  if (p < free) return CellState::Free;
  return CellState::Unknown;
}

std::string pgm5(int w, int h, const std::vector<unsigned char>& px, const std::string& hdr = "") {
  std::string s = "P5\n" + hdr + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  s.append(reinterpret_cast<const char*>(px.data()), px.size());
  return s;
}

std::string pgm2(int w, int h, const std::vector<unsigned char>& px) {
  std::string s = "P2\n# ascii\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (std::size_t i = 0; i < px.size(); ++i)
    s += std::to_string(px[i]) + ((i + 1) % static_cast<std::size_t>(w) ? " " : "\n");
  return s;
}

template <class F>
void expectError(F&& f, const std::string& file, const std::string& pos,
                 const std::string& fragment) {
  try {
    f();
    FAIL() << "no exception for " << file;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos);
    if (!pos.empty()) {
      EXPECT_EQ(e.position().substr(0, pos.size()), pos) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(RosMap, SharedMapsMatchSourcesTableAndRawPixels) {
  WMRNAV_REQUIRE_DATA("ros");
  struct Row {
    const char* name;
    int w, h;
    double res, ox, oy, occ, free;
    std::size_t nOcc, nFree, nUnk;
  };
  // SOURCES.md "Map details" table.
  const Row rows[] = {
      {"tb3_sandbox", 384, 384, 0.05, -10, -10, 0.65, 0.196, 870, 7903, 138683},
      {"map", 384, 384, 0.05, -10, -10, 0.65, 0.196, 795, 7939, 138722},
      {"depot", 604, 307, 0.05, 0, 0, 0.65, 0.25, 5947, 179481, 0},
      {"warehouse", 1006, 1674, 0.03, -15.1, -25, 0.65, 0.1, 30951, 1422292, 230801}};
  std::size_t seen = 0;
  for (const auto& e : fs::directory_iterator(test::dataDir() / "ros"))
    if (e.path().extension() == ".yaml") ++seen;
  EXPECT_EQ(seen, 4u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.name);
    const auto yaml = test::dataDir() / "ros" / (std::string(r.name) + ".yaml");
    const OccupancyGrid g = loadRosMap(yaml.string());
    ASSERT_EQ(g.width(), r.w);
    ASSERT_EQ(g.height(), r.h);
    EXPECT_DOUBLE_EQ(g.resolution(), r.res);
    EXPECT_DOUBLE_EQ(g.origin().x(), r.ox);
    EXPECT_DOUBLE_EQ(g.origin().y(), r.oy);
    EXPECT_EQ(g.count(CellState::Occupied), r.nOcc);
    EXPECT_EQ(g.count(CellState::Free), r.nFree);
    EXPECT_EQ(g.count(CellState::Unknown), r.nUnk);
    // Every pixel against the formula applied to the raw bytes, with the row flip.
    const RawPgm raw = rawPgm(test::dataDir() / "ros" / (std::string(r.name) + ".pgm"));
    ASSERT_EQ(raw.w, r.w);
    std::size_t mismatches = 0;
    for (int row = 0; row < raw.h; ++row)
      for (int col = 0; col < raw.w; ++col)
        mismatches +=
            g.at(col, raw.h - 1 - row) !=
            classify(raw.px[static_cast<std::size_t>(row) * raw.w + col], r.occ, r.free, false);
    EXPECT_EQ(mismatches, 0u);
    // Through loadScene: bounds are the grid's world extent.
    const Scene s = loadScene(yaml.string());
    ASSERT_TRUE(s.hasGrid());
    EXPECT_DOUBLE_EQ(s.bounds.xmin, r.ox);
    EXPECT_NEAR(s.bounds.xmax, r.ox + r.w * r.res, 1e-9);
    EXPECT_NEAR(s.bounds.ymax, r.oy + r.h * r.res, 1e-9);
    EXPECT_EQ(s.name, r.name);
  }
}

TEST(RosMap, HandComputedPixelsOfTb3Sandbox) {
  WMRNAV_REQUIRE_DATA("ros/tb3_sandbox.pgm");
  const RawPgm raw = rawPgm(test::dataDir() / "ros/tb3_sandbox.pgm");
  const OccupancyGrid g = loadRosMap((test::dataDir() / "ros/tb3_sandbox.yaml").string());
  // Find one pixel of each grey level in the file: 0 -> occupied, 205 -> unknown, 254 -> free.
  for (const auto& [v, want] : {std::pair<int, CellState>{0, CellState::Occupied},
                                {205, CellState::Unknown},
                                {254, CellState::Free}}) {
    bool found = false;
    for (std::size_t i = 0; i < raw.px.size() && !found; ++i) {
      if (raw.px[i] != v) continue;
      const int row = static_cast<int>(i) / raw.w, col = static_cast<int>(i) % raw.w;
      EXPECT_EQ(g.at(col, raw.h - 1 - row), want) << "value " << v;
      // World point at the pixel centre maps back to this cell.
      const Eigen::Vector2d c(-10.0 + (col + 0.5) * 0.05, -10.0 + (raw.h - 1 - row + 0.5) * 0.05);
      EXPECT_EQ(g.worldToCell(c.x(), c.y()), std::make_pair(col, raw.h - 1 - row));
      found = true;
    }
    EXPECT_TRUE(found) << v;
  }
}

TEST(RosMap, SyntheticThresholdsNegateP2AndP5) {
  test::TempDir tmp;
  // occupied_thresh 0.65 -> boundary value 255*(1-0.65) = 89.25; free_thresh 0.2 -> 204.
  // p(89) = 0.6510 > 0.65 occupied; p(90) = 0.6471 unknown; p(204) = 0.2 exactly -> not < 0.2,
  // unknown; p(205) = 0.196 free.
  const std::vector<unsigned char> px = {89, 90, 204, 205, 0, 255};
  const std::vector<CellState> want = {CellState::Occupied, CellState::Unknown,  CellState::Unknown,
                                       CellState::Free,     CellState::Occupied, CellState::Free};
  for (const bool ascii : {false, true}) {
    for (const bool negate : {false, true}) {
      SCOPED_TRACE(std::string(ascii ? "P2" : "P5") + (negate ? " negate" : ""));
      // 3 x 2 image: top row = px[0..2], bottom row = px[3..5].
      const std::string img = ascii ? pgm2(3, 2, px) : pgm5(3, 2, px, "# c\n");
      tmp.write("sub/m.pgm", img);
      const auto y = tmp.write("m.yaml",
                               "image: sub/m.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0]\n"
                               "negate: " +
                                   std::string(negate ? "1" : "0") +
                                   "\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
      const OccupancyGrid g = loadRosMap(y);
      ASSERT_EQ(g.width(), 3);
      ASSERT_EQ(g.height(), 2);
      EXPECT_EQ(g.origin(), Eigen::Vector2d(1.0, 2.0));
      for (int i = 0; i < 6; ++i) {
        const int row = i / 3, col = i % 3;
        const CellState expect = negate ? classify(px[i], 0.65, 0.2, true) : want[i];
        EXPECT_EQ(g.at(col, 1 - row), expect) << "pixel " << i;
      }
      if (negate) {
        // Negated: p = v/255, so 255 is occupied and 0 free.
        EXPECT_EQ(g.at(2, 0), CellState::Occupied);
        EXPECT_EQ(g.at(1, 0), CellState::Free);
      }
    }
  }
}

TEST(RosMap, SixteenBitPgmUsesMaxval) {
  test::TempDir tmp;
  // maxval 1000, big-endian 2-byte samples: 0 -> p 1 occupied, 500 -> p 0.5 unknown,
  // 1000 -> p 0 free, 900 -> p 0.1 free (< 0.196).
  std::string img = "P5\n4 1\n1000\n";
  for (int v : {0, 500, 1000, 900}) {
    img += static_cast<char>(v >> 8);
    img += static_cast<char>(v & 0xFF);
  }
  tmp.write("w.pgm", img);
  const OccupancyGrid g =
      loadRosMap(tmp.write("w.yaml", "image: w.pgm\nresolution: 1\norigin: [0, 0, 0]\n"));
  EXPECT_EQ(g.at(0, 0), CellState::Occupied);
  EXPECT_EQ(g.at(1, 0), CellState::Unknown);
  EXPECT_EQ(g.at(2, 0), CellState::Free);
  EXPECT_EQ(g.at(3, 0), CellState::Free);
}

TEST(RosMap, ModeScaleAndDefaults) {
  test::TempDir tmp;
  tmp.write("m.pgm", pgm5(3, 1, {0, 128, 255}));
  // No negate/thresholds: defaults negate 0, occupied 0.65, free 0.196. 128 -> p 0.498 unknown.
  const auto t = tmp.write("t.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n");
  const OccupancyGrid a = loadRosMap(t);
  EXPECT_EQ(a.at(0, 0), CellState::Occupied);
  EXPECT_EQ(a.at(1, 0), CellState::Unknown);
  EXPECT_EQ(a.at(2, 0), CellState::Free);
  // scale mode: opaque in-between pixels are free (a non-lethal cost in map_server).
  const auto s =
      tmp.write("s.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: scale\n");
  EXPECT_EQ(loadRosMap(s).at(1, 0), CellState::Free);
}

TEST(RosMap, BadFilesGiveParseErrorWithPosition) {
  test::TempDir tmp;
  tmp.write("ok.pgm", pgm5(2, 2, {0, 0, 255, 255}));
  const std::string head = "image: ok.pgm\nresolution: 0.05\n";
  const auto load = [](const std::string& p) { return [p] { (void)loadRosMap(p); }; };
  std::string f;
  f = tmp.write("a.yaml", head + "origin: [0, 0]\n");
  expectError(load(f), f, "3:", "origin");
  f = tmp.write("b.yaml", head + "origin: [0, .nan, 0]\n");
  expectError(load(f), f, "3:", "finite");
  f = tmp.write("c.yaml", head + "origin: [0, 0, 0.5]\n");
  expectError(load(f), f, "3:", "yaw");
  f = tmp.write("d.yaml", "image: ok.pgm\norigin: [0, 0, 0]\nresolution: -1\n");
  expectError([f] { (void)loadRosMap(f); }, f, "3:", "positive");
  f = tmp.write("e.yaml", head + "origin: [0, 0, 0]\noccupied_thresh: .inf\n");
  expectError(load(f), f, "4:", "finite");
  f = tmp.write("g.yaml", head + "origin: [0, 0, 0]\nmode: ternary\n");
  expectError(load(f), f, "4:", "mode");
  f = tmp.write("h.yaml", head + "origin: [0, 0, 0]\nfree_tresh: 0.2\n");
  expectError(load(f), f, "4:", "unknown key 'free_tresh'");
  f = tmp.write("i.yaml", "image: ok.pgm\norigin: [0, 0, 0]\n");
  expectError(load(f), f, "", "resolution");  // not a ROS map for loadScene, but loadRosMap insists
  f = tmp.write("j.yaml", head + "origin: [0, 0, 0\nnegate: 0\n");  // truncated flow sequence
  expectError(load(f), f, "", "YAML syntax");
  f = tmp.write("k.yaml", head + "origin: [0, 0, 0]\nnegate: maybe\n");
  expectError(load(f), f, "4:", "negate");
  f = tmp.write("l.yaml", "image: none.pgm\nresolution: 1\norigin: [0, 0, 0]\n");
  expectError(load(f), f, "1:", "not found");
  f = tmp.write("n.yaml", head + "origin: [0, 0, 0]\nfree_thresh: 0.9\n");
  expectError(load(f), f, "", "thresholds");
}

TEST(RosMap, BadPgmGivesParseErrorWithLine) {
  test::TempDir tmp;
  const auto yamlFor = [&](const std::string& img) {
    return tmp.write(img + ".yaml", "image: " + img + "\nresolution: 1\norigin: [0, 0, 0]\n");
  };
  const auto check = [&](const std::string& name, const std::string& content, int line,
                         const std::string& fragment) {
    const std::string img = tmp.write(name, content);
    const std::string y = yamlFor(name);
    expectError([y] { (void)loadRosMap(y); }, img, line > 0 ? std::to_string(line) : "", fragment);
  };
  // Header promises 4 x 4 = 16 pixels, only 10 follow; the size is on line 3.
  check("short.pgm", "P5\n# c\n4 4\n255\n" + std::string(10, '\x7f'), 3, "promises");
  check("magic.pgm", "P6\n2 2\n255\n" + std::string(12, '\0'), 1, "PGM");
  check("hdr.pgm", "P5\n2 x\n255\n" + std::string(4, '\0'), 2, "height");
  check("maxv.pgm", "P2\n2 1\n0\n0 0\n", 3, "maxval");
  check("big.pgm", "P2\n2 1\n\n100\n50 101\n", 5, "exceeds");
  check("p2short.pgm", "P2\n3 2\n255\n1 2 3\n4 5\n", 5, "ends after 5");
  check("p2junk.pgm", "P2\n2 1\n255\n1 two\n", 4, "pixel value");
  check("empty.pgm", "", 1, "PGM");
  check("trunc.pgm", "P5\n4", 2, "truncated");
}

TEST(RosMap, PngImagesColourAlphaAndRawMode) {
  test::TempDir tmp;
  const std::string hdr = "resolution: 1\norigin: [0, 0, 0]\n";
  // RGB: v = mean(R, G, B). (0,0,0) -> occ; (255,255,0) -> v 170, p 0.333 unknown;
  // (255,255,255) -> free; (200, 210, 250) -> v 220, p 0.137 free.
  tmp.write("rgb.png",
            test::encodePng(4, 1, 8, 2, {0, 0, 0, 255, 255, 0, 255, 255, 255, 200, 210, 250}));
  const OccupancyGrid a = loadRosMap(tmp.write("rgb.yaml", "image: rgb.png\n" + hdr));
  EXPECT_EQ(a.at(0, 0), CellState::Occupied);
  EXPECT_EQ(a.at(1, 0), CellState::Unknown);
  EXPECT_EQ(a.at(2, 0), CellState::Free);
  EXPECT_EQ(a.at(3, 0), CellState::Free);
  // RGBA in trinary mode: alpha is averaged in. White with alpha 0 -> v 191.25, p 0.25 unknown;
  // in scale mode alpha only marks transparency: white -> free.
  tmp.write("rgba.png", test::encodePng(1, 1, 8, 6, {255, 255, 255, 0}));
  EXPECT_EQ(loadRosMap(tmp.write("t.yaml", "image: rgba.png\n" + hdr)).at(0, 0),
            CellState::Unknown);
  EXPECT_EQ(loadRosMap(tmp.write("s.yaml", "image: rgba.png\nmode: scale\n" + hdr)).at(0, 0),
            CellState::Free);
  // Scale mode, transparent grey between the thresholds -> unknown.
  tmp.write("ga.png", test::encodePng(2, 1, 8, 4, {128, 255, 128, 10}));
  const OccupancyGrid g = loadRosMap(tmp.write("ga.yaml", "image: ga.png\nmode: scale\n" + hdr));
  EXPECT_EQ(g.at(0, 0), CellState::Free);
  EXPECT_EQ(g.at(1, 0), CellState::Unknown);
  // Raw: value is a percentage. 0 -> free, 50 -> unknown, 66 -> occupied, 255 -> unknown.
  tmp.write("raw.pgm", pgm5(4, 1, {0, 50, 66, 255}));
  const OccupancyGrid r = loadRosMap(tmp.write("raw.yaml", "image: raw.pgm\nmode: raw\n" + hdr));
  EXPECT_EQ(r.at(0, 0), CellState::Free);
  EXPECT_EQ(r.at(1, 0), CellState::Unknown);
  EXPECT_EQ(r.at(2, 0), CellState::Occupied);
  EXPECT_EQ(r.at(3, 0), CellState::Unknown);
  // A corrupt PNG behind a ROS YAML names the image file.
  const std::string bad = tmp.write("bad.png", "\x89PNG\r\n\x1a\ngarbage");
  const std::string y = tmp.write("bad.yaml", "image: bad.png\n" + hdr);
  expectError([y] { (void)loadRosMap(y); }, bad, "", "decode");
}
