// End-to-end tests of the wmrnav executable's basic subcommands (info, check, render).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "CliRun.h"
#include "TestData.h"

namespace {

namespace fs = std::filesystem;

using Result = wmrnav::test::CliResult;

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Per process: ctest runs each test case as its own process, possibly in parallel.
fs::path tmpDir() {
  const auto d = fs::temp_directory_path() / ("wmrnav_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// Removes this process's scratch folder at exit.
struct TmpCleanup {
  ~TmpCleanup() {
    std::error_code ec;
    fs::remove_all(tmpDir(), ec);
  }
} tmpCleanup;

Result run(const std::vector<std::string>& args) { return wmrnav::test::runCli(args, 300.0); }

std::string data(const std::string& rel) { return (wmrnav::test::dataDir() / rel).string(); }

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path p = tmpDir() / name;
  std::ofstream(p) << text;
  return p;
}

// 6 x 4 MovingAI map; text row k is cy = k, so cells (2, 1) and (3, 1) are blocked.
fs::path smallMap() {
  return writeFile("small.map",
                   "type octile\nheight 4\nwidth 6\nmap\n......\n..@@..\n......\n......\n");
}

// 10 m x 5 m scene with one 2 m x 1 m obstacle centred on (5, 2.5) and a 0.6 m x 0.4 m robot.
fs::path smallScene() {
  return writeFile("small.yaml", R"(name: small
bounds: [0, 0, 10, 5]
obstacles:
  - rectangle: {center: [5, 2.5], size: [2, 1]}
robot:
  footprint: {rectangle: [0.6, 0.4]}
  wheel_radius: 0.1
  half_axle: 0.25
  max_wheel_speed: 10
start: [1, 1, 0]
goal: [9, 4, 1.5707963267948966]
)");
}

// Extracts "key: <number>" from the output; NaN when absent.
double field(const std::string& out, const std::string& key) {
  const std::regex re("(^|\\n)" + key + ": ([-+0-9.eEinf]+)");
  std::smatch m;
  if (!std::regex_search(out, m, re)) return std::nan("");
  return std::stod(m[2]);
}

void expectOneLineError(const Result& r, const std::string& mustContain) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(mustContain), std::string::npos) << "stderr: " << r.err;
}

TEST(CliBasics, HelpEverywhere) {
  const Result top = run({"--help"});
  EXPECT_EQ(top.code, 0);
  for (const char* sub : {"info", "check", "render"}) {
    EXPECT_NE(top.out.find(sub), std::string::npos) << sub;
    const Result r = run({sub, "--help"});
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("--start"), std::string::npos) << sub << ":\n" << r.out;
    EXPECT_NE(r.out.find("--footprint"), std::string::npos) << sub;
  }
  EXPECT_NE(run({"render", "--help"}).out.find("--png"), std::string::npos);
}

TEST(CliInfo, NativeSceneReportsGeometryAndPoses) {
  const Result r = run({"info", smallScene().string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("scene: small"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bounds: x [0, 10] y [0, 5] m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("obstacles: 1 polygons, area 2 m^2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("grid: none"), std::string::npos);
  EXPECT_NEAR(field(r.out, "free fraction"), 1.0 - 2.0 / 50.0, 1e-6);
  EXPECT_NEAR(field(r.out, "circumscribed radius"), std::hypot(0.3, 0.2), 1e-5);
  EXPECT_NEAR(field(r.out, "inscribed radius"), 0.2, 1e-5);
  EXPECT_NEAR(field(r.out, "wheel radius r"), 0.1, 1e-12);
  EXPECT_NEAR(field(r.out, "half axle L"), 0.25, 1e-12);
  EXPECT_NE(r.out.find("max wheel speed: 10 rad/s (v <= 1 m/s, |w| <= 4 rad/s)"), std::string::npos)
      << r.out;
  // Start (1, 1): footprint x [0.7, 1.3] y [0.8, 1.2]; obstacle x [4, 6] y [2, 3].
  EXPECT_NE(r.out.find("start: (1, 1, 0) valid, clearance 2.81603 m"), std::string::npos)
      << r.out;  // hypot(2.7, 0.8)
  EXPECT_NE(r.out.find("goal: (9, 4, 1.5708) valid"), std::string::npos) << r.out;
}

TEST(CliInfo, OverridesApply) {
  // Start on the obstacle, goal outside the bounds, larger robot.
  const Result r =
      run({"info", smallScene().string(), "--start", "5,2.5,0", "--goal", "12,1,0", "--footprint",
           "1x0.5", "--wheel-radius", "0.2", "--half-axle", "0.5", "--max-wheel-speed", "5"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("footprint: 4 vertices, x [-0.5, 0.5] y [-0.25, 0.25] m"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("max wheel speed: 5 rad/s (v <= 1 m/s, |w| <= 2 rad/s)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("start: (5, 2.5, 0) invalid (in collision), clearance 0 m"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("goal: (12, 1, 0) invalid (out of bounds)"), std::string::npos) << r.out;
}

TEST(CliInfo, ShippedScenes) {
  const fs::path dir = wmrnav::test::sourceDir() / "maps";
  int n = 0;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() != ".yaml") continue;
      ++n;
      const Result r = run({"info", e.path().string()});
      EXPECT_EQ(r.code, 0) << e.path() << ": " << r.err;
      EXPECT_NE(r.out.find("bounds: "), std::string::npos) << e.path();
      EXPECT_NE(r.out.find("start: "), std::string::npos) << e.path();
    }
  if (n == 0) GTEST_SKIP() << "no scenes in " << dir << " yet";
}

TEST(CliInfo, BenchMrSvgWithRobotFootprint) {
  WMRNAV_REQUIRE_DATA("polygon/warehouse.svg");
  const Result r = run({"info", data("polygon/warehouse.svg"), "--footprint",
                        data("polygon/warehouse_robot.svg"), "--start", "-1000,-1000,0"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::regex obs("obstacles: ([0-9]+) polygons");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, obs)) << r.out;
  EXPECT_GT(std::stoi(m[1]), 10);
  EXPECT_GT(field(r.out, "circumscribed radius"), 0.0);
  EXPECT_NE(r.out.find("start: (-1000, -1000, 0) invalid (out of bounds)"), std::string::npos)
      << r.out;
  const double ff = field(r.out, "free fraction");
  EXPECT_GT(ff, 0.2);
  EXPECT_LT(ff, 1.0);
}

TEST(CliInfo, RosMapCellCountsAddUp) {
  WMRNAV_REQUIRE_DATA("ros/warehouse.yaml");
  for (bool unknownFree : {false, true}) {
    std::vector<std::string> args{"info", data("ros/warehouse.yaml")};
    if (unknownFree) args.push_back("--unknown-free");
    const Result r = run(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::regex grid("grid: ([0-9]+) x ([0-9]+) cells, resolution 0.03 m");
    const std::regex cells(
        "cells: free ([0-9]+), occupied ([0-9]+), unknown ([0-9]+) \\(unknown "
        "(blocked|free)\\)");
    std::smatch g, c;
    ASSERT_TRUE(std::regex_search(r.out, g, grid)) << r.out;
    ASSERT_TRUE(std::regex_search(r.out, c, cells)) << r.out;
    EXPECT_EQ(std::stoll(c[1]) + std::stoll(c[2]) + std::stoll(c[3]),
              std::stoll(g[1]) * std::stoll(g[2]));
    EXPECT_EQ(c[4], unknownFree ? "free" : "blocked");
    EXPECT_NE(r.out.find("origin (-15.1, -25)"), std::string::npos) << r.out;
  }
}

TEST(CliInfo, MovingAiAndImageMaps) {
  WMRNAV_REQUIRE_DATA("movingai/arena.map");
  const Result a = run({"info", data("movingai/arena.map")});
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("grid: 49 x 49 cells, resolution 1 m"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("footprint: point robot"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("start: not set"), std::string::npos) << a.out;

  WMRNAV_REQUIRE_DATA("image/intel-lab.png");
  const Result coarse = run({"info", data("image/intel-lab.png"), "--resolution", "0.05"});
  ASSERT_EQ(coarse.code, 0) << coarse.err;
  EXPECT_NE(coarse.out.find("resolution 0.05 m"), std::string::npos) << coarse.out;
  // A higher threshold marks more pixels occupied.
  const Result lo = run({"info", data("image/intel-lab.png"), "--threshold", "0.2"});
  const Result hi = run({"info", data("image/intel-lab.png"), "--threshold", "0.98"});
  ASSERT_EQ(lo.code, 0) << lo.err;
  ASSERT_EQ(hi.code, 0) << hi.err;
  EXPECT_LT(field(hi.out, "free fraction"), field(lo.out, "free fraction"));
}

TEST(CliCheck, ValidAndInvalidPoses) {
  const std::string map = smallMap().string();
  const Result free = run({"check", map, "0.5", "0.5", "0"});
  EXPECT_EQ(free.code, 0) << free.out << free.err;
  EXPECT_NE(free.out.find("in bounds: yes"), std::string::npos);
  EXPECT_NE(free.out.find("collision: no"), std::string::npos);
  EXPECT_NE(free.out.find("\nvalid\n"), std::string::npos) << free.out;
  // Point robot at (0.5, 0.5): beyond the grid counts as blocked, so the edge is 0.5 m away;
  // with --unknown-free only the blocked cells (x >= 2, y in [1, 2)) count.
  EXPECT_NEAR(field(free.out, "clearance"), 0.5, 1e-6);
  const Result open = run({"check", map, "0.5", "0.5", "0", "--unknown-free"});
  EXPECT_EQ(open.code, 0) << open.err;
  EXPECT_NEAR(field(open.out, "clearance"), std::hypot(1.5, 0.5), 1e-4);

  const Result hit = run({"check", map, "2.5", "1.5", "0"});
  EXPECT_EQ(hit.code, 1) << hit.out << hit.err;
  EXPECT_NE(hit.out.find("collision: yes"), std::string::npos) << hit.out;
  EXPECT_NE(hit.out.find("\ninvalid\n"), std::string::npos);

  const Result out = run({"check", map, "-3", "1", "0"});
  EXPECT_EQ(out.code, 1);
  EXPECT_NE(out.out.find("in bounds: no"), std::string::npos) << out.out;

  // A 0.8 m square at (1.5, 1.5) ends at x = 1.9: 0.1 m short of the blocked cell.
  const Result box = run({"check", map, "1.5", "1.5", "0", "--footprint", "0.8x0.8"});
  EXPECT_EQ(box.code, 0) << box.out << box.err;
  EXPECT_NEAR(field(box.out, "clearance"), 0.1, 1e-4);
  // Turned by 45 degrees its corner reaches x = 1.5 + 0.4 * sqrt(2) > 2.
  const Result turned =
      run({"check", map, "1.5", "1.5", "0.7853981633974483", "--footprint", "0.8x0.8"});
  EXPECT_EQ(turned.code, 1) << turned.out << turned.err;

  // Polygon scene: on the obstacle and next to it.
  EXPECT_EQ(run({"check", smallScene().string(), "5", "2.5", "3"}).code, 1);
  EXPECT_EQ(run({"check", smallScene().string(), "2", "2.5", "3"}).code, 0);
}

TEST(CliRender, WritesPngOfRequestedSize) {
  const fs::path png = tmpDir() / "render.png";
  fs::remove(png);
  const Result r = run({"render", smallScene().string(), "--png", png.string(), "--size", "640"});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(png));
  std::ifstream in(png, std::ios::binary);
  std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(b.size(), 1000u);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_TRUE(std::equal(sig, sig + 8, b.begin()));
  // IHDR: big-endian width at byte 16, height at 20. The scene is twice as wide as tall.
  auto be32 = [&](std::size_t i) {
    return (b[i] << 24) | (b[i + 1] << 16) | (b[i + 2] << 8) | b[i + 3];
  };
  EXPECT_EQ(be32(16), 640);
  EXPECT_LT(be32(20), 640);
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
}

TEST(CliRender, SharedMaps) {
  WMRNAV_REQUIRE_DATA("ros/warehouse.yaml");
  for (const char* rel : {"ros/warehouse.yaml", "movingai/arena.map", "polygon/warehouse.svg"}) {
    const fs::path png = tmpDir() / (fs::path(rel).stem().string() + ".png");
    fs::remove(png);
    const Result r = run({"render", data(rel), "-o", png.string(), "--size", "500"});
    EXPECT_EQ(r.code, 0) << rel << ": " << r.err;
    EXPECT_GT(fs::file_size(png), 1000u) << rel;
  }
  const Result bad = run({"render", smallScene().string(), "--png", "/nonexistent_dir/x.png"});
  expectOneLineError(bad, "/nonexistent_dir/x.png");
}

TEST(CliErrors, MissingFile) {
  const std::string missing = (tmpDir() / "does_not_exist.yaml").string();
  for (const char* sub : {"info", "render"}) {
    std::vector<std::string> args{sub, missing};
    if (std::string(sub) == "render") args.insert(args.end(), {"--png", "x.png"});
    expectOneLineError(run(args), missing);
  }
  expectOneLineError(run({"check", missing, "0", "0", "0"}), missing);
}

TEST(CliErrors, GarbledYamlNamesFileAndLine) {
  // Line 4 has an unknown key.
  const fs::path p =
      writeFile("garbled.yaml", "name: g\nbounds: [0, 0, 10, 5]\nrobot:\n  wheel_radiuss: 0.1\n");
  const Result r = run({"info", p.string()});
  expectOneLineError(r, p.string() + ":4");
  EXPECT_NE(r.err.find("wheel_radiuss"), std::string::npos) << r.err;
  // Broken YAML syntax (unclosed flow sequence).
  const fs::path q = writeFile("syntax.yaml", "name: g\nbounds: [0, 0, 10, 5\nstart: [1, 1]\n");
  expectOneLineError(run({"info", q.string()}), q.string() + ":");
  // MovingAI header error on line 2.
  const fs::path m = writeFile("bad.map", "type octile\nheight x\nwidth 6\nmap\n......\n");
  expectOneLineError(run({"info", m.string()}), m.string() + ":2");
}

TEST(CliErrors, NanInSceneNamesPosition) {
  const fs::path p = writeFile("nan.yaml", "name: n\nbounds: [0, 0, 10, 5]\nstart: [.nan, 1, 0]\n");
  const Result r = run({"info", p.string()});
  expectOneLineError(r, p.string() + ":3");
}

TEST(CliErrors, BadOptionValuesNameTheOption) {
  const std::string scene = smallScene().string();
  expectOneLineError(run({"info", scene, "--start", "1,2"}), "--start");
  expectOneLineError(run({"info", scene, "--goal", "1,2,nan"}), "--goal");
  expectOneLineError(run({"info", scene, "--start", "a,b,c"}), "--start");
  expectOneLineError(run({"info", scene, "--footprint", "0x0.4"}), "--footprint");
  expectOneLineError(run({"info", scene, "--footprint", "nofile.svg"}), "--footprint");
  expectOneLineError(run({"info", scene, "--wheel-radius", "-1"}), "--wheel-radius");
  expectOneLineError(run({"info", scene, "--half-axle", "abc"}), "--half-axle");
  expectOneLineError(run({"info", scene, "--max-wheel-speed", "inf"}), "--max-wheel-speed");
  expectOneLineError(run({"info", scene, "--threshold", "1.5"}), "--threshold");
  expectOneLineError(run({"info", scene, "--resolution", "0"}), "--resolution");
  expectOneLineError(run({"check", scene, "1", "nan", "0"}), "y");
  expectOneLineError(run({"check", scene, "1", "2"}), "yaw");
  expectOneLineError(run({"info", scene, "--bogus"}), "--bogus");
  expectOneLineError(run({"info"}), "scene");
  expectOneLineError(run({}), "subcommand");
  // A footprint file that is not a polygon file names that file.
  const fs::path fp = writeFile("fp.yaml", "footprint: [[0, 0], [1, 0]]\n");
  expectOneLineError(run({"info", scene, "--footprint", fp.string()}), fp.string() + ":1");
}

}  // namespace

// movingai --json writes file names through core/JsonWriter: quotes, backslashes and control
// characters (here a tab and 0x01 in the directory name) are escaped, so the JSON stays valid.
TEST(CliMovingAi, JsonEscapesControlCharacters) {
  const fs::path dir = tmpDir() / "odd\t\x01\"dir\\";
  fs::create_directories(dir);
  const fs::path map = dir / "small.map", scen = dir / "small.map.scen";
  fs::copy_file(smallMap(), map, fs::copy_options::overwrite_existing);
  // Bucket, map, width, height, start x y, goal x y, optimal length (octile: 5 + 1 diagonal).
  std::ofstream(scen) << "version 1\n0\tsmall.map\t6\t4\t0\t0\t5\t1\t" << 4 + std::sqrt(2.0)
                      << "\n";
  const fs::path json = tmpDir() / "movingai.json";
  const Result r = run({"movingai", map.string(), scen.string(), "--json", json.string(), "-q"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  std::ifstream in(json);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  for (char c : text) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 && c != '\n') << text;
  EXPECT_NE(text.find("odd\\t\\u0001\\\"dir\\\\/small.map\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"total_expansions\":"), std::string::npos) << text;
  // The whole document parses (Debian's python3, like the report tools).
  const std::string check =
      "/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1]));"
      " assert d[\"queries\"][0][\"line\"] == 2, d' " +
      quote(json.string());
  EXPECT_EQ(std::system(check.c_str()), 0) << text;
}
