// Any-angle search on the cell lattice: Lazy Theta* (Nash, Koenig, Tovey 2010) as a domain of the
// one engine (AStarSearch.h), no OMPL inside. Include this header to call
// CellLatticeSearch::searchAnyAngle.
//
// The lattice and its neighbour moves are CellLatticeSearch's (same bitmap, same no-corner-cutting
// rule for the 8 neighbour steps); a path is a sequence of cell centres joined by straight
// segments of any direction. The parent code of a state is its parent's padded cell id.
//  * Expanding s with parent p (p = s at a source), each neighbour t is offered with parent p
//    (Theta*'s "path 2") at g(p) + cost(p, t), assuming line of sight; cost() runs only when that
//    would improve t (the engine's lazy cost call), the line of sight is not checked yet; and
//    with parent s (the step, "path 1"), which only wins when costs are not lengths (a cost
//    layer: Lazy Theta*'s assumption that path 2 is never costlier needs the triangle inequality).
//  * When t is popped, the engine asks edgeValid: the line of sight p -> t (hooks.los). When it
//    fails, reopen() gives t the best closed neighbour n as parent at g(n) + cost(n, t) ("path 1",
//    checked in turn when t is popped again; a failed neighbour step is remembered per
//    direction), so every closed state rests on checked segments only: one line-of-sight check
//    per expansion in the common case.
// Heuristic: "octile" (the default, the shortest distance on an empty lattice with its moves)
// becomes the Euclidean distance, the shortest any-angle distance; it is consistent for any cost
// >= the Euclidean length, as are "euclidean" and "zero". "manhattan" is not admissible.
// With SearchParams::costHeuristic and a cellCost layer with +infinity cells (the clearance
// floor) the heuristic is max(that, B): B = the 8-connected distance (corner cutting allowed)
// over the finite cells to the goal cells, x 1 / sqrt(4 - 2 sqrt2) = 1 / 1.0824
// (CostToGoHeuristic, scale). Why admissible and consistent: the Bresenham cells of a move of
// finite cost are all finite (a shortcut priced by hooks.cost never meets the closed square of
// a +inf cell: hooks.cost's contract below; ClearanceCost::segmentCost samples every <= 0.5
// cell, and a sample within Chebyshev distance < 1 of a cell reads it; a neighbour step's are
// its two ends) and form an 8-connected path of octile length <= 1.0824 x the move's Euclidean
// length <= its cost: B(p) <= cost(p, t) + B(t). It routes the bound around the forbidden cells
// (the obstacles grown by the floor), where the Euclidean distance ignores them.
//
// Hooks (template, no std::function in the loop):
//   double cost(int x0, int y0, int x1, int y1);  // cost [cells] of the segment between centres,
//        // >= its length; +inf forbids it. With SearchParams::cellCost set, a finite cost also
//        // means that every cell whose closed square the segment meets has a finite layer value
//        // (neighbour steps excepted: their two end cells suffice); ClearanceCost::segmentCost
//        // and AStar's hook (a step: both ends finite) keep this
//   bool los(int px, int py, int x0, int y0, int x1, int y1);  // the segment (x0,y0)->(x1,y1)
//        // is drivable, (x0,y0) having been entered from (px,py) ((px,py) == (x0,y0): a source);
//        // a domain with turns in place checks the turn at (x0,y0) here
//   bool goal(int px, int py, int x, int y);      // the goal test ((px,py) as above); used when
//   static constexpr bool kGoalActive = true;     // kGoalActive, otherwise cell == target
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "wmrnav/grid/HeadingSet.h"
#include "wmrnav/planning/CellLatticeSearch.h"
#include "wmrnav/planning/CostToGoHeuristic.h"

namespace wmrnav {

/// Hooks for a plain bitmap (point robot, no cost layer): Euclidean cost, and a line of sight
/// that no blocked cell's closed square touches the segment (exact: the segment is tested
/// against each cell square it may meet).
struct BitmapLineOfSight {
  static constexpr bool kGoalActive = false;
  const CellLatticeSearch* grid = nullptr;
  double cost(int x0, int y0, int x1, int y1) const {
    return std::hypot(double(x1 - x0), double(y1 - y0));
  }
  bool los(int, int, int x0, int y0, int x1, int y1) const;
  bool goal(int, int, int, int) const { return false; }
};

/// Hooks from three callables (cost, los, goal as above), kGoalActive = true.
template <class Cost, class Los, class Goal>
struct AnyAngleHooks {
  static constexpr bool kGoalActive = true;
  Cost costFn;
  Los losFn;
  Goal goalFn;
  double cost(int x0, int y0, int x1, int y1) { return costFn(x0, y0, x1, y1); }
  bool los(int px, int py, int x0, int y0, int x1, int y1) { return losFn(px, py, x0, y0, x1, y1); }
  bool goal(int px, int py, int x, int y) { return goalFn(px, py, x, y); }
};
template <class Cost, class Los, class Goal>
AnyAngleHooks<std::decay_t<Cost>, std::decay_t<Los>, std::decay_t<Goal>> anyAngleHooks(Cost&& c,
                                                                                       Los&& l,
                                                                                       Goal&& g) {
  return {std::forward<Cost>(c), std::forward<Los>(l), std::forward<Goal>(g)};
}

namespace detail {
/// Whether the closed segment a-b (cell coordinates, cell (x, y) = [x - .5, x + .5] x ...) meets
/// the closed unit square of cell (cx, cy). Liang-Barsky clipping.
inline bool segmentMeetsCell(double ax, double ay, double bx, double by, int cx, int cy) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - (cx - 0.5), (cx + 0.5) - ax, ay - (cy - 0.5), (cy + 0.5) - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double r = q[i] / p[i];
      if (p[i] < 0.0) {
        if (r > t1) return false;
        if (r > t0) t0 = r;
      } else {
        if (r < t0) return false;
        if (r < t1) t1 = r;
      }
    }
  }
  return t0 <= t1;
}
}  // namespace detail

inline bool BitmapLineOfSight::los(int, int, int x0, int y0, int x1, int y1) const {
  const int xl = x0 < x1 ? x0 : x1, xh = x0 < x1 ? x1 : x0;
  const int yl = y0 < y1 ? y0 : y1, yh = y0 < y1 ? y1 : y0;
  // Cells whose closed squares can meet the segment lie in its bounding box grown by one cell.
  for (int y = yl - 1; y <= yh + 1; ++y)
    for (int x = xl - 1; x <= xh + 1; ++x)
      if (grid->blocked(x, y) && detail::segmentMeetsCell(x0, y0, x1, y1, x, y)) return false;
  return true;
}

template <GridHeuristic H, class Hooks>
struct CellLatticeSearch::AnyAngleDomain {
  const CellLatticeSearch& g;
  const std::vector<GridSource>& sources;
  Hooks& hooks;
  int tx, ty;
  std::size_t goalIdx;
  double hOffset;
  std::int64_t off[8];
  std::vector<std::uint8_t>& failed;  // per padded cell: bit d = a parent in direction d failed
  std::vector<std::size_t>& touched;
  // Cells with a failed bit: per direction d the largest k such that the parent k cells back
  // along -d failed its line of sight (the straight runs tried so far; see reopen()).
  std::unordered_map<std::size_t, std::array<std::uint8_t, 8>>& backoff;
  CostToGoHeuristic* ctg;  // the obstacle-aware bound (header comment), nullptr = off

  static constexpr bool kLazy = true;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  std::size_t stateCount() const { return g.blocked_.size(); }
  int cx(std::size_t id) const { return static_cast<int>(id % g.pw_) - 1; }
  int cy(std::size_t id) const { return static_cast<int>(id / g.pw_) - 1; }
  const CellSearchNode& rec(std::size_t id) const { return *g.ws_.find(id); }
  std::size_t parentOf(std::size_t id, const CellSearchNode& n) const {
    return n.parent == kFromSource ? id : n.parent;
  }

  template <class Push>
  void seed(Push&& push) {
    for (const GridSource& s : sources) {
      if (g.blocked(s.cell.x, s.cell.y)) continue;
      push(g.pad(s.cell.x, s.cell.y), s.g, 0.0f, kFromSource);
    }
  }
  double heuristicAt(int x, int y) const {
    const double h = detail::offsetHeuristic<H>(x - tx, y - ty, hOffset);
    if (!ctg) return h;
    // -1: the termination callback stopped the bound's Dijkstra (the search stops at its next
    // poll; h alone is admissible). +inf: no goal cell reachable; a finite stand-in keeps the
    // heap's quantised keys in range.
    double b = ctg->at(x, y);
    if (b < 0.0) return h;
    if (!(b < 1e8)) b = 1e8;
    return b > h ? b : h;
  }
  double heuristic(std::size_t id) const { return heuristicAt(cx(id), cy(id)); }
  bool counts(std::size_t) const { return true; }
  double closeness(std::size_t id) const {
    return detail::gridHeuristic<GridHeuristic::Octile>(cx(id) - tx, cy(id) - ty);
  }
  bool isGoal(std::size_t id, const CellSearchNode& n) {
    if constexpr (Hooks::kGoalActive) {
      const std::size_t p = parentOf(id, n);
      return hooks.goal(cx(p), cy(p), cx(id), cy(id));
    } else {
      return id == goalIdx;
    }
  }
  // The lattice direction d and run length k with b = a + k x step d, or -1.
  int runDir(std::size_t a, std::size_t b, int& k) const {
    const int dx = cx(b) - cx(a), dy = cy(b) - cy(a);
    if ((dx == 0) == (dy == 0) && std::abs(dx) != std::abs(dy)) return -1;
    k = std::max(std::abs(dx), std::abs(dy));
    const int ux = (dx > 0) - (dx < 0), uy = (dy > 0) - (dy < 0);
    for (int d = 0; d < 8; ++d)
      if (griddir::kDx[d] == ux && griddir::kDy[d] == uy) return d;
    return -1;
  }
  template <class NodeOf>
  bool edgeValid(std::size_t id, const CellSearchNode& n, NodeOf&& nodeOf) {
    if (n.parent == kFromSource) return true;
    const std::size_t p = n.parent;
    const std::size_t gp = parentOf(p, nodeOf(p));
    if (hooks.los(cx(gp), cy(gp), cx(p), cy(p), cx(id), cy(id))) return true;
    int k = 0;
    const int d = runDir(p, id, k);
    if (d >= 0) {
      std::uint8_t& f = failed[id];
      if (!f) touched.push_back(id);
      std::uint8_t& tried = backoff[id][d];  // value-initialised to 0 on first use
      if (!(f & (1u << d))) tried = 0;
      f = static_cast<std::uint8_t>(f | (1u << d));
      tried = static_cast<std::uint8_t>(std::max<int>(tried, std::min(k, 255)));
    }
    return false;
  }
  // After a failed line of sight into `id`: the best closed neighbour (Lazy Theta*'s path 1) or
  // a source; open neighbours relax it later. Per direction d the candidate is the nearest
  // closed cell k steps back along -d not tried yet (k = 1: the neighbour), reached by a
  // straight run: a cell keeps one entry heading, and where the turn in place at the neighbour
  // from that heading collides (a slot that a non-disc footprint enters only aligned, e.g.
  // narrow_passage on the cell lattice) the robot can still turn farther back, where there is
  // room, and drive straight in, as the 8-connected search's path does. Without this the search
  // exhausted where the 8-connected one has a path.
  static constexpr int kMaxBackoff = 64;
  template <class ClosedNode, class Push>
  void reopen(std::size_t id, ClosedNode&& closedNode, Push&& push) {
    const std::uint8_t* blk = g.blocked_.data();
    const std::uint8_t bad = failed[id];
    const std::array<std::uint8_t, 8>* tried = nullptr;
    if (bad) {
      auto it = backoff.find(id);
      if (it != backoff.end()) tried = &it->second;
    }
    double best = kInf;
    std::uint32_t code = 0;
    for (const GridSource& s : sources)
      if (!g.blocked(s.cell.x, s.cell.y) && g.pad(s.cell.x, s.cell.y) == id && s.g < best) {
        best = s.g;
        code = kFromSource;
      }
    const int x = cx(id), y = cy(id);
    for (int d = 0; d < 8; ++d) {
      const int k0 = (bad & (1u << d)) ? (tried ? (*tried)[d] : kMaxBackoff) : 0;
      // Walk back along -d: every cell of the run free, no corner cut at a diagonal step.
      std::int64_t p = static_cast<std::int64_t>(id);
      for (int k = 1; k <= kMaxBackoff; ++k) {
        p -= off[d];
        const std::size_t q = static_cast<std::size_t>(p);
        if (blk[q]) break;
        if ((d & 1) && (blk[q + off[d - 1]] || blk[q + off[(d + 1) & 7]])) break;
        if (k <= k0) continue;  // tried: its line of sight failed
        const CellSearchNode* pn = closedNode(q);
        if (!pn) continue;
        if (pn->g + k * griddir::baseCost(d) < best) {  // cost() >= the length
          const double c =
              pn->g + hooks.cost(x - k * griddir::kDx[d], y - k * griddir::kDy[d], x, y);
          if (c < best) {
            best = c;
            code = static_cast<std::uint32_t>(q);
          }
        }
        break;  // the nearest untried closed cell of this direction
      }
    }
    if (best < kInf) push(best, 0.0f, code);
  }
  template <class Relax>
  void expand(std::size_t c, const CellSearchNode& n, Relax&& relax) {
    const std::uint8_t* blk = g.blocked_.data();
    const bool freeE = !blk[c + off[0]], freeN = !blk[c + off[2]];
    const bool freeW = !blk[c + off[4]], freeS = !blk[c + off[6]];
    const bool allowed[8] = {
        freeE, freeE && freeN && !blk[c + off[1]], freeN, freeN && freeW && !blk[c + off[3]],
        freeW, freeW && freeS && !blk[c + off[5]], freeS, freeS && freeE && !blk[c + off[7]]};
    const int x = cx(c), y = cy(c);
    const std::size_t p = parentOf(c, n);
    const int px = cx(p), py = cy(p);
    const double gp = p == c ? n.g : rec(p).g;
    const double gc = n.g;
    for (int d = 0; d < 8; ++d) {
      if (!allowed[d]) continue;
      const std::size_t t = static_cast<std::size_t>(static_cast<std::int64_t>(c) + off[d]);
      const int nx = x + griddir::kDx[d], ny = y + griddir::kDy[d];
      // t already open through p (offered by another child of p): the same candidate, the
      // same cost (p is closed, g(p) final); pricing it again would integrate the cost layer
      // along p -> t once per such child.
      const CellSearchNode* tn = g.ws_.find(t);
      const bool offered = tn && tn->parent == static_cast<std::uint32_t>(p) && g.ws_.isOpen(*tn);
      // Lower bound of the cost through p: the segment's length (cost() >= it).
      // (sqrt of an exact integer sum: hypot's overflow care is slow and not needed here)
      const double ex = double(nx - px), ey = double(ny - py);
      const double base = gp + std::sqrt(ex * ex + ey * ey) - gc;
      if (!offered)
        relax(
            t, base, 0.0f, static_cast<std::uint32_t>(p),
            [&] {
              const double k = hooks.cost(px, py, nx, ny);
              return k < kInf ? gp + k - gc : kInf;
            },
            [&] { return heuristicAt(nx, ny); });
      // And the plain step from c (Theta*'s path 1), checked when t is popped: with lengths
      // alone path 2 is never costlier (triangle inequality) and this one loses the comparison;
      // with a cost layer (or a forbidden shortcut) it can be cheaper.
      if (p != c)
        relax(
            t, griddir::baseCost(d), 0.0f, static_cast<std::uint32_t>(c),
            [&] { return hooks.cost(x, y, nx, ny); }, [&] { return heuristicAt(nx, ny); });
    }
  }
};

template <class Hooks>
CellSearchResult CellLatticeSearch::searchAnyAngle(const std::vector<GridSource>& sources,
                                                   GridCell target, const SearchParams& p,
                                                   Hooks&& hooks) {
  checkParams(p);
  if (blocked_.empty()) throw InvalidArgument("CellLatticeSearch: search before setMap()");
  CellSearchResult r;
  const std::int64_t pw = static_cast<std::int64_t>(pw_);
  if (lazyFailed_.size() != blocked_.size()) lazyFailed_.assign(blocked_.size(), 0);
  const std::size_t goalIdx =
      inside(target.x, target.y) ? std::size_t(pad(target.x, target.y)) : ~std::size_t(0);
  SearchOutcome o;
  std::unordered_map<std::size_t, std::array<std::uint8_t, 8>> backoff;
  // The obstacle-aware bound (header comment): only where the layer forbids cells.
  CostToGoHeuristic* ctg = nullptr;
  if (p.costHeuristic && p.cellCost && goalIdx != ~std::size_t(0) &&
      (p.heuristic == GridHeuristic::Octile || p.heuristic == GridHeuristic::Euclidean)) {
    const std::size_t cells = std::size_t(width_) * std::size_t(height_);
    bool anyForbidden = false;
    ctgMask_.resize(cells);
    for (std::size_t i = 0; i < cells; ++i) {
      const bool forbidden = !(p.cellCost[i] < std::numeric_limits<float>::infinity());
      anyForbidden = anyForbidden || forbidden;
      ctgMask_[i] = forbidden ? 1 : 0;
    }
    if (anyForbidden) {
      static const HeadingSet kEight(8);
      // 1 / sqrt(4 - 2 sqrt2): octile <= 1.0824 x Euclidean; a hair lower against rounding.
      const double scale = (1.0 - 1e-12) / std::sqrt(4.0 - 2.0 * std::sqrt(2.0));
      anyAngleCtg_.beginBlocked(width_, height_, kEight, ctgMask_.data(), scale);
      // Goal cells: those within hOffset of the target (the heuristic's own goal region).
      const double r = p.hOffset * (1.0 + 1e-9) + 1e-9;
      const int ri = static_cast<int>(std::ceil(r));
      for (int y = std::max(0, target.y - ri); y <= std::min(height_ - 1, target.y + ri); ++y)
        for (int x = std::max(0, target.x - ri); x <= std::min(width_ - 1, target.x + ri); ++x)
          if (std::hypot(double(x - target.x), double(y - target.y)) <= r)
            anyAngleCtg_.addSeed(x, y, 0.0);
      for (const GridSource& s : sources)  // towards the start (CostToGoHeuristic::setFocus)
        if (inside(s.cell.x, s.cell.y)) {
          anyAngleCtg_.setFocus(s.cell.x, s.cell.y);
          break;
        }
      anyAngleCtg_.setTerminate(p.terminate);
      ctg = &anyAngleCtg_;
    }
  }
  auto runWith = [&](auto tag) {
    constexpr GridHeuristic HH = decltype(tag)::value;
    AnyAngleDomain<HH, std::remove_reference_t<Hooks>> dom{
        *this,       sources,      hooks,     target.x,
        target.y,    goalIdx,      p.hOffset, {1, 1 + pw, pw, pw - 1, -1, -1 - pw, -pw, 1 - pw},
        lazyFailed_, lazyTouched_, backoff,   HH == GridHeuristic::Euclidean ? ctg : nullptr};
    o = runAStar(dom, ws_, p);
  };
  switch (p.heuristic) {
    case GridHeuristic::Octile:  // the shortest any-angle distance: Euclidean
    case GridHeuristic::Euclidean:
      runWith(std::integral_constant<GridHeuristic, GridHeuristic::Euclidean>{});
      break;
    case GridHeuristic::Manhattan:
      runWith(std::integral_constant<GridHeuristic, GridHeuristic::Manhattan>{});
      break;
    case GridHeuristic::Zero:
      runWith(std::integral_constant<GridHeuristic, GridHeuristic::Zero>{});
      break;
  }
  for (std::size_t i : lazyTouched_) lazyFailed_[i] = 0;
  lazyTouched_.clear();
  anyAngle_ = true;
  r.status = o.status;
  r.expansions = o.expansions;
  r.maxOpenSize = o.maxOpenSize;
  if (o.haveClosest) {
    r.closest = unpad(o.closest);
    r.closestDistance = o.closestDistance;
  }
  const std::size_t end = o.found ? o.end : o.closest;
  if (o.found || o.haveClosest) {
    r.cost = ws_.find(end)->g;
    reconstruct(end, r.path);
  }
  return r;
}

}  // namespace wmrnav
