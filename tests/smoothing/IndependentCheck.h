// An independent collision check for the smoother tests: footprint and obstacles as convex
// polygons, exact intersection by the separating-axis theorem (touching counts, as in
// CollisionWorld), no FCL involved.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav::test {

using Pts = std::vector<Eigen::Vector2d>;

/// Convex polygons a and b overlap or touch (SAT over both polygons' edge normals).
inline bool convexIntersect(const Pts& a, const Pts& b) {
  auto separated = [](const Pts& p, const Pts& q) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d e = p[(i + 1) % p.size()] - p[i];
      const Eigen::Vector2d n(-e.y(), e.x());
      double pmin = INFINITY, pmax = -INFINITY, qmin = INFINITY, qmax = -INFINITY;
      for (const auto& v : p) pmin = std::min(pmin, n.dot(v)), pmax = std::max(pmax, n.dot(v));
      for (const auto& v : q) qmin = std::min(qmin, n.dot(v)), qmax = std::max(qmax, n.dot(v));
      if (pmax < qmin || qmax < pmin) return true;
    }
    return false;
  };
  return !separated(a, b) && !separated(b, a);
}

/// Footprint (convex, robot frame) placed at pose.
inline Pts place(const Polygon& footprint, const Pose2& pose) {
  Pts out;
  for (const auto& v : footprint.vertices()) out.push_back(pose.transform(v));
  return out;
}

/// Index of the first pose (along the path, linear x/y and shortest-angle yaw between the
/// given poses, at `step` metres of travel or finer when turning on the spot) whose footprint
/// intersects a convex obstacle; -1 when none does. `where` receives the colliding pose.
inline long firstCollision(const std::vector<Pose2>& path, const Polygon& footprint,
                           const std::vector<Polygon>& obstacles, double step,
                           Pose2* where = nullptr) {
  std::vector<Pts> obs;
  for (const auto& o : obstacles) obs.push_back(o.vertices());
  const double R = footprint.circumscribedRadius();
  long count = 0;
  auto hit = [&](const Pose2& p) {
    const Pts f = place(footprint, p);
    for (const auto& o : obs)
      if (convexIntersect(f, o)) return true;
    return false;
  };
  for (std::size_t i = 0; i + 1 < path.size() || (i == 0 && path.size() == 1); ++i) {
    const Pose2& a = path[i];
    const Pose2& b = path.size() == 1 ? a : path[i + 1];
    const double travel = std::hypot(b.x - a.x, b.y - a.y) + R * std::abs(angleDiff(b.yaw, a.yaw));
    const int n = std::max(1, static_cast<int>(std::ceil(travel / step)));
    for (int j = 0; j <= n; ++j, ++count) {
      const Pose2 p = interpolate(a, b, static_cast<double>(j) / n);
      if (hit(p)) {
        if (where) *where = p;
        return count;
      }
    }
  }
  return -1;
}

/// Axis-aligned box obstacle.
inline Polygon box(double x0, double y0, double x1, double y1) {
  return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

/// Sum of the (x, y) segment lengths.
inline double polyLength(const std::vector<Pose2>& p) {
  double L = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    L += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return L;
}

}  // namespace wmrnav::test
