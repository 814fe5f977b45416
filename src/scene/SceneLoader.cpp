#include "wmrnav/scene/SceneLoader.h"

#include <filesystem>
#include <system_error>

#include "TextUtil.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Limits.h"
#include "wmrnav/scene/ImageMapLoader.h"
#include "wmrnav/scene/MovingAi.h"
#include "wmrnav/scene/RosMapLoader.h"
#include "wmrnav/scene/SvgLoader.h"
#include "wmrnav/scene/YamlSceneLoader.h"

namespace wmrnav {
namespace {

Scene gridScene(const std::string& path, OccupancyGrid grid) {
  Scene s;
  s.name = std::filesystem::path(path).stem().string();
  s.sourcePath = path;
  s.bounds = grid.bounds();
  s.grid = std::move(grid);
  return s;  // default robot: point, default wheel parameters
}

}  // namespace

Scene loadScene(const std::string& path, const LoadOptions& options) {
  const std::string ext = detail::extensionOf(path);
  std::error_code ec;  // non-throwing: a name too long for the OS is "not found"
  if (!std::filesystem::exists(path, ec)) throw ParseError(path, "", "file not found");
  if (ext == ".yaml" || ext == ".yml") {
    if (isRosMapYaml(path)) return gridScene(path, loadRosMap(path, options.unknownIsOccupied));
    return loadYamlScene(path, options);
  }
  if (ext == ".map") {
    OccupancyGrid g = loadMovingAiMap(path);
    g.setUnknownIsOccupied(options.unknownIsOccupied);
    return gridScene(path, std::move(g));
  }
  if (ext == ".svg") {
    Scene s;
    s.name = std::filesystem::path(path).stem().string();
    s.sourcePath = path;
    s.obstacles = loadSvgObstacles(path);
    if (s.obstacles.empty()) throw ParseError(path, "", "no <path> obstacles (bounds undefined)");
    for (const auto& p : s.obstacles) s.bounds.expand(p.bounds());
    return s;
  }
  if (ext == ".png" || ext == ".pgm") {
    return gridScene(path, loadImageMap(path, options.imageResolution, options.imageThreshold,
                                        options.unknownIsOccupied));
  }
  throw ParseError(path, "",
                   "unsupported file type '" + ext +
                       "' (supported: .yaml/.yml scene or ROS map, .map MovingAI, .svg Bench-MR, "
                       ".png/.pgm image)");
}

std::optional<std::pair<double, double>> parseRectangleSpec(const std::string& spec) {
  const auto pos = spec.find_first_of("xX");
  if (pos == std::string::npos) return std::nullopt;
  double l = 0.0, w = 0.0;
  if (!detail::parseDouble(spec.substr(0, pos), l) || !detail::parseDouble(spec.substr(pos + 1), w))
    return std::nullopt;
  if (!(l > 0.0 && w > 0.0)) return std::nullopt;
  if (l > 2 * limits::kMaxCoordinate || w > 2 * limits::kMaxCoordinate) return std::nullopt;
  return std::make_pair(l, w);
}

Polygon footprintFromSpec(const std::string& spec) {
  if (spec == "point") return Polygon();
  if (const auto r = parseRectangleSpec(spec)) return Polygon::rectangle(r->first, r->second);
  return loadFootprint(spec);
}

Polygon loadFootprint(const std::string& path) {
  const std::string ext = detail::extensionOf(path);
  if (ext == ".svg") return loadSvgFootprint(path);
  if (ext == ".yaml" || ext == ".yml") return loadYamlFootprint(path);
  throw ParseError(path, "",
                   "unsupported footprint file type '" + ext + "' (supported: .svg, .yaml)");
}

}  // namespace wmrnav
