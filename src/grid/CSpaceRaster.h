// Internal to src/grid: the raster machinery of HeadingCSpace (row runs, masks, strip extents of
// convex polygons, summed-area tables). Not installed; see HeadingCSpace.h for the design.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace wmrnav {
namespace cspace_detail {

using V2 = Eigen::Vector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Dilation of every "may touch" raster and erosion of every "certainly inside" raster [m]:
// far above FCL's contact epsilon (1e-9) and GJK rounding, far below a cell.
constexpr double kMargin = 1e-6;

double cpuNow();

// A run of raster cells x0..x1 (inclusive) in row y.
struct Run {
  int y, x0, x1;
};

// A set of raster cells relative to a base cell, as merged runs sorted by row, with its box.
// Runs are grouped in bands of kBandRows rows with their bounding boxes: a set that meets no T
// cell is confirmed with one rectangle test per band, and only bands whose box meets one are
// tested run by run (a footprint near an obstacle touches few bands).
constexpr int kBandRows = 8;
struct Band {
  int y0, y1, x0, x1;
  std::uint32_t r0, r1;  // runs [r0, r1)
};
struct Mask {
  std::vector<Run> runs;
  std::vector<Band> bands;
  int xmin = 0, xmax = -1, ymin = 0, ymax = -1;
  bool empty() const { return runs.empty(); }
  void finish() {
    std::sort(runs.begin(), runs.end(),
              [](const Run& a, const Run& b) { return a.y < b.y || (a.y == b.y && a.x0 < b.x0); });
    std::vector<Run> out;
    for (const Run& r : runs) {
      if (!out.empty() && out.back().y == r.y && r.x0 <= out.back().x1 + 1)
        out.back().x1 = std::max(out.back().x1, r.x1);
      else
        out.push_back(r);
    }
    runs = std::move(out);
    if (runs.empty()) return;
    xmin = ymin = std::numeric_limits<int>::max();
    xmax = ymax = std::numeric_limits<int>::min();
    for (const Run& r : runs) {
      xmin = std::min(xmin, r.x0);
      xmax = std::max(xmax, r.x1);
      ymin = std::min(ymin, r.y);
      ymax = std::max(ymax, r.y);
    }
    bands.clear();
    for (std::uint32_t i = 0; i < runs.size(); ++i) {
      const Run& r = runs[i];
      if (bands.empty() || (r.y - ymin) / kBandRows != (bands.back().y0 - ymin) / kBandRows)
        bands.push_back({r.y, r.y, r.x0, r.x1, i, i});
      Band& b = bands.back();
      b.y1 = std::max(b.y1, r.y);
      b.x0 = std::min(b.x0, r.x0);
      b.x1 = std::max(b.x1, r.x1);
      b.r1 = i + 1;
    }
  }
};

// For every integer j, the x-extent of (convex P) ∩ {j + lo <= y <= j + hi} (lo <= hi), by
// walking each edge over the strips it crosses: O(vertices + rows), not O(vertices x rows).
// Rows j0.. with xa[j - j0] <= xb[j - j0] where the intersection is non-empty. P may be a
// point or a segment.
struct StripExtents {
  int j0 = 0;
  std::vector<double> xa, xb;
};
void stripExtents(const std::vector<V2>& P, double lo, double hi, StripExtents& out);
// Cells (i, j) = [i, i+1] x [j, j+1] (raster units) whose closed square meets convex P
// dilated by a square of half-size d: a superset of the cells P dilated by a disc meets.
void rasterConvex(const std::vector<V2>& P, double d, std::vector<Run>& out);
// Cells whose centre (i + 0.5, j + 0.5) is certainly inside convex P at depth >= e.
void rasterCentres(const std::vector<V2>& P, double e, std::vector<Run>& out);
// Convex hull, counter-clockwise.
std::vector<V2> hullOf(const std::vector<V2>& pts);
// Convex hull of a few points (monotone chain, no allocation once `out` has grown); `pts` is
// reordered.
void smallHull(std::vector<V2>& pts, std::vector<V2>& out);
// The polygon counter-clockwise.
std::vector<V2> ccw(std::vector<V2> v);

// Summed-area table over a w x h bit raster: s[v (w + 1) + u] = set cells (< u, < v). Unsigned
// arithmetic modulo 2^bits is exact for any rectangle of fewer than 2^bits cells, so 16-bit
// entries serve whenever every queried rectangle (mask boxes, runs) is smaller than 65,536
// cells: half the memory of 32 bits, and the build writes each entry once.
template <class T>
struct SatT {
  int w = 0, h = 0;
  std::unique_ptr<T[]> s;
  std::size_t stride() const { return std::size_t(w) + 1; }
  T rect(int u0, int u1, int v0, int v1) const {  // inclusive, inside the raster
    const std::size_t W = stride();
    const T* a = s.get() + std::size_t(v0) * W;
    const T* b = s.get() + std::size_t(v1 + 1) * W;
    return static_cast<T>(b[u1 + 1] - a[u1 + 1] - b[u0] + a[u0]);
  }
  bool any(const Mask& m, int bx, int by) const {
    if (m.empty()) return false;
    if (rect(m.xmin + bx, m.xmax + bx, m.ymin + by, m.ymax + by) == 0) return false;
    const std::size_t W = stride();
    const bool oneBand = m.bands.size() == 1;
    for (const Band& band : m.bands) {
      if (!oneBand && rect(band.x0 + bx, band.x1 + bx, band.y0 + by, band.y1 + by) == 0) continue;
      for (std::uint32_t i = band.r0; i < band.r1; ++i) {
        const Run& r = m.runs[i];
        const T* a = s.get() + std::size_t(r.y + by) * W;
        const T* b = a + W;
        const int u0 = r.x0 + bx, u1 = r.x1 + bx + 1;
        if (static_cast<T>(b[u1] - a[u1] - b[u0] + a[u0]) != 0) return true;
      }
    }
    return false;
  }
  void allocate(int w_, int h_) {
    w = w_;
    h = h_;
    s.reset(new T[stride() * (std::size_t(h) + 1)]);  // written once by the sweep
    std::fill(s.get(), s.get() + stride(), T(0));
  }
  // Row v of the raster (bits in `row`, w bytes) -> table row v + 1.
  void addRow(int v, const std::uint8_t* row) {
    const std::size_t W = stride();
    const T* a = s.get() + std::size_t(v) * W;
    T* b = s.get() + std::size_t(v + 1) * W;
    T run = 0;
    b[0] = 0;
    for (int u = 0; u < w; ++u) {
      run = static_cast<T>(run + row[u]);
      b[u + 1] = static_cast<T>(a[u + 1] + run);
    }
  }
  std::size_t bytes() const { return s ? stride() * (std::size_t(h) + 1) * sizeof(T) : 0; }
};

struct Sat {
  bool wide = false;
  SatT<std::uint16_t> narrow;
  SatT<std::uint32_t> full;
  bool any(const Mask& m, int bx, int by) const {
    return wide ? full.any(m, bx, by) : narrow.any(m, bx, by);
  }
  bool anyRect(int u0, int u1, int v0, int v1) const {  // inclusive, inside the raster
    return wide ? full.rect(u0, u1, v0, v1) != 0 : narrow.rect(u0, u1, v0, v1) != 0;
  }
  void allocate(int w, int h) { wide ? full.allocate(w, h) : narrow.allocate(w, h); }
  void addRow(int v, const std::uint8_t* row) {
    wide ? full.addRow(v, row) : narrow.addRow(v, row);
  }
  std::size_t bytes() const { return full.bytes() + narrow.bytes(); }
};

// Per-(cell, heading) entry: layer classes (2 bits each, 3 = not yet computed) and cached exact

}  // namespace cspace_detail
}  // namespace wmrnav
