// The native wmrnav scene format (YAML): bounds, optional base map, polygon obstacles, robot,
// start and goal. Every key, default, unit and frame: docs/scene-format.md.
#pragma once

#include <string>

#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Scene.h"
#include "wmrnav/scene/SceneLoader.h"

namespace wmrnav {

/// Loads a native scene file. Throws ParseError with "line:column" (1-based) positions.
Scene loadYamlScene(const std::string& path, const LoadOptions& options = {});

/// A footprint YAML: `footprint: <spec>` or a bare list of [x, y] pairs, where <spec> is as in
/// the scene's robot.footprint (vertex list or {rectangle: [length, width]}).
Polygon loadYamlFootprint(const std::string& path);

/// True when the YAML file is a ROS map_server map (top-level `image:` and `resolution:`).
bool isRosMapYaml(const std::string& path);

}  // namespace wmrnav
