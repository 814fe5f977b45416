// Independent reference geometry for the collision tests: exact planar polygon intersection
// and distance, written without FCL and without the library's decomposition.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "wmrnav/scene/OccupancyGrid.h"
#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav::ref {

using P = Eigen::Vector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();

inline double cross(const P& a, const P& b, const P& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

inline double pointSegment(const P& p, const P& a, const P& b) {
  const P ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

inline bool onSegment(const P& p, const P& a, const P& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

/// Closed segments intersect (touching included).
inline bool segmentsIntersect(const P& a, const P& b, const P& c, const P& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 == 0 && onSegment(a, c, d)) return true;
  if (d2 == 0 && onSegment(b, c, d)) return true;
  if (d3 == 0 && onSegment(c, a, b)) return true;
  if (d4 == 0 && onSegment(d, a, b)) return true;
  return false;
}

inline double segmentSegment(const P& a, const P& b, const P& c, const P& d) {
  if (segmentsIntersect(a, b, c, d)) return 0.0;
  return std::min(std::min(pointSegment(a, c, d), pointSegment(b, c, d)),
                  std::min(pointSegment(c, a, b), pointSegment(d, a, b)));
}

/// Even-odd point in polygon, boundary counts as inside.
inline bool contains(const std::vector<P>& poly, const P& p) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const P &a = poly[i], &b = poly[j];
    if (cross(a, b, p) == 0.0 && onSegment(p, a, b)) return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) in = !in;
    }
  }
  return in;
}

/// Exact intersection of two simple polygons (any convexity): crossing edges or containment.
inline bool intersects(const std::vector<P>& A, const std::vector<P>& B) {
  for (std::size_t i = 0; i < A.size(); ++i)
    for (std::size_t j = 0; j < B.size(); ++j)
      if (segmentsIntersect(A[i], A[(i + 1) % A.size()], B[j], B[(j + 1) % B.size()])) return true;
  return contains(B, A[0]) || contains(A, B[0]);
}

/// Boundary-to-boundary distance (exact, segment pairs).
inline double boundaryDistance(const std::vector<P>& A, const std::vector<P>& B) {
  double d = kInf;
  for (std::size_t i = 0; i < A.size(); ++i)
    for (std::size_t j = 0; j < B.size(); ++j)
      d = std::min(d, segmentSegment(A[i], A[(i + 1) % A.size()], B[j], B[(j + 1) % B.size()]));
  return d;
}

/// Distance between two polygons as regions (0 when they intersect).
inline double distance(const std::vector<P>& A, const std::vector<P>& B) {
  return intersects(A, B) ? 0.0 : boundaryDistance(A, B);
}

/// Separating-axis signed separation of two convex polygons (CCW): > 0 separated (a lower bound
/// of the distance), <= 0 overlapping or touching, -depth along the best edge normal.
inline double satSeparation(const std::vector<P>& A, const std::vector<P>& B) {
  double best = -kInf;
  auto axes = [&](const std::vector<P>& X, const std::vector<P>& Y) {
    for (std::size_t i = 0; i < X.size(); ++i) {
      const P e = X[(i + 1) % X.size()] - X[i];
      if (e.squaredNorm() == 0) continue;
      const P n = P(e.y(), -e.x()).normalized();  // outward for CCW
      double minY = kInf;
      for (const auto& y : Y) minY = std::min(minY, n.dot(y - X[i]));
      best = std::max(best, minY);  // gap between X's supporting line and Y
    }
  };
  axes(A, B);
  axes(B, A);
  return best;
}

inline bool isConvexCcw(const std::vector<P>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (cross(v[i], v[(i + 1) % v.size()], v[(i + 2) % v.size()]) < 0) return false;
  return true;
}

inline std::vector<P> place(const Polygon& fp, const Pose2& pose) {
  std::vector<P> out;
  for (const auto& v : fp.vertices()) out.push_back(pose.transform(v));
  return out;
}

inline Bounds boxOf(const std::vector<P>& v) {
  Bounds b;
  for (const auto& p : v) b.expand(p.x(), p.y());
  return b;
}

inline double boxDistance(const Bounds& a, const Bounds& b) {
  const double dx = std::max({0.0, a.xmin - b.xmax, b.xmin - a.xmax});
  const double dy = std::max({0.0, a.ymin - b.ymax, b.ymin - a.ymax});
  return std::hypot(dx, dy);
}

/// Square of a grid cell as a CCW polygon.
inline std::vector<P> cellSquare(const OccupancyGrid& g, int cx, int cy) {
  const double r = g.resolution();
  const double x0 = g.origin().x() + cx * r, y0 = g.origin().y() + cy * r;
  return {{x0, y0}, {x0 + r, y0}, {x0 + r, y0 + r}, {x0, y0 + r}};
}

/// Result of the reference for one pose.
struct Verdict {
  bool collides = false;
  double clearance = kInf;
  /// True when the pose lies within tol of contact (verdicts may legitimately differ).
  bool nearContact = false;
};

/// A region for the reference: its outline (simple, CCW) and a convex cover of it (used only
/// to decide whether a pose lies within tol of contact, where verdicts may differ).
struct Region {
  std::vector<P> outline;
  std::vector<std::vector<P>> pieces;
};

/// Fan triangulation from an interior point that sees every vertex (star-shaped polygons).
inline std::vector<std::vector<P>> fan(const std::vector<P>& poly, const P& center) {
  std::vector<std::vector<P>> out;
  for (std::size_t i = 0; i < poly.size(); ++i)
    out.push_back({center, poly[i], poly[(i + 1) % poly.size()]});
  return out;
}

inline Region convexRegion(std::vector<P> outline) {
  Region r;
  r.pieces = {outline};
  r.outline = std::move(outline);
  return r;
}

inline std::vector<P> placePoints(const std::vector<P>& pts, const Pose2& pose) {
  std::vector<P> out;
  for (const auto& v : pts) out.push_back(pose.transform(v));
  return out;
}

inline Region placeRegion(const Region& r, const Pose2& pose) {
  Region out;
  out.outline = placePoints(r.outline, pose);
  for (const auto& p : r.pieces) out.pieces.push_back(placePoints(p, pose));
  return out;
}

/// Brute-force reference over a list of obstacle regions. The robot is a placed Region, or a
/// single point (outline of size 1).
class PolygonReference {
 public:
  explicit PolygonReference(std::vector<Region> obstacles) : obs_(std::move(obstacles)) {
    for (const auto& o : obs_) boxes_.push_back(boxOf(o.outline));
  }

  Verdict evaluate(const Region& fp, double tol) const {
    Verdict v;
    const Bounds fb = boxOf(fp.outline);
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < obs_.size(); ++i) order.push_back({boxDistance(fb, boxes_[i]), i});
    std::sort(order.begin(), order.end());
    bool shallowOnly = true, anyOverlap = false;
    for (const auto& [bd, i] : order) {
      if (bd > v.clearance && bd > tol) break;
      const auto& o = obs_[i].outline;
      double d;
      if (fp.outline.size() == 1) {
        const P& q = fp.outline[0];
        double edge = kInf;
        for (std::size_t k = 0; k < o.size(); ++k)
          edge = std::min(edge, pointSegment(q, o[k], o[(k + 1) % o.size()]));
        d = contains(o, q) ? 0.0 : edge;
        if (edge <= tol) v.nearContact = true;
      } else {
        d = distance(fp.outline, o);
        if (d == 0.0) {
          for (const auto& a : fp.pieces)
            for (const auto& b : obs_[i].pieces) {
              const double s = satSeparation(a, b);
              if (s <= 0) anyOverlap = true;
              if (s < -tol) shallowOnly = false;
            }
        }
      }
      if (d > 0 && d <= tol) v.nearContact = true;
      v.clearance = std::min(v.clearance, d);
    }
    if (anyOverlap && shallowOnly) v.nearContact = true;
    v.collides = v.clearance == 0.0;
    return v;
  }

 private:
  std::vector<Region> obs_;
  std::vector<Bounds> boxes_;
};

/// Brute-force grid reference: the robot against every blocked cell square near it. Cells
/// outside the grid are blocked squares too when unknown counts as occupied (that is what
/// "beyond the map = unknown" means), modelled cell by cell, independent of the library.
class GridReference {
 public:
  explicit GridReference(const OccupancyGrid& g) : g_(g) {}

  bool blocked(int cx, int cy) const {
    if (!g_.inside(cx, cy)) return g_.unknownIsOccupied();
    return g_.blocked(cx, cy);
  }

  /// Exact clearance when some blocked cell lies within `radius` of the robot's bounding box;
  /// otherwise returns +inf (meaning "> radius").
  Verdict evaluate(const Region& fp, double radius, double tol) const {
    Verdict v;
    const Bounds b = boxOf(fp.outline);
    const auto [x0, y0] = g_.worldToCell(b.xmin - radius, b.ymin - radius);
    const auto [x1, y1] = g_.worldToCell(b.xmax + radius, b.ymax + radius);
    bool anyOverlap = false, shallowOnly = true;
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        if (!blocked(cx, cy)) continue;
        const auto sq = cellSquare(g_, cx, cy);
        const Bounds cb(sq[0].x(), sq[0].y(), sq[2].x(), sq[2].y());
        if (boxDistance(b, cb) > std::min(v.clearance, radius)) continue;
        double d;
        if (fp.outline.size() == 1) {
          const P& q = fp.outline[0];
          const double dx = std::max({0.0, cb.xmin - q.x(), q.x() - cb.xmax});
          const double dy = std::max({0.0, cb.ymin - q.y(), q.y() - cb.ymax});
          d = std::hypot(dx, dy);
          const double inside = std::min(std::min(q.x() - cb.xmin, cb.xmax - q.x()),
                                         std::min(q.y() - cb.ymin, cb.ymax - q.y()));
          if (d == 0.0 && inside <= tol) v.nearContact = true;
        } else {
          d = distance(fp.outline, sq);
          if (d == 0.0)
            for (const auto& a : fp.pieces) {
              const double s = satSeparation(a, sq);
              if (s <= 0) anyOverlap = true;
              if (s < -tol) shallowOnly = false;
            }
        }
        if (d > 0 && d <= tol) v.nearContact = true;
        v.clearance = std::min(v.clearance, d);
      }
    if (anyOverlap && shallowOnly) v.nearContact = true;
    if (v.clearance > radius) v.clearance = kInf;
    v.collides = v.clearance == 0.0;
    return v;
  }

 private:
  const OccupancyGrid& g_;
};

}  // namespace wmrnav::ref
