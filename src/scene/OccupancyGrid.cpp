#include "wmrnav/scene/OccupancyGrid.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Eigen::Vector2d origin,
                             CellState fill)
    : width_(width), height_(height), resolution_(resolution), origin_(std::move(origin)) {
  if (width < 0 || height < 0) throw InvalidArgument("OccupancyGrid: negative size");
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InvalidArgument("OccupancyGrid: resolution must be positive and finite");
  if (!origin_.allFinite()) throw InvalidArgument("OccupancyGrid: origin must be finite");
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                static_cast<std::uint8_t>(fill));
}

std::pair<int, int> OccupancyGrid::worldToCell(double x, double y) const {
  return {static_cast<int>(std::floor((x - origin_.x()) / resolution_)),
          static_cast<int>(std::floor((y - origin_.y()) / resolution_))};
}

Eigen::Vector2d OccupancyGrid::cellCenter(int cx, int cy) const {
  return {origin_.x() + (cx + 0.5) * resolution_, origin_.y() + (cy + 0.5) * resolution_};
}

Bounds OccupancyGrid::bounds() const {
  return {origin_.x(), origin_.y(), origin_.x() + width_ * resolution_,
          origin_.y() + height_ * resolution_};
}

std::size_t OccupancyGrid::count(CellState s) const {
  return static_cast<std::size_t>(
      std::count(cells_.begin(), cells_.end(), static_cast<std::uint8_t>(s)));
}

}  // namespace wmrnav
