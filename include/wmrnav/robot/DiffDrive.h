// Differential-drive kinematics (paper eq. 21) in REP-103 conventions, with wheel-speed and
// wheel-acceleration limits and two integrators (RK4 and the exact arc for constant wheel speeds).
//
// Model (z up, yaw CCW):
//   xdot     = r/2 (u_R + u_L) cos(theta)
//   ydot     = r/2 (u_R + u_L) sin(theta)
//   thetadot = r/(2L) (u_R - u_L)
// r = wheel radius, L = half the wheel separation, u_R/u_L = right/left wheel angular speeds
// [rad/s], positive = rolling forward.
//
// Mapping to the paper: the paper writes thetadot = r/(2L)(u_1 - u_2) with its z axis pointing
// down, i.e. its heading angle grows clockwise seen from above. With our z up the same physical
// motion has theta_ours = -theta_paper, so u_1 (the wheel that turns the robot towards positive
// paper-theta, clockwise) is our LEFT wheel and u_2 our RIGHT wheel:
//   u_L = u_1,  u_R = u_2,  theta = -theta_paper,  thetadot = r/(2L)(u_R - u_L).
#pragma once

#include <cmath>

#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/RobotDescription.h"

namespace wmrnav {

/// Wheel angular speeds [rad/s].
struct WheelSpeeds {
  double uR = 0.0;  ///< right wheel
  double uL = 0.0;  ///< left wheel
};

/// Body twist: linear speed v [m/s] along x, yaw rate omega [rad/s] (CCW positive).
struct Twist {
  double v = 0.0;
  double omega = 0.0;
};

enum class Integrator {
  kExactArc,  ///< closed form for wheel speeds held constant over the step (zero-order hold)
  kRk4,       ///< classical 4th-order Runge-Kutta on eq. (21)
};

class DiffDrive {
 public:
  /// Throws InvalidArgument when the description is invalid (RobotDescription::invalidReason).
  explicit DiffDrive(const RobotDescription& robot);

  const RobotDescription& robot() const { return robot_; }
  double wheelRadius() const { return robot_.wheelRadius; }
  double halfAxle() const { return robot_.halfAxle; }
  double maxWheelSpeed() const { return robot_.maxWheelSpeed; }

  /// Body twist produced by the wheel speeds (no limits applied).
  Twist toTwist(const WheelSpeeds& w) const;
  /// Wheel speeds for a twist (no limits applied): u_R,L = (v +- omega L) / r.
  WheelSpeeds toWheels(const Twist& t) const;

  /// Scales both wheels by the same factor so that max(|u_R|, |u_L|) <= maxWheelSpeed. The ratio
  /// u_R/u_L, hence the curvature omega/v, is preserved exactly. Non-finite input -> zero.
  WheelSpeeds saturate(const WheelSpeeds& w) const;
  /// toWheels followed by saturate.
  WheelSpeeds toWheelsSaturated(const Twist& t) const { return saturate(toWheels(t)); }

  /// Limits the change from `previous` to `command` over dt to maxWheelAccel * dt. Both wheels'
  /// changes are scaled by one factor, so the direction of the change in wheel space is kept.
  /// No-op when maxWheelAccel is infinite. Throws InvalidArgument for dt <= 0.
  WheelSpeeds limitAcceleration(const WheelSpeeds& previous, const WheelSpeeds& command,
                                double dt) const;

  /// Time derivative of the pose (xdot, ydot, thetadot) for the given wheel speeds.
  Pose2 derivative(const Pose2& pose, const WheelSpeeds& w) const;

  /// One step of length dt with wheel speeds held constant. Yaw of the result is wrapped.
  Pose2 step(const Pose2& pose, const WheelSpeeds& w, double dt,
             Integrator method = Integrator::kExactArc) const;
  /// Exact solution for constant wheel speeds (arc of radius v/omega; straight line or pure
  /// rotation as limits).
  Pose2 stepExact(const Pose2& pose, const WheelSpeeds& w, double dt) const;
  /// One RK4 step of eq. (21).
  Pose2 stepRk4(const Pose2& pose, const WheelSpeeds& w, double dt) const;

  /// Integrates over `duration` with `steps` equal steps (steps >= 1).
  Pose2 integrate(const Pose2& pose, const WheelSpeeds& w, double duration, int steps,
                  Integrator method = Integrator::kExactArc) const;

 private:
  RobotDescription robot_;
};

}  // namespace wmrnav
