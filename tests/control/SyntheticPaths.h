// Synthetic reference paths for tracker tests: exact geometry sampled densely (2 cm).
#pragma once

#include <cmath>
#include <vector>

#include "wmrnav/control/ReferencePath.h"

namespace wmrnav::test {

/// Appends a straight segment of length len from the last pose (exclusive) along its yaw.
inline void appendLine(std::vector<Pose2>& p, double len, double ds = 0.02) {
  const Pose2 a = p.back();
  const int n = std::max(1, static_cast<int>(std::ceil(len / ds)));
  for (int i = 1; i <= n; ++i) {
    const double s = len * i / n;
    p.emplace_back(a.x + s * std::cos(a.yaw), a.y + s * std::sin(a.yaw), a.yaw);
  }
}

/// Appends an arc of signed curvature kappa (left > 0) and length len.
inline void appendArc(std::vector<Pose2>& p, double kappa, double len, double ds = 0.02) {
  const Pose2 a = p.back();
  const int n = std::max(1, static_cast<int>(std::ceil(len / ds)));
  for (int i = 1; i <= n; ++i) {
    const double s = len * i / n;
    const double th = a.yaw + kappa * s;
    const double x = a.x + (std::sin(th) - std::sin(a.yaw)) / kappa;
    const double y = a.y - (std::cos(th) - std::cos(a.yaw)) / kappa;
    p.emplace_back(x, y, wrapAngle(th));
  }
}

inline ReferencePath straightPath(double len = 5.0) {
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  appendLine(p, len);
  return ReferencePath(p);
}

inline ReferencePath arcPath(double radius = 2.0, double angle = kPi / 2) {
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  appendArc(p, 1.0 / radius, radius * angle);
  return ReferencePath(p);
}

inline ReferencePath sCurvePath(double radius = 1.5) {
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  appendLine(p, 1.0);
  appendArc(p, 1.0 / radius, radius * kPi / 2);
  appendArc(p, -1.0 / radius, radius * kPi / 2);
  appendLine(p, 1.0);
  return ReferencePath(p);
}

/// 90 degree left corner, the corner replaced by a fillet of the given radius.
inline ReferencePath cornerPath(double leg = 3.0, double fillet = 0.5) {
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  appendLine(p, leg - fillet);
  appendArc(p, 1.0 / fillet, fillet * kPi / 2);
  appendLine(p, leg - fillet);
  return ReferencePath(p);
}

}  // namespace wmrnav::test
