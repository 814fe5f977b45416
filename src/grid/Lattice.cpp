#include "wmrnav/grid/Lattice.h"

#include <string>

#include "wmrnav/core/Error.h"

namespace wmrnav {

Lattice Lattice::over(const Bounds& b, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InvalidArgument("Lattice: resolution must be positive, got " +
                          std::to_string(resolution));
  if (b.empty() || !std::isfinite(b.width()) || !std::isfinite(b.height()))
    throw InvalidArgument("Lattice: empty or unbounded bounds");
  Lattice l;
  l.origin = {b.xmin, b.ymin};
  l.resolution = resolution;
  // The small slack keeps an exact multiple (20 m / 0.05 m) from losing its last cell to rounding.
  const double nx = std::floor(b.width() / resolution + 1e-9);
  const double ny = std::floor(b.height() / resolution + 1e-9);
  if (nx < 1 || ny < 1)
    throw InvalidArgument("Lattice: bounds smaller than one cell of " + std::to_string(resolution) +
                          " m");
  if (nx * ny > double(kMaxCells))
    throw InvalidArgument("Lattice: " + std::to_string(static_cast<long long>(nx)) + " x " +
                          std::to_string(static_cast<long long>(ny)) +
                          " cells exceed the ceiling of 2^26 cells (raise the resolution)");
  l.width = static_cast<int>(nx);
  l.height = static_cast<int>(ny);
  return l;
}

}  // namespace wmrnav
