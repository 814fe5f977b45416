#include "CSpaceRaster.h"

#include <cmath>
#include <ctime>

#include "wmrnav/scene/Polygon.h"

namespace wmrnav {
namespace cspace_detail {

double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

void stripExtents(const std::vector<V2>& P, double lo, double hi, StripExtents& out) {
  out.xa.clear();
  out.xb.clear();
  if (P.empty()) return;
  double ymin = kInf, ymax = -kInf;
  for (const V2& p : P) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  out.j0 = static_cast<int>(std::ceil(ymin - hi));
  const int j1 = static_cast<int>(std::floor(ymax - lo));
  if (j1 < out.j0) return;
  out.xa.assign(std::size_t(j1 - out.j0 + 1), kInf);
  out.xb.assign(out.xa.size(), -kInf);
  auto put = [&](int j, double x0, double x1) {
    if (j < out.j0 || j > j1) return;
    const std::size_t i = std::size_t(j - out.j0);
    out.xa[i] = std::min(out.xa[i], std::min(x0, x1));
    out.xb[i] = std::max(out.xb[i], std::max(x0, x1));
  };
  const std::size_t n = P.size();
  for (std::size_t e = 0; e < n; ++e) {
    const V2& p = P[e];
    const V2& q = P[(e + 1) % n];  // n == 1: the point itself
    const double ya = std::min(p.y(), q.y()), yb = std::max(p.y(), q.y());
    const int ja = static_cast<int>(std::ceil(ya - hi)), jb = static_cast<int>(std::floor(yb - lo));
    for (int j = ja; j <= jb; ++j) {
      if (p.y() == q.y()) {
        put(j, p.x(), q.x());
        continue;
      }
      // Parameters where the edge is at the strip's bottom and top, clamped to the edge.
      const double inv = 1.0 / (q.y() - p.y());
      double t0 = (j + lo - p.y()) * inv, t1 = (j + hi - p.y()) * inv;
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::clamp(t0, 0.0, 1.0);
      t1 = std::clamp(t1, 0.0, 1.0);
      if (t0 > t1) continue;
      const double x0 = t0 == 0.0 ? p.x() : t0 == 1.0 ? q.x() : p.x() + t0 * (q.x() - p.x());
      const double x1 = t1 == 0.0 ? p.x() : t1 == 1.0 ? q.x() : p.x() + t1 * (q.x() - p.x());
      put(j, x0, x1);
    }
  }
}

// Cells (i, j) = [i, i+1] x [j, j+1] (raster units) whose closed square meets convex P
// dilated by a square of half-size d: a superset of the cells P dilated by a disc meets.
void rasterConvex(const std::vector<V2>& P, double d, std::vector<Run>& out) {
  thread_local StripExtents se;
  stripExtents(P, -d, 1.0 + d, se);
  for (std::size_t i = 0; i < se.xa.size(); ++i) {
    if (!(se.xa[i] <= se.xb[i])) continue;
    out.push_back({se.j0 + int(i), static_cast<int>(std::ceil(se.xa[i] - d - 1.0)),
                   static_cast<int>(std::floor(se.xb[i] + d))});
  }
}

// Cells whose centre (i + 0.5, j + 0.5) is certainly inside convex P at depth >= e: the square
// of half-size e around it lies in P (its corners do: P is convex), so the disc of radius e
// does. From P's extents on the lines y = j + 0.5 -+ e.
void rasterCentres(const std::vector<V2>& P, double e, std::vector<Run>& out) {
  if (P.size() < 3) return;
  thread_local StripExtents lower, upper;
  stripExtents(P, 0.5 - e, 0.5 - e, lower);
  stripExtents(P, 0.5 + e, 0.5 + e, upper);
  for (std::size_t i = 0; i < lower.xa.size(); ++i) {
    const int j = lower.j0 + int(i);
    const long k = long(j) - upper.j0;
    if (k < 0 || k >= long(upper.xa.size())) continue;
    const double xa = std::max(lower.xa[i], upper.xa[std::size_t(k)]) + e;
    const double xb = std::min(lower.xb[i], upper.xb[std::size_t(k)]) - e;
    if (!(xa <= xb)) continue;
    const int i0 = static_cast<int>(std::ceil(xa - 0.5));
    const int i1 = static_cast<int>(std::floor(xb - 0.5));
    if (i0 <= i1) out.push_back({j, i0, i1});
  }
}

std::vector<V2> hullOf(const std::vector<V2>& pts) {
  Polygon h = Polygon(pts).convexHull();
  std::vector<V2> v = h.vertices();
  if (v.size() >= 3 && Polygon(v).signedArea() < 0.0) std::reverse(v.begin(), v.end());
  return v;
}

void smallHull(std::vector<V2>& pts, std::vector<V2>& out) {
  std::sort(pts.begin(), pts.end(), [](const V2& a, const V2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  out.clear();
  if (pts.size() <= 2) {
    out = pts;
    return;
  }
  auto cross = [](const V2& o, const V2& a, const V2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  out.resize(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(out[k - 2], out[k - 1], pts[i]) <= 0.0) --k;
    out[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(out[k - 2], out[k - 1], pts[i]) <= 0.0) --k;
    out[k++] = pts[i];
  }
  out.resize(k > 1 ? k - 1 : k);
}

std::vector<V2> ccw(std::vector<V2> v) {
  if (v.size() >= 3 && Polygon(v).signedArea() < 0.0) std::reverse(v.begin(), v.end());
  return v;
}

}  // namespace cspace_detail
}  // namespace wmrnav
