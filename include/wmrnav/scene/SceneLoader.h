// Loading scenes from the map formats mobile-robot people have. Dispatch is on the file:
//   *.yaml / *.yml   native wmrnav scene (has `robot:` / `obstacles:` / `map:`), or a ROS
//                    map_server map (has `image:` and `resolution:`)
//   *.map            MovingAI octile map (point robot, resolution 1)
//   *.svg            Bench-MR polygon environment (obstacles = convex hulls of <path>s)
//   *.png / *.pgm    occupancy image (threshold and resolution from LoadOptions)
// Every loader throws wmrnav::ParseError naming file and position on malformed input.
// Semantics of each format: docs/scene-format.md.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "wmrnav/scene/Scene.h"

namespace wmrnav {

struct LoadOptions {
  /// Image maps: metres per pixel (Bench-MR uses 1 pixel = 1 unit).
  double imageResolution = 1.0;
  /// Image maps: a pixel is occupied when luma/255 <= threshold (Bench-MR: 0.5, its runs 0.98).
  double imageThreshold = 0.5;
  /// Grid maps: treat unknown cells as blocked.
  bool unknownIsOccupied = true;
};

/// Loads any supported file. Relative paths inside a file resolve against that file's folder.
Scene loadScene(const std::string& path, const LoadOptions& options = {});

/// Loads a robot footprint polygon from an SVG (first <path>, centred on its vertex mean as
/// Bench-MR does) or a YAML file (`footprint: [[x, y], ...]` or a bare list).
Polygon loadFootprint(const std::string& path);

// Footprint specs, one parser for every place a user names a footprint (scene robot.footprint,
// bench configs' footprint, the CLI's --footprint). As text: "point" (no footprint),
// "LxW" (a rectangle L m long along x, W m wide, centred on the reference point), or a file
// for loadFootprint. In YAML (footprintFromYaml, YamlSceneLoader.h) also [[x, y], ...] and
// {rectangle: [L, W]}.

/// {L, W} of "LxW" (also "LXW") with 0 < L, W <= 2 * limits::kMaxCoordinate; nullopt otherwise.
std::optional<std::pair<double, double>> parseRectangleSpec(const std::string& spec);
/// "point", "LxW" or a footprint file (ParseError from the file's loader).
Polygon footprintFromSpec(const std::string& spec);

}  // namespace wmrnav
