// Any-angle (Lazy Theta*) cell-lattice search: never costlier than the 8-connected optimum, every
// segment a true line of sight (brute-force sampling, independent of the hooks), costs consistent.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "RandomGrid.h"
#include "wmrnav/planning/AnyAngleCellSearch.h"

using namespace wmrnav;

namespace {

using test::Grid;
using test::randomFree;
using test::randomGrid;

// Distance from point (px, py) to the closed square of cell (x, y).
double distToCell(double px, double py, int x, int y) {
  const double dx = std::max(0.0, std::abs(px - x) - 0.5);
  const double dy = std::max(0.0, std::abs(py - y) - 0.5);
  return std::hypot(dx, dy);
}

// Brute force: the minimum distance of points sampled every 4e-3 cell along a-b to any blocked
// cell (or outside the grid), written independently of the search.
double sampledClearance(const Grid& g, GridCell a, GridCell b) {
  const double len = std::hypot(double(b.x - a.x), double(b.y - a.y));
  const int n = std::max(1, int(std::ceil(len / 4e-3)));
  double best = INFINITY;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    const double px = a.x + t * (b.x - a.x), py = a.y + t * (b.y - a.y);
    for (int y = int(std::floor(py)) - 3; y <= int(std::ceil(py)) + 3; ++y)
      for (int x = int(std::floor(px)) - 3; x <= int(std::ceil(px)) + 3; ++x)
        if (g.blocked(x, y)) best = std::min(best, distToCell(px, py, x, y));
  }
  return best;
}

// A disc robot of radius r (cells): the segment keeps more than r from every blocked square.
struct DiscHooks {
  static constexpr bool kGoalActive = false;
  const Grid* g;
  double r;
  int calls = 0;
  double cost(int x0, int y0, int x1, int y1) const {
    return std::hypot(double(x1 - x0), double(y1 - y0));
  }
  bool los(int, int, int x0, int y0, int x1, int y1) {
    ++calls;
    // Exact segment-square distance by fine sampling is too slow here; clip against the squares
    // grown by r instead (a conservative superset test: the rounded square inside its box).
    const int xl = std::min(x0, x1) - 2, xh = std::max(x0, x1) + 2;
    const int yl = std::min(y0, y1) - 2, yh = std::max(y0, y1) + 2;
    for (int y = yl; y <= yh; ++y)
      for (int x = xl; x <= xh; ++x) {
        if (!g->blocked(x, y)) continue;
        // Distance from the segment to the square: minimise over a fine parameter grid plus the
        // exact closest-point to the square's centre region (enough for r < 0.5 margins here).
        const double len = std::hypot(double(x1 - x0), double(y1 - y0));
        const int n = std::max(4, int(len * 64));
        for (int i = 0; i <= n; ++i) {
          const double t = double(i) / n;
          if (distToCell(x0 + t * (x1 - x0), y0 + t * (y1 - y0), x, y) <= r + 1.0 / 64)
            return false;
        }
      }
    return true;
  }
  bool goal(int, int, int, int) const { return false; }
};

double pathLength(const std::vector<GridCell>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    len += std::hypot(double(path[i].x - path[i - 1].x), double(path[i].y - path[i - 1].y));
  return len;
}

}  // namespace

TEST(AnyAngleCellSearch, NoCostlierThan8ConnectedAndEverySegmentIsALineOfSight) {
  int shorter = 0, queries = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Grid g = randomGrid(40 + int(seed) * 5, 35, 0.06 * seed, seed);
    CellLatticeSearch s(g.w, g.h, g.b.data());
    std::mt19937 rng(seed * 31);
    for (int q = 0; q < 25; ++q) {
      const GridCell a = randomFree(g, rng), b = randomFree(g, rng);
      SearchParams p;
      const CellSearchResult grid8 = s.search(a, b, p);
      const CellSearchResult any = s.searchAnyAngle({{a, 0.0}}, b, p, BitmapLineOfSight{&s});
      ASSERT_EQ(grid8.found(), any.found()) << "seed " << seed << " query " << q;
      if (!any.found()) continue;
      ++queries;
      ASSERT_FALSE(any.path.empty());
      EXPECT_EQ(any.path.front(), a);
      EXPECT_EQ(any.path.back(), b);
      EXPECT_LE(any.cost, grid8.cost + 1e-9);
      EXPECT_GE(any.cost, std::hypot(double(b.x - a.x), double(b.y - a.y)) - 1e-9);
      EXPECT_NEAR(pathLength(any.path), any.cost, 1e-9);
      if (any.cost < grid8.cost - 1e-6) ++shorter;
      for (std::size_t i = 1; i < any.path.size(); ++i)
        EXPECT_GT(sampledClearance(g, any.path[i - 1], any.path[i]), 0.0)
            << "segment " << i << " of seed " << seed << " query " << q << " meets an obstacle";
    }
  }
  EXPECT_GT(queries, 100);
  EXPECT_GT(shorter, queries / 2);  // any-angle really takes shortcuts
}

TEST(AnyAngleCellSearch, EmptyMapGivesTheStraightSegment) {
  Grid g{50, 40, std::vector<std::uint8_t>(50 * 40, 0)};
  CellLatticeSearch s(g.w, g.h, g.b.data());
  const CellSearchResult r = s.searchAnyAngle({{{2, 3}, 0.0}}, {45, 31}, {}, BitmapLineOfSight{&s});
  ASSERT_TRUE(r.found());
  ASSERT_EQ(r.path.size(), 2u);
  EXPECT_NEAR(r.cost, std::hypot(43.0, 28.0), 1e-9);
  // The 8-connected search of the same query is longer.
  EXPECT_GT(s.search({2, 3}, {45, 31}).cost, r.cost + 1.0);
}

TEST(AnyAngleCellSearch, FootprintLineOfSightHooksAreRespected) {
  // A disc robot of radius 0.3 cells: the path keeps that far from every blocked square.
  for (unsigned seed = 1; seed <= 3; ++seed) {
    Grid g = randomGrid(30, 25, 0.08, seed + 100);
    CellLatticeSearch s(g.w, g.h, g.b.data());
    std::mt19937 rng(seed);
    for (int q = 0; q < 10; ++q) {
      const GridCell a = randomFree(g, rng), b = randomFree(g, rng);
      DiscHooks hooks{&g, 0.3};
      const CellSearchResult r = s.searchAnyAngle({{a, 0.0}}, b, {}, hooks);
      if (!r.found()) continue;
      EXPECT_GT(hooks.calls, 0);
      for (std::size_t i = 1; i < r.path.size(); ++i)
        EXPECT_GT(sampledClearance(g, r.path[i - 1], r.path[i]), 0.3)
            << "seed " << seed << " query " << q << " segment " << i;
    }
  }
}

TEST(AnyAngleCellSearch, CostHookIsIntegratedAlongSegments) {
  // A cost twice the length in the left half: the result is the sum of the hook's costs.
  Grid g = randomGrid(40, 30, 0.1, 7);
  CellLatticeSearch s(g.w, g.h, g.b.data());
  struct Weighted : BitmapLineOfSight {
    double cost(int x0, int y0, int x1, int y1) const {
      const double len = std::hypot(double(x1 - x0), double(y1 - y0));
      const double mid = 0.5 * (x0 + x1);
      return len * (mid < 20.0 ? 2.0 : 1.0);
    }
  };
  std::mt19937 rng(3);
  int found = 0;
  for (int q = 0; q < 20; ++q) {
    const GridCell a = randomFree(g, rng), b = randomFree(g, rng);
    Weighted hooks;
    hooks.grid = &s;
    const CellSearchResult r = s.searchAnyAngle({{a, 0.0}}, b, {}, hooks);
    if (!r.found()) continue;
    ++found;
    double sum = 0.0;
    for (std::size_t i = 1; i < r.path.size(); ++i)
      sum += hooks.cost(r.path[i - 1].x, r.path[i - 1].y, r.path[i].x, r.path[i].y);
    EXPECT_NEAR(sum, r.cost, 1e-9);
    EXPECT_GE(r.cost, pathLength(r.path) - 1e-9);
  }
  EXPECT_GT(found, 10);
}

TEST(AnyAngleCellSearch, UnreachableAndPlannerDataParents) {
  Grid g{20, 10, std::vector<std::uint8_t>(200, 0)};
  for (int y = 0; y < 10; ++y) g.b[y * 20 + 10] = 1;
  CellLatticeSearch s(g.w, g.h, g.b.data());
  const CellSearchResult r = s.searchAnyAngle({{{2, 5}, 0.0}}, {15, 5}, {}, BitmapLineOfSight{&s});
  EXPECT_EQ(r.status, SearchStatus::NoPath);
  EXPECT_EQ(r.expansions, 100u);
  EXPECT_EQ(r.closest, (GridCell{9, 5}));
  // Parents of expanded cells are cells with a line of sight to them (not only neighbours).
  int far = 0;
  s.forEachExpanded([&](GridCell c, GridCell p) {
    EXPECT_FALSE(g.blocked(p.x, p.y));
    if (std::abs(c.x - p.x) > 1 || std::abs(c.y - p.y) > 1) ++far;
  });
  EXPECT_GT(far, 50);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), (GridCell{2, 5}));
}
