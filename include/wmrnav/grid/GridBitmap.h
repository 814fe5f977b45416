// Blocked/free bitmaps (row-major, 1 = blocked) from occupancy grids, for the grid searches.
#pragma once

#include <cstdint>
#include <vector>

#include "wmrnav/scene/OccupancyGrid.h"

namespace wmrnav {

/// One byte per cell, index = cy * width + cx, 1 where OccupancyGrid::blocked() (occupied, or
/// unknown under the grid's policy).
std::vector<std::uint8_t> blockedBitmap(const OccupancyGrid& grid);

}  // namespace wmrnav
