// Issue 15's findings, one regression test each, named after the finding. Exit codes: 0 ok,
// 1 no solution / goal not reached, 2 bad input — always one line on stderr for an error.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "../scene/PngWriter.h"
#include "CliRun.h"
#include "TestData.h"
#include "wmrnav/bench/BenchmarkConfig.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/FuzzyliteEngine.h"
#include "wmrnav/control/Gains.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/geometry/BSpline.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/scene/SvgLoader.h"

namespace {

using namespace wmrnav;
using namespace wmrnav::test;
namespace fs = std::filesystem;

// A 0.6 m gap between two blocks: the 0.5 x 0.4 robot fits, with a 0.15 m margin it does not
// (0.7 m wide), with 0.075 m it does (0.55 m).
const char* kCorridor = R"(name: corridor
bounds: [0.0, 0.0, 10.0, 4.0]
obstacles:
  - {rectangle: {center: [5.0, 0.85], size: [4.0, 1.7]}}
  - {rectangle: {center: [5.0, 3.15], size: [4.0, 1.7]}}
robot:
  footprint: {rectangle: [0.5, 0.4]}
  wheel_radius: 0.05
  half_axle: 0.2
  max_wheel_speed: 20.0
start: [1.0, 2.0, 0.0]
goal: [9.0, 2.0, 0.0]
)";

std::string sceneWithBounds(const std::string& bounds) {
  return "name: b\nbounds: " + bounds +
         "\nrobot:\n  footprint: {rectangle: [0.5, 0.4]}\nstart: [1, 1, 0]\ngoal: [3, 3, 0]\n";
}

void expectOneLineError(const CliResult& r, const std::string& fragment) {
  EXPECT_FALSE(r.timedOut);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("bad numeric conversion"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("bad conversion"), std::string::npos) << r.err;
}

double jsonNumber(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

// ---- crashes and hangs ---------------------------------------------------------------------

TEST(SmoothingHangWith1e200Bounds, SceneIsRefusedWithTheLimit) {
  WMRNAV_REQUIRE_CLI();
  const auto s = writeText("huge.yaml", sceneWithBounds("[0, 0, 1e200, 1e200]"));
  const auto r = runCli({"plan", s.string(), "--planner", "geometric::RRTConnect", "--smooth",
                         "bspline", "--time", "1"},
                        30);
  expectOneLineError(r, "above the limit");
}

TEST(SmoothingHangWith1e200Bounds, ArcLengthOfAnOverflowingSplineReturns) {
  // Control points near 1e308: lengths overflow to inf; adaptiveLength used to recurse to depth
  // 24 on every span (> 60 s). Now it stops at once.
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<BSpline::Point> cp = {
      {-1e308, 0}, {1e308, 0}, {-1e308, 1e308}, {1e308, -1e308}, {0, 1e308}};
  try {
    const BSpline b(3, cp);
    (void)b.arcLengthAt(0.5 * (b.tMin() + b.tMax()));
  } catch (const Error&) {
    // refusing such a spline is fine too
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(FootprintPaddingOverflowSigsegv, PlanTrackAndBenchRefuseHugeFootprintsAndMargins) {
  // Was SIGSEGV (signed overflow of the configuration-space padding), or an 8 TB allocation.
  WMRNAV_REQUIRE_CLI();
  const std::string scene = projectFile("maps/default.yaml");
  expectOneLineError(runCli({"plan", scene, "--footprint", "1e9x1e9", "--time", "1"}),
                     "--footprint");
  expectOneLineError(runCli({"plan", scene, "--margin", "1e10", "--time", "1"}), "--margin");
  expectOneLineError(runCli({"track", scene, "--footprint", "1e9x1e9", "--time", "1"}),
                     "--footprint");
  expectOneLineError(runCli({"track", scene, "--margin", "1e10", "--time", "1"}), "--margin");
  const auto big = writeText("bigfp.yaml",
                             "name: b\nbounds: [0, 0, 20, 15]\nrobot:\n  footprint: {rectangle: "
                             "[1e9, 1e9]}\nstart: [1, 1, 0]\ngoal: [3, 3, 0]\n");
  expectOneLineError(runCli({"plan", big.string(), "--time", "1"}), "coordinate limit");
  expectOneLineError(runCli({"track", big.string(), "--time", "1"}), "coordinate limit");
  const auto cfg = writeText(
      "bigfp-bench.yaml",
      "planner_configs:\n  A: {type: wmrnav::AStar}\nscenes:\n  - file: " + big.string() + "\n");
  expectOneLineError(
      runCli({"bench", cfg.string(), "--out", (scratch() / "bigfp-out").string(), "--quiet"}),
      "coordinate limit");
  // Large but within the limits: 1e5 m footprint on a 3e5 m map is refused by the cell ceiling
  // (or planned), never an 8 TB allocation.
  const auto huge = writeText("hugefp.yaml",
                              "name: h\nbounds: [0, 0, 3e5, 3e5]\nrobot:\n  footprint: {rectangle: "
                              "[1e5, 1e5]}\nstart: [1e5, 1e5, 0]\ngoal: [2e5, 2e5, 0]\n");
  const auto r = runCli({"plan", huge.string(), "--time", "2"}, 60);
  EXPECT_FALSE(r.timedOut);
  EXPECT_TRUE(r.code == 0 || r.code == 1 || r.code == 2) << r.code << r.err;
  EXPECT_LE(r.errLines(), 1) << r.err;
}

TEST(SimulationStepCountOverflow, RateTimesTimeoutAboveTheCeilingIsRefused) {
  RobotDescription robot;
  auto controller = makeController("pure_pursuit", robot);
  const ReferencePath path({Pose2(0, 0, 0), Pose2(1, 0, 0), Pose2(2, 0, 0)});
  for (const auto& [rate, timeout] : {std::pair{1e9, 120.0}, {1e7, 100.0}, {1e12, 1.0}}) {
    SimOptions o;
    o.rate = rate;
    o.timeout = timeout;
    EXPECT_THROW((void)simulateTrace(path, *controller, o), InvalidArgument) << rate;
  }
}

TEST(SimulationStepCountOverflow, TrackRate1e9IsOneLineExit2) {
  WMRNAV_REQUIRE_CLI();
  expectOneLineError(runCli({"track", projectFile("maps/default.yaml"), "--rate", "1e9"}, 30),
                     "--rate");
  expectOneLineError(
      runCli({"track", projectFile("maps/default.yaml"), "--rate", "1e4", "--timeout", "1e4"}, 30),
      "1e7 simulation steps");
}

TEST(TuneThreadsNotCapped, HundredThousandThreadsRefused) {
  WMRNAV_REQUIRE_CLI();
  const auto out = scratch() / "g.yaml";
  expectOneLineError(runCli({"tune", "--threads", "100000", "--out", out.string()}, 30), "1024");
  EXPECT_FALSE(fs::exists(out));
}

TEST(FifoBlocksLoaders, InfoOnAFifoFailsAtOnce) {
  WMRNAV_REQUIRE_CLI();
  const fs::path fifo = scratch() / "x.map";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectOneLineError(runCli({"info", fifo.string()}, 20), "not a regular file");
  EXPECT_THROW((void)loadScene(fifo.string()), ParseError);
  EXPECT_THROW((void)Gains::fromYamlFile(fifo.string()), ParseError);
}

TEST(LatticeBuildingOutsideTimeLimit, KilometreSceneHonoursTimeAndTinyCellsHitTheCeiling) {
  // A 1 km square scene with a 1 cm robot took 173 s and 16 GB before any limit applied.
  WMRNAV_REQUIRE_CLI();
  const auto s = writeText("km.yaml",
                           "name: km\nbounds: [0, 0, 1000, 1000]\nobstacles:\n"
                           "  - {rectangle: {center: [500, 500], size: [10, 900]}}\n"
                           "robot:\n  footprint: {rectangle: [0.01, 0.01]}\n"
                           "start: [1, 1, 0]\ngoal: [999, 999, 0]\n");
  const auto json = scratch() / "km.json";
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = runCli({"plan", s.string(), "--time", "0.3", "--json", json.string()}, 60);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
  ASSERT_FALSE(r.timedOut);
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_LE(jsonNumber(readText(json), "time_s"), 0.3 + 0.15) << r.out;
  expectOneLineError(
      runCli({"plan", s.string(), "--time", "0.3", "--lattice-resolution", "0.0001"}, 60),
      "exceed the ceiling of 2^26 cells");
}

TEST(TrackTimeMarginAttemptsTakeFullTime, AttemptsShareTheTimeLimit) {
  WMRNAV_REQUIRE_CLI();
  // RRTConnect finds nothing with a 0.3 m margin and runs to the limit; before, each of the five
  // halved margins got the full --time (0.5 s -> 2.5 s).
  const auto s = writeText("corridor.yaml", kCorridor);
  const auto json = scratch() / "share.json";
  const auto r = runCli({"plan", s.string(), "--planner", "geometric::RRTConnect", "--margin",
                         "0.3", "--time", "0.5", "--seed", "7", "--json", json.string()},
                        60);
  ASSERT_FALSE(r.timedOut);
  const std::string j = readText(json);
  ASSERT_FALSE(j.empty()) << r.out << r.err;
  EXPECT_LE(jsonNumber(j, "time_s"), 0.5 + 0.15) << j.substr(0, 400);
}

TEST(MarginFallBackIsReported, PlanPrintsAndRecordsTheMarginUsed) {
  WMRNAV_REQUIRE_CLI();
  const auto s = writeText("corridor.yaml", kCorridor);
  const auto json = scratch() / "fallback.json";
  const auto r = runCli({"plan", s.string(), "--margin", "0.15", "--json", json.string()}, 60);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("FALL-BACK from 0.150 m"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("safety margin instead of 0.150 m"), std::string::npos) << r.err;
  const std::string j = readText(json);
  // 0.15 m cannot fit the 0.6 m gap; a halved margin does (0.075 or 0.0375 m on the lattice).
  EXPECT_LT(jsonNumber(j, "margin_used"), 0.1);
  EXPECT_GT(jsonNumber(j, "margin_used"), 0.0);
  EXPECT_DOUBLE_EQ(jsonNumber(j, "margin_asked"), 0.15);
  EXPECT_NE(j.find("\"margin_relaxed\": true"), std::string::npos);
}

TEST(MarginFallBackIsReported, TrackAcceptsMargin) {
  WMRNAV_REQUIRE_CLI();
  const auto s = writeText("corridor.yaml", kCorridor);
  const auto json = scratch() / "track.json";
  const auto r = runCli({"track", s.string(), "--margin", "0.15", "--time", "5", "--timeout", "60",
                         "--json", json.string()},
                        90);
  ASSERT_FALSE(r.timedOut);
  EXPECT_NE(r.out.find(" m used (FALL-BACK from 0.150 m"), std::string::npos) << r.out << r.err;
  EXPECT_LT(jsonNumber(readText(json), "margin_used"), 0.1);
}

// ---- wrong accepts -------------------------------------------------------------------------

std::string benchConfig(const std::string& extra, const std::string& sceneExtra = "") {
  return "planner_configs:\n  A: {type: wmrnav::AStar}\n" + extra +
         "scenes:\n  - file: " + projectFile("maps/default.yaml") + "\n" + sceneExtra;
}

void expectBenchError(const std::string& yaml, const std::string& fragment) {
  const auto f = writeText("bench.yaml", yaml);
  try {
    (void)loadBenchmarkConfig(f.string());
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
}

TEST(BenchConfigCasts, RunsSeedAndLinesMustBeIntegersInRange) {
  expectBenchError(benchConfig("runs: 1e308\n"), "runs: 1e308 is out of range");
  expectBenchError(benchConfig("runs: 4294967297\n"), "out of range");
  expectBenchError(benchConfig("runs: 2.5\n"), "runs: expected a positive integer, got '2.5'");
  expectBenchError(benchConfig("seed: 1e308\n"), "seed: 1e308 is out of range");
  expectBenchError(benchConfig("time_limit: 1e300\n"), "time_limit");
  expectBenchError(benchConfig("[a, b]: 1\n"), "plain name");
  const auto ok = writeText("ok.yaml", benchConfig("runs: 3\nseed: 4294967295\n"));
  const auto c = loadBenchmarkConfig(ok.string());
  EXPECT_EQ(c.runs, 3U);
  EXPECT_EQ(c.seed, 4294967295UL);
}

// Found by fuzz_bench (session 5 campaign): a scene file name longer than the OS allows made
// std::filesystem::exists throw filesystem_error ("File name too long") out of the loader; it is
// an input error naming the file and field, and a scene or map loader says "not found" likewise.
TEST(FileNameTooLong, BenchSceneAndMapLoadersGiveAParseError) {
  const std::string huge = "/tmp/" + std::string(5000, 'K') + ".yaml";
  expectBenchError(
      "planner_configs:\n  A: {type: wmrnav::AStar}\nscenes:\n  - file: \"" + huge + "\"\n",
      "no such file");
  EXPECT_THROW((void)loadScene(huge), ParseError);
  const auto scene = writeText("long_map.yaml", "name: s\nbounds: [0, 0, 10, 10]\nmap: \"" +
                                                    std::string(5000, 'M') + ".pgm\"\n");
  EXPECT_THROW((void)loadScene(scene.string()), Error);
}

TEST(BenchConfigCasts, MovingAiLinesMustBeIntegers) {
  WMRNAV_REQUIRE_DATA("movingai");
  // Needs a grid scene: any MovingAI map with its scenario file from the shared data.
  fs::path map, scen;
  for (const auto& e : fs::recursive_directory_iterator(dataDir() / "movingai"))
    if (e.path().extension() == ".scen") {
      scen = e.path();
      map = e.path().parent_path() / e.path().stem();
      if (fs::exists(map)) break;
    }
  if (!fs::exists(map)) GTEST_SKIP() << "no .map/.map.scen pair under " << dataDir() / "movingai";
  const std::string yaml =
      "planner_configs:\n  A: {type: wmrnav::AStar}\nscenes:\n  - file: " + map.string() +
      "\n    movingai_scenarios: {file: " + scen.string() + ", lines: [2.7]}\n";
  expectBenchError(yaml, "integer, got '2.7'");
}

TEST(LatticeResolutionPassedThroughToString, TinyValueRefusedExactValueKept) {
  WMRNAV_REQUIRE_CLI();
  const std::string scene = projectFile("maps/default.yaml");
  expectOneLineError(runCli({"plan", scene, "--lattice-resolution", "0.0000004"}),
                     "[0.0001, 1000] m (or 0 = automatic), got '0.0000004'");
  const auto json = scratch() / "res.json";
  const auto r = runCli({"plan", scene, "--lattice-resolution", "0.0123456789", "--time", "5",
                         "--json", json.string()},
                        60);
  ASSERT_FALSE(r.timedOut);
  EXPECT_DOUBLE_EQ(jsonNumber(readText(json), "lattice_resolution"), 0.0123456789)
      << readText(json).substr(0, 600);
}

TEST(InfiniteBoundsAccepted, HugeBoundsAreRefused) {
  WMRNAV_REQUIRE_CLI();
  const auto s = writeText("inf.yaml", sceneWithBounds("[-1e308, -1e308, 1e308, 1e308]"));
  expectOneLineError(runCli({"info", s.string()}), "bounds");
  EXPECT_THROW((void)loadScene(s.string()), ParseError);
}

TEST(GainsDuplicateKeyAccepted, SecondOccurrenceIsAnError) {
  try {
    (void)Gains::fromYamlString("K_d: 1\nK_theta: 2\nK_d: 3\n", "g.yaml");
    FAIL() << "duplicate accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "g.yaml:3: duplicate key 'K_d'");
  }
}

TEST(PngBadCrcAccepted, CorruptChunkIsRefused) {
  std::string png = encodePng(4, 4, 8, 0, std::vector<std::uint16_t>(16, 255));
  const auto good = writeText("good.png", png);
  EXPECT_NO_THROW((void)loadScene(good.string()));
  png[png.size() - 20] ^= 0x40;  // inside the IDAT chunk: its CRC no longer matches
  const auto bad = writeText("bad.png", png);
  try {
    (void)loadScene(bad.string());
    FAIL() << "bad CRC accepted";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("bad CRC"), std::string::npos) << e.what();
  }
}

// fuzz_png (session 5 campaign): an 84-byte PGM (P5) named .png claimed 604307 x 255 pixels;
// stb allocated and filled the whole raster (0.5 GB, 13 s under ASan) before finding the file
// short. Refused from its header now (regression seed:
// tests/fuzz/corpus/png/forged-pnm-header-604307x255); a genuine small non-PNG image still loads.
TEST(FuzzPngForgedPnmHeaderAmplification, TinyFileClaimingAHugeImageIsRefused) {
  const auto bad = writeText("forged.png", "P5\n604307\n255\n" + std::string(70, '\xcd'));
  try {
    (void)loadScene(bad.string());
    FAIL() << "forged header accepted";
  } catch (const ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("forged.png"), std::string::npos) << what;
    EXPECT_NE(what.find("604307 x 255"), std::string::npos) << what;
    EXPECT_NE(what.find("forged header"), std::string::npos) << what;
  }
  const auto ok = writeText("small.png", "P5\n4 3\n255\n" + std::string(12, '\xff'));
  EXPECT_NO_THROW((void)loadScene(ok.string()));
}

// Session 6 fuzz finding (fuzz_png slow unit): a raw PGM shorter than its raster, but within the
// generic pixels-per-byte ratio (55,847 bytes claiming 604307 x 255 pixels), was decoded: 154 M
// pixels allocated and filled. Raw PNM holds a byte per pixel, so it is refused from the header.
TEST(FuzzPngTruncatedRawPnm, ShortRasterIsRefusedBeforeDecoding) {
  const auto bad = writeText("short.png", "P5\n604307\n255\n255\n" + std::string(55800, '\xcd'));
  try {
    (void)loadScene(bad.string());
    FAIL() << "truncated raw PGM accepted";
  } catch (const ParseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("short.png"), std::string::npos) << what;
    EXPECT_NE(what.find("604307 x 255"), std::string::npos) << what;
    EXPECT_NE(what.find("above 1 pixels a byte"), std::string::npos) << what;
  }
  // A complete raw PGM of the same shape's first rows still loads.
  const auto ok = writeText("full.png", "P5\n64 8\n255\n" + std::string(64 * 8, '\xff'));
  EXPECT_NO_THROW((void)loadScene(ok.string()));
}

TEST(OutputsOverwriteInputs, PlanJsonOntoTheScene) {
  WMRNAV_REQUIRE_CLI();
  const auto s = writeText("s.yaml", kCorridor);
  expectOneLineError(runCli({"plan", s.string(), "--json", s.string()}), "is an input file");
  EXPECT_EQ(readText(s), kCorridor);
}

TEST(OutputsOverwriteInputs, RenderPngOntoTheScene) {
  WMRNAV_REQUIRE_CLI();
  const auto s = writeText("r.yaml", kCorridor);
  expectOneLineError(runCli({"render", s.string(), "--png", s.string()}), "is an input file");
  EXPECT_EQ(readText(s), kCorridor);
}

TEST(OutputsOverwriteInputs, MovingAiJsonOntoTheMap) {
  WMRNAV_REQUIRE_CLI();
  const std::string map = "type octile\nheight 2\nwidth 3\nmap\n...\n...\n";
  const auto m = writeText("m.map", map);
  const auto sc = writeText("m.map.scen", "version 1\n0\tm.map\t3\t2\t0\t0\t2\t0\t2\n");
  expectOneLineError(runCli({"movingai", m.string(), sc.string(), "--json", m.string()}),
                     "is an input file");
  EXPECT_EQ(readText(m), map);
}

TEST(OutputsOverwriteInputs, TuneOutOntoTheConfig) {
  WMRNAV_REQUIRE_CLI();
  const std::string text = readText(projectFile("config/tuning/default.yaml"));
  const auto c = writeText("tune.yaml", text);
  expectOneLineError(runCli({"tune", "--config", c.string(), "--out", c.string()}),
                     "is an input file");
  EXPECT_EQ(readText(c), text);
}

TEST(OutputsOverwriteInputs, TuneEvalCsvKeptWhenARunFails) {
  WMRNAV_REQUIRE_CLI();
  const auto csv = writeText("rows.csv", "label,controller\nold,row\n");
  // The gains file is bad: the run fails after the CSV was named; the old rows stay.
  const auto g = writeText("bad_gains.yaml", "K_d: -1\n");
  const auto r = runCli({"tune-eval", "--gains", g.string(), "--csv", csv.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(readText(csv), "label,controller\nold,row\n");
  for (const auto& e : fs::directory_iterator(scratch()))
    EXPECT_EQ(e.path().string().find("rows.csv.tmp"), std::string::npos) << e.path();
}

TEST(OutputsOverwriteInputs, BenchReportOntoAFileFailsBeforeTheSweep) {
  WMRNAV_REQUIRE_CLI();
  const auto report = writeText("report.txt", "x");
  const auto out = scratch() / "bench-out";
  const auto cfg = writeText("b.yaml", benchConfig("runs: 1\ntime_limit: 1\n"));
  const auto t0 = std::chrono::steady_clock::now();
  expectOneLineError(runCli({"bench", cfg.string(), "--out", out.string(), "--report",
                             report.string(), "--quiet"}),
                     "is not a folder");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
  EXPECT_FALSE(fs::exists(out));
}

// ---- unclear errors ------------------------------------------------------------------------

TEST(UnclearErrors, SvgCoordinateOverflowNamesFileAndVertex) {
  const auto f = writeText("big.svg",
                           "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\">\n"
                           "<path d=\"M0 0 L1e308 0 L1e308 1e308 z\"/>\n</svg>\n");
  try {
    (void)loadSvgObstacles(f.string());
    FAIL() << "accepted";
  } catch (const Error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(f.string()), std::string::npos) << w;
    EXPECT_NE(w.find("coordinate limit"), std::string::npos) << w;
  }
}

TEST(UnclearErrors, HugeFootprintAndMarginAreOneLine) {
  WMRNAV_REQUIRE_CLI();
  const std::string scene = projectFile("maps/default.yaml");
  expectOneLineError(runCli({"plan", scene, "--footprint", "1e308x1e308"}), "--footprint");
  expectOneLineError(runCli({"plan", scene, "--footprint", "1e3x1e3"}), "larger than the scene");
  expectOneLineError(runCli({"plan", scene, "--margin", "1e100"}), "--margin");
  expectOneLineError(runCli({"plan", scene, "--margin", "nan"}), "finite number");
  expectOneLineError(runCli({"track", scene, "--margin", "inf"}), "finite number");
}

TEST(UnclearErrors, YamlListWhereANumberOrKeyIsExpected) {
  for (const char* y : {"K_d: [1, 2]\n", "[K_d]: 1\n"}) {
    try {
      (void)Gains::fromYamlString(y, "g.yaml");
      ADD_FAILURE() << y;
    } catch (const ParseError& e) {
      const std::string w = e.what();
      EXPECT_EQ(w.rfind("g.yaml:1: ", 0), 0U) << w;
      EXPECT_EQ(w.find("bad conversion"), std::string::npos) << w;
    }
  }
}

TEST(UnclearErrors, FuzzyliteMessageIsOneLine) {
  const std::string fll =
      "Engine: e\nInputVariable: a\n  enabled: true\n  range: 0.000 abc\n"
      "OutputVariable: b\n  range: 0 1\n";
  try {
    (void)FuzzyliteEngine::fromFllString(fll, "bad.fll");
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    EXPECT_EQ(w.find("{at "), std::string::npos) << w;
    EXPECT_EQ(w.rfind("bad.fll", 0), 0U) << w;
  }
}

TEST(StartGoalInObstacleOrOutside, OneLineExit2NamingPoseAndWhy) {
  WMRNAV_REQUIRE_CLI();
  const std::string scene = projectFile("maps/default.yaml");
  for (const char* planner : {"astar", "geometric::RRTConnect"}) {
    expectOneLineError(runCli({"plan", scene, "--planner", planner, "--start", "6,4.75,0"}),
                       "start (6, 4.75, 0)");
    const auto r = runCli({"plan", scene, "--planner", planner, "--start", "6,4.75,0"});
    EXPECT_NE(r.err.find("the footprint there overlaps obstacle 0"), std::string::npos) << r.err;
    expectOneLineError(runCli({"plan", scene, "--planner", planner, "--goal", "100,1,0"}),
                       "is outside the map bounds [0, 20] x [0, 15] m");
  }
  expectOneLineError(runCli({"track", scene, "--goal", "10,12,0"}), "overlaps obstacle 1");
}

// ---- faults --------------------------------------------------------------------------------

TEST(Faults, MapImageDisappearsBetweenLoadAndUse) {
  const auto png =
      writeText("gone.png", encodePng(8, 8, 8, 0, std::vector<std::uint16_t>(64, 255)));
  const auto yaml = writeText("gone.yaml",
                              "image: gone.png\nresolution: 0.5\norigin: [0, 0, 0]\n"
                              "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
  const Scene s = loadScene(yaml.string());
  fs::remove(png);  // the scene holds its grid: nothing reads the file again
  const CollisionWorld w(s);
  EXPECT_FALSE(w.inCollision(Pose2(2, 2, 0)));
  EXPECT_THROW((void)loadScene(yaml.string()), ParseError);  // a reload names the missing file
}

TEST(Faults, DiskFullWhileWritingLeavesNoPartialFile) {
  // RLIMIT_FSIZE makes write() fail with EFBIG as a full disk would (ENOSPC), in a child.
  const fs::path target = scratch() / "report.json";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    int code = 0;
    try {
      AtomicOutputFile f(target.string());
      for (int i = 0; i < 100000; ++i) f.stream() << "0123456789";
      f.commit();
      code = 3;  // commit must fail
    } catch (const Error& e) {
      code = std::string(e.what()).find("error writing") != std::string::npos ? 0 : 4;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_FALSE(fs::exists(target));
  for (const auto& e : fs::directory_iterator(scratch()))
    EXPECT_EQ(e.path().filename().string().find("report.json"), std::string::npos) << e.path();
}

TEST(Faults, UncommittedOutputKeepsTheOldFile) {
  const auto f = writeText("keep.csv", "old\n");
  {
    AtomicOutputFile out(f.string());
    out.stream() << "new, half written";
  }  // destroyed without commit (an exception on the way)
  EXPECT_EQ(readText(f), "old\n");
}

}  // namespace
