// ROS map_server / Nav2 map_server occupancy maps: a YAML file (image, resolution, origin,
// negate, occupied_thresh, free_thresh, mode) next to a PGM or PNG image.
//
// Classification is map_server's: p = (255 - v) / 255 (v / 255 when negate), occupied when
// p > occupied_thresh, free when p < free_thresh, otherwise unknown. The origin is the world
// pose of the lower-left pixel; image row 0 is the top (grid row H - 1). A non-zero origin yaw
// is rejected (map_server stores it, Nav2's costmaps ignore it; we will not silently rotate or
// ignore it). Details, including modes scale and raw: docs/scene-format.md.
#pragma once

#include <Eigen/Core>
#include <string>

#include "wmrnav/scene/OccupancyGrid.h"

namespace wmrnav {

/// The YAML side of a ROS map, as read (image already resolved against the YAML's folder).
struct RosMapInfo {
  std::string image;        ///< absolute or YAML-relative path resolved to a usable path
  double resolution = 0.0;  ///< metres per pixel
  Eigen::Vector3d origin{0.0, 0.0, 0.0};  ///< x, y, yaw of the lower-left pixel
  bool negate = false;
  double occupiedThresh = 0.65;
  double freeThresh = 0.196;
  enum class Mode { Trinary, Scale, Raw } mode = Mode::Trinary;
};

/// Reads and validates the YAML part only. Throws ParseError (file, line:column).
RosMapInfo loadRosMapInfo(const std::string& yamlPath);

/// Loads the map; `unknownIsOccupied` is copied into the grid.
OccupancyGrid loadRosMap(const std::string& yamlPath, bool unknownIsOccupied = true);

}  // namespace wmrnav
