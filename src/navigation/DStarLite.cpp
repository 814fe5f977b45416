#include "wmrnav/navigation/DStarLite.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr double kSqrt2 = 1.41421356237309504880;
}  // namespace

DStarLite::DStarLite(int width, int height, const std::vector<std::uint8_t>& blocked)
    : w_(width), h_(height) {
  if (width <= 0 || height <= 0 ||
      blocked.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw InvalidArgument("DStarLite: bitmap size does not match width x height");
  // Internally the grid is padded with a blocked border, so moves need no bounds checks.
  pw_ = w_ + 2;
  const std::size_t n = static_cast<std::size_t>(pw_) * static_cast<std::size_t>(h_ + 2);
  blocked_.assign(n, 1);
  xs_.resize(n);
  ys_.resize(n);
  for (int y = 0; y < h_ + 2; ++y)
    for (int x = 0; x < pw_; ++x) {
      xs_[static_cast<std::size_t>(y) * pw_ + x] = x - 1;
      ys_[static_cast<std::size_t>(y) * pw_ + x] = y - 1;
    }
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x)
      blocked_[idx(x, y)] = blocked[static_cast<std::size_t>(y) * w_ + x] ? 1 : 0;
  for (int d = 0; d < 8; ++d) off_[d] = kDx[d] + kDy[d] * pw_;
  g_.assign(n, kInf);
  rhs_.assign(n, kInf);
  pos_.assign(n, -1);
}

double DStarLite::h(int a, int b) const {
  const int dx = std::abs(xs_[a] - xs_[b]), dy = std::abs(ys_[a] - ys_[b]);
  return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}

DStarLite::Key DStarLite::key(int s) const {
  const double m = std::min(g_[s], rhs_[s]);
  return {m + h(idx(start_.x, start_.y), s) + km_, m};
}

double DStarLite::cost(int from, int dir) const {
  if (blocked_[from] | blocked_[from + off_[dir]]) return kInf;
  if (dir & 1) {
    if (blocked_[from + kDx[dir]] | blocked_[from + kDy[dir] * pw_]) return kInf;
    return kSqrt2;
  }
  return 1.0;
}

// The graph is undirected (cost(u->v) == cost(v->u): both ends free, same corner cells), so
// predecessors and successors are the same neighbour set. A blocked start cell has no moves:
// the robot standing in the inflation zone gets no plan, the caller handles it (Navigator
// plans from the nearest free cell).

void DStarLite::reset(Cell start, Cell goal) {
  if (!inside(start.x, start.y) || !inside(goal.x, goal.y))
    throw InvalidArgument("DStarLite: start or goal outside the grid");
  std::fill(g_.begin(), g_.end(), kInf);
  std::fill(rhs_.begin(), rhs_.end(), kInf);
  std::fill(pos_.begin(), pos_.end(), -1);
  heap_.clear();
  start_ = start;
  goal_ = goal;
  km_ = 0.0;
  lastExpansions_ = 0;
  const int gi = idx(goal.x, goal.y);
  rhs_[gi] = 0.0;
  heapInsert(gi, key(gi));
}

void DStarLite::moveStart(Cell start) {
  if (!inside(start.x, start.y)) throw InvalidArgument("DStarLite: start outside the grid");
  km_ += h(idx(start_.x, start_.y), idx(start.x, start.y));
  start_ = start;
}

void DStarLite::requeue(int s) {
  const bool queued = pos_[s] >= 0;
  if (g_[s] != rhs_[s]) {
    if (queued)
      heapUpdate(s, key(s));
    else
      heapInsert(s, key(s));
  } else if (queued) {
    heapRemove(s);
  }
}

void DStarLite::updateVertex(int s) {
  if (s != idx(goal_.x, goal_.y)) {
    double best = kInf;
    for (int d = 0; d < 8; ++d) {
      const double c = cost(s, d);
      if (c == kInf) continue;
      const int n = s + off_[d];
      best = std::min(best, c + g_[n]);
    }
    rhs_[s] = best;
  }
  requeue(s);
}

void DStarLite::setBlocked(int x, int y, bool b) {
  if (!inside(x, y)) return;
  const int s = idx(x, y);  // padded index
  if ((blocked_[s] != 0) == b) return;
  blocked_[s] = b ? 1 : 0;
  // The cell's own edges and the diagonals passing beside it changed: the cell and its 8
  // neighbours are every vertex whose edge costs depend on it (border cells are never vertices).
  updateVertex(s);
  for (int d = 0; d < 8; ++d) {
    const int nx = x + kDx[d], ny = y + kDy[d];
    if (inside(nx, ny)) updateVertex(s + off_[d]);
  }
}

bool DStarLite::computeShortestPath(std::uint64_t maxExpansions) {
  lastExpansions_ = 0;
  const int si = idx(start_.x, start_.y);
  while (!heap_.empty()) {
    const Key top = heap_.front().first;
    const Key ks = key(si);
    // Near-ties count as "less": the octile heuristic is exact in open space, so g + h of a
    // vertex on the start's optimal path equals key(start) in real numbers and may exceed it by
    // rounding; stopping there would leave an outdated g on the path.
    const bool before = top.k1 < ks.k1 + 1e-9 * (1.0 + std::abs(ks.k1));
    if (!before && rhs_[si] == g_[si]) break;
    if (maxExpansions && lastExpansions_ >= maxExpansions) return false;
    const int u = heap_.front().second;
    ++lastExpansions_;
    const Key knew = key(u);
    if (top < knew) {
      heapUpdate(u, knew);
    } else if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
      heapRemove(u);
      for (int d = 0; d < 8; ++d) {
        const double c = cost(u, d);
        if (c == kInf) continue;
        const int n = u + off_[d];
        if (n != idx(goal_.x, goal_.y)) rhs_[n] = std::min(rhs_[n], c + g_[u]);
        requeue(n);
      }
    } else {
      const double gold = g_[u];
      g_[u] = kInf;
      updateVertex(u);
      for (int d = 0; d < 8; ++d) {
        const double c = cost(u, d);
        if (c == kInf) continue;
        const int n = u + off_[d];
        if (rhs_[n] == c + gold) updateVertex(n);
      }
    }
  }
  return g_[si] < kInf;
}

std::vector<DStarLite::Cell> DStarLite::path() const {
  std::vector<Cell> out;
  int s = idx(start_.x, start_.y);
  if (!(g_[s] < kInf)) return out;
  const int gi = idx(goal_.x, goal_.y);
  out.push_back(start_);
  const std::size_t limit = blocked_.size();  // no simple path is longer
  while (s != gi && out.size() <= limit) {
    int best = -1;
    double bestV = kInf;
    for (int d = 0; d < 8; ++d) {
      const double c = cost(s, d);
      if (c == kInf) continue;
      const int n = s + off_[d];
      const double v = c + g_[n];
      if (v < bestV) bestV = v, best = n;
    }
    if (best < 0) return {};
    s = best;
    out.push_back({xs_[s], ys_[s]});
  }
  if (s != gi) return {};
  return out;
}

// ---- indexed binary heap ----------------------------------------------------------------------

void DStarLite::siftUp(std::size_t i) {
  auto e = heap_[i];
  while (i > 0) {
    const std::size_t p = (i - 1) / 2;
    if (!(e.first < heap_[p].first)) break;
    heap_[i] = heap_[p];
    pos_[heap_[i].second] = static_cast<std::int32_t>(i);
    i = p;
  }
  heap_[i] = e;
  pos_[e.second] = static_cast<std::int32_t>(i);
}

void DStarLite::siftDown(std::size_t i) {
  auto e = heap_[i];
  const std::size_t n = heap_.size();
  while (true) {
    std::size_t c = 2 * i + 1;
    if (c >= n) break;
    if (c + 1 < n && heap_[c + 1].first < heap_[c].first) ++c;
    if (!(heap_[c].first < e.first)) break;
    heap_[i] = heap_[c];
    pos_[heap_[i].second] = static_cast<std::int32_t>(i);
    i = c;
  }
  heap_[i] = e;
  pos_[e.second] = static_cast<std::int32_t>(i);
}

void DStarLite::heapInsert(int s, Key k) {
  heap_.push_back({k, s});
  siftUp(heap_.size() - 1);
}

void DStarLite::heapUpdate(int s, Key k) {
  const std::size_t i = static_cast<std::size_t>(pos_[s]);
  const Key old = heap_[i].first;
  heap_[i].first = k;
  if (k < old)
    siftUp(i);
  else
    siftDown(i);
}

void DStarLite::heapRemove(int s) {
  const std::size_t i = static_cast<std::size_t>(pos_[s]);
  pos_[s] = -1;
  const auto last = heap_.back();
  heap_.pop_back();
  if (i == heap_.size()) return;
  heap_[i] = last;
  pos_[last.second] = static_cast<std::int32_t>(i);
  siftUp(i);
  siftDown(static_cast<std::size_t>(pos_[last.second]));
}

}  // namespace wmrnav
