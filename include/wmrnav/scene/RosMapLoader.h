// ROS map_server / Nav2 map_server occupancy maps: a YAML file (image, resolution, origin,
// negate, occupied_thresh, free_thresh, mode) next to a PGM or PNG image.
//
// Classification is map_server's: p = (255 - v) / 255 (v / 255 when negate), occupied when
// p > occupied_thresh, free when p < free_thresh, otherwise unknown. The origin is the world
// pose of the lower-left pixel; image row 0 is the top (grid row H - 1). A non-zero origin yaw
// is rejected (map_server stores it, Nav2's costmaps ignore it; we will not silently rotate or
// ignore it). Details, including modes scale and raw: docs/scene-format.md.
#pragma once

#include <string>

#include "wmrnav/scene/OccupancyGrid.h"

namespace wmrnav {

/// Loads the map; `unknownIsOccupied` is copied into the grid.
OccupancyGrid loadRosMap(const std::string& yamlPath, bool unknownIsOccupied = true);

}  // namespace wmrnav
