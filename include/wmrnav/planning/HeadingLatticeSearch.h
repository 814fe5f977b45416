// A* over (cell, heading) states of a regular lattice: the kinematically correct lattice for a
// differential-drive robot, which can only drive along its heading (forward or backward) and
// turn in place. No OMPL inside: edge validity, the lazily checked start/goal connections and
// the goal test come in through callbacks; costs and coordinates are in cell units.
//
// State (x, y, h), h an index into a HeadingSet. Moves:
//   Forward / Backward  to (x +- dx(h), y +- dy(h), h), cost |(dx, dy)| (x reverseCost backward);
//   TurnLeft / TurnRight to (x, y, h +- 1), cost turnCost x the angle.
// With turnCost 0 A* minimises the x-y length (the paper's criterion); equal-length paths are
// then ordered by a secondary key, total rotation plus reverseTieBreak x backward travel, so the
// search does not pick arbitrary turns or reversals.
//
// Start and goal: sources are (state, initial cost) pairs, verified lazily (sourceValid) when
// popped, so only connections that could be part of an optimal path are checked. Goal links
// (cell, drive yaw, cost) are pushed as entries of a virtual goal node when their cell is
// expanded, with the turn from the state's heading to the link's yaw added, and verified when
// popped (linkValid): the connection costs are part of A*'s ordering, so with weight 1 the result
// is optimal over lattice paths plus connections.
//
// Heuristic: h = max(0, N(centre - goal) - offset) x weight with N a norm under which no move is
// shorter than its cost, so h is admissible and consistent:
//   octile     the shortest distance on an empty grid with the lattice's moves (8 headings: the
//              8-grid octile distance; 16 / 32: the 16- / 32-grid distance, the gauge of the
//              convex hull of the moves scaled to unit length). The 8-grid octile is NOT
//              admissible for knight moves: octile(2, 1) = 1 + sqrt2 = 2.414 > sqrt5 = 2.236.
//   euclidean  admissible for every move; manhattan is not admissible (as in CellLatticeSearch);
//   zero.
// offset = max over links of (N(link cell - goal) - link cost), and N's bound for nodes within
// goalRadius, so nodes that reach the goal through a link or the region stay admissible.
// With a cost layer (SearchParams::cellCost, costHeuristic) the heuristic is instead the least
// cost to the link cells / goal region over the lattice's 2-D relaxation (CostToGoHeuristic.h:
// each move an edge at exactly its cost, turns free, +inf cells excluded), admissible and
// consistent, and it sees the layer and the forbidden cells that the norm ignores.
//
// The heading-lattice *domain* of the one engine (AStarSearch.h): state id = (y W + x) H + h; the
// start connections and goal links are virtual nodes above the lattice ids, so their lazy checks
// run when A* pops them. Memory: the SearchWorkspace (chunks allocated where the search goes,
// reused by later queries, reset by generation stamps).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "wmrnav/grid/HeadingSet.h"
#include "wmrnav/planning/AStarSearch.h"
#include "wmrnav/planning/CostToGoHeuristic.h"

namespace wmrnav {

struct HeadingState {
  int x = 0, y = 0, h = 0;
  bool operator==(const HeadingState& o) const { return x == o.x && y == o.y && h == o.h; }
  bool operator!=(const HeadingState& o) const { return !(*this == o); }
};

enum class HeadingMove : std::uint8_t { Forward = 0, Backward = 1, TurnLeft = 2, TurnRight = 3 };

/// A start connection ending at `state` with cost g (verified by sourceValid when popped).
struct HeadingSource {
  HeadingState state;
  double g = 0.0;
  double turn = 0.0;  ///< its secondary key (rotation [rad], reverseTieBreak x backward)
};

/// A goal connection from cell (x, y): turn in place to `yaw`, then the rest (drive to the goal,
/// final turn), whose cost is `cost` (>= the straight distance to the goal).
struct HeadingGoalLink {
  int x = 0, y = 0;
  double yaw = 0.0;
  double cost = 0.0;
  double turn = 0.0;  ///< its secondary key after the first turn (as HeadingSource::turn)
};

struct HeadingSearchCallbacks {
  /// Required: the move from `from` is collision-free (the target is inside the lattice).
  std::function<bool(const HeadingState& from, HeadingMove m)> moveValid;
  /// Optional: source i's connection is collision-free (default: yes).
  std::function<bool(std::size_t i)> sourceValid;
  /// Optional: link k taken from state s (including the turn from s.h to the link's yaw) is
  /// collision-free (default: yes).
  std::function<bool(const HeadingState& s, std::size_t k)> linkValid;
  /// Optional: an expanded state satisfies the goal by itself (e.g. a goal region).
  std::function<bool(const HeadingState& s)> isGoal;
};

using HeadingSearchResult = SearchResult<HeadingState>;

class HeadingLatticeSearch {
 public:
  /// Throws InvalidArgument for a non-positive size, headings not 8/16/32 or too many states.
  void setSize(int width, int height, int headings);
  int width() const { return width_; }
  int height() const { return height_; }
  const HeadingSet& headings() const { return *set_; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  std::size_t stateCount() const { return std::size_t(width_) * height_ * set_->size(); }
  std::size_t index(const HeadingState& s) const {
    return (std::size_t(s.y) * width_ + s.x) * set_->size() + s.h;
  }
  /// The state a move leads to (may be outside the lattice).
  HeadingState apply(const HeadingState& s, HeadingMove m) const;

  /// Throws InvalidArgument for bad params (headings differing from setSize, weight < 1,
  /// reverseCost < 1, turnCost < 0) or a missing moveValid.
  HeadingSearchResult search(const std::vector<HeadingSource>& sources,
                             const std::vector<HeadingGoalLink>& links, const SearchParams& params,
                             const HeadingSearchCallbacks& callbacks);

  /// Visits every state expanded by the last search: f(state, parent, sourceIndex) where
  /// sourceIndex >= 0 (and parent == state) for states entered from a source.
  void forEachExpanded(
      const std::function<void(const HeadingState&, const HeadingState&, int)>& f) const;

  /// The heuristic's norm of (dx, dy) [cells] for the given heuristic and heading count.
  static double norm(GridHeuristic h, int headings, double dx, double dy);

 private:
  static constexpr std::uint32_t kFromSource = 0x80000000u;
  /// Ids above the lattice states: one virtual node per source (popped -> its lazy check), one per
  /// (goal link, arrival heading) (popped -> the link's lazy check, then the goal).
  static constexpr std::size_t kMaxVirtual = std::size_t(1) << 20;
  HeadingState stateOf(std::size_t id) const;
  HeadingState parentOf(const HeadingState& s, std::uint32_t move) const;
  struct Domain;

  /// One immutable set per heading count for the process: a planner constructed per run (as
  /// OMPL's benchmark and test harness do) no longer rebuilds the tables (a tenth of a small
  /// solve). Throws InvalidArgument unless n is 8, 16 or 32.
  static const HeadingSet& sharedSet(int n);

  int width_ = 0, height_ = 0;
  const HeadingSet* set_ = &sharedSet(16);
  SearchWorkspace ws_;
  CostToGoHeuristic costToGo_;  // SearchParams::costHeuristic's Dijkstra, its memory reused
};

}  // namespace wmrnav
