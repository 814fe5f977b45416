#include "wmrnav/grid/DistanceField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {
// The nearest cell centre of coordinate v (-1 below -0.5: outside); std::lround was a tenth
// of an any-angle search.
inline int nearest(double v) { return v >= -0.5 ? static_cast<int>(v + 0.5) : -1; }
}  // namespace

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFar = 1e18;
constexpr double kHalfDiagonal = 0.70710678118654752440;  // sqrt2 / 2

// FH's lower envelope of the parabolas (q - v)^2 + f[v]: apexes v[0..k], breakpoints z[0..k+1].
void lowerEnvelope(const double* f, int n, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
    while (s <= z[k]) {
      --k;
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
}
}  // namespace

void squaredDistanceTransform1D(const double* f, int n, double* d, int* v, double* z) {
  lowerEnvelope(f, n, v, z);
  int k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double t = q - v[k];
    d[q] = t * t + f[v[k]];
  }
}

void DistanceField::build(int width, int height, const std::uint8_t* blocked, double cell,
                          bool outsideBlocked) {
  if (width <= 0 || height <= 0 || !blocked || !(cell > 0.0) || !std::isfinite(cell))
    throw InvalidArgument("DistanceField::build: need a positive size and cell and a raster, got " +
                          std::to_string(width) + " x " + std::to_string(height) + " at " +
                          std::to_string(cell) + " m");
  width_ = width;
  height_ = height;
  cell_ = cell;
  // With a blocked outside, a ring of blocked cells around the raster (transform on w+2 x h+2).
  const int r = outsideBlocked ? 1 : 0;
  const int W = width + 2 * r, H = height + 2 * r;
  std::vector<double> g(static_cast<std::size_t>(W) * H, outsideBlocked ? 0.0 : kFar);
  bool any = outsideBlocked;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = blocked + static_cast<std::size_t>(y) * width;
    double* dst = &g[static_cast<std::size_t>(y + r) * W + r];
    for (int x = 0; x < width; ++x) {
      dst[x] = row[x] ? 0.0 : kFar;
      any = any || row[x];
    }
  }
  dist_.assign(static_cast<std::size_t>(width) * height, std::numeric_limits<float>::infinity());
  if (!any) return;
  const int n = std::max(W, H);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < W; ++x) {  // columns
    for (int y = 0; y < H; ++y) f[y] = g[static_cast<std::size_t>(y) * W + x];
    squaredDistanceTransform1D(f.data(), H, d.data(), v.data(), z.data());
    for (int y = 0; y < H; ++y) g[static_cast<std::size_t>(y) * W + x] = d[y];
  }
  const double half = cell * kHalfDiagonal;
  for (int y = 0; y < height; ++y) {  // rows (only the raster's own)
    const double* row = &g[static_cast<std::size_t>(y + r) * W];
    std::copy(row, row + W, f.begin());
    squaredDistanceTransform1D(f.data(), W, d.data(), v.data(), z.data());
    float* out = &dist_[static_cast<std::size_t>(y) * width];
    for (int x = 0; x < width; ++x) {
      const double q = d[x + r];
      // Blocked cells: 0; otherwise the centre distance minus half a cell diagonal (header).
      const double b = q <= 0.0 ? 0.0 : std::max(0.0, std::sqrt(q) * cell - half);
      float fb = static_cast<float>(b);
      if (static_cast<double>(fb) > b) fb = std::nextafter(fb, 0.0f);  // rounding must not raise it
      out[x] = fb;
    }
  }
}

namespace {
// The lower envelope of the parabolas (q - v)^2 + f[v] (FH), evaluated at the sorted real
// positions at[0..m): the exact 1-D squared distance at points between the samples too.
void squaredDistanceAt(const double* f, int n, const double* at, int m, double* d, int* v,
                       double* z) {
  lowerEnvelope(f, n, v, z);
  int k = 0;
  for (int i = 0; i < m; ++i) {
    while (z[k + 1] < at[i]) ++k;
    const double t = at[i] - v[k];
    d[i] = t * t + f[v[k]];
  }
}
}  // namespace

void DistanceField::buildSampled(int rasterWidth, int rasterHeight, const std::uint8_t* blocked,
                                 double rasterCell, int width, int height, double cell,
                                 double originX, double originY, double step, bool outsideBlocked) {
  if (rasterWidth <= 0 || rasterHeight <= 0 || width <= 0 || height <= 0 || !blocked ||
      !(rasterCell > 0.0) || !std::isfinite(rasterCell) || !(cell > 0.0) || !std::isfinite(cell) ||
      !(step > 0.0) || !std::isfinite(originX) || !std::isfinite(originY))
    throw InvalidArgument(
        "DistanceField::buildSampled: need positive sizes, cells and step and a "
        "raster, got raster " +
        std::to_string(rasterWidth) + " x " + std::to_string(rasterHeight) + " at " +
        std::to_string(rasterCell) + " m for " + std::to_string(width) + " x " +
        std::to_string(height) + " cells");
  width_ = width;
  height_ = height;
  cell_ = cell;
  const int r = outsideBlocked ? 1 : 0;  // the blocked ring, as in build()
  const int W = rasterWidth + 2 * r, H = rasterHeight + 2 * r;
  bool any = outsideBlocked;
  for (std::size_t i = 0, n = std::size_t(rasterWidth) * rasterHeight; i < n && !any; ++i)
    any = blocked[i] != 0;
  dist_.assign(static_cast<std::size_t>(width) * height, std::numeric_limits<float>::infinity());
  if (!any) return;
  // Sample positions in the ringed raster's index space.
  std::vector<double> ax(width), ay(height);
  for (int x = 0; x < width; ++x) ax[x] = originX + step * x + r;
  for (int y = 0; y < height; ++y) ay[y] = originY + step * y + r;
  // Columns: each raster column's 1-D transform at the lattice rows only (height x W).
  std::vector<double> g(static_cast<std::size_t>(height) * W);
  const int n = std::max(W, H);
  std::vector<double> f(n), d(std::max(n, std::max(width, height))), z(n + 1);
  std::vector<int> v(n);
  for (int u = 0; u < W; ++u) {
    const bool ring = u < r || u >= W - r;
    for (int q = 0; q < H; ++q) {
      const bool out = ring || q < r || q >= H - r;
      f[q] = out ? 0.0
                 : (blocked[static_cast<std::size_t>(q - r) * rasterWidth + (u - r)] ? 0.0 : kFar);
    }
    squaredDistanceAt(f.data(), H, ay.data(), height, d.data(), v.data(), z.data());
    for (int y = 0; y < height; ++y) g[static_cast<std::size_t>(y) * W + u] = d[y];
  }
  const double half = rasterCell * kHalfDiagonal;
  for (int y = 0; y < height; ++y) {
    squaredDistanceAt(&g[static_cast<std::size_t>(y) * W], W, ax.data(), width, d.data(), v.data(),
                      z.data());
    float* out = &dist_[static_cast<std::size_t>(y) * width];
    for (int x = 0; x < width; ++x) {
      const double b = std::max(0.0, std::sqrt(std::max(0.0, d[x])) * rasterCell - half);
      float fb = static_cast<float>(b);
      if (static_cast<double>(fb) > b) fb = std::nextafter(fb, 0.0f);  // rounding must not raise it
      out[x] = fb;
    }
  }
}

void DistanceField::assign(int width, int height, double cell, std::vector<float> values) {
  if (width <= 0 || height <= 0 || !(cell > 0.0) ||
      values.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw InvalidArgument("DistanceField::assign: " + std::to_string(values.size()) +
                          " values for " + std::to_string(width) + " x " + std::to_string(height) +
                          " cells");
  width_ = width;
  height_ = height;
  cell_ = cell;
  dist_ = std::move(values);
}

float DistanceField::minAlong(double x0, double y0, double x1, double y1) const {
  if (dist_.empty()) return 0.0f;
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.5)));
  const double step = len / steps;  // <= 0.5 cell
  double best = kInf;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const double qx = x0 + t * (x1 - x0), qy = y0 + t * (y1 - y0);
    const int cx = nearest(qx), cy = nearest(qy);
    const double ox = qx - cx, oy = qy - cy;
    const double off = std::sqrt(ox * ox + oy * oy) + 0.5 * step;
    const double v = static_cast<double>(at(cx, cy)) - off * cell_;
    if (v < best) best = v;
    if (best <= 0.0) return 0.0f;
  }
  return static_cast<float>(best);
}

double DistanceField::clearPrefix(double x0, double y0, double x1, double y1, double reach) const {
  if (dist_.empty() || !(cell_ > 0.0)) return 0.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const double len = std::sqrt(dx * dx + dy * dy);  // [cells]
  const double need = reach / cell_;                // [cells]
  double s = 0.0;                                   // proven up to s [cells] along the segment
  for (;;) {
    const double t = len > 0.0 ? std::min(1.0, s / len) : 0.0;
    const double qx = x0 + t * dx, qy = y0 + t * dy;
    const int cx = nearest(qx), cy = nearest(qy);
    const double ox = qx - cx, oy = qy - cy;
    // Lower bound [cells] of the distance at every point within m of q, m = margin.
    const double margin =
        static_cast<double>(at(cx, cy)) / cell_ - std::sqrt(ox * ox + oy * oy) - need;
    if (!(margin >= 1.0 / 64.0)) return len > 0.0 ? std::min(1.0, s / len) : 0.0;
    if (s + margin >= len) return 1.0;
    s += margin;
  }
}

}  // namespace wmrnav
