// Bench-MR style occupancy images (PNG, or PGM): grey level -> occupied/free.
//
// Luma as stb_image's 1-channel conversion; a pixel is occupied when luma / 255 <= threshold,
// otherwise free (no unknown cells). Rows are flipped (image row 0 = top -> cy = H - 1 - row),
// origin (0, 0), `resolution` metres per pixel.
#pragma once

#include <string>

#include "wmrnav/scene/OccupancyGrid.h"

namespace wmrnav {

OccupancyGrid loadImageMap(const std::string& path, double resolution = 1.0, double threshold = 0.5,
                           bool unknownIsOccupied = true);

}  // namespace wmrnav
