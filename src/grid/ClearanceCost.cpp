#include "wmrnav/grid/ClearanceCost.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {
constexpr float kInfF = std::numeric_limits<float>::infinity();
// The nearest cell centre of coordinate v (-1 below -0.5: outside); std::lround was a tenth
// of an any-angle search.
inline int nearest(double v) { return v >= -0.5 ? static_cast<int>(v + 0.5) : -1; }

}  // namespace

void checkClearanceParams(const ClearanceCost::Params& p, const char* who) {
  auto ok = [](double v) { return v >= 0.0 && std::isfinite(v); };
  if (!ok(p.weight) || !ok(p.decay) || !ok(p.range) || !ok(p.inscribed) || !ok(p.floor))
    throw InvalidArgument(std::string(who) +
                          ": clearance weight, decay, range, inscribed radius and floor must be "
                          "finite and >= 0 (weight " +
                          std::to_string(p.weight) + ", decay " + std::to_string(p.decay) +
                          ", range " + std::to_string(p.range) + ", floor " +
                          std::to_string(p.floor) + ")");
}

double ClearanceCost::extraAt(double c) const {
  if (!(p_.weight > 0.0) || !(c < p_.range)) return 0.0;
  return p_.weight * std::exp(-p_.decay * std::max(c, 0.0));
}

void ClearanceCost::build(const DistanceField& d, const Params& p) {
  checkClearanceParams(p, "ClearanceCost");
  if (d.empty())
    throw InvalidArgument("ClearanceCost: the distance field is empty (build it first)");
  p_ = p;
  width_ = d.width();
  height_ = d.height();
  active_ = p.weight > 0.0 || p.floor > 0.0;
  layer_.clear();
  unfloored_.clear();
  zeroRun_.clear();
  if (!active_) return;
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  layer_.resize(n);
  if (p.floor > 0.0) unfloored_.resize(n);
  const float* dist = d.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double c = static_cast<double>(dist[i]) - p.inscribed;
    const float e = static_cast<float>(extraAt(c));
    if (p.floor > 0.0) {
      unfloored_[i] = e;
      layer_[i] = c < p.floor ? kInfF : e;
    } else {
      layer_[i] = e;
    }
  }
  buildZeroRuns();
}

void ClearanceCost::buildZeroRuns() {
  // Two-pass chessboard distance transform, seeds = cells with a nonzero (or infinite) extra
  // cost; cells outside the layer read as 0 in sample(), so they are no seeds. Rows are walked
  // through raw pointers (this runs once per query on the whole lattice).
  const int w = width_, h = height_;
  zeroRun_.assign(static_cast<std::size_t>(w) * h, 255);
  std::uint8_t* z = zeroRun_.data();
  const float* l = layer_.data();
  auto step = [](std::uint8_t n) { return static_cast<std::uint8_t>(n < 255 ? n + 1 : 255); };
  for (int y = 0; y < h; ++y) {
    std::uint8_t* row = z + static_cast<std::size_t>(y) * w;
    const std::uint8_t* up = y > 0 ? row - w : nullptr;
    const float* lr = l + static_cast<std::size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      if (lr[x] != 0.0f) {
        row[x] = 0;
        continue;
      }
      std::uint8_t m = row[x];
      if (x > 0) m = std::min(m, step(row[x - 1]));
      if (up) {
        m = std::min(m, step(up[x]));
        if (x > 0) m = std::min(m, step(up[x - 1]));
        if (x + 1 < w) m = std::min(m, step(up[x + 1]));
      }
      row[x] = m;
    }
  }
  for (int y = h - 1; y >= 0; --y) {
    std::uint8_t* row = z + static_cast<std::size_t>(y) * w;
    const std::uint8_t* down = y + 1 < h ? row + w : nullptr;
    for (int x = w - 1; x >= 0; --x) {
      std::uint8_t m = row[x];
      if (m == 0) continue;
      if (x + 1 < w) m = std::min(m, step(row[x + 1]));
      if (down) {
        m = std::min(m, step(down[x]));
        if (x + 1 < w) m = std::min(m, step(down[x + 1]));
        if (x > 0) m = std::min(m, step(down[x - 1]));
      }
      row[x] = m;
    }
  }
}

void ClearanceCost::exempt(int x, int y, double radius) {
  if (!active_ || unfloored_.empty()) return;
  const int r = static_cast<int>(std::ceil(radius));
  for (int v = std::max(0, y - r); v <= std::min(height_ - 1, y + r); ++v)
    for (int u = std::max(0, x - r); u <= std::min(width_ - 1, x + r); ++u)
      if (double(u - x) * (u - x) + double(v - y) * (v - y) <= radius * radius) {
        const std::size_t i = static_cast<std::size_t>(v) * width_ + u;
        layer_[i] = unfloored_[i];
      }
}

std::size_t ClearanceCost::forbiddenCells() const {
  return static_cast<std::size_t>(std::count(layer_.begin(), layer_.end(), kInfF));
}

double ClearanceCost::bottleneck(const DistanceField& d, double inscribed, double cap, int ax,
                                 int ay, int bx, int by, double exemptRadius) {
  const int w = d.width(), h = d.height();
  auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h; };
  if (d.empty() || !(cap > 0.0) || !inside(ax, ay) || !inside(bx, by)) return 0.0;
  constexpr int kLevels = 256;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  // Level of each cell (kLevels = at least cap), then a counting sort, highest level first.
  std::vector<std::uint16_t> level(n);
  std::vector<std::uint32_t> count(kLevels + 2, 0);
  const float* dist = d.data();
  const double r2 = exemptRadius * exemptRadius;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const double c = static_cast<double>(dist[i]) - inscribed;
      int l = c >= cap ? kLevels : c <= 0.0 ? 0 : static_cast<int>(c / cap * kLevels);
      if (double(x - ax) * (x - ax) + double(y - ay) * (y - ay) <= r2 ||
          double(x - bx) * (x - bx) + double(y - by) * (y - by) <= r2)
        l = kLevels;
      level[i] = static_cast<std::uint16_t>(l);
      ++count[kLevels - l + 1];
    }
  for (int k = 1; k <= kLevels + 1; ++k) count[k] += count[k - 1];
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[count[kLevels - level[i]]++] = std::uint32_t(i);
  // Union-find (path halving, union by index); parent = n: not yet activated.
  std::vector<std::uint32_t> parent(n, std::uint32_t(n));
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  const std::uint32_t a = std::uint32_t(std::size_t(ay) * w + ax);
  const std::uint32_t b = std::uint32_t(std::size_t(by) * w + bx);
  std::size_t k = 0;
  for (int l = kLevels; l >= 0; --l) {
    for (; k < n && level[order[k]] == l; ++k) {
      const std::uint32_t i = order[k];
      parent[i] = i;
      const int x = int(i % std::uint32_t(w)), y = int(i / std::uint32_t(w));
      const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
      for (int q = 0; q < 4; ++q) {
        if (!inside(nx[q], ny[q])) continue;
        const std::uint32_t j = std::uint32_t(std::size_t(ny[q]) * w + nx[q]);
        if (parent[j] == n) continue;
        const std::uint32_t ri = find(i), rj = find(j);
        if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
      }
    }
    if (parent[a] != n && parent[b] != n && find(a) == find(b))
      return std::min(cap, cap * l / kLevels);
  }
  return 0.0;
}

double ClearanceCost::sample(double x, double y) const {
  // Bilinear between the four centres around (x, y); corners of zero weight are skipped (so an
  // exact centre or an edge midpoint reads only its own cells, and inf * 0 never occurs).
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  double v = 0.0;
  const double wx[2] = {1.0 - fx, fx}, wy[2] = {1.0 - fy, fy};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const double w = wx[i] * wy[j];
      if (w <= 0.0) continue;
      v += w * static_cast<double>(at(x0 + i, y0 + j));
    }
  return v;
}

double ClearanceCost::sampleInside(double x, double y) const {
  // sample() for 0 <= x <= width - 1, 0 <= y <= height - 1 (a segment between centres): the
  // same terms in the same order, without the bounds checks (a corner beyond the last row or
  // column has weight 0).
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const double wx[2] = {1.0 - fx, fx}, wy[2] = {1.0 - fy, fy};
  const float* row = layer_.data() + static_cast<std::size_t>(y0) * width_ + x0;
  double v = 0.0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const double w = wx[i] * wy[j];
      if (w <= 0.0) continue;
      v += w * static_cast<double>(row[j * width_ + i]);
    }
  return v;
}

double ClearanceCost::segmentCost(int x0, int y0, int x1, int y1) const {
  const double len = std::hypot(double(x1 - x0), double(y1 - y0));
  if (!active_ || len == 0.0) return len;
  const int n = std::max(1, static_cast<int>(std::ceil(len / 0.5 - 1e-9)));
  // Chebyshev distance between consecutive samples [cells].
  const double stepInf = double(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) / n;
  double sum = 0.0;
  for (int k = 0; k <= n;) {
    const double t = static_cast<double>(k) / n;
    const double qx = x0 + t * (x1 - x0), qy = y0 + t * (y1 - y0);
    // Samples within Chebyshev distance z - 2.5 of q read only cells within z - 1 of q's
    // nearest centre (a sample reads the 4 centres around it, each within 1 of it; q is within
    // 0.5 of that centre): all 0, they add exactly 0 to the sum.
    const int cx = nearest(qx), cy = nearest(qy);
    const bool in = cx >= 0 && cy >= 0 && cx < width_ && cy < height_;
    const int z = in ? zeroRun_[static_cast<std::size_t>(cy) * width_ + cx] : 0;
    if (z >= 3) {
      k += 1 + static_cast<int>((z - 2.5) / stepInf);
      continue;
    }
    const bool within = qx >= 0.0 && qy >= 0.0 && qx <= width_ - 1 && qy <= height_ - 1;
    const double v = within ? sampleInside(qx, qy) : sample(qx, qy);
    if (!(v < std::numeric_limits<double>::infinity())) return v;
    sum += (k == 0 || k == n) ? 0.5 * v : v;
    ++k;
  }
  return len * (1.0 + sum / n);
}

}  // namespace wmrnav
