// The native wmrnav scene format (YAML): bounds, optional base map, polygon obstacles, robot,
// start and goal. Every key, default, unit and frame: docs/scene-format.md.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Scene.h"
#include "wmrnav/scene/SceneLoader.h"

namespace wmrnav {

class YamlFile;

/// Loads a native scene file. Throws ParseError with "line:column" (1-based) positions.
Scene loadYamlScene(const std::string& path, const LoadOptions& options = {});

/// A footprint YAML: `footprint: <spec>` or a bare list of [x, y] pairs, where <spec> is as in
/// the scene's robot.footprint (vertex list or {rectangle: [length, width]}).
Polygon loadYamlFootprint(const std::string& path);

/// The footprint spec at `n` of YAML file `file` (the one parser of scene files, footprint files
/// and bench configs): [[x, y], ...], {rectangle: [length, width]}, {file: path} (relative to
/// `file`'s folder) or a string as footprintFromSpec ("point", "LxW", a file). ParseError at the
/// node's line:column, `what` naming the key.
Polygon footprintFromYaml(const YAML::Node& n, const std::string& file, const std::string& what);

/// A polygon read from node `at` of `f`, validated and oriented counter-clockwise; when invalid,
/// ParseError at the node's line:column, "<what>: <reason>" (scene and scenario files).
Polygon checkedPolygon(const YamlFile& f, const YAML::Node& at, std::vector<Eigen::Vector2d> v,
                       const std::string& what);

/// A rectangle {center: [x, y], size: [length, width], yaw: rad (default 0)} at node `r`, as a
/// checkedPolygon (scene obstacles, scenario static obstacles).
Polygon rectangleFromYaml(const YamlFile& f, const YAML::Node& r, const std::string& what);

/// True when the YAML file is a ROS map_server map (top-level `image:` and `resolution:`).
bool isRosMapYaml(const std::string& path);

}  // namespace wmrnav
