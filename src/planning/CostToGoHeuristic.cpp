#include "wmrnav/planning/CostToGoHeuristic.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace wmrnav {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Min-heap order on (distance, cell) for std::push_heap / std::pop_heap.
template <class E>
struct Later {
  bool operator()(const E& a, const E& b) const { return a.key > b.key; }
};
}  // namespace

void CostToGoHeuristic::begin(int width, int height, const HeadingSet& hs, const float* layer,
                              bool reverse, double reverseCost, double scale) {
  const std::size_t cells = std::size_t(width) * std::size_t(height);
  if (width != width_ || height != height_ || dist_.size() != cells) {
    dist_.assign(cells, 0.0);
    stamp_.assign(cells, 0u);
    gen_ = 0;
  }
  if (gen_ >= 0xfffffff0u) {  // two stamps per query; on wrap-around forget every record once
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    gen_ = 0;
  }
  gen_ += 2;
  if (width != width_ || &hs != hs_ || sampleAt_.empty()) {
    sampleOff_.clear();
    sampleAt_.assign(1, 0);
    for (int h = 0; h < hs.size(); ++h) {
      const int dx = hs.dx(h), dy = hs.dy(h);
      const int n = std::max(1, static_cast<int>(std::lround(hs.length(h))));
      for (int k = 0; k <= n; ++k) {
        // floor(v + 0.5), not lround (which rounds halves away from zero): the samples of a
        // segment are then the same cells whichever end it is driven from (a reversed move is
        // priced as the forward move from its far end), so reversing is never cheaper than
        // driving the same segment forwards.
        const long ox = static_cast<long>(std::floor(double(k) * dx / n + 0.5));
        const long oy = static_cast<long>(std::floor(double(k) * dy / n + 0.5));
        sampleOff_.push_back(std::int64_t(oy) * width + ox);
      }
      sampleAt_.push_back(sampleOff_.size());
    }
  }
  width_ = width;
  height_ = height;
  hs_ = &hs;
  nh_ = hs.size();
  layer_ = layer;
  reverse_ = reverse;
  reverseCost_ = reverseCost;
  scale_ = scale;
  blocked_ = nullptr;
  stopped_ = exhausted_ = false;
  heap_.clear();
  focused_ = false;
  settled_ = 0;
  terminate_ = nullptr;
}

void CostToGoHeuristic::beginBlocked(int width, int height, const HeadingSet& hs,
                                     const std::uint8_t* blocked, double scale) {
  begin(width, height, hs, nullptr, false, 1.0, scale);
  blocked_ = blocked;
}

void CostToGoHeuristic::setFocus(int x, int y) {
  // Re-key the seeds already queued (the heap is only the seeds before the first at()).
  focused_ = true;
  focusX_ = x;
  focusY_ = y;
  std::vector<Entry> seeds;
  seeds.swap(heap_);
  for (const Entry& e : seeds)
    if (stamp_[e.cell] == open() && e.d == dist_[e.cell]) {
      stamp_[e.cell] = 0;  // relax() below re-opens it with its key
      relax(e.cell, e.d);
    }
}

void CostToGoHeuristic::relax(std::size_t u, double d) {
  if (stamp_[u] == closed()) return;
  if (stamp_[u] == open() && !(d < dist_[u])) return;
  stamp_[u] = open();
  dist_[u] = d;
  double key = d;
  if (focused_) {
    const double ex = double(u % std::size_t(width_)) - focusX_;
    const double ey = double(u / std::size_t(width_)) - focusY_;
    key += scale_ * (1.0 - 1e-9) * std::sqrt(ex * ex + ey * ey);
  }
  heap_.push_back({key, d, u});
  std::push_heap(heap_.begin(), heap_.end(), Later<Entry>{});
}

void CostToGoHeuristic::addSeed(int x, int y, double cost) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || !(cost >= 0.0)) return;
  relax(std::size_t(y) * std::size_t(width_) + std::size_t(x), cost);
}

double CostToGoHeuristic::resume(std::size_t target) {
  if (stopped_) return -1.0;
  if (exhausted_) return kInf;  // every reachable cell is settled
  const HeadingSet& hs = *hs_;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), Later<Entry>{});
    const double d = heap_.back().d;
    const std::size_t v = heap_.back().cell;
    heap_.pop_back();
    if (stamp_[v] == closed() || d > dist_[v]) continue;  // a stale entry
    stamp_[v] = closed();
    if ((++settled_ & 1023u) == 0 && terminate_ && terminate_()) {
      stopped_ = true;
      return v == target ? d : -1.0;
    }
    const int vx = static_cast<int>(v % std::size_t(width_));
    const int vy = static_cast<int>(v / std::size_t(width_));
    if (blocked_) {  // beginBlocked(): both ends free, scale x length
      if (!blocked_[v])
        for (int h = 0; h < nh_; ++h) {
          const int ux = vx - hs.dx(h), uy = vy - hs.dy(h);
          if (ux < 0 || uy < 0 || ux >= width_ || uy >= height_) continue;
          const std::size_t u = std::size_t(uy) * std::size_t(width_) + std::size_t(ux);
          if (!blocked_[u]) relax(u, d + hs.length(h) * scale_);
        }
      if (v == target) return d;
      continue;
    }
    for (int h = 0; h < nh_; ++h) {
      const int dx = hs.dx(h), dy = hs.dy(h);
      const double len = hs.length(h);
      // Forward predecessor u = v - d(h): its forward move of heading h ends at v. The
      // expressions are HeadingLatticeSearch's, operation for operation (consistency is exact).
      const int ux = vx - dx, uy = vy - dy;
      if (ux >= 0 && uy >= 0 && ux < width_ && uy < height_) {
        double c = len;
        if (layer_) c *= factor(ux, uy, h);
        c *= scale_;  // exact for 1
        if (c < kInf) relax(std::size_t(uy) * std::size_t(width_) + std::size_t(ux), d + c);
      }
      // Backward predecessor u = v + d(h): it drives backward along heading h to v, priced as
      // the forward move from v reversed.
      if (!reverse_) continue;
      const int bx = vx + dx, by = vy + dy;
      if (bx >= 0 && by >= 0 && bx < width_ && by < height_) {
        double c = len * reverseCost_;
        if (layer_) c *= factor(vx, vy, h);
        c *= scale_;
        if (c < kInf) relax(std::size_t(by) * std::size_t(width_) + std::size_t(bx), d + c);
      }
    }
    if (v == target) return d;
  }
  exhausted_ = true;
  return kInf;
}

}  // namespace wmrnav
