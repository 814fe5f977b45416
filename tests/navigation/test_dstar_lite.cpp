// D* Lite against an independent full search (CellLatticeSearch, same move model) after every change.
#include <gtest/gtest.h>

#include <random>

#include "wmrnav/navigation/DStarLite.h"
#include "wmrnav/planning/CellLatticeSearch.h"

namespace wmrnav {
namespace {

std::vector<std::uint8_t> randomMap(int w, int h, double density, std::mt19937& rng) {
  std::bernoulli_distribution b(density);
  std::vector<std::uint8_t> m(static_cast<std::size_t>(w) * h);
  for (auto& c : m) c = b(rng) ? 1 : 0;
  return m;
}

TEST(DStarLite, MatchesFullSearchAfterChangesAndMoves) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 30, h = 25;
    auto m = randomMap(w, h, 0.25, rng);
    DStarLite::Cell s{1, 1}, g{w - 2, h - 2};
    m[s.y * w + s.x] = 0;
    m[g.y * w + g.x] = 0;
    DStarLite d(w, h, m);
    d.reset(s, g);
    std::uniform_int_distribution<int> X(0, w - 1), Y(0, h - 1);
    for (int round = 0; round < 15; ++round) {
      const bool found = d.computeShortestPath();
      CellLatticeSearch ref(w, h, m);
      const CellSearchResult r = ref.search({d.start().x, d.start().y}, {g.x, g.y});
      ASSERT_EQ(found, r.found()) << "trial " << trial << " round " << round << " "
                                  << toString(r.status) << " " << d.startDistance();
      if (found) {
        EXPECT_NEAR(d.startDistance(), r.cost, 1e-9);
        const auto p = d.path();
        ASSERT_FALSE(p.empty());
        EXPECT_EQ(p.front(), d.start());
        EXPECT_EQ(p.back(), g);
        double len = 0.0;
        for (std::size_t k = 1; k < p.size(); ++k) {
          EXPECT_FALSE(m[p[k].y * w + p[k].x]);
          const int dx = std::abs(p[k].x - p[k - 1].x), dy = std::abs(p[k].y - p[k - 1].y);
          ASSERT_LE(std::max(dx, dy), 1);
          len += (dx && dy) ? std::sqrt(2.0) : 1.0;
        }
        EXPECT_NEAR(len, r.cost, 1e-9);
        // The robot moves a few cells along the path.
        const std::size_t k = std::min<std::size_t>(p.size() - 1, 3);
        d.moveStart(p[k]);
      }
      // Flip a handful of cells (never the start or the goal).
      for (int c = 0; c < 6; ++c) {
        const int x = X(rng), y = Y(rng);
        if ((x == d.start().x && y == d.start().y) || (x == g.x && y == g.y)) continue;
        m[y * w + x] ^= 1;
        d.setBlocked(x, y, m[y * w + x] != 0);
      }
    }
  }
}

TEST(DStarLite, LocalChangeNearTheRobotRepairsLocally) {
  // A cluttered 200 x 200 map; a box appears just ahead of the robot on its path. The repair
  // must expand far fewer vertices than a search from scratch on the changed map.
  std::mt19937 rng(3);
  const int w = 200, h = 200;
  auto m = randomMap(w, h, 0.2, rng);
  const DStarLite::Cell s{5, 100}, g{195, 100};
  m[s.y * w + s.x] = m[g.y * w + g.x] = 0;
  DStarLite d(w, h, m);
  d.reset(s, g);
  ASSERT_TRUE(d.computeShortestPath());
  const auto p = d.path();
  ASSERT_GT(p.size(), 20u);
  d.moveStart(p[5]);
  for (int k = 8; k <= 10; ++k) {
    m[p[k].y * w + p[k].x] = 1;
    d.setBlocked(p[k].x, p[k].y, true);
  }
  const bool ok = d.computeShortestPath();
  DStarLite fresh(w, h, m);
  fresh.reset(p[5], g);
  ASSERT_EQ(ok, fresh.computeShortestPath());
  if (ok) {
    EXPECT_NEAR(d.startDistance(), fresh.startDistance(), 1e-9);
  }
  EXPECT_LT(d.lastExpansions(), fresh.lastExpansions() / 5)
      << d.lastExpansions() << " vs " << fresh.lastExpansions();
}

}  // namespace
}  // namespace wmrnav
