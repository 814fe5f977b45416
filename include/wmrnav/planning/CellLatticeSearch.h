// A* / weighted A* / Dijkstra on a 4- or 8-connected cell lattice: the cell-lattice *domain* of
// the one engine (AStarSearch.h), no OMPL inside.
//
// Lattice: cells (x, y), 0 <= x < width, 0 <= y < height, of a row-major blocked/free bitmap
// (index = y * width + x, nonzero = blocked). Moves: the 4 orthogonal neighbours at cost 1 and,
// with connectivity 8, the 4 diagonal neighbours at cost sqrt(2), allowed only when both
// orthogonal cells beside the diagonal are free (no corner cutting). Costs are in cell units.
// State ids are indices of the bitmap padded with a blocked border, so neighbours need no
// bounds checks; the parent code is the direction the cell was entered by.
//
// Memory: the bitmap is copied in setMap(); the search records live in a CellSearchWorkspace
// (flat records, 16-byte heap entries; reset by generation stamps, never cleared per query).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "wmrnav/planning/AStarSearch.h"
#include "wmrnav/planning/CostToGoHeuristic.h"

namespace wmrnav {

struct GridCell {
  int x = 0, y = 0;
  bool operator==(const GridCell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const GridCell& o) const { return !(*this == o); }
};

using CellSearchResult = SearchResult<GridCell>;

/// Move directions, counter-clockwise from +x: 0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S, 7 SE
/// (y up, REP-103). Heading of direction d = d * pi / 4. Odd directions are diagonals.
namespace griddir {
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr double kSqrt2 = 1.41421356237309504880;
inline double heading(int d) { return d <= 4 ? d * (kPi / 4.0) : (d - 8) * (kPi / 4.0); }
inline double baseCost(int d) { return (d & 1) ? kSqrt2 : 1.0; }
}  // namespace griddir

/// A search source with its initial cost (e.g. the distance from a continuous start state).
struct GridSource {
  GridCell cell;
  double g = 0.0;
};

/// Default edge hook: the plain bitmap, no per-edge call.
struct NoEdgeHook {
  static constexpr bool kActive = false;
  double operator()(int, int, int, int, double base) const { return base; }
};
/// Default goal test: the target cell itself.
struct TargetGoal {
  static constexpr bool kActive = false;
  bool operator()(int, int, int) const { return false; }
};
/// Wraps any callable double(x, y, dirIn, dirOut, base) as an active edge hook.
template <class F>
struct EdgeHookFn {
  static constexpr bool kActive = true;
  F f;
  double operator()(int x, int y, int dirIn, int dirOut, double base) {
    return f(x, y, dirIn, dirOut, base);
  }
};
template <class F>
EdgeHookFn<std::decay_t<F>> edgeHook(F&& f) {
  return {std::forward<F>(f)};
}
/// Every source is valid (the default source check of a lazy hook).
struct AllSourcesValid {
  bool operator()(int, int) const { return true; }
};
/// As EdgeHookFn, evaluated lazily (AStarSearch.h, IsLazyDomain): moves are pushed at their
/// base cost and the hook is called for a move only when its target is popped through it. For
/// expensive checks (a plain OMPL validity checker) most generated moves are never checked. The
/// hook must return base or +infinity. `source(x, y)`: the same for the connection into a source
/// cell, asked when the cell is popped as a source (a failed source is not re-seeded).
template <class F, class S = AllSourcesValid>
struct LazyEdgeHookFn {
  static constexpr bool kActive = true;
  static constexpr bool kLazy = true;
  F f;
  S s;
  double operator()(int x, int y, int dirIn, int dirOut, double base) {
    return f(x, y, dirIn, dirOut, base);
  }
  bool source(int x, int y) { return s(x, y); }
};
template <class F>
LazyEdgeHookFn<std::decay_t<F>> lazyEdgeHook(F&& f) {
  return {std::forward<F>(f), {}};
}
template <class F, class S>
LazyEdgeHookFn<std::decay_t<F>, std::decay_t<S>> lazyEdgeHook(F&& f, S&& s) {
  return {std::forward<F>(f), std::forward<S>(s)};
}
namespace detail {
template <class H>
constexpr bool hookIsLazy() {
  return IsLazyDomain<H>::value;
}
}  // namespace detail
/// Wraps any callable bool(x, y, dirIn) as an active goal test.
template <class F>
struct GoalTestFn {
  static constexpr bool kActive = true;
  F f;
  bool operator()(int x, int y, int dirIn) { return f(x, y, dirIn); }
};
template <class F>
GoalTestFn<std::decay_t<F>> goalTest(F&& f) {
  return {std::forward<F>(f)};
}

class CellLatticeSearch {
 public:
  CellLatticeSearch() = default;
  CellLatticeSearch(int width, int height, const std::uint8_t* blocked) {
    setMap(width, height, blocked);
  }
  CellLatticeSearch(int width, int height, const std::vector<std::uint8_t>& blocked) {
    setMap(width, height, blocked);
  }
  /// Replaces the map (sizes the workspace once per map size); blocked = nullptr: every cell
  /// free. Throws InvalidArgument on a bad size.
  void setMap(int width, int height, const std::uint8_t* blocked);
  void setMap(int width, int height, const std::vector<std::uint8_t>& blocked);
  /// Changes one cell without reallocation.
  void setBlocked(int x, int y, bool blocked);

  int width() const { return width_; }
  int height() const { return height_; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool blocked(int x, int y) const { return !inside(x, y) || blocked_[pad(x, y)] != 0; }
  /// Bytes of search state per cell (workspace record + heap position + bitmap).
  static constexpr std::size_t bytesPerCell() { return sizeof(CellSearchNode) + 4 + 1; }
  const CellSearchWorkspace& workspace() const { return ws_; }

  /// Single-source, single-goal search on the bitmap. Throws InvalidArgument for bad params.
  CellSearchResult search(GridCell start, GridCell goal, const SearchParams& params = {});

  /// General form. `hook(x, y, dirIn, dirOut, base)` is called for each move from (x, y) in
  /// direction dirOut that the bitmap allows and that could improve the target's g; dirIn is the
  /// direction (x, y) was entered by (-1 at a source). It returns the move's cost (>= base) or
  /// +infinity to forbid it. `isGoal(x, y, dirIn)` (when Goal::kActive) replaces the
  /// "cell == target" test; `target` then only steers the heuristic.
  template <class Hook = NoEdgeHook, class Goal = TargetGoal>
  CellSearchResult search(const std::vector<GridSource>& sources, GridCell target,
                          const SearchParams& params, Hook&& hook = Hook{}, Goal&& isGoal = Goal{});

  /// Any-angle form (Lazy Theta*; AnyAngleCellSearch.h, include it to call this): paths are cell
  /// centres joined by straight segments of any direction; `hooks` gives their cost, line of
  /// sight and the goal test. The path holds the segments' end cells only.
  template <class Hooks>
  CellSearchResult searchAnyAngle(const std::vector<GridSource>& sources, GridCell target,
                                  const SearchParams& params, Hooks&& hooks);

  /// Visits every cell expanded by the last search: f(cell, parent); parent == cell at sources.
  template <class F>
  void forEachExpanded(F&& f) const;
  /// Path from a source to `cell` through the parents of the last search (empty if not reached).
  std::vector<GridCell> pathTo(GridCell cell) const;

 private:
  static constexpr std::uint32_t kFromSource = 0xffffffffu;
  std::uint32_t pad(int x, int y) const {
    return static_cast<std::uint32_t>(y + 1) * pw_ + static_cast<std::uint32_t>(x + 1);
  }
  GridCell unpad(std::size_t p) const {
    return {static_cast<int>(p % pw_) - 1, static_cast<int>(p / pw_) - 1};
  }
  std::size_t parentId(std::size_t id, std::uint32_t code) const {
    if (code == kFromSource) return id;
    if (anyAngle_) return code;  // any-angle: the parent's cell id
    return id - static_cast<std::ptrdiff_t>(griddir::kDx[code]) -
           static_cast<std::ptrdiff_t>(griddir::kDy[code]) * pw_;
  }
  void reconstruct(std::size_t end, std::vector<GridCell>& out) const;
  // Lazy hooks: per padded cell, bit d = the move into it in direction d was checked invalid
  // (cleared after each search through lazyTouched_).
  std::vector<std::uint8_t> lazyFailed_;
  std::vector<std::size_t> lazyTouched_;
  // The any-angle search's obstacle-aware bound (AnyAngleCellSearch.h): its Dijkstra and the
  // cost layer's +inf cells it runs on.
  CostToGoHeuristic anyAngleCtg_;
  std::vector<std::uint8_t> ctgMask_;
  static void checkParams(const SearchParams& p);

  template <GridHeuristic H, bool Conn8, class Hook, class Goal>
  struct Domain;
  template <GridHeuristic H, class Hooks>
  struct AnyAngleDomain;
  bool anyAngle_ = false;  // the last search was any-angle (parent codes are cell ids)
  template <GridHeuristic H, bool Conn8, class Hook, class Goal>
  void run(const std::vector<GridSource>& sources, GridCell target, const SearchParams& p,
           Hook& hook, Goal& isGoal, CellSearchResult& r);

  int width_ = 0, height_ = 0;
  std::uint32_t pw_ = 0, ph_ = 0;
  std::vector<std::uint8_t> blocked_;
  CellSearchWorkspace ws_;
  std::vector<GridSource> single_;  // search(start, goal)'s one source, reused (no allocation)
};

// ---- implementation of the templates ----------------------------------------------------------

namespace detail {
template <GridHeuristic H>
inline double gridHeuristic(int dx, int dy) {
  dx = dx < 0 ? -dx : dx;
  dy = dy < 0 ? -dy : dy;
  if constexpr (H == GridHeuristic::Octile) {
    const int mn = dx < dy ? dx : dy, mx = dx < dy ? dy : dx;
    return mx + (griddir::kSqrt2 - 1.0) * mn;
  } else if constexpr (H == GridHeuristic::Euclidean) {
    return std::sqrt(double(dx) * dx + double(dy) * dy);
  } else if constexpr (H == GridHeuristic::Manhattan) {
    return double(dx + dy);
  } else {
    return 0.0;
  }
}
/// The heuristic of both cell domains (8-connected and any-angle): max(0, h - hOffset).
template <GridHeuristic H>
inline double offsetHeuristic(int dx, int dy, double hOffset) {
  double v = gridHeuristic<H>(dx, dy);
  if (hOffset > 0.0) v = v > hOffset ? v - hOffset : 0.0;
  return v;
}
}  // namespace detail

template <GridHeuristic H, bool Conn8, class Hook, class Goal>
struct CellLatticeSearch::Domain {
  const CellLatticeSearch& g;
  const std::vector<GridSource>& sources;
  Hook& hook;
  Goal& goal;
  int tx, ty;
  std::size_t goalIdx;
  double hOffset;
  std::int64_t off[8];
  std::vector<std::uint8_t>* failed = nullptr;  // lazy hooks only
  std::vector<std::size_t>* touched = nullptr;
  const float* cost = nullptr;  // SearchParams::cellCost (unpadded, row-major)
  std::int64_t costOff[8] = {};

  // The cost layer's index of a padded id.
  std::size_t costIndex(std::size_t id) const {
    return (id / g.pw_ - 1) * static_cast<std::size_t>(g.width_) + (id % g.pw_ - 1);
  }
  // Move of direction d into `to` from `from` (padded ids): length x (1 + mean of both ends).
  double moveCost(std::size_t from, int d) const {
    const double base = (d & 1) ? griddir::kSqrt2 : 1.0;
    if (!cost) return base;
    const std::size_t i = costIndex(from);
    return base * (1.0 + 0.5 * (double(cost[i]) + double(cost[i + costOff[d]])));
  }
  std::vector<std::size_t> badSources{};  // lazy hooks: source cells whose check failed

  static constexpr bool kLazy = detail::hookIsLazy<std::decay_t<Hook>>();

  std::size_t stateCount() const { return g.blocked_.size(); }
  template <class Push>
  void seed(Push&& push) {
    for (const GridSource& s : sources) {
      if (g.blocked(s.cell.x, s.cell.y)) continue;
      push(g.pad(s.cell.x, s.cell.y), s.g, 0.0f, kFromSource);
    }
  }
  double heuristicAt(int x, int y) const {
    return detail::offsetHeuristic<H>(x - tx, y - ty, hOffset);
  }
  double heuristic(std::size_t id) const {
    return heuristicAt(static_cast<int>(id % g.pw_) - 1, static_cast<int>(id / g.pw_) - 1);
  }
  bool counts(std::size_t) const { return true; }
  // The engine asks closeness() of every popped cell just before expanding it: its coordinates
  // are kept for expand() (one division per expansion).
  std::size_t lastId = ~std::size_t(0);
  int lastX = 0, lastY = 0;
  void coords(std::size_t id, int& x, int& y) {
    if (id != lastId) {
      lastId = id;
      lastX = static_cast<int>(id % g.pw_) - 1;
      lastY = static_cast<int>(id / g.pw_) - 1;
    }
    x = lastX;
    y = lastY;
  }
  double closeness(std::size_t id) {
    int x, y;
    coords(id, x, y);
    return detail::gridHeuristic<GridHeuristic::Octile>(x - tx, y - ty);
  }
  bool isGoal(std::size_t id, const CellSearchNode& n) {
    if constexpr (std::decay_t<Goal>::kActive) {
      const int x = static_cast<int>(id % g.pw_) - 1, y = static_cast<int>(id / g.pw_) - 1;
      return goal(x, y, n.parent == kFromSource ? -1 : static_cast<int>(n.parent));
    } else {
      return id == goalIdx;
    }
  }
  // Lazy hooks: the move that reached `id` (its parent code) is checked when `id` is popped.
  bool sourceFailed(std::size_t id) const {
    for (std::size_t b : badSources)
      if (b == id) return true;
    return false;
  }
  template <class NodeOf>
  bool edgeValid(std::size_t id, const CellSearchNode& n, NodeOf&& nodeOf) {
    if (n.parent == kFromSource) {
      if (hook.source(static_cast<int>(id % g.pw_) - 1, static_cast<int>(id / g.pw_) - 1))
        return true;
      badSources.push_back(id);
      return false;
    }
    const int d = static_cast<int>(n.parent);
    const std::size_t p = static_cast<std::size_t>(static_cast<std::int64_t>(id) - off[d]);
    const CellSearchNode& pn = nodeOf(p);
    const int px = static_cast<int>(p % g.pw_) - 1, py = static_cast<int>(p / g.pw_) - 1;
    const int dirIn = pn.parent == kFromSource ? -1 : static_cast<int>(pn.parent);
    const double base = (d & 1) ? griddir::kSqrt2 : 1.0;
    if (hook(px, py, dirIn, d, base) < std::numeric_limits<double>::infinity()) return true;
    std::uint8_t& f = (*failed)[id];
    if (!f) touched->push_back(id);
    f = static_cast<std::uint8_t>(f | (1u << d));
    return false;
  }
  // After an invalid move into `id`: the best remaining way in from a closed neighbour (whose
  // relaxation the failed entry had pruned) or from a source; open neighbours relax it later.
  template <class ClosedNode, class Push>
  void reopen(std::size_t id, ClosedNode&& closedNode, Push&& push) {
    const std::uint8_t* blk = g.blocked_.data();
    const std::uint8_t bad = (*failed)[id];
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t code = 0;
    for (const GridSource& s : sources)
      if (!g.blocked(s.cell.x, s.cell.y) && g.pad(s.cell.x, s.cell.y) == id && s.g < best &&
          !sourceFailed(id)) {
        best = s.g;
        code = kFromSource;
      }
    for (int d = 0; d < 8; d += (Conn8 ? 1 : 2)) {
      if (bad & (1u << d)) continue;
      const std::size_t p = static_cast<std::size_t>(static_cast<std::int64_t>(id) - off[d]);
      if (blk[p]) continue;
      if ((d & 1) && (blk[p + off[d - 1]] || blk[p + off[(d + 1) & 7]])) continue;
      const CellSearchNode* pn = closedNode(p);
      if (!pn) continue;
      const double c = pn->g + moveCost(p, d);
      if (c < best) {
        best = c;
        code = static_cast<std::uint32_t>(d);
      }
    }
    if (best < std::numeric_limits<double>::infinity()) push(best, 0.0f, code);
  }
  template <class Relax>
  void expand(std::size_t c, const CellSearchNode& n, Relax&& relax) {
    // Lazy hooks (a plain OMPL checker): each expansion costs far more in its edge checks than
    // in the loop, so one compact loop instead of the unrolled moves (a small search's cold
    // instruction-cache footprint: the unrolled copies were ~3 KB touched per solve).
    if constexpr (kLazy) {
      (void)n;
      expandLoop(c, relax);
    } else if (cost) {
      expandAll<true>(c, n, relax, std::make_integer_sequence<int, 8>{});
    } else {
      // Without a cost layer (the MovingAI fast path) the per-move cost test is compiled out.
      expandAll<false>(c, n, relax, std::make_integer_sequence<int, 8>{});
    }
  }
  // The cost layer at cell (cx, cy): its index and half its extra cost; false: never entered.
  bool costAt(int cx, int cy, std::size_t& ci, double& half) const {
    ci = static_cast<std::size_t>(cy) * static_cast<std::size_t>(g.width_) +
         static_cast<std::size_t>(cx);
    half = 0.5 * double(cost[ci]);
    return half < std::numeric_limits<double>::infinity();
  }
  // The moves of expandAll in the same order (0..7) with the same costs, as a runtime loop.
  template <class Relax>
  void expandLoop(std::size_t c, Relax& relax) {
    // Bit d: the move in direction d is allowed (orthogonal: the target is free; diagonal: it
    // and both orthogonal cells beside it are free).
    const std::uint8_t* blk = g.blocked_.data();
    unsigned allowed = 0;
    for (int d = 0; d < 8; d += 2)
      if (!blk[c + off[d]]) allowed |= 1u << d;
    if constexpr (Conn8)
      for (int d = 1; d < 8; d += 2)
        if ((allowed >> (d - 1) & 1u) && (allowed >> ((d + 1) & 7) & 1u) && !blk[c + off[d]])
          allowed |= 1u << d;
    int cx, cy;
    coords(c, cx, cy);
    std::size_t ci = 0;
    double half = 0.0;
    if (cost && !costAt(cx, cy, ci, half)) return;
    for (int d = 0; d < 8; d += (Conn8 ? 1 : 2)) {
      if (!(allowed >> d & 1u)) continue;
      double base = (d & 1) ? griddir::kSqrt2 : 1.0;
      if (cost) {
        base *= 1.0 + half + 0.5 * double(cost[ci + costOff[d]]);
        if (!(base < std::numeric_limits<double>::infinity())) continue;
      }
      const std::size_t t = static_cast<std::size_t>(static_cast<std::int64_t>(c) + off[d]);
      const int nx = cx + griddir::kDx[d], ny = cy + griddir::kDy[d];
      relax(
          t, base, 0.0f, static_cast<std::uint32_t>(d), [base] { return base; },
          [&] { return heuristicAt(nx, ny); });
    }
  }
  // The eight directions unrolled at compile time (in the order 0..7, which the tie-breaks
  // depend on): each move's base cost, offsets and heuristic step are constants.
  template <bool Cost, class Relax, int... Ds>
  void expandAll(std::size_t c, const CellSearchNode& n, Relax& relax,
                 std::integer_sequence<int, Ds...>) {
    const std::uint8_t* blk = g.blocked_.data();
    const bool freeE = !blk[c + off[0]], freeN = !blk[c + off[2]];
    const bool freeW = !blk[c + off[4]], freeS = !blk[c + off[6]];
    bool allowed[8] = {freeE, false, freeN, false, freeW, false, freeS, false};
    if constexpr (Conn8) {
      allowed[1] = freeE && freeN && !blk[c + off[1]];
      allowed[3] = freeN && freeW && !blk[c + off[3]];
      allowed[5] = freeW && freeS && !blk[c + off[5]];
      allowed[7] = freeS && freeE && !blk[c + off[7]];
    }
    // The cell's coordinates once per expansion: the neighbours' heuristics follow from them.
    int cx, cy;
    coords(c, cx, cy);
    int dirIn = -1;
    if constexpr (std::decay_t<Hook>::kActive)
      dirIn = n.parent == kFromSource ? -1 : static_cast<int>(n.parent);
    // The cost layer (SearchParams::cellCost): length x (1 + mean of both ends).
    std::size_t ci = 0;
    double half = 0.0;
    if constexpr (Cost) {
      ci = static_cast<std::size_t>(cy) * static_cast<std::size_t>(g.width_) +
           static_cast<std::size_t>(cx);
      half = 0.5 * double(cost[ci]);
      if (!(half < std::numeric_limits<double>::infinity())) return;  // a forbidden cell
    }
    (move<Cost, Ds>(c, allowed[Ds], cx, cy, dirIn, ci, half, relax), ...);
  }
  template <bool Cost, int D, class Relax>
  void move(std::size_t c, bool allowed, int cx, int cy, int dirIn, std::size_t ci, double half,
            Relax& relax) {
    if constexpr (!Conn8 && (D & 1)) return;
    if (!allowed) return;
    double base = (D & 1) ? griddir::kSqrt2 : 1.0;
    if constexpr (Cost) {
      base *= 1.0 + half + 0.5 * double(cost[ci + costOff[D]]);
      if (!(base < std::numeric_limits<double>::infinity())) return;
    }
    const std::size_t t = static_cast<std::size_t>(static_cast<std::int64_t>(c) + off[D]);
    auto ht = [&] { return heuristicAt(cx + griddir::kDx[D], cy + griddir::kDy[D]); };
    if constexpr (kLazy) {
      relax(
          t, base, 0.0f, static_cast<std::uint32_t>(D), [base] { return base; }, ht);
    } else if constexpr (std::decay_t<Hook>::kActive) {
      relax(
          t, base, 0.0f, static_cast<std::uint32_t>(D),
          [&] { return hook(cx, cy, dirIn, D, base); }, ht);
    } else {
      (void)dirIn;
      relax(
          t, base, 0.0f, static_cast<std::uint32_t>(D), [base] { return base; }, ht);
    }
  }
};

template <GridHeuristic H, bool Conn8, class Hook, class Goal>
void CellLatticeSearch::run(const std::vector<GridSource>& sources, GridCell target,
                            const SearchParams& p, Hook& hook, Goal& isGoal, CellSearchResult& r) {
  const std::int64_t pw = static_cast<std::int64_t>(pw_);
  Domain<H, Conn8, Hook, Goal> dom{
      *this,
      sources,
      hook,
      isGoal,
      target.x,
      target.y,
      inside(target.x, target.y) ? std::size_t(pad(target.x, target.y)) : ~std::size_t(0),
      p.hOffset,
      {1, 1 + pw, pw, pw - 1, -1, -1 - pw, -pw, 1 - pw}};
  if (p.cellCost) {
    const std::int64_t w = width_;
    dom.cost = p.cellCost;
    const std::int64_t co[8] = {1, 1 + w, w, w - 1, -1, -1 - w, -w, 1 - w};
    std::copy(co, co + 8, dom.costOff);
  }
  if constexpr (decltype(dom)::kLazy) {
    if (lazyFailed_.size() != blocked_.size()) lazyFailed_.assign(blocked_.size(), 0);
    if (lazyTouched_.capacity() == 0) lazyTouched_.reserve(32);  // no reallocation chain
    dom.failed = &lazyFailed_;
    dom.touched = &lazyTouched_;
  }
  const SearchOutcome o = runAStar(dom, ws_, p);
  anyAngle_ = false;
  for (std::size_t i : lazyTouched_) lazyFailed_[i] = 0;
  lazyTouched_.clear();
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
}

template <class Hook, class Goal>
CellSearchResult CellLatticeSearch::search(const std::vector<GridSource>& sources, GridCell target,
                                           const SearchParams& p, Hook&& hook, Goal&& isGoal) {
  checkParams(p);
  CellSearchResult r;
  const bool c8 = p.connectivity == 8;
#define WMRNAV_CELL_RUN(HH)                                \
  do {                                                     \
    if (c8)                                                \
      run<HH, true>(sources, target, p, hook, isGoal, r);  \
    else                                                   \
      run<HH, false>(sources, target, p, hook, isGoal, r); \
  } while (0)
  switch (p.heuristic) {
    case GridHeuristic::Octile:
      WMRNAV_CELL_RUN(GridHeuristic::Octile);
      break;
    case GridHeuristic::Euclidean:
      WMRNAV_CELL_RUN(GridHeuristic::Euclidean);
      break;
    case GridHeuristic::Manhattan:
      WMRNAV_CELL_RUN(GridHeuristic::Manhattan);
      break;
    case GridHeuristic::Zero:
      WMRNAV_CELL_RUN(GridHeuristic::Zero);
      break;
  }
#undef WMRNAV_CELL_RUN
  return r;
}

template <class F>
void CellLatticeSearch::forEachExpanded(F&& f) const {
  ws_.forEachClosed([&](std::size_t id, const CellSearchNode& n) {
    f(unpad(id), unpad(parentId(id, n.parent)));
  });
}

}  // namespace wmrnav
