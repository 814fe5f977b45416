#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "TempDir.h"
#include "TestData.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/scene/MovingAi.h"
#include "wmrnav/scene/SceneLoader.h"

namespace fs = std::filesystem;
using namespace wmrnav;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Independent reading of a .map: header dims and passable count from the raw text.
struct RawMap {
  int width = 0, height = 0;
  std::size_t passable = 0, dots = 0, ats = 0;
};

RawMap rawCount(const fs::path& p) {
  std::istringstream in(slurp(p));
  RawMap r;
  std::string line, key;
  std::getline(in, line);  // type
  for (int i = 0; i < 2; ++i) {
    std::getline(in, line);
    std::istringstream ls(line);
    int v = 0;
    ls >> key >> v;
    (key == "height" ? r.height : r.width) = v;
  }
  std::getline(in, line);  // map
  while (std::getline(in, line)) {
    for (char c : line) {
      if (c == '.' || c == 'G' || c == 'S') ++r.passable;
      if (c == '.') ++r.dots;
      if (c == '@') ++r.ats;
    }
  }
  return r;
}

std::size_t nonEmptyLines(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) ++n;
  }
  return n;
}

std::vector<fs::path> filesWithExt(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void expectParseError(const std::string& path, int line, const std::string& fragment = "") {
  try {
    (void)loadMovingAiMap(path);
    FAIL() << "no exception for " << path;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    if (line > 0) {
      EXPECT_EQ(e.position(), std::to_string(line)) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    if (!fragment.empty()) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

void expectScenError(const std::string& path, int line) {
  try {
    (void)loadMovingAiScenarios(path);
    FAIL() << "no exception for " << path;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.position(), std::to_string(line)) << e.what();
  }
}

}  // namespace

TEST(MovingAi, AllMapsLoadWithIndependentCounts) {
  for (const char* dir : {"movingai", "movingai_street"}) {
    WMRNAV_REQUIRE_DATA(dir);
    const auto maps = filesWithExt(test::dataDir() / dir, ".map");
    ASSERT_FALSE(maps.empty());
    for (const auto& m : maps) {
      SCOPED_TRACE(m.string());
      const RawMap raw = rawCount(m);
      const OccupancyGrid g = loadMovingAiMap(m.string());
      EXPECT_EQ(g.width(), raw.width);
      EXPECT_EQ(g.height(), raw.height);
      EXPECT_DOUBLE_EQ(g.resolution(), 1.0);
      EXPECT_EQ(g.origin(), Eigen::Vector2d(0.0, 0.0));
      EXPECT_EQ(g.count(CellState::Free), raw.passable);
      EXPECT_EQ(g.count(CellState::Occupied), g.cellCount() - raw.passable);
      EXPECT_EQ(g.count(CellState::Unknown), 0u);
    }
  }
}

TEST(MovingAi, StreetMapCountsMatchBenchMrTable) {
  WMRNAV_REQUIRE_DATA("movingai_street");
  struct Row {
    const char* file;
    int size;
    std::size_t dots, ats;
  };
  const Row rows[] = {{"Berlin_0_256.map", 256, 48147, 17389},
                      {"Denver_1_256.map", 256, 48145, 17391},
                      {"Boston_2_512.map", 512, 196653, 65491},
                      {"NewYork_1_512.map", 512, 196500, 65644},
                      {"Boston_1_1024.map", 1024, 794702, 253874}};
  for (const auto& r : rows) {
    SCOPED_TRACE(r.file);
    const auto p = test::dataDir() / "movingai_street" / r.file;
    const RawMap raw = rawCount(p);
    EXPECT_EQ(raw.dots, r.dots);
    EXPECT_EQ(raw.ats, r.ats);
    const OccupancyGrid g = loadMovingAiMap(p.string());
    EXPECT_EQ(g.width(), r.size);
    EXPECT_EQ(g.height(), r.size);
    EXPECT_EQ(g.count(CellState::Free), r.dots);
    EXPECT_EQ(g.count(CellState::Occupied), r.ats);
  }
}

TEST(MovingAi, RowsAreNotFlipped) {
  WMRNAV_REQUIRE_DATA("movingai_street/Berlin_0_256.map");
  const auto p = test::dataDir() / "movingai_street/Berlin_0_256.map";
  std::istringstream in(slurp(p));
  std::vector<std::string> rows;
  std::string line;
  for (int i = 0; i < 4; ++i) std::getline(in, line);
  while (std::getline(in, line)) rows.push_back(line);
  const OccupancyGrid g = loadMovingAiMap(p.string());
  for (int cy : {0, 1, 100, 255})
    for (int cx : {0, 7, 128, 255})
      EXPECT_EQ(g.at(cx, cy) == CellState::Free, rows[cy][cx] == '.') << cx << "," << cy;
}

TEST(MovingAi, AllScenariosParseWithLineCounts) {
  const std::map<std::string, std::size_t> streetProblems = {{"Berlin_0_256.map.scen", 930},
                                                             {"Denver_1_256.map.scen", 830},
                                                             {"Boston_2_512.map.scen", 1850},
                                                             {"NewYork_1_512.map.scen", 1820},
                                                             {"Boston_1_1024.map.scen", 3720}};
  for (const char* dir : {"movingai", "movingai_street"}) {
    WMRNAV_REQUIRE_DATA(dir);
    const auto scens = filesWithExt(test::dataDir() / dir, ".scen");
    ASSERT_FALSE(scens.empty());
    for (const auto& s : scens) {
      SCOPED_TRACE(s.string());
      const auto qs = loadMovingAiScenarios(s.string());
      EXPECT_EQ(qs.size(), nonEmptyLines(s) - 1);
      ASSERT_FALSE(qs.empty());
      EXPECT_EQ(qs.front().line, 2);
      for (std::size_t i = 1; i < qs.size(); ++i) EXPECT_GT(qs[i].line, qs[i - 1].line);
      if (std::string(dir) == "movingai_street") {
        EXPECT_EQ(qs.size(), streetProblems.at(s.filename().string()));
      }
      // The map named on each line exists next to the .scen and matches the stated size.
      const auto mapPath = s.parent_path() / fs::path(qs.front().map).filename();
      if (fs::exists(mapPath)) {
        const RawMap raw = rawCount(mapPath);
        EXPECT_EQ(qs.front().mapWidth, raw.width);
        EXPECT_EQ(qs.front().mapHeight, raw.height);
      }
    }
  }
}

TEST(MovingAi, ScenarioFieldsMatchRawLine) {
  WMRNAV_REQUIRE_DATA("movingai/8room_000.map.scen");
  const auto qs = loadMovingAiScenarios((test::dataDir() / "movingai/8room_000.map.scen").string());
  ASSERT_GE(qs.size(), 2u);
  // "0\t8room_000.map\t512\t512\t151\t309\t150\t310\t1.41421356"
  const auto& q = qs[1];
  EXPECT_EQ(q.line, 3);
  EXPECT_EQ(q.bucket, 0);
  EXPECT_EQ(q.map, "8room_000.map");
  EXPECT_EQ(q.mapWidth, 512);
  EXPECT_EQ(q.mapHeight, 512);
  EXPECT_EQ(q.startX, 151);
  EXPECT_EQ(q.startY, 309);
  EXPECT_EQ(q.goalX, 150);
  EXPECT_EQ(q.goalY, 310);
  EXPECT_DOUBLE_EQ(q.optimalLength, 1.41421356);
}

TEST(MovingAi, LoadSceneGivesPointRobotOnGridBounds) {
  WMRNAV_REQUIRE_DATA("movingai/arena.map");
  const Scene s = loadScene((test::dataDir() / "movingai/arena.map").string());
  ASSERT_TRUE(s.hasGrid());
  EXPECT_TRUE(s.robot.isPoint());
  EXPECT_EQ(s.name, "arena");
  EXPECT_DOUBLE_EQ(s.bounds.xmin, 0.0);
  EXPECT_DOUBLE_EQ(s.bounds.xmax, s.grid->width());
  EXPECT_DOUBLE_EQ(s.bounds.ymax, s.grid->height());
  EXPECT_EQ(s.invalidReason(), "");
}

TEST(MovingAi, CrlfAndMissingFinalNewlineAccepted) {
  test::TempDir tmp;
  const auto p = tmp.write("crlf.map", "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@G\r\nS.T");
  const OccupancyGrid g = loadMovingAiMap(p);
  ASSERT_EQ(g.width(), 3);
  ASSERT_EQ(g.height(), 2);
  EXPECT_EQ(g.at(0, 0), CellState::Free);
  EXPECT_EQ(g.at(1, 0), CellState::Occupied);
  EXPECT_EQ(g.at(2, 0), CellState::Free);
  EXPECT_EQ(g.at(0, 1), CellState::Free);
  EXPECT_EQ(g.at(1, 1), CellState::Free);
  EXPECT_EQ(g.at(2, 1), CellState::Occupied);
  const auto s = tmp.write("crlf.scen", "version 1\r\n0\tcrlf.map\t3\t2\t0\t0\t1\t1\t1.414");
  const auto qs = loadMovingAiScenarios(s);
  ASSERT_EQ(qs.size(), 1u);
  EXPECT_EQ(qs[0].goalY, 1);
  EXPECT_DOUBLE_EQ(qs[0].optimalLength, 1.414);
}

TEST(MovingAi, BadMapsGiveParseErrorWithLine) {
  test::TempDir tmp;
  expectParseError(tmp.write("a.map", "type hex\nheight 1\nwidth 1\nmap\n.\n"), 1, "octile");
  expectParseError(tmp.write("b.map", "tpye octile\nheight 1\nwidth 1\nmap\n.\n"), 1);
  expectParseError(tmp.write("c.map", "type octile\nheight x1\nwidth 1\nmap\n.\n"), 2, "height");
  expectParseError(tmp.write("d.map", "type octile\nheight 1\nwidth -3\nmap\n.\n"), 3, "width");
  expectParseError(tmp.write("e.map", "type octile\nheight 1\nwidth 1\nmop\n.\n"), 4, "map");
  // Wrong row length on the 2nd map row = file line 6.
  expectParseError(tmp.write("f.map", "type octile\nheight 3\nwidth 3\nmap\n...\n..\n...\n"), 6,
                   "row 1");
  // Too few rows: the missing row would be line 7.
  expectParseError(tmp.write("g.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n"), 7);
  // Too many rows.
  expectParseError(tmp.write("h.map", "type octile\nheight 1\nwidth 2\nmap\n..\n@@\n"), 6);
  // Truncated header and empty file.
  expectParseError(tmp.write("i.map", "type octile\nheight 4\n"), 0, "truncated");
  expectParseError(tmp.write("j.map", ""), 0, "empty");
  // Garbled: binary junk.
  expectParseError(tmp.write("k.map", std::string("\x89PNG\r\n\x1a\n\0\0", 10)), 1);
  expectParseError((tmp.path() / "missing.map").string(), 0, "cannot open");
  // A garbled header must not make the loader allocate a terabyte grid.
  expectParseError(tmp.write("l.map", "type octile\nheight 1000000\nwidth 1000000\nmap\n..\n"), 4,
                   "promises");
}

TEST(MovingAi, BadScenariosGiveParseErrorWithLine) {
  test::TempDir tmp;
  const std::string good = "0\tm.map\t4\t4\t0\t0\t3\t3\t4.24\n";
  expectScenError(tmp.write("a.scen", "version 2\n" + good), 1);
  expectScenError(tmp.write("b.scen", "verison 1\n" + good), 1);
  expectScenError(tmp.write("c.scen", "version 1\n" + good + "0\tm.map\t4\t4\t0\t0\t3\n"), 3);
  expectScenError(tmp.write("d.scen", "version 1\n" + good + "\n0\tm.map\t4\t4\tx\t0\t3\t3\t1\n"),
                  4);
  expectScenError(tmp.write("e.scen", "version 1\n0\tm.map\t4\t4\t0\t0\t3\t3\tnan\n"), 2);
  expectScenError(tmp.write("f.scen", "version 1\n0\tm.map\t4\t4\t0\t0\t3\t9\t1\n"), 2);
  expectScenError(tmp.write("g.scen", "version 1\n0\tm.map\t4\t4\t0\t0\t3\t3\t1\t7\n"), 2);
}
