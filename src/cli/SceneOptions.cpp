#include "SceneOptions.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Limits.h"
#include "wmrnav/scene/SceneLoader.h"

namespace wmrnav::cli {
namespace {

// Whole-string strict number parse (strtod alone accepts trailing junk).
std::optional<double> parseNumber(const std::string& s) {
  const char* b = s.c_str();
  while (*b == ' ') ++b;
  if (!*b) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(b, &end);
  while (*end == ' ') ++end;
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

}  // namespace

std::optional<Pose2> parsePose(const std::string& text) {
  const auto parts = split(text, ',');
  if (parts.size() != 3) return std::nullopt;
  const auto x = parseNumber(parts[0]), y = parseNumber(parts[1]), yaw = parseNumber(parts[2]);
  if (!x || !y || !yaw) return std::nullopt;
  return Pose2(*x, *y, wrapAngle(*yaw));
}

CLI::Validator poseValidator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        return parsePose(s) ? ""
                            : "expected X,Y,YAW (three finite numbers, m and rad), got '" + s + "'";
      },
      "X,Y,YAW");
}

CLI::Validator positiveNumber() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const auto v = parseNumber(s);
        return v && *v > 0.0 ? "" : "expected a positive finite number, got '" + s + "'";
      },
      "POSITIVE");
}

CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        return parseNumber(s) ? "" : "expected a finite number, got '" + s + "'";
      },
      "NUMBER");
}

CLI::Validator numberIn(double lo, double hi, const std::string& unit) {
  const std::string range = "[" + num(lo) + ", " + num(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        const auto v = parseNumber(s);
        return v && *v >= lo && *v <= hi
                   ? ""
                   : "expected a finite number in " + range + ", got '" + s + "'";
      },
      range);
}

CLI::Validator integerIn(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        const char* b = s.c_str();
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(b, &end, 10);
        const bool ok = !s.empty() && errno == 0 && *end == '\0' && v >= lo && v <= hi;
        return ok ? "" : "expected an integer in " + range + ", got '" + s + "'";
      },
      "INT in " + range);
}

namespace {

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p,
                        const Eigen::Vector2d& q) {
    return (p.x() - o.x()) * (q.y() - o.y()) - (p.y() - o.y()) * (q.x() - o.x());
  };
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Interiors or boundaries touch (what the collision checker calls a collision, up to touching).
bool polygonsOverlap(const Polygon& a, const Polygon& b) {
  const Bounds ba = a.bounds(), bb = b.bounds();
  if (ba.xmax < bb.xmin || bb.xmax < ba.xmin || ba.ymax < bb.ymin || bb.ymax < ba.ymin)
    return false;
  for (const auto& v : a.vertices())
    if (b.contains(v)) return true;
  for (const auto& v : b.vertices())
    if (a.contains(v)) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segmentsCross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return false;
}

}  // namespace

std::string poseProblem(const Scene& scene, const CollisionWorld& world, const Pose2& pose) {
  const Bounds& b = scene.bounds;
  const std::string where =
      "[" + num(b.xmin) + ", " + num(b.xmax) + "] x [" + num(b.ymin) + ", " + num(b.ymax) + "] m";
  if (!b.contains(pose.x, pose.y)) return "is outside the map bounds " + where;
  if (!world.inCollision(pose)) return {};
  if (scene.robot.isPoint()) {
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
      if (scene.obstacles[i].contains(pose.position()))
        return "lies in obstacle " + std::to_string(i);
    return "lies in an occupied map cell";
  }
  const Polygon fp = scene.robot.footprint.transformed(pose);
  const Bounds fb = fp.bounds();
  if (fb.xmin < b.xmin || fb.xmax > b.xmax || fb.ymin < b.ymin || fb.ymax > b.ymax) {
    // The footprint may still fit (bounds test on vertices); only say so when a vertex leaves.
    for (const auto& v : fp.vertices())
      if (!b.contains(v.x(), v.y()))
        return "the footprint there extends outside the map bounds " + where;
  }
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
    if (polygonsOverlap(fp, scene.obstacles[i]))
      return "the footprint there overlaps obstacle " + std::to_string(i);
  if (scene.grid) {
    const auto& g = *scene.grid;
    auto [x0, y0] = g.worldToCell(fb.xmin, fb.ymin);
    auto [x1, y1] = g.worldToCell(fb.xmax, fb.ymax);
    const double cells = (double(x1) - x0 + 1) * (double(y1) - y0 + 1);
    if (cells <= 4e6) {
      const double r = g.resolution();
      for (int cy = std::max(0, y0); cy <= std::min(g.height() - 1, y1); ++cy)
        for (int cx = std::max(0, x0); cx <= std::min(g.width() - 1, x1); ++cx) {
          if (!g.blocked(cx, cy)) continue;
          const Eigen::Vector2d c = g.cellCenter(cx, cy);
          if (polygonsOverlap(fp, Polygon::rectangle(r, r, c.x(), c.y())))
            return "the footprint there overlaps the occupied map cell (" + std::to_string(cx) +
                   ", " + std::to_string(cy) + ") at (" + num(c.x()) + ", " + num(c.y()) + ")";
        }
    }
    return "the footprint there overlaps occupied map cells";
  }
  return "the footprint there is in collision";
}

void checkStartGoal(const Scene& scene, const CollisionWorld& world) {
  for (const auto& [label, pose] :
       {std::pair{"start", scene.start}, std::pair{"goal", scene.goal}}) {
    if (!pose) continue;
    const std::string why = poseProblem(scene, world, *pose);
    if (!why.empty())
      throw InvalidArgument(std::string(label) + " " + formatPose(*pose) + ": " + why +
                            (scene.sourcePath.empty() ? "" : " (" + scene.sourcePath + ")"));
  }
}

std::vector<std::string> SceneOptions::inputFiles() const {
  std::vector<std::string> v{scenePath};
  if (!footprint.empty() && !parseRectangleSpec(footprint)) v.push_back(footprint);
  return v;
}

void SceneOptions::add(CLI::App& app) {
  app.add_option("scene", scenePath,
                 "Scene file: wmrnav scene YAML, ROS map YAML, MovingAI .map, Bench-MR .svg, or "
                 ".png/.pgm occupancy image")
      ->required();
  app.add_option("--start", start, "Override the start pose X,Y,YAW (m, m, rad)")
      ->check(poseValidator());
  app.add_option("--goal", goal, "Override the goal pose X,Y,YAW (m, m, rad)")
      ->check(poseValidator());
  app.add_option("--footprint", footprint,
                 "Override the footprint: an SVG/YAML polygon file, LxW for a rectangle "
                 "centred on the reference point (e.g. 0.5x0.4), or 'point'")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            if (s == "point" || parseRectangleSpec(s) || std::filesystem::is_regular_file(s))
              return "";
            return "'" + s +
                   "' is neither a footprint file, 'point' nor LxW with 0 < L, W <= 2e6 m (e.g. "
                   "0.5x0.4)";
          },
          "FILE|LxW"));
  app.add_option("--wheel-radius", wheelRadius, "Override the wheel radius r [m]")
      ->check(numberIn(1e-4, 100, "m"));
  app.add_option("--half-axle", halfAxle, "Override half the wheel separation L [m]")
      ->check(numberIn(1e-4, 100, "m"));
  app.add_option("--max-wheel-speed", maxWheelSpeed, "Override the wheel speed limit [rad/s]")
      ->check(numberIn(1e-6, 1e5, "rad/s"));
  app.add_option("--resolution", resolution, "Image maps: metres per pixel (default 1)")
      ->check(numberIn(1e-4, 1e3, "m"));
  app.add_option("--threshold", threshold,
                 "Image maps: a pixel is occupied when luma/255 <= threshold (default 0.5)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            const auto v = parseNumber(s);
            return v && *v >= 0.0 && *v <= 1.0 ? ""
                                               : "expected a number in [0, 1], got '" + s + "'";
          },
          "[0,1]"));
  app.add_flag("--unknown-free", unknownFree,
               "Grid maps: treat unknown cells as free (default: blocked)");
}

Scene SceneOptions::load() const {
  LoadOptions lo;
  if (resolution) lo.imageResolution = *resolution;
  if (threshold) lo.imageThreshold = *threshold;
  lo.unknownIsOccupied = !unknownFree;
  Scene s = loadScene(scenePath, lo);
  if (!start.empty()) s.start = parsePose(start);
  if (!goal.empty()) s.goal = parsePose(goal);
  if (!footprint.empty()) s.robot.footprint = footprintFromSpec(footprint);
  if (wheelRadius) s.robot.wheelRadius = *wheelRadius;
  if (halfAxle) s.robot.halfAxle = *halfAxle;
  if (maxWheelSpeed) s.robot.maxWheelSpeed = *maxWheelSpeed;
  if (s.grid) s.grid->setUnknownIsOccupied(!unknownFree);
  if (const std::string why = s.invalidReason(); !why.empty())
    throw InvalidArgument(scenePath + ": " + why);
  return s;
}

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string formatPose(const Pose2& p) {
  return "(" + num(p.x) + ", " + num(p.y) + ", " + num(p.yaw) + ")";
}

}  // namespace wmrnav::cli
