// The heading lattice's cost-aware heuristic (Nav2 Smac's "obstacle heuristic", with the cost
// layer inside): the least cost from a cell to the goal over the 2-D relaxation of the heading
// lattice, computed by a Dijkstra from the goal cells over the cell grid. No OMPL inside.
//
// Relaxation: one node per cell; for each heading h an edge u -> u + d(h) costing exactly what
// HeadingLatticeSearch charges for that forward move (length x (1 + mean of the layer at the
// move's samples), computed here, by the same code), and with reverse on, an edge
// u + d(h) -> u costing the backward move's (length x reverseCost) x the same factor. Turns
// move no cell and cost >= 0; collisions only remove lattice moves. Every lattice path therefore
// maps onto a 2-D walk of at most its cost, so the 2-D distance D is an admissible heuristic, and
// D(u) <= c(u -> v) + D(v) for every lattice move (the Dijkstra relaxes that very edge): it is
// consistent, and A* with it stays optimal and never re-opens a closed state. Where the layer is
// +infinity (the clearance floor, in practice the obstacles grown by the inscribed radius) no
// edge exists, so D also routes around obstacles: A* no longer floods the region in front of a
// wall or a costly slot that the straight-line norm ignores (narrow_passage: 148 k -> a few
// thousand expansions).
//
// Lazy and resumable (Silver's Reverse Resumable A*, as Nav2): the Dijkstra settles cells in
// increasing D only until the cell asked for is settled, so it covers the cells whose D is below
// the largest D the search asked for, not the map. Memory is sized once per lattice size and
// reset by generation stamps (no per-query allocation or clearing proportional to the map). The
// termination callback is polled while it runs (work proportional to the map stays under it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "wmrnav/grid/HeadingSet.h"

namespace wmrnav {

class CostToGoHeuristic {
 public:
  /// Starts a query on a width x height lattice with the moves of `hs` and the cost layer
  /// (row-major, width x height, >= 0, +inf = never entered; must outlive the query; nullptr =
  /// lengths only). Every edge cost is multiplied by `scale` (1: the heading lattice's costs; the
  /// any-angle search's bound uses 1 / 1.0824, AnyAngleCellSearch.h). O(1) when the size is
  /// unchanged (records kept, generation bumped).
  void begin(int width, int height, const HeadingSet& hs, const float* layer, bool reverse,
             double reverseCost, double scale = 1.0);
  /// begin() for a plain bitmap (row-major, nonzero = never entered; must outlive the query):
  /// edge u -> v exists when neither end is blocked and costs scale x its length. The same as
  /// begin() with a 0 / +inf layer on 8 headings (each move's samples are its two ends), without
  /// the layer reads.
  void beginBlocked(int width, int height, const HeadingSet& hs, const std::uint8_t* blocked,
                    double scale);
  /// A goal cell: from (x, y) the goal is reached for `cost` more [cells] (>= 0). Before at().
  void addSeed(int x, int y, double cost);
  /// Orders the search towards cell (x, y) (where the caller's queries will be: the start), as
  /// Silver's Reverse Resumable A*: A* from the goal cells with the bound
  /// scale x |cell - (x, y)| x (1 - 1e-9), consistent because no edge is cheaper than scale x its
  /// length, so every settled cell still has its exact cost-to-go, and a query settles about
  /// the cells around the start-goal corridor instead of the whole disc of its cost around the
  /// goal. Results are the same with or without it. After begin(), before the first at().
  void setFocus(int x, int y);
  /// Polled every 1024 settled cells; returning true stops the Dijkstra for this query.
  void setTerminate(std::function<bool()> terminate) { terminate_ = std::move(terminate); }

  /// The least cost from cell (x, y) (index y W + x) to a seed over the relaxation [cells];
  /// +infinity when no seed is reachable; -1 when the termination callback stopped the Dijkstra
  /// before settling the cell (the caller then needs another admissible bound). Resumes the
  /// Dijkstra as needed.
  double at(std::size_t cell) { return stamp_[cell] == closed() ? dist_[cell] : resume(cell); }
  double at(int x, int y) { return at(std::size_t(y) * std::size_t(width_) + std::size_t(x)); }

  /// 1 + the mean of the layer over the samples of heading h's forward move from cell (x, y):
  /// the cells nearest to the points k/n of the move, k = 0..n, n = max(1, round(length)),
  /// rounded floor(v + 0.5), so a segment has the same samples whichever end it is driven from.
  /// 1 without a layer. Callers multiply a move's length by it (HeadingLatticeSearch).
  double factor(int x, int y, int h) const {
    if (!layer_) return 1.0;
    const float* c = layer_ + (std::int64_t(y) * width_ + x);
    double sum = 0.0;
    for (std::size_t k = sampleAt_[h]; k < sampleAt_[h + 1]; ++k) sum += double(c[sampleOff_[k]]);
    return 1.0 + sum / double(sampleAt_[h + 1] - sampleAt_[h]);
  }

  /// Cells settled by this query's Dijkstra (its work).
  std::size_t settled() const { return settled_; }
  bool stopped() const { return stopped_; }

 private:
  std::uint32_t open() const { return gen_; }
  std::uint32_t closed() const { return gen_ + 1; }
  double resume(std::size_t target);
  void relax(std::size_t u, double d);

  int width_ = 0, height_ = 0, nh_ = 0;
  const HeadingSet* hs_ = nullptr;
  const float* layer_ = nullptr;
  const std::uint8_t* blocked_ = nullptr;  // beginBlocked()
  bool reverse_ = false, stopped_ = false, exhausted_ = false;
  double reverseCost_ = 1.0, scale_ = 1.0;
  std::vector<std::int64_t> sampleOff_;  // per heading: layer offsets of the samples
  std::vector<std::size_t> sampleAt_;    // sampleOff_[sampleAt_[h] .. sampleAt_[h + 1])
  std::vector<double> dist_;             // valid where stamp_ is open() or closed()
  std::vector<std::uint32_t> stamp_;
  std::uint32_t gen_ = 0;
  struct Entry {
    double key, d;  // key = d + the focus bound (= d without a focus)
    std::size_t cell;
  };
  std::vector<Entry> heap_;  // min-heap on key, lazy deletion
  bool focused_ = false;
  double focusX_ = 0.0, focusY_ = 0.0;
  std::size_t settled_ = 0;
  std::function<bool()> terminate_;
};

}  // namespace wmrnav
