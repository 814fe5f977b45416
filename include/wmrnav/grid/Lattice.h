// A regular planning lattice: width x height cells of size `resolution`, cell (x, y) centred at
// origin + ((x + 0.5) res, (y + 0.5) res). Row-major index y * width + x (y up, REP-103).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "wmrnav/scene/Bounds.h"

namespace wmrnav {

struct Lattice {
  Eigen::Vector2d origin{0.0, 0.0};  ///< lower-left corner of cell (0, 0)
  double resolution = 1.0;
  int width = 0, height = 0;

  /// Ceiling on the cell count (2^26 = 67 M: an 8192^2 map; the search and validity layers
  /// cost tens of bytes per cell). Checked before anything is allocated.
  static constexpr std::size_t kMaxCells = std::size_t(1) << 26;

  /// Cells whose centres lie inside `b` (a partial strip at the top/right is left out).
  /// Throws InvalidArgument for empty bounds, a non-positive resolution or more than kMaxCells.
  static Lattice over(const Bounds& b, double resolution);

  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(x);
  }
  std::size_t cellCount() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  Eigen::Vector2d centre(int x, int y) const {
    return {origin.x() + (x + 0.5) * resolution, origin.y() + (y + 0.5) * resolution};
  }
  /// Cell containing the point (floor); may be outside the lattice.
  void cellOf(double px, double py, int& x, int& y) const {
    x = static_cast<int>(std::floor((px - origin.x()) / resolution));
    y = static_cast<int>(std::floor((py - origin.y()) / resolution));
  }
};

}  // namespace wmrnav
