#include "wmrnav/smoothing/VertexReduction.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"

namespace wmrnav {

using P = Eigen::Vector2d;

std::vector<std::size_t> removeCollinear(const std::vector<Pose2>& raw, double tolerance) {
  std::vector<std::size_t> idx;  // consecutive duplicates dropped
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!idx.empty() && raw[idx.back()].x == raw[i].x && raw[idx.back()].y == raw[i].y) {
      if (i + 1 == raw.size()) idx.back() = i;  // keep the goal's own pose
      continue;
    }
    idx.push_back(i);
  }
  if (idx.size() <= 2) return idx;
  // One pass (A* paths have long runs): from the anchor, each vertex m passed over confines the
  // chord's direction to within asin(tol / d_m) of its own, so that m stays within tol of the
  // chord line; a later vertex ends the run when its direction leaves the intersection of
  // those cones, or when it is not beyond all of them (then the projection could fall off the
  // chord's end, e.g. a reversal).
  std::vector<std::size_t> keep = {idx[0]};
  std::size_t anchor = 0;  // position in idx
  double ref = 0.0, lo = 0.0, hi = 0.0, reach = 0.0;
  auto startRun = [&](std::size_t a) {
    anchor = a;
    const P d = raw[idx[a + 1]].position() - raw[idx[a]].position();
    ref = std::atan2(d.y(), d.x());
    lo = -kPi / 2;
    hi = kPi / 2;
    reach = 0.0;
  };
  auto cone = [&](std::size_t m, double& ang, double& dist) {
    const P d = raw[idx[m]].position() - raw[idx[anchor]].position();
    dist = d.norm();
    ang = angleDiff(std::atan2(d.y(), d.x()), ref);
  };
  startRun(0);
  for (std::size_t j = anchor + 1; j < idx.size(); ++j) {
    double ang, dist;
    cone(j, ang, dist);
    if (j > anchor + 1 && !(ang >= lo && ang <= hi && dist >= reach)) {
      keep.push_back(idx[j - 1]);
      startRun(j - 1);
      cone(j, ang, dist);  // j is the new run's first vertex
    }
    const double half = tolerance >= dist ? kPi / 2 : std::asin(tolerance / dist);
    lo = std::max(lo, ang - half);
    hi = std::min(hi, ang + half);
    reach = std::max(reach, dist);
  }
  keep.push_back(idx.back());
  return keep;
}

std::vector<std::size_t> shortcutVertices(const std::vector<Pose2>& raw,
                                          const std::vector<std::size_t>& verts,
                                          const CollisionWorld& world, double flip,
                                          double clearance) {
  if (verts.size() <= 2) return verts;
  auto free = [&](std::size_t i, std::size_t j) {
    const double h = wrapAngle(std::atan2(raw[j].y - raw[i].y, raw[j].x - raw[i].x) + flip);
    const Pose2 a(raw[i].x, raw[i].y, h), b(raw[j].x, raw[j].y, h);
    return world.isValid(a) && world.isValid(b) &&
           world.sweptHullClearance(a, b, clearance) >= clearance;
  };
  std::vector<std::size_t> sc = {verts[0]};
  std::size_t i = 0;
  while (i + 1 < verts.size()) {
    std::size_t j = i + 1;
    while (j + 1 < verts.size() && free(verts[i], verts[j + 1])) ++j;
    sc.push_back(verts[j]);
    i = j;
  }
  return sc;
}

}  // namespace wmrnav
