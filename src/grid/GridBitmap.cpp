#include "wmrnav/grid/GridBitmap.h"

namespace wmrnav {

std::vector<std::uint8_t> blockedBitmap(const OccupancyGrid& grid) {
  std::vector<std::uint8_t> out(grid.cellCount());
  const auto& cells = grid.data();
  const bool unknownBlocked = grid.unknownIsOccupied();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto s = static_cast<CellState>(cells[i]);
    out[i] = (s == CellState::Occupied || (s == CellState::Unknown && unknownBlocked)) ? 1 : 0;
  }
  return out;
}

}  // namespace wmrnav
