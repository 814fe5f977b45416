// A 2-D occupancy grid with free / occupied / unknown cells.
//
// Cell (cx, cy) covers [ox + cx*res, ox + (cx+1)*res) x [oy + cy*res, oy + (cy+1)*res), where
// (ox, oy) = origin() is the world position of the lower-left corner of cell (0, 0). cy grows
// with world y (REP-103, y up). Loaders map their file's row order onto this (see
// docs/scene-format.md): ROS/image maps flip rows (row 0 of the image is the top), MovingAI maps
// do not (text row k is cy = k, so .scen coordinates are used as given).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "wmrnav/scene/Bounds.h"

namespace wmrnav {

enum class CellState : std::uint8_t { Free = 0, Occupied = 1, Unknown = 2 };

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(int width, int height, double resolution, Eigen::Vector2d origin = {0.0, 0.0},
                CellState fill = CellState::Free);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  std::size_t cellCount() const { return cells_.size(); }

  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  std::size_t index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(cx);
  }
  CellState at(int cx, int cy) const { return static_cast<CellState>(cells_[index(cx, cy)]); }
  void set(int cx, int cy, CellState s) { cells_[index(cx, cy)] = static_cast<std::uint8_t>(s); }

  /// Unknown cells count as blocked unless this is false (default true, like Nav2's planners).
  bool unknownIsOccupied() const { return unknownIsOccupied_; }
  void setUnknownIsOccupied(bool b) { unknownIsOccupied_ = b; }
  /// Blocked = occupied, or unknown under the policy above, or outside the grid.
  bool blocked(int cx, int cy) const {
    if (!inside(cx, cy)) return true;
    const auto s = at(cx, cy);
    return s == CellState::Occupied || (s == CellState::Unknown && unknownIsOccupied_);
  }

  /// Cell containing a world point (floor); may be outside the grid.
  std::pair<int, int> worldToCell(double x, double y) const;
  Eigen::Vector2d cellCenter(int cx, int cy) const;
  /// World bounds covered by the grid.
  Bounds bounds() const;
  std::size_t count(CellState s) const;

  /// Raw storage, row-major by cy (index = cy * width + cx), values of CellState.
  const std::vector<std::uint8_t>& data() const { return cells_; }
  std::vector<std::uint8_t>& data() { return cells_; }

 private:
  int width_ = 0, height_ = 0;
  double resolution_ = 1.0;
  Eigen::Vector2d origin_{0.0, 0.0};
  bool unknownIsOccupied_ = true;
  std::vector<std::uint8_t> cells_;
};

}  // namespace wmrnav
