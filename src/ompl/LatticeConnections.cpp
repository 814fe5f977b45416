#include "wmrnav/ompl/LatticeConnections.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "wmrnav/core/Angle.h"

namespace wmrnav {

void LatticeConnections::cells(const Pose2& p, double lineReach,
                               std::vector<std::pair<GridCell, bool>>& out) const {
  out.clear();
  const Lattice& lat = lattice_;
  const double res = lat.resolution;
  int px, py;
  lat.cellOf(p.x, p.y, px, py);
  // The 3 x 3 cells: at most nine, de-duplicated by a scan (a hash set per connection was most
  // of a small solve's allocations); the heading line's cells below use the set.
  out.reserve(9);
  auto listed = [&](std::size_t idx) {
    for (const auto& o : out)
      if (lat.index(o.first.x, o.first.y) == idx) return true;
    return false;
  };
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (usable_(px + dx, py + dy) && !listed(lat.index(px + dx, py + dy)))
        out.push_back({{px + dx, py + dy}, false});
  if (!(lineReach > 0.0)) return;
  std::unordered_set<std::size_t> seen;
  for (const auto& o : out) seen.insert(lat.index(o.first.x, o.first.y));
  const double ux = std::cos(p.yaw), uy = std::sin(p.yaw);
  int x0, y0, x1, y1;
  lat.cellOf(p.x - lineReach * std::abs(ux) - res, p.y - lineReach * std::abs(uy) - res, x0, y0);
  lat.cellOf(p.x + lineReach * std::abs(ux) + res, p.y + lineReach * std::abs(uy) + res, x1, y1);
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, lat.width - 1);
  y1 = std::min(y1, lat.height - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d c = lat.centre(x, y);
      const double vx = c.x() - p.x, vy = c.y() - p.y;
      const double along = vx * ux + vy * uy, perp = std::abs(vx * uy - vy * ux);
      if (std::abs(along) > lineReach || perp > res * (1.0 + 1e-9)) continue;
      if (usable_(x, y) && seen.insert(lat.index(x, y)).second) out.push_back({{x, y}, true});
    }
}

std::vector<LatticeConnection> LatticeConnections::connections(const Pose2& p, Side side,
                                                               bool reverse, double lineReach,
                                                               bool yaws) const {
  std::vector<std::pair<GridCell, bool>> cs;
  cells(p, lineReach, cs);
  std::vector<LatticeConnection> out;
  out.reserve(reverse ? 2 * cs.size() : cs.size());
  const double res = lattice_.resolution;
  for (const auto& [cell, line] : cs) {
    const Eigen::Vector2d c = lattice_.centre(cell.x, cell.y);
    const double d = std::hypot(c.x() - p.x, c.y() - p.y);
    if (d < 1e-9 * res) {
      out.push_back({cell, p.yaw, false, d});
      continue;
    }
    if (!yaws) {  // no heading to drive along (and no atan2 per cell)
      out.push_back({cell, 0.0, false, d});
      continue;
    }
    // Direction of travel: start -> centre, or centre -> goal.
    const double fwd = side == Side::Start ? std::atan2(c.y() - p.y, c.x() - p.x)
                                           : std::atan2(p.y - c.y(), p.x - c.x());
    const double bwd = wrapAngle(fwd + kPi);
    const double rf = std::abs(angleDiff(fwd, p.yaw)), rb = std::abs(angleDiff(bwd, p.yaw));
    // Around the pose both ways; along the heading line the smaller turn only.
    if (!reverse || !line || rf <= rb) out.push_back({cell, fwd, false, d});
    if (reverse && (!line || rb < rf)) out.push_back({cell, bwd, true, d});
  }
  return out;
}

}  // namespace wmrnav
