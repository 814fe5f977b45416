// A planar pose in REP-103 conventions: x forward, y left, yaw counter-clockwise (rad).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "wmrnav/core/Angle.h"

namespace wmrnav {

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Pose2() = default;
  Pose2(double x_, double y_, double yaw_) : x(x_), y(y_), yaw(yaw_) {}

  Eigen::Vector2d position() const { return {x, y}; }
  bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw); }

  /// Maps a point from this pose's frame into the world frame.
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }
  /// Maps a world point into this pose's frame.
  Eigen::Vector2d inverseTransform(const Eigen::Vector2d& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double dx = p.x() - x, dy = p.y() - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
};

/// Linear interpolation in x, y and shortest-angle interpolation in yaw (t in [0, 1]).
inline Pose2 interpolate(const Pose2& a, const Pose2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
          wrapAngle(a.yaw + t * angleDiff(b.yaw, a.yaw))};
}

}  // namespace wmrnav
