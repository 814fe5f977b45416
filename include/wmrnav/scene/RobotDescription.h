// The wheeled mobile robot: footprint and differential-drive parameters (SI units).
#pragma once

#include <limits>
#include <string>

#include "wmrnav/scene/Polygon.h"

namespace wmrnav {

struct RobotDescription {
  /// Footprint in the robot frame (x forward, y left), reference point = axle centre at the
  /// origin. Empty = point robot (MovingAI conformance runs).
  Polygon footprint;
  double wheelRadius = 0.05;    ///< r [m]
  double halfAxle = 0.2;        ///< L, half the wheel separation [m]
  double maxWheelSpeed = 20.0;  ///< |u_R|, |u_L| limit [rad/s]
  /// Wheel angular-acceleration limit [rad/s^2]; infinity = none.
  double maxWheelAccel = std::numeric_limits<double>::infinity();
  /// Path curvature limit [1/m] (1 / minimum turning radius) for robots that cannot turn on the
  /// spot; infinity (default) for a differential drive. The pipeline reports the smoothed
  /// path's maximum curvature against min(this, curvatureAt(tracking speed)).
  double maxCurvature = std::numeric_limits<double>::infinity();

  bool isPoint() const { return footprint.empty(); }
  /// Top linear speed r * u_max [m/s].
  double maxLinearSpeed() const { return wheelRadius * maxWheelSpeed; }
  /// Top turn rate on the spot r * u_max / L [rad/s].
  double maxAngularSpeed() const { return wheelRadius * maxWheelSpeed / halfAxle; }
  /// Largest |curvature| [1/m] the differential drive follows at linear speed v > 0 without
  /// slowing down: the outer wheel v (1 + L kappa) / r reaches u_max at
  /// kappa = (r u_max / v - 1) / L (eq. 21); 0 at top speed, +infinity for v -> 0.
  double curvatureAt(double v) const {
    const double top = maxLinearSpeed();
    if (!(v > 0.0)) return std::numeric_limits<double>::infinity();
    return v >= top ? 0.0 : (top / v - 1.0) / halfAxle;
  }
  /// Empty when valid, else the reason.
  std::string invalidReason() const;
};

}  // namespace wmrnav
