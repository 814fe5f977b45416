#include "wmrnav/robot/DiffDrive.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "wmrnav/core/Error.h"

namespace wmrnav {

DiffDrive::DiffDrive(const RobotDescription& robot) : robot_(robot) {
  if (std::string r = robot_.invalidReason(); !r.empty()) throw InvalidArgument("DiffDrive: " + r);
}

Twist DiffDrive::toTwist(const WheelSpeeds& w) const {
  const double r = robot_.wheelRadius, L = robot_.halfAxle;
  return {0.5 * r * (w.uR + w.uL), 0.5 * r / L * (w.uR - w.uL)};
}

WheelSpeeds DiffDrive::toWheels(const Twist& t) const {
  const double r = robot_.wheelRadius, L = robot_.halfAxle;
  return {(t.v + t.omega * L) / r, (t.v - t.omega * L) / r};
}

WheelSpeeds DiffDrive::saturate(const WheelSpeeds& w) const {
  if (!std::isfinite(w.uR) || !std::isfinite(w.uL)) return {};
  const double m = std::max(std::abs(w.uR), std::abs(w.uL));
  if (m <= robot_.maxWheelSpeed) return w;
  const double k = robot_.maxWheelSpeed / m;
  return {w.uR * k, w.uL * k};
}

WheelSpeeds DiffDrive::limitAcceleration(const WheelSpeeds& previous, const WheelSpeeds& command,
                                         double dt) const {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InvalidArgument("DiffDrive::limitAcceleration: dt must be positive and finite");
  if (!std::isfinite(robot_.maxWheelAccel)) return command;
  const double dR = command.uR - previous.uR, dL = command.uL - previous.uL;
  const double m = std::max(std::abs(dR), std::abs(dL));
  const double lim = robot_.maxWheelAccel * dt;
  if (m <= lim) return command;
  const double k = lim / m;
  return {previous.uR + k * dR, previous.uL + k * dL};
}

Pose2 DiffDrive::derivative(const Pose2& pose, const WheelSpeeds& w) const {
  const Twist t = toTwist(w);
  return {t.v * std::cos(pose.yaw), t.v * std::sin(pose.yaw), t.omega};
}

Pose2 DiffDrive::stepExact(const Pose2& p, const WheelSpeeds& w, double dt) const {
  const Twist t = toTwist(w);
  const double dth = t.omega * dt;
  const double ds = t.v * dt;
  // sin(dth)/dth and (1-cos dth)/dth via half-angle forms: stable for dth -> 0 (straight line).
  const double half = 0.5 * dth;
  double sinc;  // sin(half)/half
  if (std::abs(half) < 1e-6)
    sinc = 1.0 - half * half / 6.0;
  else
    sinc = std::sin(half) / half;
  // Chord of length ds * sinc(half) along the mean heading yaw + half.
  const double chord = ds * sinc;
  const double a = p.yaw + half;
  return {p.x + chord * std::cos(a), p.y + chord * std::sin(a), wrapAngle(p.yaw + dth)};
}

Pose2 DiffDrive::stepRk4(const Pose2& p, const WheelSpeeds& w, double dt) const {
  // Yaw is integrated unwrapped inside the step and wrapped once at the end.
  auto add = [](const Pose2& a, const Pose2& d, double h) {
    return Pose2{a.x + h * d.x, a.y + h * d.y, a.yaw + h * d.yaw};
  };
  const Pose2 k1 = derivative(p, w);
  const Pose2 k2 = derivative(add(p, k1, 0.5 * dt), w);
  const Pose2 k3 = derivative(add(p, k2, 0.5 * dt), w);
  const Pose2 k4 = derivative(add(p, k3, dt), w);
  const double h = dt / 6.0;
  return {p.x + h * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x),
          p.y + h * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y),
          wrapAngle(p.yaw + h * (k1.yaw + 2.0 * k2.yaw + 2.0 * k3.yaw + k4.yaw))};
}

Pose2 DiffDrive::step(const Pose2& pose, const WheelSpeeds& w, double dt, Integrator method) const {
  return method == Integrator::kRk4 ? stepRk4(pose, w, dt) : stepExact(pose, w, dt);
}

Pose2 DiffDrive::integrate(const Pose2& pose, const WheelSpeeds& w, double duration, int steps,
                           Integrator method) const {
  if (steps < 1) throw InvalidArgument("DiffDrive::integrate: steps must be >= 1");
  if (!std::isfinite(duration)) throw InvalidArgument("DiffDrive::integrate: duration not finite");
  const double dt = duration / steps;
  Pose2 p = pose;
  for (int i = 0; i < steps; ++i) p = step(p, w, dt, method);
  return p;
}

}  // namespace wmrnav
