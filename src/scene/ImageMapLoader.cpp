#include "wmrnav/scene/ImageMapLoader.h"

#include <cmath>

#include "wmrnav/core/Error.h"
#include "wmrnav/scene/RasterImage.h"

namespace wmrnav {

OccupancyGrid loadImageMap(const std::string& path, double resolution, double threshold,
                           bool unknownIsOccupied) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InvalidArgument("loadImageMap: resolution must be positive and finite");
  if (!std::isfinite(threshold)) throw InvalidArgument("loadImageMap: threshold must be finite");
  const RasterImage img = readLuma(path);
  OccupancyGrid grid(img.width, img.height, resolution, {0.0, 0.0}, CellState::Free);
  grid.setUnknownIsOccupied(unknownIsOccupied);
  const double maxv = img.maxValue;
  for (int row = 0; row < img.height; ++row) {
    const int cy = img.height - 1 - row;  // image row 0 is the top
    for (int cx = 0; cx < img.width; ++cx) {
      if (img.at(cx, row) / maxv <= threshold) grid.set(cx, cy, CellState::Occupied);
    }
  }
  return grid;
}

}  // namespace wmrnav
