#include "SceneOptions.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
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

std::optional<std::pair<double, double>> parseRectangle(const std::string& text) {
  auto pos = text.find_first_of("xX");
  if (pos == std::string::npos) return std::nullopt;
  const auto l = parseNumber(text.substr(0, pos)), w = parseNumber(text.substr(pos + 1));
  if (!l || !w || *l <= 0.0 || *w <= 0.0) return std::nullopt;
  return std::make_pair(*l, *w);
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
                 "Override the footprint: an SVG/YAML polygon file, or LxW for a rectangle "
                 "centred on the reference point (e.g. 0.5x0.4)")
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            if (parseRectangle(s) || std::filesystem::is_regular_file(s)) return "";
            return "'" + s + "' is neither a footprint file nor LxW (e.g. 0.5x0.4)";
          },
          "FILE|LxW"));
  app.add_option("--wheel-radius", wheelRadius, "Override the wheel radius r [m]")
      ->check(positiveNumber());
  app.add_option("--half-axle", halfAxle, "Override half the wheel separation L [m]")
      ->check(positiveNumber());
  app.add_option("--max-wheel-speed", maxWheelSpeed, "Override the wheel speed limit [rad/s]")
      ->check(positiveNumber());
  app.add_option("--resolution", resolution, "Image maps: metres per pixel (default 1)")
      ->check(positiveNumber());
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
  if (!footprint.empty()) {
    if (const auto r = parseRectangle(footprint)) {
      s.robot.footprint = Polygon::rectangle(r->first, r->second);
    } else {
      s.robot.footprint = loadFootprint(footprint);
    }
  }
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
