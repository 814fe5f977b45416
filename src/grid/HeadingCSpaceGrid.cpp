// HeadingCSpace's exact grid classifier. When a scene's only obstacles are an occupancy grid,
// the obstacle set is a union of closed cell squares, so a convex shape can be tested against
// it exactly by rasterising the shape over the grid's own cells (no raster approximation):
//   free      the shape dilated by kMargin meets no blocked square (every obstacle point is then
//             > kMargin away: FCL's touching distance is 1e-9), or
//   collides  the shape eroded by kMargin meets a blocked square, i.e. the shape reaches
//             kMargin into the square's interior: an overlap of positive depth.
// Otherwise (a shape within kMargin of a cell's edge) the caller runs FCL. Poses test the
// footprint's convex pieces; moves the pieces' hulls at both ends (a translation's exact swept
// set); turns the hulls of sub-arcs dilated by the arcs' bulge and by motionInCollision's grazing
// resolution (as the turn layer), and collide when a pose on the turn collides. The verdicts are
// the exact checker's (CollisionWorld::inCollision / motionInCollision); test_heading_cspace
// checks them on the ROS maps.
#include <algorithm>
#include <cmath>

#include "HeadingCSpaceImpl.h"

namespace wmrnav {

bool HeadingCSpace::Impl::gridMeets(const std::vector<V2>& P, double dilation) const {
  const OccupancyGrid& g = *grid;
  const double inv = 1.0 / g.resolution();
  thread_local std::vector<V2> q;
  thread_local std::vector<Run> runs;
  q.clear();
  for (const V2& p : P) q.push_back((p - g.origin()) * inv);
  runs.clear();
  rasterConvex(q, dilation * inv, runs);
  const bool outside = g.unknownIsOccupied();
  const std::uint8_t unknown = outside ? std::uint8_t(CellState::Unknown) : std::uint8_t(0xff);
  const std::uint8_t* data = g.data().data();
  const int W = g.width(), H = g.height();
  for (const Run& r : runs) {
    if (r.x0 > r.x1) continue;
    if (r.y < 0 || r.y >= H) {
      if (outside) return true;
      continue;
    }
    if ((r.x0 < 0 || r.x1 >= W) && outside) return true;
    const int a = std::max(r.x0, 0), b = std::min(r.x1, W - 1);
    const std::uint8_t* row = data + g.index(0, r.y);
    for (int x = a; x <= b; ++x)
      if (row[x] == std::uint8_t(CellState::Occupied) || row[x] == unknown) return true;
  }
  return false;
}

namespace {
void place(const std::vector<V2>& piece, const V2& c, double yaw, std::vector<V2>& out) {
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  for (const V2& p : piece) out.push_back(c + V2(cs * p.x() - sn * p.y(), sn * p.x() + cs * p.y()));
}
}  // namespace

int HeadingCSpace::Impl::gridPose(int x, int y, int h) const {
  const V2 c = lat.centre(x, y);
  thread_local std::vector<V2> at;
  bool free = true;
  for (const auto& piece : pieces) {
    at.clear();
    place(piece, c, hs.yaw(h), at);
    if (gridMeets(at, -kMargin)) return 1;
    if (free && gridMeets(at, kMargin)) free = false;
  }
  return free ? -1 : 0;
}

int HeadingCSpace::Impl::gridMove(int x, int y, int h) const {
  const V2 a = lat.centre(x, y), b = lat.centre(x + hs.dx(h), y + hs.dy(h));
  thread_local std::vector<V2> pts, hull;
  bool free = true;
  for (const auto& piece : pieces) {
    pts.clear();
    place(piece, a, hs.yaw(h), pts);
    place(piece, b, hs.yaw(h), pts);
    smallHull(pts, hull);
    if (gridMeets(hull, -kMargin)) return 1;
    if (free && gridMeets(hull, kMargin)) free = false;
  }
  return free ? -1 : 0;
}

int HeadingCSpace::Impl::gridTurn(int x, int y, int h) const {
  const V2 c = lat.centre(x, y);
  const double turn = hs.turnAngle(h), yaw0 = hs.yaw(h);
  const double gr = grid->resolution();
  thread_local std::vector<V2> pts, hull;
  // Sub-arcs whose bulge stays within a quarter of a grid cell (at most 16).
  int m = 1;
  while (m < 16 && fpRadius * (1.0 - std::cos(turn / m / 2.0)) > 0.25 * gr) ++m;
  const double delta = turn / m;
  const double graze = 2.0 * fpRadius * turn / CollisionWorld::kMaxAdvanceSteps;
  const double dilate = kMargin + fpRadius * (1.0 - std::cos(delta / 2.0)) + graze;
  // A pose on the turn in collision: motionInCollision cannot advance past it.
  for (int i = 0; i <= m; ++i)
    for (const auto& piece : pieces) {
      pts.clear();
      place(piece, c, yaw0 + delta * i, pts);
      if (gridMeets(pts, -kMargin)) return 1;
    }
  for (int i = 0; i < m; ++i)
    for (const auto& piece : pieces) {
      pts.clear();
      place(piece, c, yaw0 + delta * i, pts);
      place(piece, c, yaw0 + delta * (i + 1), pts);
      smallHull(pts, hull);
      if (gridMeets(hull, dilate)) return 0;
    }
  return -1;
}

}  // namespace wmrnav
