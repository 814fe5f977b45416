// Axis-aligned planar bounds [xmin, xmax] x [ymin, ymax] in metres.
#pragma once

#include <algorithm>
#include <limits>

namespace wmrnav {

struct Bounds {
  double xmin = std::numeric_limits<double>::infinity();
  double ymin = std::numeric_limits<double>::infinity();
  double xmax = -std::numeric_limits<double>::infinity();
  double ymax = -std::numeric_limits<double>::infinity();

  Bounds() = default;
  Bounds(double x0, double y0, double x1, double y1) : xmin(x0), ymin(y0), xmax(x1), ymax(y1) {}

  bool empty() const { return !(xmax >= xmin && ymax >= ymin); }
  double width() const { return empty() ? 0.0 : xmax - xmin; }
  double height() const { return empty() ? 0.0 : ymax - ymin; }
  bool contains(double x, double y) const {
    return x >= xmin && x <= xmax && y >= ymin && y <= ymax;
  }
  void expand(double x, double y) {
    xmin = std::min(xmin, x);
    ymin = std::min(ymin, y);
    xmax = std::max(xmax, x);
    ymax = std::max(ymax, y);
  }
  void expand(const Bounds& o) {
    if (o.empty()) return;
    expand(o.xmin, o.ymin);
    expand(o.xmax, o.ymax);
  }
};

}  // namespace wmrnav
