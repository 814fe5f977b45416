#include "wmrnav/scene/Polygon.h"

#include <algorithm>

#include "TextUtil.h"
#include "wmrnav/core/Limits.h"
#include "wmrnav/scene/ConvexHull.h"
// Boost.Geometry trips -Wmaybe-uninitialized inside its own templates (GCC 12).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "wmrnav/core/Error.h"

namespace wmrnav {
using detail::g6;
namespace bg = boost::geometry;
namespace {
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*clockwise=*/false, /*closed=*/true>;

BgPolygon toBoost(const std::vector<Polygon::Point>& v) {
  BgPolygon p;
  for (const auto& q : v) bg::append(p.outer(), BgPoint(q.x(), q.y()));
  if (!v.empty()) bg::append(p.outer(), BgPoint(v.front().x(), v.front().y()));
  return p;
}

double cross(const Polygon::Point& a, const Polygon::Point& b, const Polygon::Point& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double segmentDistance(const Polygon::Point& p, const Polygon::Point& a, const Polygon::Point& b) {
  const Polygon::Point ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}
}  // namespace

Polygon Polygon::rectangle(double length, double width, double cx, double cy) {
  const double hx = 0.5 * length, hy = 0.5 * width;
  return Polygon({{cx - hx, cy - hy}, {cx + hx, cy - hy}, {cx + hx, cy + hy}, {cx - hx, cy + hy}});
}

double Polygon::signedArea() const {
  double a = 0.0;
  const std::size_t n = v_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = v_[i];
    const Point& q = v_[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double Polygon::area() const { return std::abs(signedArea()); }

bool Polygon::isConvex() const {
  const std::size_t n = v_.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = cross(v_[i], v_[(i + 1) % n], v_[(i + 2) % n]);
    if (c == 0.0) continue;
    const int s = c > 0 ? 1 : -1;
    if (sign == 0)
      sign = s;
    else if (s != sign)
      return false;
  }
  return sign != 0;
}

Polygon::Point Polygon::vertexMean() const {
  Point m = Point::Zero();
  for (const auto& p : v_) m += p;
  return v_.empty() ? m : Point(m / static_cast<double>(v_.size()));
}

Polygon::Point Polygon::centroid() const {
  const double a = signedArea();
  if (a == 0.0) return vertexMean();
  double cx = 0.0, cy = 0.0;
  const std::size_t n = v_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = v_[i];
    const Point& q = v_[(i + 1) % n];
    const double w = p.x() * q.y() - q.x() * p.y();
    cx += (p.x() + q.x()) * w;
    cy += (p.y() + q.y()) * w;
  }
  return {cx / (6.0 * a), cy / (6.0 * a)};
}

Bounds Polygon::bounds() const {
  Bounds b;
  for (const auto& p : v_) b.expand(p.x(), p.y());
  return b;
}

std::string Polygon::invalidReason() const {
  if (v_.size() < 3) return "polygon needs at least 3 vertices, got " + std::to_string(v_.size());
  for (std::size_t i = 0; i < v_.size(); ++i) {
    if (!std::isfinite(v_[i].x()) || !std::isfinite(v_[i].y()))
      return "vertex " + std::to_string(i) + " is not finite";
    // Boost.Geometry's exact predicates overflow (boost::numeric "bad numeric conversion")
    // long before 1e308; refuse with the vertex named instead.
    if (std::abs(v_[i].x()) > limits::kMaxCoordinate ||
        std::abs(v_[i].y()) > limits::kMaxCoordinate)
      return "vertex " + std::to_string(i) + " (" + g6(v_[i].x()) + ", " + g6(v_[i].y()) +
             ") is beyond the coordinate limit of 1e6 m";
  }
  if (!(area() > 0.0)) return "polygon has zero area";
  // Boost.Geometry wants a fixed orientation; judge simplicity on a CCW copy.
  std::vector<Point> ccw = v_;
  if (signedArea() < 0.0) std::reverse(ccw.begin(), ccw.end());
  const BgPolygon bp = toBoost(ccw);
  std::string reason;
  if (!bg::is_valid(bp, reason)) {
    // Repeated consecutive vertices are harmless (Inkscape writes them); only real defects count.
    if (reason.find("duplicate") == std::string::npos) return "polygon is not simple: " + reason;
  }
  if (bg::intersects(bp)) return "polygon is self-intersecting";
  return {};
}

void Polygon::validate() const {
  const std::string r = invalidReason();
  if (!r.empty()) throw GeometryError(r);
}

void Polygon::normalise() {
  std::vector<Point> out;
  out.reserve(v_.size());
  for (const auto& p : v_) {
    if (out.empty() || (p - out.back()).norm() > 0.0) out.push_back(p);
  }
  while (out.size() > 1 && (out.front() - out.back()).norm() == 0.0) out.pop_back();
  v_ = std::move(out);
  if (signedArea() < 0.0) std::reverse(v_.begin(), v_.end());
}

Polygon Polygon::convexHull() const {
  std::vector<Point> pts = v_, hull;
  convexHullInto(pts, hull);
  return Polygon(hull);
}

Polygon Polygon::transformed(const Pose2& pose) const {
  std::vector<Point> out;
  out.reserve(v_.size());
  for (const auto& p : v_) out.push_back(pose.transform(p));
  return Polygon(std::move(out));
}

Polygon Polygon::buffered(double margin) const {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw InvalidArgument("Polygon::buffered: margin must be finite and >= 0");
  if (margin == 0.0 || v_.size() < 3) return *this;
  std::vector<Point> ccw = v_;
  if (signedArea() < 0.0) std::reverse(ccw.begin(), ccw.end());
  bg::model::multi_polygon<BgPolygon> out;
  // Mitre limit large enough that corners up to ~170 deg stay sharp (an exact offset).
  bg::buffer(toBoost(ccw), out, bg::strategy::buffer::distance_symmetric<double>(margin),
             bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(100.0),
             bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
  if (out.empty()) throw GeometryError("Polygon::buffered: empty result");
  std::vector<Point> r;
  for (const auto& q : out.front().outer()) r.emplace_back(q.x(), q.y());
  Polygon p(std::move(r));
  p.normalise();
  return p;
}

Polygon Polygon::translated(const Point& d) const {
  std::vector<Point> out;
  out.reserve(v_.size());
  for (const auto& p : v_) out.push_back(p + d);
  return Polygon(std::move(out));
}

bool Polygon::contains(const Point& p) const {
  const std::size_t n = v_.size();
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = v_[i];
    const Point& b = v_[j];
    if (segmentDistance(p, a, b) == 0.0) return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double Polygon::boundaryDistance(const Point& p) const {
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = v_.size();
  for (std::size_t i = 0; i < n; ++i) d = std::min(d, segmentDistance(p, v_[i], v_[(i + 1) % n]));
  return d;
}

double Polygon::circumscribedRadius() const {
  double r = 0.0;
  for (const auto& p : v_) r = std::max(r, p.norm());
  return r;
}

double Polygon::inscribedRadius() const {
  if (!contains(Point::Zero())) return 0.0;
  return boundaryDistance(Point::Zero());
}

}  // namespace wmrnav
