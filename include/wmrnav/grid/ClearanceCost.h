// Clearance-aware travel cost of a lattice (issue 12, docs/clearance.md): an extra cost per unit
// length of each cell from the DistanceField, like Nav2's inflation layer entering Smac's travel
// cost. No OMPL inside.
//
// With c = d - inscribed the clearance estimate of the footprint at the cell centre (d: the
// field's lower bound of the distance from the reference point to the obstacles; c is then a
// lower bound of the footprint's clearance at its best heading, exact for a disc):
//   extra = +infinity                              where c < floor (the floor forbids the cell)
//   extra = weight * exp(-decay * max(c, 0))       where c < range
//   extra = 0                                      elsewhere (open space costs nothing extra).
// A move of length L (cells) costs L * (1 + mean of the extra along it), so the cost is >= the
// length and every length heuristic (octile, 16-grid, euclidean) stays admissible and
// consistent. weight = 0 and floor = 0: the layer is inactive (plain shortest paths).
#pragma once

#include <cstdint>
#include <vector>

#include "wmrnav/grid/DistanceField.h"

namespace wmrnav {

class ClearanceCost {
 public:
  struct Params {
    double weight = 0.0;     ///< extra cost at contact (dimensionless, >= 0)
    double decay = 0.0;      ///< [1/m], >= 0
    double range = 0.0;      ///< [m] clearance beyond which the extra cost is 0
    double inscribed = 0.0;  ///< [m] the footprint's inscribed radius (0: point robot)
    double floor = 0.0;      ///< [m] cells with a smaller clearance estimate are forbidden
  };

  /// Throws InvalidArgument for negative or non-finite parameters or an empty field.
  void build(const DistanceField& d, const Params& p);
  /// Lifts the floor within `radius` cells of cell (x, y) (start / goal: a tight start must stay
  /// reachable); the exponential cost stays.
  void exempt(int x, int y, double radius);
  /// weight > 0 or floor > 0.
  bool active() const { return active_; }
  const Params& params() const { return p_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// width * height, row-major; nullptr when !active().
  const float* layer() const { return active_ ? layer_.data() : nullptr; }
  /// The extra cost of cell (x, y) (0 outside or when inactive).
  float at(int x, int y) const {
    if (!active_ || x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
    return layer_[static_cast<std::size_t>(y) * width_ + x];
  }
  /// Cells the floor forbids (after exemptions).
  std::size_t forbiddenCells() const;
  /// The extra cost of a clearance estimate c [m] (before the floor).
  double extraAt(double c) const;

  /// The bottleneck (maximin) clearance estimate [m] of the widest 4-connected cell path from
  /// cell `a` to cell `b`, capped at `cap`: the largest t such that the cells with
  /// min(d - inscribed, cap) >= t (cells within `exemptRadius` cells of a or b counting as
  /// `cap`) connect a and b; rounded down to cap / 256. 0 when a or b is outside or they never
  /// connect. Union-find over the cells in decreasing order, stopped once a and b connect, so
  /// only cells at least that clear are visited.
  static double bottleneck(const DistanceField& d, double inscribed, double cap, int ax, int ay,
                           int bx, int by, double exemptRadius);

  /// Cost [cells] of the straight segment between cell centres (x0, y0) - (x1, y1): its length x
  /// (1 + the mean of the extra cost), the mean by the trapezoidal rule over samples every
  /// <= 0.5 cell, each sample bilinear between the centres around it (so a 4-neighbour move costs
  /// exactly length x (1 + mean of its two ends), as the lattice moves); +infinity when a sample
  /// touches a forbidden cell with positive weight. Just the length when inactive.
  double segmentCost(int x0, int y0, int x1, int y1) const;

 private:
  double sample(double x, double y) const;
  double sampleInside(double x, double y) const;
  /// zeroRun_: per cell the chessboard distance (capped at 255) to the nearest cell whose extra
  /// cost is not 0 (0: the cell itself). segmentCost skips the samples it proves 0 from it, so a
  /// long shortcut through open space costs a few lookups, not one per half cell (any-angle
  /// search prices up to 8 shortcuts per expansion). exempt() only turns cells to 0 or finite
  /// values of unfloored_, so the distances stay lower bounds without an update.
  void buildZeroRuns();
  Params p_;
  bool active_ = false;
  int width_ = 0, height_ = 0;
  std::vector<float> layer_;
  std::vector<float> unfloored_;  // the layer before the floor (exempt() restores from it)
  std::vector<std::uint8_t> zeroRun_;
};

/// Validates ClearanceCost::Params (throws InvalidArgument naming `who`).
void checkClearanceParams(const ClearanceCost::Params& p, const char* who);

}  // namespace wmrnav
