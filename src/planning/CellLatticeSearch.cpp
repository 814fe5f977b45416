#include "wmrnav/planning/CellLatticeSearch.h"

#include <algorithm>
#include <string>

namespace wmrnav {

void CellLatticeSearch::setMap(int width, int height, const std::uint8_t* blocked) {
  if (width <= 0 || height <= 0)
    throw InvalidArgument("CellLatticeSearch: grid size must be positive, got " +
                          std::to_string(width) + " x " + std::to_string(height));
  // Padded indices are uint32 in pad().
  if ((static_cast<std::uint64_t>(width) + 2) * (static_cast<std::uint64_t>(height) + 2) >=
      0xffffffffull)
    throw InvalidArgument("CellLatticeSearch: grid too large (" + std::to_string(width) + " x " +
                          std::to_string(height) + ")");
  width_ = width;
  height_ = height;
  pw_ = static_cast<std::uint32_t>(width) + 2;
  ph_ = static_cast<std::uint32_t>(height) + 2;
  const std::size_t n = static_cast<std::size_t>(pw_) * ph_;
  blocked_.assign(n, 1);  // the border stays blocked
  for (int y = 0; y < height; ++y) {
    std::uint8_t* dst = &blocked_[pad(0, y)];
    if (!blocked) {
      std::fill(dst, dst + width, std::uint8_t(0));
      continue;
    }
    const std::uint8_t* row = blocked + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) dst[x] = row[x] ? 1 : 0;
  }
  ws_.reserve(n);
}

void CellLatticeSearch::setMap(int width, int height, const std::vector<std::uint8_t>& blocked) {
  if (width <= 0 || height <= 0 ||
      blocked.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw InvalidArgument("CellLatticeSearch: bitmap has " + std::to_string(blocked.size()) +
                          " cells, expected " + std::to_string(width) + " x " +
                          std::to_string(height));
  setMap(width, height, blocked.data());
}

void CellLatticeSearch::setBlocked(int x, int y, bool b) {
  if (!inside(x, y))
    throw InvalidArgument("CellLatticeSearch::setBlocked: cell (" + std::to_string(x) + ", " +
                          std::to_string(y) + ") outside the grid");
  blocked_[pad(x, y)] = b ? 1 : 0;
}

void CellLatticeSearch::checkParams(const SearchParams& p) {
  if (p.connectivity != 4 && p.connectivity != 8)
    throw InvalidArgument("CellLatticeSearch: connectivity must be 4 or 8, got " +
                          std::to_string(p.connectivity));
  checkSearchParams(p, "CellLatticeSearch");
}

void CellLatticeSearch::reconstruct(std::size_t end, std::vector<GridCell>& out) const {
  // Step 11: P(1) = goal; Step 12: P(i+1) = parent(P(i)) until a source; Step 13: reverse.
  // Two walks: count, then fill from the back into an exactly sized vector (no reallocation,
  // no reverse; a MovingAI query can be a few microseconds). On the cell lattice a step
  // moves the coordinates by the parent direction (no division per cell).
  std::size_t len = 1;
  for (std::size_t c = end;; ++len) {
    const std::uint32_t code = ws_.find(c)->parent;
    if (code == kFromSource) break;
    c = parentId(c, code);
  }
  out.resize(len);
  std::size_t c = end;
  GridCell cell = unpad(end);
  for (std::size_t i = len; i-- > 0;) {
    out[i] = cell;
    const std::uint32_t code = ws_.find(c)->parent;
    if (code == kFromSource) break;
    c = parentId(c, code);
    if (anyAngle_) {
      cell = unpad(c);
    } else {
      cell.x -= griddir::kDx[code];
      cell.y -= griddir::kDy[code];
    }
  }
}

std::vector<GridCell> CellLatticeSearch::pathTo(GridCell cell) const {
  std::vector<GridCell> out;
  if (!inside(cell.x, cell.y) || blocked_.empty()) return out;
  const CellSearchNode* n = ws_.find(pad(cell.x, cell.y));
  if (!n || !ws_.isReached(*n)) return out;
  reconstruct(pad(cell.x, cell.y), out);
  return out;
}

CellSearchResult CellLatticeSearch::search(GridCell start, GridCell goal,
                                           const SearchParams& params) {
  checkParams(params);
  if (blocked_.empty()) throw InvalidArgument("CellLatticeSearch: search before setMap()");
  CellSearchResult r;
  if (blocked(start.x, start.y)) {
    r.status = SearchStatus::InvalidStart;
    return r;
  }
  if (blocked(goal.x, goal.y)) {
    r.status = SearchStatus::InvalidGoal;
    return r;
  }
  single_.assign(1, GridSource{start, 0.0});
  return search(single_, goal, params, NoEdgeHook{}, TargetGoal{});
}

}  // namespace wmrnav
