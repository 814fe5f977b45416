#include "wmrnav/navigation/DynamicScenario.h"

#include <cmath>
#include <filesystem>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Yaml.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/scene/YamlSceneLoader.h"

namespace wmrnav {
namespace {

Polygon discPolygon(double r) {
  // Regular 24-gon circumscribing the disc: its edges touch the circle, so it contains it.
  constexpr int kN = 24;
  const double R = r / std::cos(kPi / kN);
  std::vector<Eigen::Vector2d> v;
  for (int k = 0; k < kN; ++k) {
    const double a = 2.0 * kPi * k / kN;
    v.emplace_back(R * std::cos(a), R * std::sin(a));
  }
  return Polygon(v);
}

Polygon staticObstacle(const YamlFile& f, const YAML::Node& n, const std::string& what) {
  f.requireMap(n, what, {"polygon", "rectangle"});
  if (n.size() != 1) f.fail(n, what + ": give exactly one of polygon or rectangle");
  if (const YAML::Node p = n["polygon"])
    return checkedPolygon(f, p, f.points(p, what + ".polygon"), what);
  return rectangleFromYaml(f, n["rectangle"], what + ".rectangle");
}

Eigen::Vector2d point(const YamlFile& f, const YAML::Node& n, const std::string& what) {
  const auto v = f.numbers(n, what, 2, 2);
  return {v[0], v[1]};
}

MovingObstacleSpec movingObstacle(const YamlFile& f, const YAML::Node& n, const std::string& what,
                                  const Bounds& bounds) {
  f.requireMap(n, what,
               {"name", "disc", "polygon", "rectangle", "waypoints", "velocity", "random_walk"});
  MovingObstacleSpec s;
  s.name = n["name"] ? f.string(n["name"], what + ".name") : what;
  const int shapes = (n["disc"] ? 1 : 0) + (n["polygon"] ? 1 : 0) + (n["rectangle"] ? 1 : 0);
  if (shapes != 1) f.fail(n, what + ": give exactly one shape: disc, polygon or rectangle");
  if (const YAML::Node d = n["disc"]) {
    s.shape = MovingObstacleSpec::Shape::kDisc;
    s.radius = f.number(d, what + ".disc");
    if (!(s.radius > 0.0)) f.fail(d, what + ".disc: radius must be > 0");
    s.local = discPolygon(s.radius);
  } else if (const YAML::Node p = n["polygon"]) {
    s.shape = MovingObstacleSpec::Shape::kPolygon;
    s.local = checkedPolygon(f, p, f.points(p, what + ".polygon"), what + ".polygon");
    s.radius = s.local.circumscribedRadius();
  } else {
    const YAML::Node r = n["rectangle"];
    const auto v = f.numbers(r, what + ".rectangle", 2, 2);
    if (!(v[0] > 0.0 && v[1] > 0.0)) f.fail(r, what + ".rectangle: length and width must be > 0");
    s.shape = MovingObstacleSpec::Shape::kPolygon;
    s.local = Polygon::rectangle(v[0], v[1]);
    s.radius = s.local.circumscribedRadius();
  }
  const int motions =
      (n["waypoints"] ? 1 : 0) + (n["velocity"] ? 1 : 0) + (n["random_walk"] ? 1 : 0);
  if (motions != 1)
    f.fail(n, what + ": give exactly one motion: waypoints, velocity or random_walk");
  if (const YAML::Node w = n["waypoints"]) {
    s.motion = MovingObstacleSpec::Motion::kWaypoints;
    if (!w.IsSequence() || w.size() < 1)
      f.fail(w, what + ".waypoints: expected a list of [t, x, y]");
    for (std::size_t k = 0; k < w.size(); ++k) {
      const std::string wk = what + ".waypoints[" + std::to_string(k) + "]";
      const auto v = f.numbers(w[k], wk, 3, 3);
      if (!s.times.empty() && !(v[0] > s.times.back()))
        f.fail(w[k], wk + ": times must increase strictly");
      s.times.push_back(v[0]);
      s.points.emplace_back(v[1], v[2]);
    }
  } else if (const YAML::Node v = n["velocity"]) {
    s.motion = MovingObstacleSpec::Motion::kConstantVelocity;
    f.requireMap(v, what + ".velocity", {"start", "velocity", "yaw"});
    s.start = point(f, f.required(v, "start", what + ".velocity.start"), what + ".velocity.start");
    s.velocity = point(f, f.required(v, "velocity", what + ".velocity.velocity"),
                       what + ".velocity.velocity");
    s.yaw = v["yaw"] ? f.number(v["yaw"], what + ".velocity.yaw")
                     : (s.velocity.norm() > 0 ? std::atan2(s.velocity.y(), s.velocity.x()) : 0.0);
  } else {
    const YAML::Node r = n["random_walk"];
    s.motion = MovingObstacleSpec::Motion::kRandomWalk;
    f.requireMap(r, what + ".random_walk", {"start", "speed", "turn_std", "region", "keep_out"});
    s.start =
        point(f, f.required(r, "start", what + ".random_walk.start"), what + ".random_walk.start");
    if (r["speed"]) s.speed = f.number(r["speed"], what + ".random_walk.speed");
    if (r["turn_std"]) s.turnStd = f.number(r["turn_std"], what + ".random_walk.turn_std");
    if (r["keep_out"]) s.keepOut = f.number(r["keep_out"], what + ".random_walk.keep_out");
    if (!(s.speed >= 0.0) || !(s.turnStd >= 0.0) || !(s.keepOut >= 0.0))
      f.fail(r, what + ".random_walk: speed, turn_std and keep_out must be >= 0");
    if (const YAML::Node g = r["region"]) {
      const auto b = f.numbers(g, what + ".random_walk.region", 4, 4);
      if (!(b[2] > b[0] && b[3] > b[1]))
        f.fail(g, what + ".random_walk.region: expected [xmin, ymin, xmax, ymax] with min < max");
      s.region = Bounds(b[0], b[1], b[2], b[3]);
    } else {
      s.region = bounds;
    }
    if (!s.region.contains(s.start.x(), s.start.y()))
      f.fail(r, what + ".random_walk.start: outside its region");
  }
  return s;
}

}  // namespace

Scene DynamicScenario::trueStaticScene() const {
  Scene s = scene;
  s.obstacles.insert(s.obstacles.end(), unknown.begin(), unknown.end());
  return s;
}

DynamicScenario loadDynamicScenario(const std::string& path) {
  const YamlFile f(path);
  const YAML::Node& root = f.root();
  if (!root.IsMap())
    throw ParseError(path, YamlFile::position(root),
                     "expected a navigation scenario mapping (see docs/scene-format.md)");
  f.requireMap(
      root, "scenario",
      {"name", "description", "scene", "start", "goal", "timeout", "sensor", "moving", "unknown"});
  DynamicScenario d;
  d.sourcePath = path;
  d.name =
      root["name"] ? f.string(root["name"], "name") : std::filesystem::path(path).stem().string();
  if (root["description"]) (void)f.string(root["description"], "description");
  const YAML::Node sn = f.required(root, "scene", "scene");
  const std::string scenePath = f.resolve(f.string(sn, "scene"));
  if (!std::filesystem::exists(scenePath)) f.fail(sn, "scene file '" + scenePath + "' not found");
  d.scene = loadScene(scenePath);
  auto poseOf = [&](const YAML::Node& n, const std::string& what) {
    const auto v = f.numbers(n, what, 2, 3);
    const Pose2 p(v[0], v[1], v.size() == 3 ? wrapAngle(v[2]) : 0.0);
    if (!d.scene.bounds.contains(p.x, p.y)) f.fail(n, what + ": position is outside the bounds");
    return p;
  };
  if (root["start"]) d.scene.start = poseOf(root["start"], "start");
  if (root["goal"]) d.scene.goal = poseOf(root["goal"], "goal");
  if (!d.scene.start || !d.scene.goal)
    f.fail(root, "the scenario needs a start and a goal (here or in its scene file)");
  if (const YAML::Node t = root["timeout"]) {
    d.timeout = f.number(t, "timeout");
    if (!(d.timeout > 0.0)) f.fail(t, "timeout: must be > 0");
  }
  if (const YAML::Node s = root["sensor"]) {
    f.requireMap(s, "sensor", {"range", "fov", "noise", "rate"});
    if (s["range"]) d.sensor.range = f.number(s["range"], "sensor.range");
    if (s["fov"]) d.sensor.fov = f.number(s["fov"], "sensor.fov");
    if (s["noise"]) d.sensor.noise = f.number(s["noise"], "sensor.noise");
    if (s["rate"]) d.sensor.rate = f.number(s["rate"], "sensor.rate");
    if (!(d.sensor.range > 0.0) || !(d.sensor.fov > 0.0 && d.sensor.fov <= 2.0 * kPi + 1e-3) ||
        !(d.sensor.noise >= 0.0) || !(d.sensor.rate > 0.0))
      f.fail(s, "sensor: need range > 0, 0 < fov <= 2 pi, noise >= 0, rate > 0");
  }
  if (const YAML::Node m = root["moving"]) {
    if (!m.IsSequence()) f.fail(m, "moving: expected a list of obstacles");
    for (std::size_t i = 0; i < m.size(); ++i)
      d.moving.push_back(
          movingObstacle(f, m[i], "moving[" + std::to_string(i) + "]", d.scene.bounds));
  }
  if (const YAML::Node u = root["unknown"]) {
    if (!u.IsSequence()) f.fail(u, "unknown: expected a list of obstacles");
    for (std::size_t i = 0; i < u.size(); ++i)
      d.unknown.push_back(staticObstacle(f, u[i], "unknown[" + std::to_string(i) + "]"));
  }
  return d;
}

}  // namespace wmrnav
