#include "wmrnav/scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "TextUtil.h"
#include "wmrnav/core/Limits.h"

namespace wmrnav {
using detail::g6;
namespace {
// A footprint wider than the whole map can never be placed: refuse it up front (it would also
// size the configuration space's padding from an absurd radius).
bool footprint_fits(const RobotDescription& r, const Bounds& b) {
  if (r.footprint.empty()) return true;
  const Bounds f = r.footprint.bounds();
  return f.width() <= b.width() && f.height() <= b.height();
}
}  // namespace

std::string RobotDescription::invalidReason() const {
  if (!(wheelRadius > 0.0) || !std::isfinite(wheelRadius))
    return "robot.wheel_radius must be positive and finite";
  if (!(halfAxle > 0.0) || !std::isfinite(halfAxle))
    return "robot.half_axle must be positive and finite";
  if (!(maxWheelSpeed > 0.0) || !std::isfinite(maxWheelSpeed))
    return "robot.max_wheel_speed must be positive and finite";
  if (!(maxWheelAccel > 0.0)) return "robot.max_wheel_accel must be positive";
  if (!(maxCurvature > 0.0)) return "robot.max_curvature must be positive (omit it for none)";
  if (!footprint.empty()) {
    const std::string r = footprint.invalidReason();
    if (!r.empty()) return "robot.footprint: " + r;
  }
  return {};
}

double Scene::freeFraction() const {
  const double total = bounds.width() * bounds.height();
  if (!(total > 0.0)) return 0.0;
  double blocked = 0.0;
  if (grid) {
    const double cellArea = grid->resolution() * grid->resolution();
    std::size_t n = 0;
    for (int cy = 0; cy < grid->height(); ++cy)
      for (int cx = 0; cx < grid->width(); ++cx) n += grid->blocked(cx, cy) ? 1 : 0;
    blocked += static_cast<double>(n) * cellArea;
  }
  for (const auto& p : obstacles) blocked += p.area();
  return std::clamp(1.0 - blocked / total, 0.0, 1.0);
}

std::string Scene::invalidReason() const {
  if (bounds.empty() || !(bounds.width() > 0.0) || !(bounds.height() > 0.0))
    return "scene bounds are empty";
  if (!std::isfinite(bounds.xmin) || !std::isfinite(bounds.xmax) || !std::isfinite(bounds.ymin) ||
      !std::isfinite(bounds.ymax))
    return "scene bounds are not finite";
  {
    const double m = std::max({std::abs(bounds.xmin), std::abs(bounds.xmax), std::abs(bounds.ymin),
                               std::abs(bounds.ymax)});
    if (m > limits::kMaxCoordinate)
      return "scene bounds reach " + g6(m) + " m, above the limit of " +
             g6(limits::kMaxCoordinate) + " m (|coordinate|)";
  }
  if (std::string r = robot.invalidReason(); !r.empty()) return r;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (std::string r = obstacles[i].invalidReason(); !r.empty())
      return "obstacle " + std::to_string(i) + ": " + r;
  }
  if (!footprint_fits(robot, bounds))
    return "robot footprint (" + g6(robot.footprint.bounds().width()) + " x " +
           g6(robot.footprint.bounds().height()) + " m) is larger than the scene bounds";
  if (start && !start->isFinite()) return "start pose is not finite";
  if (goal && !goal->isFinite()) return "goal pose is not finite";
  return {};
}

}  // namespace wmrnav
