// Angle helpers. All angles are radians, wrapped to (-pi, pi] (REP-103, yaw counter-clockwise).
#pragma once

#include <cmath>

namespace wmrnav {

constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  if (!std::isfinite(a)) return a;
  a = std::fmod(a, 2.0 * kPi);  // (-2pi, 2pi)
  if (a <= -kPi) a += 2.0 * kPi;
  else if (a > kPi) a -= 2.0 * kPi;
  return a;
}

/// Signed shortest rotation from a to b, in (-pi, pi].
inline double angleDiff(double b, double a) { return wrapAngle(b - a); }

}  // namespace wmrnav
