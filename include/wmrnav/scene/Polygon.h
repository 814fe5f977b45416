// A simple planar polygon (convex or not), vertices in order, implicitly closed.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "wmrnav/scene/Bounds.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class Polygon {
 public:
  using Point = Eigen::Vector2d;

  Polygon() = default;
  /// Takes the vertices as given (no validation; call validate() or normalise()).
  explicit Polygon(std::vector<Point> vertices) : v_(std::move(vertices)) {}

  /// Axis-aligned rectangle centred on (cx, cy).
  static Polygon rectangle(double length, double width, double cx = 0.0, double cy = 0.0);

  const std::vector<Point>& vertices() const { return v_; }
  std::size_t size() const { return v_.size(); }
  bool empty() const { return v_.empty(); }
  const Point& operator[](std::size_t i) const { return v_[i]; }

  /// Shoelace area, positive for counter-clockwise order.
  double signedArea() const;
  double area() const;
  bool isCounterClockwise() const { return signedArea() > 0.0; }
  /// True when every turn has the same sign (collinear vertices allowed).
  bool isConvex() const;
  Point vertexMean() const;
  /// Area centroid.
  Point centroid() const;
  Bounds bounds() const;

  /// Empty string when the polygon is valid: >= 3 finite vertices, non-zero area and simple
  /// (no self-intersection; checked with Boost.Geometry). Otherwise the reason.
  std::string invalidReason() const;
  /// Throws GeometryError with invalidReason() when invalid.
  void validate() const;
  /// Drops a repeated closing vertex and consecutive duplicates, orients counter-clockwise.
  void normalise();

  Polygon convexHull() const;
  /// Vertices rotated by pose.yaw about the origin, then translated by (pose.x, pose.y).
  Polygon transformed(const Pose2& pose) const;
  Polygon translated(const Point& d) const;
  /// Outward offset by `margin` >= 0 with mitred corners (a rectangle stays a rectangle), via
  /// Boost.Geometry's buffer. Used to plan with a safety margin around the real footprint.
  Polygon buffered(double margin) const;

  /// Point-in-polygon (boundary counts as inside). Works for non-convex polygons.
  bool contains(const Point& p) const;
  /// Distance from p to the polygon's boundary.
  double boundaryDistance(const Point& p) const;

  /// Largest distance of a vertex from the origin (robot frame: the reference point).
  double circumscribedRadius() const;
  /// Radius of the largest origin-centred disc inside the polygon (0 if the origin is outside).
  double inscribedRadius() const;

 private:
  std::vector<Point> v_;
};

}  // namespace wmrnav
