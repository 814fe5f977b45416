#include "wmrnav/scene/YamlSceneLoader.h"

#include <cmath>
#include <filesystem>
#include <system_error>

#include "TextUtil.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Yaml.h"

namespace wmrnav {
namespace {

Polygon footprintSpec(const YamlFile& f, const YAML::Node& n, const std::string& what,
                      bool allowFile) {
  if (allowFile && n.IsScalar()) {
    const std::string spec = f.string(n, what);
    if (spec == "point" || parseRectangleSpec(spec)) return footprintFromSpec(spec);
    try {
      return loadFootprint(f.resolve(spec));
    } catch (const ParseError&) {
      throw;
    } catch (const Error& e) {
      f.fail(n, what + " '" + spec + "': " + e.what());
    }
  }
  if (n.IsSequence()) return checkedPolygon(f, n, f.points(n, what), what);
  if (n.IsMap()) {
    if (allowFile)
      f.requireMap(n, what, {"rectangle", "file"});
    else
      f.requireMap(n, what, {"rectangle"});
    if (n.size() != 1) f.fail(n, what + ": give exactly one of rectangle or file");
    if (const YAML::Node r = n["rectangle"]) {
      const auto s = f.numbers(r, what + ".rectangle", 2, 2);
      if (!(s[0] > 0.0 && s[1] > 0.0)) f.fail(r, what + ".rectangle: length and width must be > 0");
      return checkedPolygon(f, r, Polygon::rectangle(s[0], s[1]).vertices(), what);
    }
    const YAML::Node file = n["file"];
    return loadFootprint(f.resolve(f.string(file, what + ".file")));
  }
  f.fail(n, what + ": expected a list of [x, y] pairs, {rectangle: [length, width]}" +
                std::string(allowFile ? ", {file: path}, a file, 'point' or LxW" : ""));
}

Pose2 pose(const YamlFile& f, const YAML::Node& n, const std::string& what, const Bounds& b) {
  const auto v = f.numbers(n, what, 2, 3);
  const Pose2 p(v[0], v[1], v.size() == 3 ? wrapAngle(v[2]) : 0.0);
  if (!b.contains(p.x, p.y)) f.fail(n, what + ": position is outside the scene bounds");
  return p;
}

/// Loads the `map:` entry (any non-native format) into `scene`.
void loadBaseMap(const YamlFile& f, const YAML::Node& mapNode, const LoadOptions& opt,
                 Scene& scene) {
  const std::string mapPath = f.resolve(f.string(mapNode, "map"));
  std::error_code ec;  // non-throwing: a name too long for the OS is "not found"
  if (!std::filesystem::exists(mapPath, ec))
    f.fail(mapNode, "map file '" + mapPath + "' not found");
  const std::string ext = detail::extensionOf(mapPath);
  if ((ext == ".yaml" || ext == ".yml") && !isRosMapYaml(mapPath))
    f.fail(mapNode,
           "map: '" + mapPath + "' is not a ROS map YAML (native scenes cannot be nested)");
  const Scene base = loadScene(mapPath, opt);
  scene.bounds = base.bounds;
  scene.grid = base.grid;
  scene.obstacles = base.obstacles;
}

}  // namespace

bool isRosMapYaml(const std::string& path) {
  const YamlFile f(path);
  return f.root().IsMap() && f.root()["image"] && f.root()["resolution"];
}

Polygon checkedPolygon(const YamlFile& f, const YAML::Node& at, std::vector<Eigen::Vector2d> v,
                       const std::string& what) {
  Polygon p(std::move(v));
  if (const std::string why = p.invalidReason(); !why.empty()) f.fail(at, what + ": " + why);
  p.normalise();
  return p;
}

Polygon rectangleFromYaml(const YamlFile& f, const YAML::Node& r, const std::string& what) {
  f.requireMap(r, what, {"center", "size", "yaw"});
  const auto c = f.numbers(f.required(r, "center", what + ".center"), what + ".center", 2, 2);
  const YAML::Node sizeNode = f.required(r, "size", what + ".size");
  const auto s = f.numbers(sizeNode, what + ".size", 2, 2);
  if (!(s[0] > 0.0 && s[1] > 0.0)) f.fail(sizeNode, what + ".size: length and width must be > 0");
  const double yaw = r["yaw"] ? f.number(r["yaw"], what + ".yaw") : 0.0;
  return checkedPolygon(
      f, r, Polygon::rectangle(s[0], s[1]).transformed({c[0], c[1], yaw}).vertices(), what);
}

Scene loadYamlScene(const std::string& path, const LoadOptions& options) {
  const YamlFile f(path);
  const YAML::Node& root = f.root();
  if (!root.IsMap())
    throw ParseError(path, YamlFile::position(root),
                     "expected a scene mapping (see docs/scene-format.md)");
  f.requireMap(root, "scene",
               {"name", "description", "bounds", "map", "map_options", "obstacles", "robot",
                "start", "goal"});

  Scene scene;
  scene.sourcePath = path;
  scene.name =
      root["name"] ? f.string(root["name"], "name") : std::filesystem::path(path).stem().string();
  if (root["description"]) (void)f.string(root["description"], "description");

  LoadOptions opt = options;
  if (const YAML::Node mo = root["map_options"]) {
    if (!root["map"]) f.fail(mo, "map_options given without map");
    f.requireMap(mo, "map_options", {"resolution", "threshold", "unknown_is_occupied"});
    if (mo["resolution"]) {
      opt.imageResolution = f.number(mo["resolution"], "map_options.resolution");
      if (!(opt.imageResolution > 0.0))
        f.fail(mo["resolution"], "map_options.resolution must be positive");
    }
    if (mo["threshold"]) {
      opt.imageThreshold = f.number(mo["threshold"], "map_options.threshold");
      if (!(opt.imageThreshold >= 0.0 && opt.imageThreshold <= 1.0))
        f.fail(mo["threshold"], "map_options.threshold must be in [0, 1]");
    }
    if (mo["unknown_is_occupied"])
      opt.unknownIsOccupied =
          f.boolean(mo["unknown_is_occupied"], "map_options.unknown_is_occupied");
  }
  if (const YAML::Node m = root["map"]) loadBaseMap(f, m, opt, scene);

  if (const YAML::Node b = root["bounds"]) {
    const auto v = f.numbers(b, "bounds", 4, 4);
    if (!(v[0] < v[2] && v[1] < v[3]))
      f.fail(b, "bounds: expected [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
    scene.bounds = Bounds(v[0], v[1], v[2], v[3]);
  } else if (!root["map"]) {
    f.fail(root, "bounds is required (no map: to take them from)");
  }

  if (const YAML::Node obs = root["obstacles"]) {
    if (!obs.IsSequence()) f.fail(obs, "obstacles: expected a list");
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const YAML::Node o = obs[i];
      const std::string what = "obstacles[" + std::to_string(i) + "]";
      if (o.IsSequence()) {
        scene.obstacles.push_back(checkedPolygon(f, o, f.points(o, what), what));
      } else if (o.IsMap()) {
        f.requireMap(o, what, {"rectangle"});
        scene.obstacles.push_back(rectangleFromYaml(
            f, f.required(o, "rectangle", what + ".rectangle"), what + ".rectangle"));
      } else {
        f.fail(o, what + ": expected a vertex list or {rectangle: {...}}");
      }
    }
  }

  if (const YAML::Node r = root["robot"]) {
    f.requireMap(r, "robot",
                 {"footprint", "wheel_radius", "half_axle", "max_wheel_speed", "max_wheel_accel",
                  "max_curvature"});
    RobotDescription& rd = scene.robot;
    if (r["footprint"]) rd.footprint = footprintSpec(f, r["footprint"], "robot.footprint", true);
    if (r["wheel_radius"]) rd.wheelRadius = f.number(r["wheel_radius"], "robot.wheel_radius");
    if (r["half_axle"]) rd.halfAxle = f.number(r["half_axle"], "robot.half_axle");
    if (r["max_wheel_speed"])
      rd.maxWheelSpeed = f.number(r["max_wheel_speed"], "robot.max_wheel_speed");
    if (r["max_wheel_accel"])
      rd.maxWheelAccel = f.number(r["max_wheel_accel"], "robot.max_wheel_accel");
    if (r["max_curvature"]) rd.maxCurvature = f.number(r["max_curvature"], "robot.max_curvature");
    if (const std::string why = rd.invalidReason(); !why.empty()) f.fail(r, why);
  }

  if (root["start"]) scene.start = pose(f, root["start"], "start", scene.bounds);
  if (root["goal"]) scene.goal = pose(f, root["goal"], "goal", scene.bounds);

  if (const std::string why = scene.invalidReason(); !why.empty()) throw ParseError(path, "", why);
  return scene;
}

Polygon loadYamlFootprint(const std::string& path) {
  const YamlFile f(path);
  const YAML::Node& root = f.root();
  if (root.IsSequence()) return footprintSpec(f, root, "footprint", false);
  if (!root.IsMap())
    throw ParseError(path, YamlFile::position(root),
                     "expected `footprint: ...` or a list of [x, y] pairs");
  f.requireMap(root, "footprint file", {"footprint"});
  return footprintSpec(f, f.required(root, "footprint", "footprint"), "footprint", false);
}

Polygon footprintFromYaml(const YAML::Node& n, const std::string& file, const std::string& what) {
  return footprintSpec(YamlFile(file, n), n, what, true);
}

}  // namespace wmrnav
