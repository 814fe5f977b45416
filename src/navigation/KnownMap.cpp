#include "wmrnav/navigation/KnownMap.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {

KnownMap::KnownMap(const Scene& scene, double resolution, double inflation)
    : res_(resolution), inflation_(inflation) {
  if (!(resolution > 0.0) || !(inflation >= 0.0) || scene.bounds.empty())
    throw InvalidArgument("KnownMap: resolution must be > 0, inflation >= 0, bounds non-empty");
  x0_ = scene.bounds.xmin;
  y0_ = scene.bounds.ymin;
  w_ = std::max(1, static_cast<int>(std::ceil(scene.bounds.width() / res_ - 1e-9)));
  h_ = std::max(1, static_cast<int>(std::ceil(scene.bounds.height() / res_ - 1e-9)));
  static_.assign(static_cast<std::size_t>(w_) * h_, 0);
  temp_.assign(static_.size(), 0);
  for (const Polygon& p : scene.obstacles) rasterisePolygon(p, nullptr);
  if (scene.grid) {
    const OccupancyGrid& g = *scene.grid;
    const double half = 0.5 * g.resolution();
    const int reach = static_cast<int>(std::ceil((inflation_ + half) / res_)) + 1;
    for (int gy = 0; gy < g.height(); ++gy)
      for (int gx = 0; gx < g.width(); ++gx) {
        if (!g.blocked(gx, gy)) continue;
        const Eigen::Vector2d c = g.cellCenter(gx, gy);
        const DStarLite::Cell m = cellOf(c);
        for (int y = std::max(0, m.y - reach); y <= std::min(h_ - 1, m.y + reach); ++y)
          for (int x = std::max(0, m.x - reach); x <= std::min(w_ - 1, m.x + reach); ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
            if (static_[i]) continue;
            const Eigen::Vector2d q = centre(x, y);
            const double dx = std::max(std::abs(q.x() - c.x()) - half, 0.0);
            const double dy = std::max(std::abs(q.y() - c.y()) - half, 0.0);
            if (dx * dx + dy * dy < inflation_ * inflation_ || (dx == 0.0 && dy == 0.0))
              static_[i] = 1;
          }
      }
    if (g.unknownIsOccupied()) {
      // Beyond the grid is blocked: cells whose centre is within the inflation of its edge.
      const Bounds gb = g.bounds();
      for (int y = 0; y < h_; ++y)
        for (int x = 0; x < w_; ++x) {
          const Eigen::Vector2d q = centre(x, y);
          const double d =
              std::min({q.x() - gb.xmin, gb.xmax - q.x(), q.y() - gb.ymin, gb.ymax - q.y()});
          if (d < inflation_) static_[static_cast<std::size_t>(y) * w_ + x] = 1;
        }
    }
  }
  blocked_ = static_;
}

bool KnownMap::isBlocked(int x, int y) const {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return true;
  return blocked_[static_cast<std::size_t>(y) * w_ + x] != 0;
}

DStarLite::Cell KnownMap::cellOf(const Eigen::Vector2d& p) const {
  const int x = static_cast<int>(std::floor((p.x() - x0_) / res_));
  const int y = static_cast<int>(std::floor((p.y() - y0_) / res_));
  return {std::clamp(x, 0, w_ - 1), std::clamp(y, 0, h_ - 1)};
}

Eigen::Vector2d KnownMap::centre(int x, int y) const {
  return {x0_ + (x + 0.5) * res_, y0_ + (y + 0.5) * res_};
}

void KnownMap::rasterisePolygon(const Polygon& p, std::vector<DStarLite::Cell>* changed) {
  const Bounds b = p.bounds();
  const DStarLite::Cell lo = cellOf({b.xmin - inflation_ - res_, b.ymin - inflation_ - res_});
  const DStarLite::Cell hi = cellOf({b.xmax + inflation_ + res_, b.ymax + inflation_ + res_});
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
      if (static_[i]) continue;
      const Eigen::Vector2d q = centre(x, y);
      if (p.contains(q) || p.boundaryDistance(q) < inflation_) {
        static_[i] = 1;
        if (changed) refresh(static_cast<int>(i), changed);
      }
    }
}

void KnownMap::refresh(int i, std::vector<DStarLite::Cell>* changed) {
  const std::uint8_t now = (static_[i] || temp_[i]) ? 1 : 0;
  if (now != blocked_[i]) {
    blocked_[i] = now;
    if (changed) changed->push_back({i % w_, i / w_});
  }
}

std::vector<DStarLite::Cell> KnownMap::addObstacle(const Polygon& p) {
  std::vector<DStarLite::Cell> changed;
  rasterisePolygon(p, &changed);
  return changed;
}

std::vector<DStarLite::Cell> KnownMap::setTemporaryDiscs(
    const std::vector<std::pair<Eigen::Vector2d, double>>& discs) {
  std::vector<DStarLite::Cell> changed;
  std::vector<int> old;
  old.swap(tempCells_);
  for (int i : old) temp_[i] = 0;
  for (const auto& [c, r] : discs) {
    const double R = r + inflation_;
    const DStarLite::Cell lo = cellOf(c - Eigen::Vector2d(R, R));
    const DStarLite::Cell hi = cellOf(c + Eigen::Vector2d(R, R));
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const int i = y * w_ + x;
        if (temp_[i]) continue;
        if ((centre(x, y) - c).norm() < R) {
          temp_[i] = 1;
          tempCells_.push_back(i);
        }
      }
  }
  for (int i : old) refresh(i, &changed);
  for (int i : tempCells_) refresh(i, &changed);
  return changed;
}

bool KnownMap::segmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * res_))));
  for (int k = 0; k <= n; ++k) {
    const DStarLite::Cell c = cellOf(a + (b - a) * (double(k) / n));
    if (isBlocked(c.x, c.y)) return false;
  }
  return true;
}

}  // namespace wmrnav
