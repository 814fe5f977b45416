// D* Lite (Koenig & Likhachev 2002, the optimised version of their Fig. 4) on an 8-connected
// grid of blocked/free cells: the shortest path from the robot's cell to the goal is kept up to
// date when cells change and the robot moves, re-expanding only the cells whose distance to the
// goal the change affects. No OMPL inside.
//
// Graph: cells (x, y), row-major index y * width + x. Moves to the 8 neighbours, cost 1 and
// sqrt(2) (cell units); a move is allowed when its target is free and, for a diagonal, both
// orthogonal cells beside it are free (no corner cutting, as CellLatticeSearch). Heuristic: octile
// distance to the start (consistent). The search runs backwards from the goal, g / rhs are
// distances to the goal; keys k = [min(g, rhs) + h(s_start, s) + k_m, min(g, rhs)] in an indexed
// binary heap. Ties between equal-cost paths are broken by the order of the neighbour loop.
//
// Once the per-heading configuration space of the A* engine (branch `engine`) lands, the
// navigation layer will feed this class from it instead of its own inflated bitmap
// (KnownMap.h); the class itself only sees free/blocked cells.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace wmrnav {

class DStarLite {
 public:
  struct Cell {
    int x = 0, y = 0;
    bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  };
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  /// blocked: row-major, nonzero = blocked. Throws InvalidArgument for a bad size.
  DStarLite(int width, int height, const std::vector<std::uint8_t>& blocked);

  int width() const { return w_; }
  int height() const { return h_; }
  bool blocked(int x, int y) const { return !inside(x, y) || blocked_[idx(x, y)] != 0; }
  /// Bytes of state per cell (g, rhs, heap position, bitmap, coordinates; padded grid).
  static constexpr std::size_t bytesPerCell() { return 8 + 8 + 4 + 1 + 8; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w_ && y < h_; }

  /// Starts a new problem (forgets all search state). Both cells must be inside the grid.
  void reset(Cell start, Cell goal);
  /// The robot moved to `start` (km update; the next compute repairs the rest).
  void moveStart(Cell start);
  /// Changes one cell; the affected vertices are updated and queued (no search yet).
  void setBlocked(int x, int y, bool blocked);
  /// Runs the search until the start is consistent. Returns false when the goal is unreachable
  /// (g(start) = infinity) or the expansion budget (0 = none) is exhausted.
  bool computeShortestPath(std::uint64_t maxExpansions = 0);
  /// Greedy descent on g + c from the start to the goal (empty when unreachable).
  std::vector<Cell> path() const;
  /// Distance (cell units) from the start to the goal, +inf if unreachable.
  double startDistance() const { return g_[idx(start_.x, start_.y)]; }

  Cell start() const { return start_; }
  Cell goal() const { return goal_; }
  /// Vertex expansions of the last computeShortestPath().
  std::uint64_t lastExpansions() const { return lastExpansions_; }

 private:
  struct Key {
    double k1, k2;
    bool operator<(const Key& o) const { return k1 < o.k1 || (k1 == o.k1 && k2 < o.k2); }
  };
  int idx(int x, int y) const { return (y + 1) * pw_ + (x + 1); }  // padded index
  double h(int a, int b) const;
  Key key(int s) const;
  void updateVertex(int s);
  /// Keeps s queued exactly while it is locally inconsistent (g != rhs), keyed by key(s).
  void requeue(int s);
  double cost(int from, int dir) const;  // move from `from` in direction dir; inf if not allowed
  // indexed binary heap
  void heapInsert(int s, Key k);
  void heapUpdate(int s, Key k);
  void heapRemove(int s);
  void siftUp(std::size_t i);
  void siftDown(std::size_t i);

  int w_ = 0, h_ = 0, pw_ = 0;
  int off_[8] = {};
  std::vector<std::uint8_t> blocked_;  // padded with a blocked border
  std::vector<std::int32_t> xs_, ys_;  // cell coordinates of each padded index
  std::vector<double> g_, rhs_;
  std::vector<std::int32_t> pos_;  // heap position, -1 when not queued
  std::vector<std::pair<Key, int>> heap_;
  Cell start_, goal_;
  double km_ = 0.0;
  std::uint64_t lastExpansions_ = 0;
};

}  // namespace wmrnav
