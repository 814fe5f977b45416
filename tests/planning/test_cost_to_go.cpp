// CostToGoHeuristic (the heading lattice's cost-aware heuristic) against an independent reverse
// Dijkstra over the (cell, heading) lattice: admissible, consistent on every move, exact when
// turns are free; and HeadingLatticeSearch with it finds the same optimum with fewer expansions.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

#include "wmrnav/core/Angle.h"
#include "wmrnav/grid/ClearanceCost.h"
#include "wmrnav/grid/DistanceField.h"
#include "wmrnav/planning/CostToGoHeuristic.h"
#include "wmrnav/planning/HeadingLatticeSearch.h"

using namespace wmrnav;

namespace {

// The lattice's move cost, written out independently of the engine: length x (1 + mean of the
// layer at the cells a + floor(k (dx, dy) / n + 0.5), k = 0..n, n = max(1, round(length))).
double moveCost(const std::vector<float>& layer, int w, const HeadingSet& hs, int ax, int ay,
                int h) {
  const int steps = std::max(1, int(std::lround(hs.length(h))));
  double sum = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const int sx = ax + int(std::floor(double(k) * hs.dx(h) / steps + 0.5));
    const int sy = ay + int(std::floor(double(k) * hs.dy(h) / steps + 0.5));
    sum += layer[std::size_t(sy) * w + sx];
  }
  return hs.length(h) * (1.0 + sum / (steps + 1));
}

struct Edge {
  std::size_t from, to;
  double cost;
};

// Every move of the (x, y, h) lattice (forward, backward with reverseCost, turns with tc per
// rad), cost-layer +infinity cells excluded, as an explicit edge list.
std::vector<Edge> latticeEdges(int w, int hgt, const HeadingSet& hs,
                               const std::vector<float>& layer, bool reverse, double rc,
                               double tc) {
  const int n = hs.size();
  auto id = [&](int x, int y, int h) { return (std::size_t(y) * w + x) * n + h; };
  auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < hgt; };
  std::vector<Edge> e;
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x)
      for (int h = 0; h < n; ++h) {
        const int fx = x + hs.dx(h), fy = y + hs.dy(h);
        if (inside(fx, fy)) {
          const double c = moveCost(layer, w, hs, x, y, h);
          if (std::isfinite(c)) e.push_back({id(x, y, h), id(fx, fy, h), c});
        }
        const int bx = x - hs.dx(h), by = y - hs.dy(h);
        if (reverse && inside(bx, by)) {
          const double c = rc * moveCost(layer, w, hs, bx, by, h);
          if (std::isfinite(c)) e.push_back({id(x, y, h), id(bx, by, h), c});
        }
        e.push_back({id(x, y, h), id(x, y, hs.next(h)), tc * hs.turnAngle(h)});
        e.push_back({id(x, y, h), id(x, y, hs.prev(h)), tc * hs.turnAngle(hs.prev(h))});
      }
  return e;
}

// Exact cost-to-go of every lattice state: reverse Dijkstra from the seed cells (any heading).
std::vector<double> referenceCostToGo(std::size_t states, int n, const std::vector<Edge>& edges,
                                      const std::vector<std::pair<std::size_t, double>>& seeds) {
  std::vector<std::vector<std::pair<std::size_t, double>>> in(states);
  for (const Edge& e : edges) in[e.to].push_back({e.from, e.cost});
  std::vector<double> dist(states, INFINITY);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (const auto& [cell, c] : seeds)
    for (int h = 0; h < n; ++h) {
      const std::size_t s = cell * n + h;
      if (c < dist[s]) {
        dist[s] = c;
        q.push({c, s});
      }
    }
  while (!q.empty()) {
    const auto [d, s] = q.top();
    q.pop();
    if (d > dist[s]) continue;
    for (const auto& [p, c] : in[s])
      if (d + c < dist[p]) {
        dist[p] = d + c;
        q.push({d + c, p});
      }
  }
  return dist;
}

std::vector<float> randomLayer(std::mt19937& rng, int w, int hgt, double pInf) {
  std::vector<float> layer(std::size_t(w) * hgt);
  for (auto& v : layer) {
    const double u = std::uniform_real_distribution<>(0, 1)(rng);
    v = u < pInf ? INFINITY : u < 0.45 ? 0.0f : float(2.5 * u);
  }
  return layer;
}

}  // namespace

// D <= the exact cost-to-go of every heading (admissible); D(u) <= c + D(v) on every lattice
// move (consistent); D == the exact cost-to-go minimised over headings when turns are free (the
// relaxation loses nothing else).
TEST(CostToGoHeuristic, AdmissibleConsistentAndExactWithFreeTurns) {
  std::mt19937 rng(5);
  const int w = 17, hgt = 13;
  int finite = 0;
  for (int n : {8, 16, 32}) {
    const HeadingSet hs(n);
    for (int trial = 0; trial < 6; ++trial) {
      const std::vector<float> layer = randomLayer(rng, w, hgt, 0.1);
      const bool reverse = trial % 3 != 0;
      const double rc = trial % 2 ? 1.0 : 1.6, tc = trial % 4 < 2 ? 0.0 : 0.7;
      // Seeds: a goal cell at 0 and two link cells with a cost (the seeds' own layer values
      // stay as drawn: an infinite one is unreachable, as in the lattice).
      const std::vector<std::pair<int, int>> cells = {{w - 2, hgt - 2}, {w - 4, hgt - 2}, {3, 9}};
      const std::vector<double> costs = {0.0, 1.25, 4.0};
      CostToGoHeuristic ctg;
      ctg.begin(w, hgt, hs, layer.data(), reverse, rc);
      std::vector<std::pair<std::size_t, double>> seeds;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        ctg.addSeed(cells[k].first, cells[k].second, costs[k]);
        seeds.push_back({std::size_t(cells[k].second) * w + cells[k].first, costs[k]});
      }
      const std::vector<Edge> edges = latticeEdges(w, hgt, hs, layer, reverse, rc, tc);
      const std::vector<double> ref = referenceCostToGo(std::size_t(w) * hgt * n, n, edges, seeds);
      // Query the cells in a scrambled order (the Dijkstra resumes).
      std::vector<std::size_t> order(std::size_t(w) * hgt);
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = (i * 37) % order.size();
      std::vector<double> D(order.size());
      for (std::size_t c : order) D[c] = ctg.at(c);
      // Focused towards a start cell (Reverse Resumable A*): the same exact values.
      CostToGoHeuristic focused;
      focused.begin(w, hgt, hs, layer.data(), reverse, rc);
      for (std::size_t k = 0; k < cells.size(); ++k)
        focused.addSeed(cells[k].first, cells[k].second, costs[k]);
      focused.setFocus(1, 2);
      for (std::size_t c : order) {
        const double f = focused.at(c);
        if (std::isfinite(D[c]))
          EXPECT_NEAR(f, D[c], 1e-9 * (1.0 + D[c])) << "focused, headings " << n << " cell " << c;
        else
          EXPECT_FALSE(std::isfinite(f)) << c;
      }
      for (std::size_t c = 0; c < D.size(); ++c) {
        double best = INFINITY;
        for (int h = 0; h < n; ++h) best = std::min(best, ref[c * n + h]);
        ASSERT_GE(D[c], 0.0);
        if (!std::isfinite(best)) {
          // Unreachable in the lattice, so in the relaxation (turns are always possible).
          EXPECT_FALSE(std::isfinite(D[c])) << c;
          continue;
        }
        ++finite;
        EXPECT_LE(D[c], best + 1e-9) << "headings " << n << " trial " << trial << " cell " << c;
        if (tc == 0.0)
          EXPECT_NEAR(D[c], best, 1e-9 * (1.0 + best))
              << "headings " << n << " trial " << trial << " cell " << c;
      }
      for (const Edge& e : edges) {
        const std::size_t cu = e.from / n, cv = e.to / n;
        if (!std::isfinite(D[cv])) continue;
        EXPECT_LE(D[cu], e.cost + D[cv] + 1e-9) << "headings " << n << " trial " << trial;
      }
      // The move factor is the lattice's (the engine prices its moves with it).
      for (int h = 0; h < n; ++h) {
        const int x = 6, y = 5;
        const double f = ctg.factor(x, y, h);
        const double ref1 = moveCost(layer, w, hs, x, y, h) / hs.length(h);
        if (std::isfinite(ref1))
          EXPECT_NEAR(f, ref1, 1e-12);
        else
          EXPECT_FALSE(std::isfinite(f));
      }
    }
  }
  EXPECT_GT(finite, 500);
}

// A second query on the same object starts from nothing (generation stamps), and the work stops
// at the first poll of a termination callback that says stop.
TEST(CostToGoHeuristic, ReusedAcrossQueriesAndHonoursTermination) {
  const int w = 300, hgt = 300;
  const HeadingSet hs(16);
  std::vector<float> layer(std::size_t(w) * hgt, 0.2f);
  CostToGoHeuristic ctg;
  ctg.begin(w, hgt, hs, layer.data(), true, 1.0);
  ctg.addSeed(0, 0, 0.0);
  const double far = ctg.at(w - 1, hgt - 1);
  EXPECT_TRUE(std::isfinite(far));
  EXPECT_GE(far, 1.2 * std::hypot(w - 1, hgt - 1) - 1e-3);  // every move costs 1.2 x length
  EXPECT_FALSE(ctg.stopped());
  // Lazy: a near cell of a new query settles only the cells with a lower cost.
  ctg.begin(w, hgt, hs, layer.data(), true, 1.0);
  ctg.addSeed(w - 1, hgt - 1, 0.0);
  EXPECT_NEAR(ctg.at(w - 2, hgt - 1), 1.2, 1e-6);  // 0.2f is not 0.2
  EXPECT_LT(ctg.settled(), 64u);
  EXPECT_NEAR(ctg.at(0, 0), far, 1e-9 * far);  // the same cost the other way round
  // Termination: polled every 1024 settled cells.
  ctg.begin(w, hgt, hs, layer.data(), true, 1.0);
  ctg.addSeed(0, 0, 0.0);
  int polls = 0;
  ctg.setTerminate([&polls] { return ++polls >= 1; });
  EXPECT_EQ(ctg.at(w - 1, hgt - 1), -1.0);
  EXPECT_TRUE(ctg.stopped());
  EXPECT_EQ(polls, 1);
  EXPECT_EQ(ctg.settled(), 1024u);
  EXPECT_EQ(ctg.at(w - 1, hgt - 2), -1.0);  // stays stopped for this query
}

// The search with the cost-to-go heuristic (the default) and with the norm: the same optimal
// cost on random layers (with goal links, a goal region, reverse and turn costs), and far fewer
// expansions where the layer makes the straight line expensive.
TEST(HeadingLatticeSearch, CostHeuristicSameOptimumFewerExpansions) {
  std::mt19937 rng(33);
  const int w = 26, hgt = 20;
  int compared = 0;
  for (int n : {8, 16, 32}) {
    for (int trial = 0; trial < 9; ++trial) {
      std::vector<float> layer = randomLayer(rng, w, hgt, 0.12);
      const HeadingState start{1, 2, int(rng() % n)};
      const double gx = w - 3, gy = hgt - 2;
      layer[std::size_t(start.y) * w + start.x] = 0.0f;
      layer[std::size_t(gy) * w + std::size_t(gx)] = 0.0f;
      HeadingLatticeSearch a;
      a.setSize(w, hgt, n);
      SearchParams p;
      p.headings = n;
      p.reverse = trial % 3 != 0;
      p.reverseCost = trial % 2 ? 1.0 : 1.5;
      p.turnCost = trial % 4 < 2 ? 0.0 : 0.6;
      p.hasGoalPoint = true;
      p.goalX = gx + 0.3;  // not a cell centre
      p.goalY = gy - 0.2;
      p.cellCost = layer.data();
      HeadingSearchCallbacks cb;
      cb.moveValid = [](const HeadingState&, HeadingMove) { return true; };
      std::vector<HeadingGoalLink> links;
      if (trial % 2 == 0) {
        // Goal links: the goal cell and one two cells away, at their costs.
        links = {{int(gx), int(gy), 0.0, 0.4, 0.0}, {int(gx) - 2, int(gy), 0.3, 2.2, 0.0}};
      } else {
        // A goal region of radius 1.6 cells around the goal point.
        p.goalRadius = 1.6;
        cb.isGoal = [&p](const HeadingState& s) {
          return std::hypot(s.x - p.goalX, s.y - p.goalY) <= p.goalRadius;
        };
      }
      for (GridHeuristic hk : {GridHeuristic::Octile, GridHeuristic::Euclidean}) {
        p.heuristic = hk;
        p.costHeuristic = false;
        const HeadingSearchResult norm = a.search({{start, 0.0, 0.0}}, links, p, cb);
        p.costHeuristic = true;
        const HeadingSearchResult ctg = a.search({{start, 0.0, 0.0}}, links, p, cb);
        ASSERT_EQ(norm.status, ctg.status) << n << " " << trial;
        if (!norm.found()) continue;
        EXPECT_NEAR(ctg.cost, norm.cost, 1e-9 * (1.0 + norm.cost))
            << "headings " << n << " trial " << trial << " " << toString(hk);
        EXPECT_LE(ctg.expansions, norm.expansions) << n << " " << trial;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 25);

  // A wall with one costly slot (the narrow_passage case): the norm floods the region in front
  // of the wall, the cost-to-go leads through the slot.
  const int W = 80, H = 40;
  std::vector<float> layer(std::size_t(W) * H, 0.0f);
  for (int y = 0; y < H; ++y)
    for (int x = 38; x <= 41; ++x)
      layer[std::size_t(y) * W + x] = std::abs(y - 20) <= 1 ? 3.0f : INFINITY;
  HeadingLatticeSearch a;
  a.setSize(W, H, 16);
  SearchParams p;
  p.headings = 16;
  p.hasGoalPoint = true;
  p.goalX = 75;
  p.goalY = 35;
  p.cellCost = layer.data();
  HeadingSearchCallbacks cb;
  cb.moveValid = [](const HeadingState&, HeadingMove) { return true; };
  const std::vector<HeadingGoalLink> links = {{75, 35, 0.0, 0.0, 0.0}};
  p.costHeuristic = false;
  const HeadingSearchResult norm = a.search({{{4, 5, 0}, 0.0, 0.0}}, links, p, cb);
  p.costHeuristic = true;
  const HeadingSearchResult ctg = a.search({{{4, 5, 0}, 0.0, 0.0}}, links, p, cb);
  ASSERT_TRUE(norm.found());
  ASSERT_TRUE(ctg.found());
  EXPECT_NEAR(ctg.cost, norm.cost, 1e-9 * norm.cost);
  EXPECT_LT(3 * ctg.expansions, norm.expansions)
      << "cost-to-go " << ctg.expansions << ", norm " << norm.expansions;
  // A termination callback that says stop ends the search, heuristic included.
  p.terminate = [] { return true; };
  p.checkInterval = 1;
  EXPECT_EQ(a.search({{{4, 5, 0}, 0.0, 0.0}}, links, p, cb).status, SearchStatus::Terminated);
}

// The any-angle search's obstacle-aware bound (AnyAngleCellSearch.h): the 8-connected distance
// over the clearance layer's finite cells x 1 / 1.0824 is consistent on every shortcut that
// ClearanceCost::segmentCost prices finite (and on every neighbour step), so A* may use it.
TEST(CostToGoHeuristic, AnyAngleBoundConsistentOnFiniteSegments) {
  std::mt19937 rng(8);
  const int w = 40, hgt = 30;
  const HeadingSet eight(8);
  const double scale = (1.0 - 1e-12) / std::sqrt(4.0 - 2.0 * std::sqrt(2.0));
  std::size_t checked = 0, forbidden = 0;
  for (int trial = 0; trial < 6; ++trial) {
    // Random blobs of obstacles, the clearance cost of a point robot with a floor that forbids
    // the cells next to them.
    std::vector<std::uint8_t> obst(std::size_t(w) * hgt, 0);
    for (int b = 0; b < 14; ++b) {
      const int cx = int(rng() % w), cy = int(rng() % hgt), r = 1 + int(rng() % 3);
      for (int y = std::max(0, cy - r); y <= std::min(hgt - 1, cy + r); ++y)
        for (int x = std::max(0, cx - r); x <= std::min(w - 1, cx + r); ++x)
          obst[std::size_t(y) * w + x] = 1;
    }
    DistanceField field;
    field.build(w, hgt, obst.data(), 0.1, false);
    ClearanceCost cost;
    ClearanceCost::Params cp;
    cp.weight = 0.5;
    cp.decay = 10.0;
    cp.range = 0.3;
    cp.floor = 0.05 + 0.02 * trial;
    cost.build(field, cp);
    std::vector<std::uint8_t> mask(obst.size());
    for (std::size_t i = 0; i < mask.size(); ++i) {
      mask[i] = !(cost.layer()[i] < INFINITY);
      forbidden += mask[i];
    }
    CostToGoHeuristic ctg;
    ctg.beginBlocked(w, hgt, eight, mask.data(), scale);
    ctg.addSeed(w / 2, hgt / 2, 0.0);
    ctg.addSeed(3, 3, 0.0);
    ctg.setFocus(w - 3, hgt - 5);  // as the search does (the values are the same)
    std::vector<double> D(mask.size());
    for (std::size_t c = 0; c < D.size(); ++c) D[c] = ctg.at(c);
    for (int k = 0; k < 12000; ++k) {
      const int x0 = int(rng() % w), y0 = int(rng() % hgt);
      const int x1 = int(rng() % w), y1 = int(rng() % hgt);
      const double c = cost.segmentCost(x0, y0, x1, y1);
      if (!(c < INFINITY)) continue;
      const double d0 = D[std::size_t(y0) * w + x0], d1 = D[std::size_t(y1) * w + x1];
      // A finite segment joins cells of the same component (both finite or both unreachable).
      ASSERT_EQ(std::isfinite(d0), std::isfinite(d1)) << x0 << "," << y0 << " " << x1 << "," << y1;
      if (!std::isfinite(d0)) continue;
      EXPECT_LE(d0, c + d1 + 1e-9) << x0 << "," << y0 << " -> " << x1 << "," << y1;
      EXPECT_LE(d1, c + d0 + 1e-9) << x1 << "," << y1 << " -> " << x0 << "," << y0;
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000u);  // most random long segments cross a forbidden cell
  EXPECT_GT(forbidden, 500u);
}
