// A planning scene: bounds, static obstacles (polygons and/or an occupancy grid), the robot,
// start and goal. Plain data; loaders (SceneLoader.h) fill it, CollisionWorld queries it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "wmrnav/scene/Bounds.h"
#include "wmrnav/scene/OccupancyGrid.h"
#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/RobotDescription.h"

namespace wmrnav {

struct Scene {
  std::string name;        ///< short name (file stem unless the file names it)
  std::string sourcePath;  ///< file it was loaded from, if any
  /// Planning bounds for the reference point. A state outside them is invalid.
  Bounds bounds;
  /// Simple polygons, counter-clockwise, validated on load.
  std::vector<Polygon> obstacles;
  /// Optional occupancy grid (ROS map, image, MovingAI). Footprint cells beyond the grid count
  /// as unknown (blocked unless grid->unknownIsOccupied() is false).
  std::optional<OccupancyGrid> grid;
  RobotDescription robot;
  std::optional<Pose2> start;
  std::optional<Pose2> goal;

  bool hasGrid() const { return grid.has_value(); }
  /// Fraction of free area: grid cells not blocked, minus polygon area (approximate when
  /// polygons overlap one another or the grid).
  double freeFraction() const;
  /// Empty when consistent (bounds non-empty, robot valid, obstacles valid), else the reason.
  std::string invalidReason() const;
};

}  // namespace wmrnav
