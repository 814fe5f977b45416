// BENCHMARK-ONLY BASELINE (not part of the library): the flat-array GridAStar as it was before
// the one-engine rewrite (git 3c7fcce^: include/wmrnav/planning/GridAStar.h), in namespace
// wmrnav::baseline, so bench_astar can run today's engine and this one on the same scenario
// files in one process and report their ratio per map (issue 11, "search speed no worse than
// today"). Kept verbatim apart from the namespace; do not use it elsewhere.
//
// A* / weighted A* / Dijkstra on an 4- or 8-connected grid lattice (no OMPL inside).
//
// Lattice: cells (x, y), 0 <= x < width, 0 <= y < height, of a row-major blocked/free bitmap
// (index = y * width + x, nonzero = blocked). Moves: the 4 orthogonal neighbours at cost 1 and,
// with connectivity 8, the 4 diagonal neighbours at cost sqrt(2), allowed only when both
// orthogonal cells beside the diagonal are free (no corner cutting). Costs are in cell units.
//
// Mapping of the paper's Section 3.1 (Steps 1-13) onto the code (GridAStar::run):
//   Step 1   OPEN = `heap_` (4-ary min-heap on f, ties broken towards larger g), seeded with the
//            source(s), g(n0) = 0 (or the source's given cost), f(n0) = w h(n0). CLOSE is not a
//            separate array: a cell is closed when its generation stamp equals `closedStamp`.
//   Step 2   `while (heapSize_ > 0)`; an exhausted OPEN returns NoPath (the "fail plan").
//   Step 3   pop the minimum-f cell x and mark it closed; goal test on x (goal popped, not
//            generated, so the cost is optimal with an admissible, consistent heuristic).
//   Step 4-5 loop over the 8 (or 4) neighbour offsets of x; the bitmap is padded with a blocked
//            border so no bounds checks are needed.
//   Step 6   skip y_i if closed (stamp == closedStamp). Closed cells are never re-opened: with
//            the consistent heuristics (octile, euclidean, zero) they already have optimal g;
//            weighted A* without re-opening stays within w * optimal.
//   Step 7   g^(y_i) = g(x) + dis(x, y_i) (1 or sqrt(2), or the edge hook's cost).
//   Step 8-10 k = "y_i new" (stamp older than this query: push) or "g^ < g(y_i)" (decrease-key in
//            place); then parent(y_i) = x and g(y_i) = g^.
//   Step 11-13 reconstructPath(): P(1) = goal, P(i+1) = parent(P(i)) until a source, reversed.
//
// Memory: all per-cell search state is allocated in setMap() and reused by every query; a new
// query bumps a generation counter instead of clearing arrays, so search() does not allocate
// inside the loop (only the returned path vector). Per cell: g (double, 8 B) + parent (4 B) +
// stamp (4 B) + heap position (4 B) + bitmap (1 B) = 21 B. The heap holds at most one entry per
// cell (decrease-key, no duplicates), so its storage is reserved once as well.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace baseline {

enum class GridHeuristic {
  Octile,     ///< max(dx,dy) + (sqrt2 - 1) min(dx,dy): exact on an empty 8-grid (default)
  Euclidean,  ///< sqrt(dx^2 + dy^2): admissible, weaker than octile on 8-grids
  Manhattan,  ///< dx + dy: exact on an empty 4-grid; NOT admissible with connectivity 8
  Zero        ///< Dijkstra
};
/// "octile", "euclidean", "manhattan", "zero" (or "dijkstra"); throws InvalidArgument.
GridHeuristic parseGridHeuristic(const std::string& name);
const char* toString(GridHeuristic h);

enum class GridSearchStatus {
  Found,           ///< path to a goal cell
  NoPath,          ///< OPEN exhausted: goal unreachable from every source
  ExpansionLimit,  ///< maxExpansions reached first
  Terminated,      ///< the terminate callback returned true
  InvalidStart,    ///< no source on a free cell inside the grid
  InvalidGoal      ///< goal cell blocked or outside the grid (single-goal search)
};
const char* toString(GridSearchStatus s);

struct GridCell {
  int x = 0, y = 0;
  bool operator==(const GridCell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const GridCell& o) const { return !(*this == o); }
};

/// Move directions, counter-clockwise from +x: 0 E, 1 NE, 2 N, 3 NW, 4 W, 5 SW, 6 S, 7 SE
/// (y up, REP-103). Heading of direction d = d * pi / 4. Odd directions are diagonals.
namespace griddir {
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr double kSqrt2 = 1.41421356237309504880;
inline double heading(int d) { return d <= 4 ? d * (kPi / 4.0) : (d - 8) * (kPi / 4.0); }
inline double baseCost(int d) { return (d & 1) ? kSqrt2 : 1.0; }
}  // namespace griddir

struct GridSearchParams {
  int connectivity = 8;  ///< 4 or 8
  GridHeuristic heuristic = GridHeuristic::Octile;
  double weight = 1.0;              ///< f = g + weight * h, weight >= 1
  std::uint64_t maxExpansions = 0;  ///< 0 = unlimited
  /// Polled every `checkInterval` expansions; returning true stops the search (Terminated).
  std::function<bool()> terminate;
  std::uint32_t checkInterval = 2048;
  /// Called at the same interval with (expansions so far, current OPEN size), e.g. for OMPL
  /// progress properties.
  std::function<void(std::uint64_t, std::size_t)> progress;
  /// The heuristic is max(0, h - hOffset): keeps it admissible when any cell within hOffset
  /// (cell units) of the target satisfies the goal test.
  double hOffset = 0.0;
};

/// A search source with its initial cost (e.g. the distance from a continuous start state).
struct GridSource {
  GridCell cell;
  double g = 0.0;
};

struct GridSearchResult {
  GridSearchStatus status = GridSearchStatus::NoPath;
  /// Found: sources' cell .. goal cell. Otherwise: path to `closest` (empty if nothing expanded).
  std::vector<GridCell> path;
  double cost = std::numeric_limits<double>::infinity();  ///< g of path.back() (cell units)
  std::uint64_t expansions = 0;
  std::size_t maxOpenSize = 0;
  /// Expanded cell with the smallest (unweighted) heuristic to the target: the end point of an
  /// approximate solution.
  GridCell closest;
  double closestH = std::numeric_limits<double>::infinity();
  bool found() const { return status == GridSearchStatus::Found; }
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

/// Wraps any callable double(x, y, dirIn, dirOut, base) as an active edge hook (lambdas can't
/// carry kActive themselves).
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
/// Wraps any callable bool(x, y, dirIn) as an active goal test (dirIn as for the edge hook).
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

class GridAStar {
 public:
  GridAStar() = default;
  /// Copies the bitmap (row-major, nonzero = blocked) and allocates the search state.
  GridAStar(int width, int height, const std::uint8_t* blocked) { setMap(width, height, blocked); }
  GridAStar(int width, int height, const std::vector<std::uint8_t>& blocked) {
    setMap(width, height, blocked);
  }
  /// Replaces the map; allocates only when the size changes. Throws InvalidArgument on bad size.
  void setMap(int width, int height, const std::uint8_t* blocked);
  void setMap(int width, int height, const std::vector<std::uint8_t>& blocked);
  /// Changes one cell without reallocation.
  void setBlocked(int x, int y, bool blocked);

  int width() const { return width_; }
  int height() const { return height_; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool blocked(int x, int y) const { return !inside(x, y) || blocked_[pad(x, y)] != 0; }
  /// Bytes of search state per cell (g, parent, stamp, heap position, bitmap).
  static constexpr std::size_t bytesPerCell() {
    return sizeof(NodeState) + sizeof(std::uint32_t) + 1;
  }

  /// Single-source, single-goal search on the bitmap. Throws InvalidArgument for bad params
  /// (connectivity not 4/8, weight < 1 or not finite) or an empty map.
  GridSearchResult search(GridCell start, GridCell goal, const GridSearchParams& params = {});

  /// General form. `hook(x, y, dirIn, dirOut, base)` is called for each move from (x, y) in
  /// direction dirOut that the bitmap allows (target free, no corner cutting) and that could
  /// improve the target's g; dirIn is the direction (x, y) was entered by (-1 at a source).
  /// It returns the move's cost, which must be >= base (so the heuristic stays admissible), or
  /// +infinity to forbid the move. Results may depend on dirIn (e.g. rotation in place); the
  /// search stays on cells, so a cell's entry direction is the one of its best parent.
  /// `isGoal(x, y, dirIn)` (when Goal::kActive) replaces the "cell == target" goal test; `target`
  /// then only steers the heuristic. Sources on blocked cells are ignored.
  template <class Hook = NoEdgeHook, class Goal = TargetGoal>
  GridSearchResult search(const std::vector<GridSource>& sources, GridCell target,
                          const GridSearchParams& params, Hook&& hook = Hook{},
                          Goal&& isGoal = Goal{});

  /// Visits every cell expanded (closed) by the last search: f(cell, parent); parent == cell for
  /// sources.
  template <class F>
  void forEachExpanded(F&& f) const;
  /// Path from a source to `cell` through the parents of the last search (cell must have been
  /// reached by it).
  std::vector<GridCell> pathTo(GridCell cell) const;

 private:
  struct NodeState {
    double g;
    std::uint32_t parent;  // padded index
    std::uint32_t stamp;   // == openStamp_: open/seen this query; == openStamp_ + 1: closed
  };
  struct HeapEntry {
    std::uint64_t key;  // f quantised to 2^-20 cell: exact ties, so the g tie-break works
    float g;            // tie-break only (larger g first)
    std::uint32_t cell;
  };
  static bool before(const HeapEntry& a, const HeapEntry& b) {
    return a.key < b.key || (a.key == b.key && a.g > b.g);
  }
  static std::uint64_t quantise(double f) {
    return static_cast<std::uint64_t>(f * 1048576.0 + 0.5);
  }

  std::uint32_t pad(int x, int y) const {
    return static_cast<std::uint32_t>(y + 1) * pw_ + static_cast<std::uint32_t>(x + 1);
  }
  GridCell unpad(std::uint32_t p) const {
    return {static_cast<int>(p % pw_) - 1, static_cast<int>(p / pw_) - 1};
  }
  static void checkParams(const GridSearchParams& p);  // throws InvalidArgument
  void beginQuery();
  void heapPush(const HeapEntry& e);
  HeapEntry heapPop();
  void heapDecrease(std::uint32_t pos, const HeapEntry& e);
  void reconstruct(std::uint32_t end, std::vector<GridCell>& out) const;

  template <GridHeuristic H, bool Conn8, class Hook, class Goal>
  void run(const std::vector<GridSource>& sources, GridCell target, const GridSearchParams& p,
           Hook& hook, Goal& isGoal, GridSearchResult& r);

  int width_ = 0, height_ = 0;
  std::uint32_t pw_ = 0, ph_ = 0;  // padded size
  std::vector<std::uint8_t> blocked_;
  std::vector<NodeState> state_;
  std::vector<std::uint32_t> heapPos_;
  std::vector<HeapEntry> heap_;
  std::size_t heapSize_ = 0;
  std::uint32_t openStamp_ = 0;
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
}  // namespace detail

inline void GridAStar::heapPush(const HeapEntry& e) {
  std::size_t i = heapSize_++;
  while (i > 0) {
    const std::size_t parent = (i - 1) >> 2;
    if (!before(e, heap_[parent])) break;
    heap_[i] = heap_[parent];
    heapPos_[heap_[i].cell] = static_cast<std::uint32_t>(i);
    i = parent;
  }
  heap_[i] = e;
  heapPos_[e.cell] = static_cast<std::uint32_t>(i);
}

inline void GridAStar::heapDecrease(std::uint32_t pos, const HeapEntry& e) {
  std::size_t i = pos;
  while (i > 0) {
    const std::size_t parent = (i - 1) >> 2;
    if (!before(e, heap_[parent])) break;
    heap_[i] = heap_[parent];
    heapPos_[heap_[i].cell] = static_cast<std::uint32_t>(i);
    i = parent;
  }
  heap_[i] = e;
  heapPos_[e.cell] = static_cast<std::uint32_t>(i);
}

inline GridAStar::HeapEntry GridAStar::heapPop() {
  const HeapEntry top = heap_[0];
  const HeapEntry last = heap_[--heapSize_];
  const std::size_t n = heapSize_;
  if (n == 0) return top;
  std::size_t i = 0;
  for (;;) {
    const std::size_t c = 4 * i + 1;
    if (c >= n) break;
    std::size_t best = c;
    const std::size_t end = c + 4 < n ? c + 4 : n;
    for (std::size_t k = c + 1; k < end; ++k)
      if (before(heap_[k], heap_[best])) best = k;
    if (!before(heap_[best], last)) break;
    heap_[i] = heap_[best];
    heapPos_[heap_[i].cell] = static_cast<std::uint32_t>(i);
    i = best;
  }
  heap_[i] = last;
  heapPos_[last.cell] = static_cast<std::uint32_t>(i);
  return top;
}

template <GridHeuristic H, bool Conn8, class Hook, class Goal>
void GridAStar::run(const std::vector<GridSource>& sources, GridCell target,
                    const GridSearchParams& p, Hook& hook, Goal& isGoal, GridSearchResult& r) {
  constexpr bool kHook = std::decay_t<Hook>::kActive;
  constexpr bool kGoalTest = std::decay_t<Goal>::kActive;
  const std::uint32_t open = openStamp_, closed = openStamp_ + 1;
  const std::int32_t pw = static_cast<std::int32_t>(pw_);
  const std::int32_t off[8] = {1, 1 + pw, pw, pw - 1, -1, -1 - pw, -pw, 1 - pw};
  const double w = p.weight;
  const double hOffset = p.hOffset;
  const int tx = target.x, ty = target.y;
  const std::uint32_t goalIdx = inside(tx, ty) ? pad(tx, ty) : 0xffffffffu;
  auto h = [&](int x, int y) {
    double v = detail::gridHeuristic<H>(x - tx, y - ty);
    if (hOffset > 0.0) v = v > hOffset ? v - hOffset : 0.0;
    return v;
  };
  const std::uint8_t* blk = blocked_.data();
  NodeState* st = state_.data();

  // Step 1: OPEN <- sources.
  for (const GridSource& s : sources) {
    if (blocked(s.cell.x, s.cell.y)) continue;
    const std::uint32_t c = pad(s.cell.x, s.cell.y);
    NodeState& n = st[c];
    if (n.stamp == open) {
      if (s.g >= n.g) continue;
      n.g = s.g;
      heapDecrease(heapPos_[c], {quantise(s.g + w * h(s.cell.x, s.cell.y)), float(s.g), c});
    } else {
      n = {s.g, c, open};
      heapPush({quantise(s.g + w * h(s.cell.x, s.cell.y)), float(s.g), c});
    }
  }
  if (heapSize_ == 0) {
    r.status = GridSearchStatus::InvalidStart;
    return;
  }
  r.maxOpenSize = heapSize_;

  const std::uint64_t maxExp = p.maxExpansions;
  const std::uint32_t interval = p.checkInterval ? p.checkInterval : 2048;
  std::uint32_t countdown = interval;
  const bool hasTerminate = static_cast<bool>(p.terminate);
  const bool hasCallbacks = hasTerminate || static_cast<bool>(p.progress);
  std::uint64_t expansions = 0;
  std::uint32_t bestIdx = 0xffffffffu;
  double bestH = std::numeric_limits<double>::infinity(), bestG = 0.0;
  std::size_t maxOpen = heapSize_;

  while (heapSize_ > 0) {  // Step 2
    // Step 3: x = argmin f; CLOSE <- x.
    const HeapEntry top = heapPop();
    const std::uint32_t c = top.cell;
    NodeState& cur = st[c];
    cur.stamp = closed;
    ++expansions;
    const int cx = static_cast<int>(c % pw_) - 1, cy = static_cast<int>(c / pw_) - 1;
    const double g = cur.g;
    {
      const double hc = detail::gridHeuristic<GridHeuristic::Octile>(cx - tx, cy - ty);
      if (hc < bestH || (hc == bestH && g < bestG)) {
        bestH = hc;
        bestG = g;
        bestIdx = c;
      }
    }
    int dirIn = -1;
    if constexpr (kHook || kGoalTest) {
      if (cur.parent != c) {
        const std::int32_t d = static_cast<std::int32_t>(c) - static_cast<std::int32_t>(cur.parent);
        for (int k = 0; k < 8; ++k)
          if (off[k] == d) dirIn = k;
      }
    }
    bool done = false;
    if constexpr (kGoalTest) {
      done = isGoal(cx, cy, dirIn);
    } else {
      done = (c == goalIdx);
    }
    if (done) {
      r.status = GridSearchStatus::Found;
      r.cost = g;
      reconstruct(c, r.path);  // Steps 11-13
      r.expansions = expansions;
      r.maxOpenSize = maxOpen;
      r.closest = unpad(bestIdx);
      r.closestH = bestH;
      return;
    }
    if (maxExp && expansions >= maxExp) {
      r.status = GridSearchStatus::ExpansionLimit;
      break;
    }
    if (hasCallbacks && --countdown == 0) {
      countdown = interval;
      if (p.progress) p.progress(expansions, heapSize_);
      if (hasTerminate && p.terminate()) {
        r.status = GridSearchStatus::Terminated;
        break;
      }
    }

    // Steps 4-10 over the neighbours y_i.
    const bool freeE = !blk[c + off[0]], freeN = !blk[c + off[2]];
    const bool freeW = !blk[c + off[4]], freeS = !blk[c + off[6]];
    bool allowed[8] = {freeE, false, freeN, false, freeW, false, freeS, false};
    if constexpr (Conn8) {
      allowed[1] = freeE && freeN && !blk[c + off[1]];
      allowed[3] = freeN && freeW && !blk[c + off[3]];
      allowed[5] = freeW && freeS && !blk[c + off[5]];
      allowed[7] = freeS && freeE && !blk[c + off[7]];
    }
    for (int d = 0; d < 8; d += (Conn8 ? 1 : 2)) {
      if (!allowed[d]) continue;
      const std::uint32_t nIdx = static_cast<std::uint32_t>(static_cast<std::int32_t>(c) + off[d]);
      NodeState& n = st[nIdx];
      if (n.stamp == closed) continue;  // Step 6
      const double base = (d & 1) ? griddir::kSqrt2 : 1.0;
      double ng = g + base;  // Step 7
      const bool seen = (n.stamp == open);
      if (seen && ng >= n.g) continue;  // Steps 8-9: k = false
      if constexpr (kHook) {
        const double cost = hook(cx, cy, dirIn, d, base);
        if (!(cost < std::numeric_limits<double>::infinity())) continue;
        ng = g + cost;
        if (seen && ng >= n.g) continue;
      }
      // Step 10: update parent and g.
      const int nx = cx + griddir::kDx[d], ny = cy + griddir::kDy[d];
      if (seen) {
        n.g = ng;
        n.parent = c;
        heapDecrease(heapPos_[nIdx], {quantise(ng + w * h(nx, ny)), float(ng), nIdx});
      } else {
        n = {ng, c, open};
        heapPush({quantise(ng + w * h(nx, ny)), float(ng), nIdx});
      }
    }
    if (heapSize_ > maxOpen) maxOpen = heapSize_;
  }
  if (heapSize_ == 0 && r.status != GridSearchStatus::ExpansionLimit &&
      r.status != GridSearchStatus::Terminated)
    r.status = GridSearchStatus::NoPath;  // Step 2: OPEN exhausted
  r.expansions = expansions;
  r.maxOpenSize = maxOpen;
  if (bestIdx != 0xffffffffu) {
    r.closest = unpad(bestIdx);
    r.closestH = bestH;
    r.cost = st[bestIdx].g;
    reconstruct(bestIdx, r.path);
  }
}

template <class Hook, class Goal>
GridSearchResult GridAStar::search(const std::vector<GridSource>& sources, GridCell target,
                                   const GridSearchParams& p, Hook&& hook, Goal&& isGoal) {
  checkParams(p);
  GridSearchResult r;
  beginQuery();
  const bool c8 = p.connectivity == 8;
#define WMRNAV_GRID_RUN(HH)                                \
  do {                                                     \
    if (c8)                                                \
      run<HH, true>(sources, target, p, hook, isGoal, r);  \
    else                                                   \
      run<HH, false>(sources, target, p, hook, isGoal, r); \
  } while (0)
  switch (p.heuristic) {
    case GridHeuristic::Octile:
      WMRNAV_GRID_RUN(GridHeuristic::Octile);
      break;
    case GridHeuristic::Euclidean:
      WMRNAV_GRID_RUN(GridHeuristic::Euclidean);
      break;
    case GridHeuristic::Manhattan:
      WMRNAV_GRID_RUN(GridHeuristic::Manhattan);
      break;
    case GridHeuristic::Zero:
      WMRNAV_GRID_RUN(GridHeuristic::Zero);
      break;
  }
#undef WMRNAV_GRID_RUN
  return r;
}

template <class F>
void GridAStar::forEachExpanded(F&& f) const {
  const std::uint32_t closed = openStamp_ + 1;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::uint32_t c = pad(x, y);
      if (state_[c].stamp == closed) f(GridCell{x, y}, unpad(state_[c].parent));
    }
}

}  // namespace baseline
}  // namespace wmrnav
