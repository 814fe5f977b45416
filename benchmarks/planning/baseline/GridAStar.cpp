// Benchmark-only baseline (see GridAStar.h in this directory).
#include "GridAStar.h"

#include <algorithm>
#include <cctype>

namespace wmrnav {
namespace baseline {

GridHeuristic parseGridHeuristic(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (n == "octile") return GridHeuristic::Octile;
  if (n == "euclidean") return GridHeuristic::Euclidean;
  if (n == "manhattan") return GridHeuristic::Manhattan;
  if (n == "zero" || n == "dijkstra") return GridHeuristic::Zero;
  throw InvalidArgument("unknown heuristic '" + name +
                        "' (expected octile, euclidean, manhattan or zero)");
}

const char* toString(GridHeuristic h) {
  switch (h) {
    case GridHeuristic::Octile:
      return "octile";
    case GridHeuristic::Euclidean:
      return "euclidean";
    case GridHeuristic::Manhattan:
      return "manhattan";
    case GridHeuristic::Zero:
      return "zero";
  }
  return "?";
}

const char* toString(GridSearchStatus s) {
  switch (s) {
    case GridSearchStatus::Found:
      return "found";
    case GridSearchStatus::NoPath:
      return "no path";
    case GridSearchStatus::ExpansionLimit:
      return "expansion limit";
    case GridSearchStatus::Terminated:
      return "terminated";
    case GridSearchStatus::InvalidStart:
      return "invalid start";
    case GridSearchStatus::InvalidGoal:
      return "invalid goal";
  }
  return "?";
}

void GridAStar::setMap(int width, int height, const std::uint8_t* blocked) {
  if (width <= 0 || height <= 0)
    throw InvalidArgument("GridAStar: grid size must be positive, got " + std::to_string(width) +
                          " x " + std::to_string(height));
  // Padded indices and heap positions are uint32.
  if ((static_cast<std::uint64_t>(width) + 2) * (static_cast<std::uint64_t>(height) + 2) >=
      0xffffffffull)
    throw InvalidArgument("GridAStar: grid too large (" + std::to_string(width) + " x " +
                          std::to_string(height) + ")");
  width_ = width;
  height_ = height;
  pw_ = static_cast<std::uint32_t>(width) + 2;
  ph_ = static_cast<std::uint32_t>(height) + 2;
  const std::size_t n = static_cast<std::size_t>(pw_) * ph_;
  blocked_.assign(n, 1);  // the border stays blocked
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = blocked + static_cast<std::size_t>(y) * width;
    std::uint8_t* dst = &blocked_[pad(0, y)];
    for (int x = 0; x < width; ++x) dst[x] = row[x] ? 1 : 0;
  }
  if (state_.size() != n) {
    state_.assign(n, NodeState{0.0, 0, 0});
    heapPos_.assign(n, 0);
    heap_.resize(n);
    openStamp_ = 0;
  }
}

void GridAStar::setMap(int width, int height, const std::vector<std::uint8_t>& blocked) {
  if (width <= 0 || height <= 0 ||
      blocked.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw InvalidArgument("GridAStar: bitmap has " + std::to_string(blocked.size()) +
                          " cells, expected " + std::to_string(width) + " x " +
                          std::to_string(height));
  setMap(width, height, blocked.data());
}

void GridAStar::setBlocked(int x, int y, bool b) {
  if (!inside(x, y))
    throw InvalidArgument("GridAStar::setBlocked: cell (" + std::to_string(x) + ", " +
                          std::to_string(y) + ") outside the grid");
  blocked_[pad(x, y)] = b ? 1 : 0;
}

void GridAStar::checkParams(const GridSearchParams& p) {
  if (p.connectivity != 4 && p.connectivity != 8)
    throw InvalidArgument("GridAStar: connectivity must be 4 or 8, got " +
                          std::to_string(p.connectivity));
  if (!(p.weight >= 1.0) || !std::isfinite(p.weight))
    throw InvalidArgument("GridAStar: weight must be finite and >= 1, got " +
                          std::to_string(p.weight));
  if (!(p.hOffset >= 0.0)) throw InvalidArgument("GridAStar: hOffset must be >= 0");
}

void GridAStar::beginQuery() {
  if (state_.empty()) throw InvalidArgument("GridAStar: search before setMap()");
  // Two stamps per query (open, closed); on wrap-around clear once and start over.
  if (openStamp_ >= 0xfffffff0u) {
    for (auto& s : state_) s.stamp = 0;
    openStamp_ = 0;
  }
  openStamp_ += 2;
  heapSize_ = 0;
}

void GridAStar::reconstruct(std::uint32_t end, std::vector<GridCell>& out) const {
  // Step 11: P(1) = goal; Step 12: P(i+1) = parent(P(i)) until a source; Step 13: reverse.
  out.clear();
  std::uint32_t c = end;
  for (;;) {
    out.push_back(unpad(c));
    const std::uint32_t p = state_[c].parent;
    if (p == c) break;
    c = p;
  }
  std::reverse(out.begin(), out.end());
}

std::vector<GridCell> GridAStar::pathTo(GridCell cell) const {
  std::vector<GridCell> out;
  if (!inside(cell.x, cell.y)) return out;
  const std::uint32_t c = pad(cell.x, cell.y);
  if (state_[c].stamp != openStamp_ && state_[c].stamp != openStamp_ + 1) return out;
  reconstruct(c, out);
  return out;
}

GridSearchResult GridAStar::search(GridCell start, GridCell goal, const GridSearchParams& params) {
  if (blocked(start.x, start.y)) {
    checkParams(params);
    GridSearchResult r;
    r.status = GridSearchStatus::InvalidStart;
    return r;
  }
  if (blocked(goal.x, goal.y)) {
    checkParams(params);
    GridSearchResult r;
    r.status = GridSearchStatus::InvalidGoal;
    return r;
  }
  const std::vector<GridSource> sources{{start, 0.0}};
  return search(sources, goal, params, NoEdgeHook{}, TargetGoal{});
}

}  // namespace baseline
}  // namespace wmrnav
