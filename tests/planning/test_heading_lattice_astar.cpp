// HeadingLatticeSearch (search over (cell, heading)) against an independent Dijkstra on random
// grids, plus HeadingSet geometry and the heuristic norms.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/planning/HeadingLatticeSearch.h"

using namespace wmrnav;

TEST(HeadingSet, StepsYawsAndPassedCells) {
  EXPECT_THROW(HeadingSet(12), InvalidArgument);
  for (int n : {8, 16, 32}) {
    const HeadingSet hs(n);
    ASSERT_EQ(hs.size(), n);
    double total = 0.0;
    for (int h = 0; h < n; ++h) {
      EXPECT_NEAR(hs.yaw(h), std::atan2(double(hs.dy(h)), double(hs.dx(h))), 1e-12);
      EXPECT_NEAR(hs.length(h), std::hypot(hs.dx(h), hs.dy(h)), 1e-12);
      EXPECT_GT(hs.turnAngle(h), 0.0);
      total += hs.turnAngle(h);
      // Ends are always passed cells.
      const auto& pc = hs.passedCells(h);
      auto has = [&](int x, int y) {
        for (const auto& c : pc)
          if (c.first == x && c.second == y) return true;
        return false;
      };
      EXPECT_TRUE(has(0, 0));
      EXPECT_TRUE(has(hs.dx(h), hs.dy(h)));
      if (std::abs(hs.dx(h)) <= 1 && std::abs(hs.dy(h)) <= 1) {
        EXPECT_EQ(pc.size(), 2u) << h;
      }
    }
    EXPECT_NEAR(total, 2 * kPi, 1e-9);
  }
  const HeadingSet hs(16);
  // (2, 1) passes between (1, 0) and (1, 1).
  const auto& k = hs.passedCells(1);
  ASSERT_EQ(k.size(), 4u);
  std::vector<std::pair<int, int>> want = {{0, 0}, {1, 0}, {1, 1}, {2, 1}};
  for (const auto& c : want) EXPECT_NE(std::find(k.begin(), k.end(), c), k.end());
  int lo, hi;
  hs.bracket(0.6, lo, hi);  // between 26.6 and 45 deg
  EXPECT_EQ(lo, 1);
  EXPECT_EQ(hi, 2);
  hs.bracket(-kPi / 2, lo, hi);
  EXPECT_EQ(lo, 12);
  EXPECT_EQ(hi, 12);
  hs.bracket(kPi, lo, hi);
  EXPECT_EQ(lo, 8);
  EXPECT_EQ(hi, 8);
}

// The "octile" norm is exact for every move of its heading set, a norm (>= Euclidean), and the
// 8-grid octile overestimates a knight move.
TEST(HeadingLatticeSearch, HeuristicNorms) {
  for (int n : {8, 16, 32}) {
    const HeadingSet hs(n);
    for (int h = 0; h < n; ++h)
      EXPECT_NEAR(HeadingLatticeSearch::norm(GridHeuristic::Octile, n, hs.dx(h), hs.dy(h)),
                  hs.length(h), 1e-12)
          << n << " " << h;
    for (double a = 0.0; a < 2 * kPi; a += 0.01) {
      const double x = 7.3 * std::cos(a), y = 7.3 * std::sin(a);
      const double v = HeadingLatticeSearch::norm(GridHeuristic::Octile, n, x, y);
      EXPECT_GE(v, 7.3 - 1e-12);
      EXPECT_LE(v, HeadingLatticeSearch::norm(GridHeuristic::Octile, 8, x, y) + 1e-12);
    }
  }
  EXPECT_GT(HeadingLatticeSearch::norm(GridHeuristic::Octile, 8, 2, 1), std::sqrt(5.0));
}

namespace {

// Textbook Dijkstra over (x, y, h) with the same move rules, as the reference. With a cost layer
// (SearchParams::cellCost) a move of length L from cell a costs L x (1 + the mean of the layer at
// the cells a + round(k (dx, dy) / n), k = 0..n, n = max(1, round(L))); a backward move is the
// forward move from its target, reversed.
double referenceCost(int w, int hgt, const std::vector<std::uint8_t>& blocked, const HeadingSet& hs,
                     HeadingState start, int gx, int gy, double goalYaw, bool reverse, double rc,
                     double tc, const std::vector<float>* layer = nullptr) {
  const int n = hs.size();
  auto free = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < hgt && !blocked[y * w + x];
  };
  auto id = [&](int x, int y, int h) { return (std::size_t(y) * w + x) * n + h; };
  std::vector<double> dist(std::size_t(w) * hgt * n, INFINITY);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[id(start.x, start.y, start.h)] = 0.0;
  q.push({0.0, id(start.x, start.y, start.h)});
  double best = INFINITY;
  while (!q.empty()) {
    // Not a structured binding: the lambda below captures d (C++20 for bindings; clang 14 refuses).
    const double d = q.top().first;
    const std::size_t i = q.top().second;
    q.pop();
    if (d > dist[i]) continue;
    const int h = int(i % n), x = int((i / n) % w), y = int(i / n / w);
    if (x == gx && y == gy) best = std::min(best, d + tc * std::abs(angleDiff(goalYaw, hs.yaw(h))));
    auto relax = [&](int nx, int ny, int nh, double c) {
      const std::size_t j = id(nx, ny, nh);
      if (d + c < dist[j]) {
        dist[j] = d + c;
        q.push({d + c, j});
      }
    };
    for (int sgn : {1, -1}) {
      if (sgn < 0 && !reverse) continue;
      const int ax = sgn > 0 ? x : x - hs.dx(h), ay = sgn > 0 ? y : y - hs.dy(h);
      bool ok = true;
      for (const auto& [ox, oy] : hs.passedCells(h)) ok = ok && free(ax + ox, ay + oy);
      double f = 1.0;
      if (ok && layer) {
        const int steps = std::max(1, int(std::lround(hs.length(h))));
        double sum = 0.0;
        for (int k = 0; k <= steps; ++k) {
          // floor(v + 0.5), as the engine: a segment samples the same cells from either end.
          const int sx = ax + int(std::floor(double(k) * hs.dx(h) / steps + 0.5));
          const int sy = ay + int(std::floor(double(k) * hs.dy(h) / steps + 0.5));
          sum += (*layer)[std::size_t(sy) * w + sx];
        }
        f = 1.0 + sum / (steps + 1);
        ok = std::isfinite(f);
      }
      if (ok)
        relax(x + sgn * hs.dx(h), y + sgn * hs.dy(h), h, hs.length(h) * f * (sgn > 0 ? 1.0 : rc));
    }
    relax(x, y, hs.next(h), tc * hs.turnAngle(h));
    relax(x, y, hs.prev(h), tc * hs.turnAngle(hs.prev(h)));
  }
  return best;
}

// The options of the random-grid tests: goal point (gx, gy), the given reverse and turn costs.
SearchParams gridParams(int n, bool reverse, double rc, double tc, int gx, int gy) {
  SearchParams p;
  p.headings = n;
  p.reverse = reverse;
  p.reverseCost = rc;
  p.turnCost = tc;
  p.hasGoalPoint = true;
  p.goalX = gx;
  p.goalY = gy;
  return p;
}

// Moves valid when every passed cell of the bitmap is free (turns always).
HeadingSearchCallbacks bitmapMoves(const HeadingLatticeSearch& a, int w, int hgt,
                                   const std::vector<std::uint8_t>& blocked) {
  HeadingSearchCallbacks cb;
  cb.moveValid = [&a, w, hgt, &blocked](const HeadingState& s, HeadingMove m) {
    if (m == HeadingMove::TurnLeft || m == HeadingMove::TurnRight) return true;
    const HeadingState from = m == HeadingMove::Forward ? s : a.apply(s, m);
    for (const auto& [ox, oy] : a.headings().passedCells(s.h)) {
      const int x = from.x + ox, y = from.y + oy;
      if (x < 0 || y < 0 || x >= w || y >= hgt || blocked[std::size_t(y) * w + x]) return false;
    }
    return true;
  };
  return cb;
}

}  // namespace

TEST(HeadingLatticeSearch, OptimalAgainstDijkstraOnRandomGrids) {
  std::mt19937 rng(7);
  const int w = 24, hgt = 20;
  int solved = 0;
  for (int n : {8, 16, 32}) {
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<std::uint8_t> blocked(std::size_t(w) * hgt);
      for (auto& b : blocked) b = std::uniform_real_distribution<>(0, 1)(rng) < 0.22;
      const HeadingState start{1, 1, int(rng() % n)};
      const int gx = w - 2, gy = hgt - 3;
      blocked[start.y * w + start.x] = 0;
      blocked[gy * w + gx] = 0;
      const bool reverse = trial % 3 != 0;
      const double rc = trial % 2 ? 1.0 : 1.7, tc = trial % 4 < 2 ? 0.0 : 0.8;
      HeadingLatticeSearch a;
      a.setSize(w, hgt, n);
      const HeadingSet& hs = a.headings();
      SearchParams p = gridParams(n, reverse, rc, tc, gx, gy);
      p.reverseTieBreak = 0.01;
      const HeadingSearchCallbacks cb = bitmapMoves(a, w, hgt, blocked);
      const std::vector<HeadingGoalLink> links = {{gx, gy, 0.0, 0.0, 0.0}};
      const double ref = referenceCost(w, hgt, blocked, hs, start, gx, gy, 0.0, reverse, rc, tc);
      for (GridHeuristic hk :
           {GridHeuristic::Octile, GridHeuristic::Euclidean, GridHeuristic::Zero}) {
        p.heuristic = hk;
        const HeadingSearchResult r = a.search({{start, 0.0, 0.0}}, links, p, cb);
        if (!std::isfinite(ref)) {
          EXPECT_EQ(r.status, SearchStatus::NoPath);
          continue;
        }
        ASSERT_TRUE(r.found()) << n << " " << trial;
        EXPECT_NEAR(r.cost, ref, 1e-6)
            << "headings " << n << " trial " << trial << " h " << toString(hk);
        EXPECT_EQ(r.path.front(), start);
        EXPECT_EQ(r.path.back().x, gx);
        EXPECT_EQ(r.path.back().y, gy);
        EXPECT_EQ(r.link, 0);
        // Consecutive states differ by one move.
        for (std::size_t i = 1; i < r.path.size(); ++i) {
          bool step = false;
          for (int m = 0; m < 4; ++m)
            step = step || a.apply(r.path[i - 1], HeadingMove(m)) == r.path[i];
          EXPECT_TRUE(step) << i;
        }
        if (hk == GridHeuristic::Octile) ++solved;
      }
    }
  }
  EXPECT_GT(solved, 10);
}

TEST(HeadingLatticeSearch, LazySourcesAndLinks) {
  HeadingLatticeSearch a;
  a.setSize(10, 10, 8);
  SearchParams p;
  p.headings = 8;
  p.hasGoalPoint = true;
  p.goalX = 8;
  p.goalY = 1;
  HeadingSearchCallbacks cb;
  cb.moveValid = [](const HeadingState&, HeadingMove) { return true; };
  // The cheaper source is rejected by sourceValid, the cheaper link by linkValid.
  cb.sourceValid = [](std::size_t i) { return i != 0; };
  cb.linkValid = [](const HeadingState&, std::size_t k) { return k != 0; };
  const std::vector<HeadingSource> sources = {{{1, 1, 0}, 0.0, 0.0}, {{1, 2, 0}, 0.5, 0.0}};
  const std::vector<HeadingGoalLink> links = {{8, 1, 0.0, 0.0, 0.0}, {7, 1, 0.0, 1.0, 0.0}};
  const auto r = a.search(sources, links, p, cb);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.source, 1);
  EXPECT_EQ(r.link, 1);
  // From (1, 2) heading E to (7, 1): 5 + sqrt2 (turning is free), plus the link's 1.0.
  EXPECT_NEAR(r.cost, 0.5 + 5.0 + std::sqrt(2.0) + 1.0, 1e-9);
  EXPECT_EQ(r.sourcesAccepted, 1u);
  // No valid source at all.
  cb.sourceValid = [](std::size_t) { return false; };
  EXPECT_EQ(a.search(sources, links, p, cb).status, SearchStatus::InvalidStart);
  // Bad parameters.
  p.reverseCost = 0.5;
  EXPECT_THROW(a.search(sources, links, p, cb), InvalidArgument);
}

// SearchParams::cellCost on the heading lattice: A* finds the optimum of the layered cost.
TEST(HeadingLatticeSearch, CostLayerOptimalAgainstDijkstra) {
  std::mt19937 rng(21);
  const int w = 22, hgt = 18;
  int solved = 0;
  for (int n : {8, 16, 32}) {
    for (int trial = 0; trial < 8; ++trial) {
      std::vector<std::uint8_t> blocked(std::size_t(w) * hgt);
      for (auto& b : blocked) b = std::uniform_real_distribution<>(0, 1)(rng) < 0.12;
      std::vector<float> layer(blocked.size());
      for (auto& v : layer) {
        const double u = std::uniform_real_distribution<>(0, 1)(rng);
        v = u < 0.08 ? INFINITY : u < 0.5 ? 0.0f : float(3.0 * u);
      }
      const HeadingState start{1, 1, int(rng() % n)};
      const int gx = w - 2, gy = hgt - 3;
      blocked[start.y * w + start.x] = 0;
      blocked[gy * w + gx] = 0;
      layer[start.y * w + start.x] = 0.0f;
      layer[gy * w + gx] = 0.0f;
      const bool reverse = trial % 3 != 0;
      const double rc = trial % 2 ? 1.0 : 1.5, tc = trial % 4 < 2 ? 0.0 : 0.5;
      HeadingLatticeSearch a;
      a.setSize(w, hgt, n);
      const HeadingSet& hs = a.headings();
      SearchParams p = gridParams(n, reverse, rc, tc, gx, gy);
      p.cellCost = layer.data();
      const HeadingSearchCallbacks cb = bitmapMoves(a, w, hgt, blocked);
      const std::vector<HeadingGoalLink> links = {{gx, gy, 0.0, 0.0, 0.0}};
      const double ref =
          referenceCost(w, hgt, blocked, hs, start, gx, gy, 0.0, reverse, rc, tc, &layer);
      for (GridHeuristic hk : {GridHeuristic::Octile, GridHeuristic::Zero}) {
        p.heuristic = hk;
        const HeadingSearchResult r = a.search({{start, 0.0, 0.0}}, links, p, cb);
        if (!std::isfinite(ref)) {
          EXPECT_EQ(r.status, SearchStatus::NoPath);
          continue;
        }
        ASSERT_TRUE(r.found()) << n << " " << trial;
        EXPECT_NEAR(r.cost, ref, 1e-6 * (1.0 + ref)) << "headings " << n << " trial " << trial;
        ++solved;
      }
    }
  }
  EXPECT_GT(solved, 20);
}
