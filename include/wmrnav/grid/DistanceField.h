// Conservative Euclidean distance [m] from each lattice cell centre to the nearest obstacle point,
// computed by an exact Euclidean distance transform (Felzenszwalb-Huttenlocher) on a blocked
// raster. No OMPL inside.
//
// Why a lower bound: a blocked cell only says "may contain an obstacle somewhere in its square",
// so the distance from a centre p to the obstacles is at least the distance to the nearest blocked
// cell's square, which is at least |p - c_B| - cell * sqrt2 / 2 (c_B its centre). at() returns
// that bound (>= 0), so callers may prove a footprint free from it (line-of-sight shortcuts, the
// clearance cost's floor) and never claim more clearance than there is.
//
// Cells outside the raster count as blocked when `outsideBlocked` (a virtual ring of blocked cells
// around it), which keeps the bound valid when obstacles beyond the raster are unknown.
#pragma once

#include <cstdint>
#include <vector>

namespace wmrnav {

class DistanceField {
 public:
  DistanceField() = default;
  /// blocked: row-major width x height, nonzero = may contain an obstacle; cell = size [m].
  /// Throws InvalidArgument for a non-positive size or cell, or a null raster.
  void build(int width, int height, const std::uint8_t* blocked, double cell,
             bool outsideBlocked = true);
  /// The same bound from a finer raster (rasterWidth x rasterHeight cells of rasterCell [m]),
  /// evaluated at the lattice's width x height cell centres, lattice cell (x, y)'s centre at
  /// raster-centre coordinates (originX + step x, originY + step y): the exact distance from that
  /// point to the nearest blocked raster cell's centre minus rasterCell * sqrt2 / 2 (>= 0), so a
  /// raster k times finer loses k times less than build() at the lattice's cells. cell() is
  /// `cell` (the lattice's, for minAlong). Throws InvalidArgument as build() does.
  void buildSampled(int rasterWidth, int rasterHeight, const std::uint8_t* blocked,
                    double rasterCell, int width, int height, double cell, double originX,
                    double originY, double step, bool outsideBlocked = true);
  /// A field from given values [m] (row-major width x height, >= 0; e.g. exact distances computed
  /// elsewhere), for the queries below. Throws InvalidArgument for a size mismatch.
  void assign(int width, int height, double cell, std::vector<float> values);
  int width() const { return width_; }
  int height() const { return height_; }
  double cell() const { return cell_; }
  bool empty() const { return dist_.empty(); }
  /// Metres (lower bound); 0 for blocked cells and outside the raster (nothing is known there);
  /// +infinity everywhere when nothing is blocked (and the outside is not).
  float at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
    return dist_[static_cast<std::size_t>(y) * width_ + x];
  }
  /// The row-major values (width x height).
  const float* data() const { return dist_.data(); }
  /// Lower bound [m] of the distance to the obstacles at any point of the segment (x0, y0) -
  /// (x1, y1) in cell coordinates (cell (x, y) centred at (x, y)). Sampled every <= 0.5 cell,
  /// each sample's bound lowered by its offset from the nearest centre and half the step (the
  /// distance is 1-Lipschitz), so it is sound between the samples too.
  float minAlong(double x0, double y0, double x1, double y1) const;
  /// The fraction t in [0, 1] of the segment (x0, y0) - (x1, y1) (cell coordinates) from its
  /// start whose points are all at least `reach` [m] from the obstacles by this bound (1: the
  /// whole segment). Sphere tracing: from a point q whose bound exceeds reach by m, the next m
  /// along the segment are proven too (1-Lipschitz), so open space costs a few lookups where
  /// minAlong samples every half cell; it stops where the margin falls below 1/64 cell.
  double clearPrefix(double x0, double y0, double x1, double y1, double reach) const;

 private:
  int width_ = 0, height_ = 0;
  double cell_ = 0.0;
  std::vector<float> dist_;
};

/// Felzenszwalb-Huttenlocher 1-D squared distance transform of f (n values, "no seed" = a large
/// finite value such as 1e18) into d; v (n) and z (n + 1) are scratch. Shared with
/// ConfigurationGrid.
void squaredDistanceTransform1D(const double* f, int n, double* d, int* v, double* z);

}  // namespace wmrnav
