// Lazy source checks of the cell lattice (LazyEdgeHookFn's source check, CellLatticeSearch.h):
// the same costs as checking every source before the search, no path through a source whose
// check failed, and no path at all when every source fails.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "wmrnav/planning/CellLatticeSearch.h"

using namespace wmrnav;

TEST(CellLatticeSearch, LazySourcesMatchEagerSources) {
  std::mt19937 rng(7);
  int compared = 0, someFailed = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const int w = 10 + trial % 13, h = 9 + trial % 11;
    std::vector<std::uint8_t> b(std::size_t(w) * h, 0);
    std::bernoulli_distribution blk(0.15), bad(0.4);
    for (auto& c : b) c = blk(rng) ? 1 : 0;
    // Up to 9 sources around (1, 1) with costs as a start's distances; ~40 % fail their check.
    std::vector<GridSource> all, valid;
    std::set<std::pair<int, int>> failing;
    for (int dy = 0; dy < 3; ++dy)
      for (int dx = 0; dx < 3; ++dx) {
        const GridCell c{dx, dy};
        const double g = std::hypot(dx - 0.8, dy - 0.7);
        all.push_back({c, g});
        if (bad(rng))
          failing.insert({c.x, c.y});
        else
          valid.push_back({c, g});
      }
    b.back() = 0;
    const GridCell goal{w - 1, h - 1};
    int checks = 0;
    std::set<std::pair<int, int>> checked;
    auto move = [](int, int, int, int, double base) { return base; };
    auto source = [&](int x, int y) {
      ++checks;
      checked.insert({x, y});
      return failing.count({x, y}) == 0;
    };
    CellLatticeSearch lazySearch(w, h, b), eagerSearch(w, h, b);
    SearchParams p;
    p.connectivity = trial % 4 == 0 ? 4 : 8;
    const auto rl = lazySearch.search(all, goal, p, lazyEdgeHook(move, source));
    const auto re = eagerSearch.search(valid, goal, p, lazyEdgeHook(move));
    ASSERT_EQ(rl.found(), re.found()) << "trial " << trial;
    if (!failing.empty()) ++someFailed;
    if (!re.found()) continue;
    ++compared;
    EXPECT_NEAR(rl.cost, re.cost, 1e-9) << "trial " << trial;
    // The path starts at a source that passed its check.
    const GridCell s = rl.path.front();
    EXPECT_TRUE(checked.count({s.x, s.y})) << "trial " << trial;
    EXPECT_EQ(failing.count({s.x, s.y}), 0u) << "trial " << trial;
    EXPECT_LE(checks, 9) << "each source is checked at most once";
  }
  EXPECT_GT(compared, 40);
  EXPECT_GT(someFailed, 40);
}

TEST(CellLatticeSearch, EveryLazySourceFailingGivesNoPath) {
  const std::vector<std::uint8_t> b(8 * 8, 0);
  CellLatticeSearch search(8, 8, b);
  int checks = 0;
  auto move = [](int, int, int, int, double base) { return base; };
  auto source = [&](int, int) {
    ++checks;
    return false;
  };
  const std::vector<GridSource> src{{{0, 0}, 0.0}, {{1, 0}, 1.0}, {{0, 1}, 1.0}};
  const auto r = search.search(src, GridCell{7, 7}, SearchParams{}, lazyEdgeHook(move, source));
  EXPECT_FALSE(r.found());
  EXPECT_EQ(r.status, SearchStatus::NoPath);
  EXPECT_EQ(checks, 3);
}
