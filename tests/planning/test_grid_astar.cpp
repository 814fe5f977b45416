// CellLatticeSearch against an independent textbook Dijkstra on random grids, plus the search
// options.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>
#include <set>
#include <tuple>

#include "RandomGrid.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/planning/CellLatticeSearch.h"

using namespace wmrnav;

namespace {

using test::Grid;
using test::randomFree;
using test::randomGrid;

// Reference: plain Dijkstra with std::priority_queue, written independently of CellLatticeSearch.
// With a cost layer (SearchParams::cellCost) a move costs length x (1 + mean of both ends'
// values) and cells of value +infinity are never entered.
double referenceCost(const Grid& g, GridCell s, GridCell t, int conn,
                     const std::vector<float>* layer = nullptr) {
  if (g.blocked(s.x, s.y) || g.blocked(t.x, t.y)) return -1.0;
  std::vector<double> dist(g.b.size(), INFINITY);
  using QE = std::pair<double, int>;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE>> q;
  dist[s.y * g.w + s.x] = 0.0;
  q.push({0.0, s.y * g.w + s.x});
  while (!q.empty()) {
    auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    const int x = i % g.w, y = i / g.w;
    if (x == t.x && y == t.y) return d;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        if (!dx && !dy) continue;
        const bool diag = dx && dy;
        if (diag && conn == 4) continue;
        if (g.blocked(x + dx, y + dy)) continue;
        if (diag && (g.blocked(x + dx, y) || g.blocked(x, y + dy))) continue;
        const int j = (y + dy) * g.w + x + dx;
        double step = diag ? std::sqrt(2.0) : 1.0;
        if (layer) step *= 1.0 + 0.5 * (double((*layer)[i]) + double((*layer)[j]));
        if (!std::isfinite(step)) continue;
        const double nd = d + step;
        if (nd < dist[j]) {
          dist[j] = nd;
          q.push({nd, j});
        }
      }
  }
  return INFINITY;
}

// Checks a returned path cell by cell and returns its length.
double checkedLength(const Grid& g, const std::vector<GridCell>& path, int conn) {
  double len = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_FALSE(g.blocked(path[i].x, path[i].y));
    if (i == 0) continue;
    const int dx = path[i].x - path[i - 1].x, dy = path[i].y - path[i - 1].y;
    EXPECT_LE(std::abs(dx), 1);
    EXPECT_LE(std::abs(dy), 1);
    EXPECT_TRUE(dx || dy);
    if (dx && dy) {
      EXPECT_EQ(conn, 8);
      EXPECT_FALSE(g.blocked(path[i - 1].x + dx, path[i - 1].y)) << "corner cut";
      EXPECT_FALSE(g.blocked(path[i - 1].x, path[i - 1].y + dy)) << "corner cut";
      len += std::sqrt(2.0);
    } else {
      len += 1.0;
    }
  }
  return len;
}

}  // namespace

TEST(CellLatticeSearch, MatchesReferenceDijkstraOnRandomGrids) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Grid g = randomGrid(60 + int(seed) * 7, 50, 0.1 * seed, seed);
    CellLatticeSearch astar(g.w, g.h, g.b.data());
    std::mt19937 rng(seed * 77);
    for (int q = 0; q < 40; ++q) {
      const GridCell s = randomFree(g, rng), t = randomFree(g, rng);
      for (int conn : {4, 8}) {
        const double ref = referenceCost(g, s, t, conn);
        for (GridHeuristic hk : {GridHeuristic::Octile, GridHeuristic::Euclidean,
                                 GridHeuristic::Zero, GridHeuristic::Manhattan}) {
          if (hk == GridHeuristic::Manhattan && conn == 8) continue;  // inadmissible there
          SearchParams p;
          p.connectivity = conn;
          p.heuristic = hk;
          const CellSearchResult r = astar.search(s, t, p);
          if (std::isinf(ref)) {
            EXPECT_EQ(r.status, SearchStatus::NoPath);
            continue;
          }
          ASSERT_EQ(r.status, SearchStatus::Found) << "seed " << seed << " q " << q;
          EXPECT_NEAR(r.cost, ref, 1e-9);
          ASSERT_FALSE(r.path.empty());
          EXPECT_EQ(r.path.front(), s);
          EXPECT_EQ(r.path.back(), t);
          EXPECT_NEAR(checkedLength(g, r.path, conn), ref, 1e-9);
        }
      }
    }
  }
}

// SearchParams::cellCost: A* still finds the optimum of its (layered) cost, with the bitmap alone,
// with an eager edge hook and with a lazy one; the cost of the returned path recomputed.
TEST(CellLatticeSearch, CostLayerOptimalAgainstReferenceDijkstra) {
  int solved = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Grid g = randomGrid(30 + int(seed) * 5, 25, 0.05 * seed, seed + 100);
    std::mt19937 rng(seed * 31);
    std::vector<float> layer(g.b.size());
    std::uniform_real_distribution<float> u(0.0f, 4.0f);
    for (auto& v : layer) v = u(rng) < 0.3f ? INFINITY : (u(rng) < 2.0f ? 0.0f : u(rng));
    CellLatticeSearch astar(g.w, g.h, g.b.data());
    for (int q = 0; q < 25; ++q) {
      const GridCell s = randomFree(g, rng), t = randomFree(g, rng);
      layer[s.y * g.w + s.x] = 0.5f;  // sources and targets must be usable
      layer[t.y * g.w + t.x] = 0.0f;
      for (int conn : {4, 8}) {
        const double ref = referenceCost(g, s, t, conn, &layer);
        for (int mode = 0; mode < 3; ++mode) {
          SearchParams p;
          p.connectivity = conn;
          p.heuristic = mode == 2 ? GridHeuristic::Euclidean : GridHeuristic::Octile;
          p.cellCost = layer.data();
          const std::vector<GridSource> src{{s, 0.0}};
          auto pass = [](int, int, int, int, double base) { return base; };
          CellSearchResult r;
          if (mode == 0)
            r = astar.search(s, t, p);
          else if (mode == 1)
            r = astar.search(src, t, p, edgeHook(pass));
          else
            r = astar.search(src, t, p, lazyEdgeHook(pass));
          if (std::isinf(ref)) {
            EXPECT_EQ(r.status, SearchStatus::NoPath);
            continue;
          }
          ASSERT_EQ(r.status, SearchStatus::Found) << "seed " << seed << " q " << q;
          EXPECT_NEAR(r.cost, ref, 1e-9 * (1.0 + ref)) << "seed " << seed << " q " << q;
          double c = 0.0;
          for (std::size_t i = 1; i < r.path.size(); ++i) {
            const GridCell a = r.path[i - 1], b = r.path[i];
            const bool diag = a.x != b.x && a.y != b.y;
            c += (diag ? std::sqrt(2.0) : 1.0) *
                 (1.0 + 0.5 * (double(layer[a.y * g.w + a.x]) + double(layer[b.y * g.w + b.x])));
          }
          EXPECT_NEAR(c, ref, 1e-9 * (1.0 + ref));
          EXPECT_GE(c, checkedLength(g, r.path, conn) - 1e-9);
          ++solved;
        }
      }
    }
  }
  EXPECT_GT(solved, 60);
}

// An all-zero layer changes nothing: the same cost and the same path as without a layer.
TEST(CellLatticeSearch, ZeroCostLayerGivesTheSamePath) {
  const Grid g = randomGrid(50, 40, 0.2, 9);
  const std::vector<float> zero(g.b.size(), 0.0f);
  CellLatticeSearch a(g.w, g.h, g.b.data()), b(g.w, g.h, g.b.data());
  std::mt19937 rng(4);
  for (int q = 0; q < 30; ++q) {
    const GridCell s = randomFree(g, rng), t = randomFree(g, rng);
    SearchParams p;
    const CellSearchResult r0 = a.search(s, t, p);
    p.cellCost = zero.data();
    const CellSearchResult r1 = b.search(s, t, p);
    ASSERT_EQ(r0.status, r1.status);
    EXPECT_EQ(r0.cost, r1.cost);
    EXPECT_EQ(r0.path, r1.path);
    EXPECT_EQ(r0.expansions, r1.expansions);
  }
}

TEST(CellLatticeSearch, WeightedStaysWithinBoundAndDijkstraExpandsMore) {
  const Grid g = randomGrid(200, 200, 0.25, 42);
  CellLatticeSearch astar(g.w, g.h, g.b.data());
  std::mt19937 rng(5);
  std::uint64_t expA = 0, expD = 0, expW = 0;
  for (int q = 0; q < 30; ++q) {
    const GridCell s = randomFree(g, rng), t = randomFree(g, rng);
    SearchParams p;
    const auto a = astar.search(s, t, p);
    p.heuristic = GridHeuristic::Zero;
    const auto d = astar.search(s, t, p);
    p.heuristic = GridHeuristic::Octile;
    p.weight = 1.5;
    const auto wa = astar.search(s, t, p);
    ASSERT_EQ(a.found(), d.found());
    ASSERT_EQ(a.found(), wa.found());
    if (!a.found()) continue;
    EXPECT_NEAR(a.cost, d.cost, 1e-9);
    EXPECT_LE(a.expansions, d.expansions);
    EXPECT_LE(wa.cost, 1.5 * a.cost + 1e-9);
    EXPECT_GE(wa.cost, a.cost - 1e-9);
    EXPECT_NEAR(checkedLength(g, wa.path, 8), wa.cost, 1e-9);
    expA += a.expansions;
    expD += d.expansions;
    expW += wa.expansions;
  }
  EXPECT_LT(expA, expD);
  EXPECT_LT(expW, expA);
}

TEST(CellLatticeSearch, NoCornerCutting) {
  // Two blocked cells touching diagonally: the diagonal between them is forbidden.
  // . #
  // # .
  Grid g{2, 2, {0, 1, 1, 0}};
  CellLatticeSearch astar(g.w, g.h, g.b.data());
  const auto r = astar.search({0, 0}, {1, 1});
  EXPECT_EQ(r.status, SearchStatus::NoPath);
  // One blocked side is enough to forbid it too.
  Grid g2{2, 2, {0, 1, 0, 0}};
  astar.setMap(g2.w, g2.h, g2.b);
  const auto r2 = astar.search({0, 0}, {1, 1});
  ASSERT_TRUE(r2.found());
  EXPECT_NEAR(r2.cost, 2.0, 1e-12);
  Grid g3{2, 2, {0, 0, 0, 0}};
  astar.setMap(g3.w, g3.h, g3.b);
  EXPECT_NEAR(astar.search({0, 0}, {1, 1}).cost, std::sqrt(2.0), 1e-12);
}

TEST(CellLatticeSearch, StartEqualsGoalAndInvalidEndpoints) {
  Grid g = randomGrid(20, 20, 0.0, 1);
  g.b[5 * 20 + 5] = 1;
  CellLatticeSearch astar(g.w, g.h, g.b.data());
  const auto r = astar.search({3, 3}, {3, 3});
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.cost, 0.0);
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.expansions, 1u);
  EXPECT_EQ(astar.search({5, 5}, {1, 1}).status, SearchStatus::InvalidStart);
  EXPECT_EQ(astar.search({1, 1}, {5, 5}).status, SearchStatus::InvalidGoal);
  EXPECT_EQ(astar.search({-1, 1}, {1, 1}).status, SearchStatus::InvalidStart);
  EXPECT_EQ(astar.search({1, 1}, {1, 20}).status, SearchStatus::InvalidGoal);
}

TEST(CellLatticeSearch, UnreachableGivesClosestNode) {
  // A wall at x = 10 splits the map; the goal is on the far side.
  Grid g{20, 10, std::vector<std::uint8_t>(200, 0)};
  for (int y = 0; y < 10; ++y) g.b[y * 20 + 10] = 1;
  CellLatticeSearch astar(g.w, g.h, g.b.data());
  const auto r = astar.search({2, 5}, {15, 5});
  EXPECT_EQ(r.status, SearchStatus::NoPath);
  EXPECT_EQ(r.expansions, 100u);  // the whole left half
  EXPECT_EQ(r.closest, (GridCell{9, 5}));
  EXPECT_NEAR(r.closestDistance, 6.0, 1e-12);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), (GridCell{2, 5}));
  EXPECT_EQ(r.path.back(), (GridCell{9, 5}));
  EXPECT_NEAR(r.cost, 7.0, 1e-12);
}

TEST(CellLatticeSearch, ExpansionLimitAndTerminateCallback) {
  Grid g{300, 300, std::vector<std::uint8_t>(90000, 0)};
  for (int y = 0; y < 299; ++y) g.b[y * 300 + 150] = 1;  // long detour forces many expansions
  CellLatticeSearch astar(g.w, g.h, g.b.data());
  SearchParams p;
  p.maxExpansions = 500;
  const auto r = astar.search({10, 10}, {290, 10}, p);
  EXPECT_EQ(r.status, SearchStatus::ExpansionLimit);
  EXPECT_EQ(r.expansions, 500u);
  int calls = 0;
  SearchParams q;
  q.checkInterval = 1000;
  q.terminate = [&] { return ++calls == 3; };
  const auto t = astar.search({10, 10}, {290, 10}, q);
  EXPECT_EQ(t.status, SearchStatus::Terminated);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(t.expansions, 3000u);
  // The same query without limits succeeds afterwards (generation stamps reset nothing stale).
  const auto ok = astar.search({10, 10}, {290, 10});
  ASSERT_TRUE(ok.found());
  EXPECT_GT(ok.expansions, 3000u);
}

TEST(CellLatticeSearch, ForEachExpandedMatchesCounter) {
  const Grid g = randomGrid(80, 80, 0.2, 9);
  CellLatticeSearch astar(g.w, g.h, g.b.data());
  std::mt19937 rng(3);
  for (int q = 0; q < 5; ++q) {
    const auto r = astar.search(randomFree(g, rng), randomFree(g, rng));
    std::uint64_t n = 0, roots = 0;
    astar.forEachExpanded([&](GridCell c, GridCell parent) {
      ++n;
      if (c == parent)
        ++roots;
      else
        EXPECT_LE(std::abs(c.x - parent.x) + std::abs(c.y - parent.y), 2);
    });
    EXPECT_EQ(n, r.expansions);
    EXPECT_EQ(roots, 1u);
  }
}

TEST(CellLatticeSearch, EdgeHookAndGoalTest) {
  Grid g{30, 30, std::vector<std::uint8_t>(900, 0)};
  CellLatticeSearch astar(g.w, g.h, g.b.data());
  SearchParams p;
  // Forbid every move heading east (dir 0) or with an east component: the goal east is unreachable.
  auto noEast = [](int, int, int, int d, double base) {
    return (d == 0 || d == 1 || d == 7) ? INFINITY : base;
  };
  const std::vector<GridSource> src{{{5, 5}, 0.0}};
  EXPECT_EQ(astar.search(src, {20, 5}, p, edgeHook(noEast)).status, SearchStatus::NoPath);
  // Doubling the cost of diagonal moves makes the 4-connected path optimal: cost 10 + 10.
  auto diagDouble = [](int, int, int, int d, double base) { return (d & 1) ? 2 * base : base; };
  const auto r = astar.search(src, {15, 15}, p, edgeHook(diagDouble));
  ASSERT_TRUE(r.found());
  EXPECT_NEAR(r.cost, 20.0, 1e-9);
  // dirIn is the direction the cell was entered by: never a reversal of dirOut at a source.
  int sourceCalls = 0;
  auto checkIn = [&](int x, int y, int in, int out, double base) {
    if (x == 5 && y == 5) {
      EXPECT_EQ(in, -1);
      ++sourceCalls;
    } else {
      EXPECT_GE(in, 0);
    }
    EXPECT_GE(out, 0);
    return base;
  };
  ASSERT_TRUE(astar.search(src, {9, 9}, p, edgeHook(checkIn)).found());
  EXPECT_EQ(sourceCalls, 8);
  // Goal test: any cell with x >= 25; the heuristic target only steers the search.
  const auto gr = astar.search(src, {25, 5}, p, NoEdgeHook{},
                               goalTest([](int x, int, int) { return x >= 25; }));
  ASSERT_TRUE(gr.found());
  EXPECT_EQ(gr.path.back().x, 25);
  EXPECT_NEAR(gr.cost, 20.0, 1e-9);
  // Multiple sources with initial costs: the cheaper one wins.
  const std::vector<GridSource> two{{{0, 0}, 0.0}, {{29, 29}, 0.5}};
  const auto m = astar.search(two, {28, 29}, p);
  ASSERT_TRUE(m.found());
  EXPECT_NEAR(m.cost, 1.5, 1e-12);
  EXPECT_EQ(m.path.front(), (GridCell{29, 29}));
}

TEST(CellLatticeSearch, BadParametersThrow) {
  Grid g{4, 4, std::vector<std::uint8_t>(16, 0)};
  CellLatticeSearch astar(g.w, g.h, g.b.data());
  SearchParams p;
  p.connectivity = 6;
  EXPECT_THROW(astar.search({0, 0}, {3, 3}, p), InvalidArgument);
  p.connectivity = 8;
  p.weight = 0.5;
  EXPECT_THROW(astar.search({0, 0}, {3, 3}, p), InvalidArgument);
  EXPECT_THROW(astar.setMap(4, 5, g.b), InvalidArgument);
  EXPECT_THROW(CellLatticeSearch(0, 3, g.b.data()), InvalidArgument);
  EXPECT_THROW(parseGridHeuristic("bogus"), InvalidArgument);
  EXPECT_EQ(parseGridHeuristic("Dijkstra"), GridHeuristic::Zero);
  EXPECT_LE(CellLatticeSearch::bytesPerCell(), 25u);
}

// Lazy edge evaluation (lazyEdgeHook) against the eager hook on random grids whose hook forbids
// random moves: the same optimal cost, every move of the lazy path (with the entry direction the
// hook saw) approved by the hook when it was checked, fewer hook calls. (Verdicts do not depend
// on the entry direction here: with such verdicts a cell search is not a shortest-path problem,
// and the two orders may legitimately differ.)
TEST(CellLatticeSearch, LazyHookMatchesEagerHook) {
  std::mt19937 rng(11);
  int lazyCalls = 0, eagerCalls = 0, failedSome = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 12 + trial % 17, h = 10 + trial % 13;
    Grid g{w, h, std::vector<std::uint8_t>(std::size_t(w) * h, 0)};
    std::bernoulli_distribution blk(0.2);
    for (auto& c : g.b) c = blk(rng) ? 1 : 0;
    g.b[0] = 0;
    g.b.back() = 0;
    const std::uint32_t salt = rng();
    // Deterministic pseudo-random verdict per (x, y, dirIn, dirOut): ~15 % of moves forbidden.
    auto forbidden = [salt](int x, int y, int out) {
      std::uint32_t k = salt ^ (std::uint32_t(x) * 73856093u) ^ (std::uint32_t(y) * 19349663u) ^
                        (std::uint32_t(out) * 2654435761u);
      k ^= k >> 13;
      k *= 0x5bd1e995u;
      k ^= k >> 15;
      return k % 100 < 15;
    };
    std::set<std::tuple<int, int, int, int>> approved;
    auto lazy = [&](int x, int y, int in, int out, double base) {
      ++lazyCalls;
      if (forbidden(x, y, out)) return double(INFINITY);
      approved.insert({x, y, in, out});
      return base;
    };
    auto eager = [&](int x, int y, int, int out, double base) {
      ++eagerCalls;
      return forbidden(x, y, out) ? double(INFINITY) : base;
    };
    CellLatticeSearch a(w, h, g.b), b(w, h, g.b);
    SearchParams p;
    p.connectivity = (trial % 3 == 0) ? 4 : 8;
    const std::vector<GridSource> src{{{0, 0}, 0.0}};
    const GridCell goal{w - 1, h - 1};
    const auto rl = a.search(src, goal, p, lazyEdgeHook(lazy));
    const auto re = b.search(src, goal, p, edgeHook(eager));
    ASSERT_EQ(rl.found(), re.found()) << "trial " << trial;
    if (!re.found()) continue;
    ++failedSome;
    EXPECT_NEAR(rl.cost, re.cost, 1e-9) << "trial " << trial;
    ASSERT_EQ(rl.path.front(), (GridCell{0, 0}));
    ASSERT_EQ(rl.path.back(), goal);
    int in = -1;
    for (std::size_t i = 1; i < rl.path.size(); ++i) {
      int d = -1;
      for (int k = 0; k < 8; ++k)
        if (rl.path[i].x - rl.path[i - 1].x == griddir::kDx[k] &&
            rl.path[i].y - rl.path[i - 1].y == griddir::kDy[k])
          d = k;
      ASSERT_GE(d, 0);
      EXPECT_TRUE(approved.count({rl.path[i - 1].x, rl.path[i - 1].y, in, d}))
          << "trial " << trial << " step " << i << " never checked";
      in = d;
    }
    // The search object is reusable: a second lazy query gives the same answer.
    const int calls = lazyCalls;
    approved.clear();
    const auto again = a.search(src, goal, p, lazyEdgeHook(lazy));
    EXPECT_NEAR(again.cost, rl.cost, 1e-12);
    lazyCalls = calls;
  }
  EXPECT_GT(failedSome, 20);
  EXPECT_LT(lazyCalls, eagerCalls);
}
