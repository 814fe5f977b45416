// MovingAI conformance: CellLatticeSearch (8-connected, sqrt(2) diagonals, no corner cutting) must
// find the stored optimal length of EVERY scenario line of every map in <data>/movingai/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "TestData.h"
#include "wmrnav/grid/GridBitmap.h"
#include "wmrnav/planning/CellLatticeSearch.h"
#include "wmrnav/scene/MovingAi.h"

using namespace wmrnav;
namespace fs = std::filesystem;

namespace {

// The map files, found at test-registration time so each map is its own ctest entry (parallel).
std::vector<std::string> mapNames() {
  std::vector<std::string> names;
  const fs::path dir = test::dataDir() / "movingai";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".map" && fs::exists(e.path().string() + ".scen"))
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  if (names.empty()) names.push_back("none");  // one (skipped) instance when data is absent
  return names;
}

class MovingAiConformance : public ::testing::TestWithParam<std::string> {};

void runMap(const std::string& name, GridHeuristic heuristic) {
  const fs::path map = test::dataDir() / "movingai" / (name + ".map");
  const OccupancyGrid grid = loadMovingAiMap(map.string());
  const auto queries = loadMovingAiScenarios(map.string() + ".scen");
  ASSERT_FALSE(queries.empty());
  CellLatticeSearch astar(grid.width(), grid.height(), blockedBitmap(grid));
  SearchParams p;
  p.heuristic = heuristic;
  int bad = 0;
  for (const auto& q : queries) {
    ASSERT_EQ(q.mapWidth, grid.width()) << "line " << q.line;
    ASSERT_EQ(q.mapHeight, grid.height()) << "line " << q.line;
    const auto r = astar.search({q.startX, q.startY}, {q.goalX, q.goalY}, p);
    ASSERT_EQ(r.status, SearchStatus::Found) << name << " line " << q.line;
    // Gen-2011 files print ~6 significant digits: compare relatively.
    const double tol = 1e-4 * std::max(1.0, q.optimalLength);
    if (std::abs(r.cost - q.optimalLength) > tol) {
      if (++bad <= 10)
        ADD_FAILURE() << name << " line " << q.line << ": found " << r.cost << ", optimal "
                      << q.optimalLength;
    }
    ASSERT_EQ(r.path.front(), (GridCell{q.startX, q.startY}));
    ASSERT_EQ(r.path.back(), (GridCell{q.goalX, q.goalY}));
  }
  EXPECT_EQ(bad, 0) << name << ": " << bad << " of " << queries.size() << " lines differ";
}

}  // namespace

TEST_P(MovingAiConformance, EveryScenarioLineIsOptimal) {
  WMRNAV_REQUIRE_DATA("movingai/" + GetParam() + ".map");
  runMap(GetParam(), GridHeuristic::Octile);
}

INSTANTIATE_TEST_SUITE_P(Maps, MovingAiConformance, ::testing::ValuesIn(mapNames()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });
