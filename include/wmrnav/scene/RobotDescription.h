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
  double wheelRadius = 0.05;   ///< r [m]
  double halfAxle = 0.2;       ///< L, half the wheel separation [m]
  double maxWheelSpeed = 20.0; ///< |u_R|, |u_L| limit [rad/s]
  /// Wheel angular-acceleration limit [rad/s^2]; infinity = none.
  double maxWheelAccel = std::numeric_limits<double>::infinity();

  bool isPoint() const { return footprint.empty(); }
  /// Top linear speed r * u_max [m/s].
  double maxLinearSpeed() const { return wheelRadius * maxWheelSpeed; }
  /// Top turn rate on the spot r * u_max / L [rad/s].
  double maxAngularSpeed() const { return wheelRadius * maxWheelSpeed / halfAxle; }
  /// Empty when valid, else the reason.
  std::string invalidReason() const;
};

}  // namespace wmrnav
