#include "wmrnav/grid/HeadingCSpace.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "wmrnav/collision/ConvexDecomposition.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

using V2 = Eigen::Vector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Dilation of every "may touch" raster and erosion of every "certainly inside" raster [m]:
// far above FCL's contact epsilon (1e-9) and GJK rounding, far below a cell.
constexpr double kMargin = 1e-6;

double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// A run of raster cells x0..x1 (inclusive) in row y.
struct Run {
  int y, x0, x1;
};

// A set of raster cells relative to a base cell, as merged runs sorted by row, with its box.
struct Mask {
  std::vector<Run> runs;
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
  }
};

// x-extent of (convex P) ∩ {y0 <= y <= y1}; false when empty. P may be a point or a segment.
bool stripExtent(const std::vector<V2>& P, double y0, double y1, double& xa, double& xb) {
  xa = kInf;
  xb = -kInf;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    const V2& p = P[i];
    if (p.y() >= y0 && p.y() <= y1) {
      xa = std::min(xa, p.x());
      xb = std::max(xb, p.x());
    }
    if (n < 2) continue;
    const V2& q = P[(i + 1) % n];
    if (p.y() == q.y()) continue;
    for (double yl : {y0, y1}) {
      if ((p.y() - yl) * (q.y() - yl) <= 0.0) {
        const double x = p.x() + (yl - p.y()) * (q.x() - p.x()) / (q.y() - p.y());
        xa = std::min(xa, x);
        xb = std::max(xb, x);
      }
    }
  }
  return xa <= xb;
}

// Cells (i, j) = [i, i+1] x [j, j+1] (raster units) whose closed square meets convex P
// dilated by a square of half-size d: a superset of the cells P dilated by a disc meets.
void rasterConvex(const std::vector<V2>& P, double d, std::vector<Run>& out) {
  if (P.empty()) return;
  double ymin = kInf, ymax = -kInf;
  for (const V2& p : P) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const int j0 = static_cast<int>(std::ceil(ymin - d - 1.0));
  const int j1 = static_cast<int>(std::floor(ymax + d));
  for (int j = j0; j <= j1; ++j) {
    double xa, xb;
    if (!stripExtent(P, j - d, j + 1.0 + d, xa, xb)) continue;
    out.push_back(
        {j, static_cast<int>(std::ceil(xa - d - 1.0)), static_cast<int>(std::floor(xb + d))});
  }
}

// Cells whose centre (i + 0.5, j + 0.5) lies inside convex CCW P at depth >= e (every edge's
// supporting half-plane shifted inwards by e): certainly interior points of P.
void rasterCentres(const std::vector<V2>& P, double e, std::vector<Run>& out) {
  const std::size_t n = P.size();
  if (n < 3) return;
  double ymin = kInf, ymax = -kInf;
  for (const V2& p : P) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const int j0 = static_cast<int>(std::ceil(ymin - 0.5));
  const int j1 = static_cast<int>(std::floor(ymax - 0.5));
  for (int j = j0; j <= j1; ++j) {
    const double y = j + 0.5;
    double lo = -kInf, hi = kInf;
    bool ok = true;
    for (std::size_t i = 0; i < n && ok; ++i) {
      const V2& a = P[i];
      const V2& b = P[(i + 1) % n];
      V2 nrm(b.y() - a.y(), -(b.x() - a.x()));  // outward for CCW
      const double len = nrm.norm();
      if (len == 0.0) continue;
      nrm /= len;
      // nrm . (p - a) <= -e  <=>  nrm.x * x <= nrm . a - e - nrm.y * y
      const double rhs = nrm.dot(a) - e - nrm.y() * y;
      if (std::abs(nrm.x()) < 1e-12) {
        if (0.0 > rhs) ok = false;
      } else if (nrm.x() > 0.0) {
        hi = std::min(hi, rhs / nrm.x());
      } else {
        lo = std::max(lo, rhs / nrm.x());
      }
    }
    if (!ok || !(lo <= hi)) continue;
    const int i0 = static_cast<int>(std::ceil(lo - 0.5));
    const int i1 = static_cast<int>(std::floor(hi - 0.5));
    if (i0 <= i1) out.push_back({j, i0, i1});
  }
}

std::vector<V2> hullOf(const std::vector<V2>& pts) {
  Polygon h = Polygon(pts).convexHull();
  std::vector<V2> v = h.vertices();
  if (v.size() >= 3 && Polygon(v).signedArea() < 0.0) std::reverse(v.begin(), v.end());
  return v;
}

std::vector<V2> ccw(std::vector<V2> v) {
  if (v.size() >= 3 && Polygon(v).signedArea() < 0.0) std::reverse(v.begin(), v.end());
  return v;
}

// Summed-area table over a w x h byte raster: S[(v) (w+1) + u] = cells (< u, < v) set.
// uint32 arithmetic modulo 2^32 is exact for rectangle counts below 2^32 cells.
struct Sat {
  int w = 0, h = 0;
  std::vector<std::uint32_t> s;
  std::uint32_t rect(int u0, int u1, int v0, int v1) const {  // inclusive, inside the raster
    const std::size_t W = std::size_t(w) + 1;
    return s[std::size_t(v1 + 1) * W + std::size_t(u1 + 1)] - s[std::size_t(v0) * W + (u1 + 1)] -
           s[std::size_t(v1 + 1) * W + u0] + s[std::size_t(v0) * W + u0];
  }
  bool any(const Mask& m, int bx, int by) const {
    if (m.empty()) return false;
    if (rect(m.xmin + bx, m.xmax + bx, m.ymin + by, m.ymax + by) == 0) return false;
    for (const Run& r : m.runs)
      if (rect(r.x0 + bx, r.x1 + bx, r.y + by, r.y + by) != 0) return true;
    return false;
  }
};

// Per-(cell, heading) entry: layer classes (2 bits each, 3 = not yet computed) and cached exact
// verdicts (known / ok bits).
constexpr std::uint16_t kPoseShift = 0, kMoveShift = 2, kTurnShift = 4;
constexpr std::uint16_t kLayerBits = 0x3F;  // all three classes "not computed"
constexpr std::uint16_t kPoseKnown = 1u << 6, kPoseOk = 1u << 7;
constexpr std::uint16_t kMoveKnown = 1u << 8, kMoveOk = 1u << 9;
constexpr std::uint16_t kTurnKnown = 1u << 10, kTurnOk = 1u << 11;
constexpr int kTile = 8;  // chunks are 8 x 8 cells x all headings

}  // namespace

struct HeadingCSpace::Impl {
  Lattice lat;
  std::shared_ptr<const CollisionWorld> world;
  HeadingSet hs;
  std::size_t maxBytes = 0;
  int k = 1;           // raster cells per lattice cell (per axis)
  double s = 1.0;      // raster cell size [m]
  int pad = 0;         // raster cells beyond the lattice on each side
  int rw = 0, rh = 0;  // raster size
  V2 rorigin{0, 0};    // raster lower-left corner
  bool exact = false;  // point robot on an aligned grid: layers decide everything

  // Scene geometry (copied: the scene need not outlive this object).
  std::vector<Polygon> obstacles;
  std::optional<OccupancyGrid> grid;

  // Per heading masks, relative to raster cell (k x + pad, k y + pad) of lattice cell (x, y).
  std::vector<Mask> poseMask, coreMask, moveMask, turnMask;

  // Build state.
  int phase = 0;
  int row = 0;
  std::size_t piece = 0;
  double buildCpu = 0.0;
  std::vector<std::uint8_t> touch, inside;  // during build only
  Sat satT, satI;

  // Lazy caches.
  int tilesW = 0, tilesH = 0;
  std::vector<std::unique_ptr<std::uint16_t[]>> chunks;
  std::vector<std::uint32_t> chunkGen;
  std::uint32_t gen = 1;
  std::size_t chunkCount = 0;
  std::uint64_t checks = 0;

  std::size_t chunkBytes() const { return std::size_t(kTile) * kTile * hs.size() * 2; }

  std::uint16_t& entry(int x, int y, int h) {
    const std::size_t t = std::size_t(y / kTile) * tilesW + std::size_t(x / kTile);
    std::unique_ptr<std::uint16_t[]>& c = chunks[t];
    const std::size_t n = std::size_t(kTile) * kTile * hs.size();
    if (!c) {
      c.reset(new std::uint16_t[n]);
      std::fill(c.get(), c.get() + n, kLayerBits);
      chunkGen[t] = gen;
      ++chunkCount;
    } else if (chunkGen[t] != gen) {
      for (std::size_t i = 0; i < n; ++i) c[i] &= kLayerBits;  // forget exact verdicts
      chunkGen[t] = gen;
    }
    return c[(std::size_t((y % kTile) * kTile + (x % kTile))) * hs.size() + h];
  }

  Pose2 pose(int x, int y, int h) const {
    const V2 c = lat.centre(x, y);
    return {c.x(), c.y(), hs.yaw(h)};
  }
  int bx(int x) const { return k * x + pad; }
  int by(int y) const { return k * y + pad; }

  Class computePose(int x, int y, int h) const {
    if (!satT.any(poseMask[h], bx(x), by(y))) return Class::Free;
    if (exact || satI.any(coreMask[h], bx(x), by(y))) return Class::Blocked;
    return Class::Uncertain;
  }
  Class poseLayer(int x, int y, int h) {
    std::uint16_t& e = entry(x, y, h);
    const int c = (e >> kPoseShift) & 3;
    if (c != 3) return static_cast<Class>(c);
    const Class r = computePose(x, y, h);
    e = static_cast<std::uint16_t>((e & ~(3u << kPoseShift)) | (unsigned(r) << kPoseShift));
    return r;
  }
  Class moveLayer(int x, int y, int h) {
    const int nx = x + hs.dx(h), ny = y + hs.dy(h);
    if (!lat.inside(x, y) || !lat.inside(nx, ny)) return Class::Blocked;
    std::uint16_t& e = entry(x, y, h);
    const int c = (e >> kMoveShift) & 3;
    if (c != 3) return static_cast<Class>(c);
    Class r;
    if (!satT.any(moveMask[h], bx(x), by(y)))
      r = Class::Free;
    else if (exact || poseLayer(x, y, h) == Class::Blocked ||
             poseLayer(nx, ny, h) == Class::Blocked)
      r = Class::Blocked;
    else
      r = Class::Uncertain;
    std::uint16_t& e2 = entry(x, y, h);  // same chunk; poseLayer may have touched others
    e2 = static_cast<std::uint16_t>((e2 & ~(3u << kMoveShift)) | (unsigned(r) << kMoveShift));
    return r;
  }
  Class turnLayer(int x, int y, int h) {
    if (!lat.inside(x, y)) return Class::Blocked;
    std::uint16_t& e = entry(x, y, h);
    const int c = (e >> kTurnShift) & 3;
    if (c != 3) return static_cast<Class>(c);
    Class r;
    if (!satT.any(turnMask[h], bx(x), by(y)))
      r = Class::Free;
    else if (exact || poseLayer(x, y, h) == Class::Blocked ||
             poseLayer(x, y, hs.next(h)) == Class::Blocked)
      r = Class::Blocked;
    else
      r = Class::Uncertain;
    std::uint16_t& e2 = entry(x, y, h);
    e2 = static_cast<std::uint16_t>((e2 & ~(3u << kTurnShift)) | (unsigned(r) << kTurnShift));
    return r;
  }

  void buildMasks(const Polygon& footprint);
  bool step(const std::function<bool()>& terminate);
};

void HeadingCSpace::Impl::buildMasks(const Polygon& footprint) {
  const int H = hs.size();
  poseMask.assign(H, {});
  coreMask.assign(H, {});
  moveMask.assign(H, {});
  turnMask.assign(H, {});
  const double d = kMargin / s;
  std::vector<std::vector<V2>> pieces;  // robot frame [m], CCW convex
  if (footprint.empty()) {
    pieces.push_back({V2(0, 0)});
  } else {
    Polygon f = footprint;
    f.normalise();
    for (const Polygon& p : convexDecomposition(f)) pieces.push_back(ccw(p.vertices()));
  }
  const V2 c0(0.5 * k, 0.5 * k);  // lattice cell centre in raster units, relative to base cell
  auto place = [&](const std::vector<V2>& piece, double yaw, const V2& shift) {
    const double cs = std::cos(yaw), sn = std::sin(yaw);
    std::vector<V2> out;
    out.reserve(piece.size());
    for (const V2& p : piece)
      out.push_back(c0 + shift + V2(cs * p.x() - sn * p.y(), sn * p.x() + cs * p.y()) / s);
    return out;
  };
  for (int h = 0; h < H; ++h) {
    const double yaw = hs.yaw(h);
    const V2 step(double(hs.dx(h)) * k, double(hs.dy(h)) * k);
    const double turn = hs.turnAngle(h);
    for (const auto& piece : pieces) {
      const std::vector<V2> at = place(piece, yaw, V2(0, 0));
      rasterConvex(at, d, poseMask[h].runs);
      if (!footprint.empty()) rasterCentres(at, d, coreMask[h].runs);
      std::vector<V2> sweep = at;
      for (const V2& p : place(piece, yaw, step)) sweep.push_back(p);
      rasterConvex(hullOf(sweep), d, moveMask[h].runs);
      // Turn: hulls of consecutive rotated copies; the arcs bulge past their chords by at most
      // rho (1 - cos(delta / 2)). motionInCollision's conservative advancement may give up
      // (report a collision) when the sweep grazes an obstacle closer than about
      // R * turn / kMaxAdvanceSteps: keep twice that clear as well.
      double rho = 0.0;
      for (const V2& p : piece) rho = std::max(rho, p.norm());
      int m = 1;
      while (m < 64 && rho * (1.0 - std::cos(turn / m / 2.0)) > 0.05 * s) ++m;
      const double delta = turn / m;
      const double graze =
          2.0 * footprint.circumscribedRadius() * turn / CollisionWorld::kMaxAdvanceSteps;
      const double dt = d + (rho * (1.0 - std::cos(delta / 2.0)) + graze) / s;
      std::vector<V2> prev = at;
      for (int i = 1; i <= m; ++i) {
        const std::vector<V2> cur = place(piece, yaw + delta * i, V2(0, 0));
        std::vector<V2> both = prev;
        both.insert(both.end(), cur.begin(), cur.end());
        rasterConvex(hullOf(both), dt, turnMask[h].runs);
        prev = cur;
      }
    }
    if (footprint.empty() && k % 2 == 1) {
      // The point itself is the centre of raster cell (k / 2, k / 2): if that centre is an
      // obstacle point, the robot is in it.
      coreMask[h].runs.push_back({k / 2, k / 2, k / 2});
    }
    poseMask[h].finish();
    coreMask[h].finish();
    moveMask[h].finish();
    turnMask[h].finish();
  }
}

bool HeadingCSpace::Impl::step(const std::function<bool()>& terminate) {
  auto stop = [&]() { return terminate && terminate(); };
  const std::size_t n = std::size_t(rw) * rh;
  if (phase == 0) {
    touch.assign(n, 0);
    inside.assign(n, 0);
    phase = 1;
    row = 0;
  }
  if (phase == 1) {  // occupancy grid -> touch / inside rasters, row by row
    if (grid) {
      const OccupancyGrid& g = *grid;
      const double gr = g.resolution(), gox = g.origin().x(), goy = g.origin().y();
      const std::uint8_t unk = g.unknownIsOccupied() ? 1 : 0;
      const std::uint8_t outside = unk;
      const std::uint8_t lut[3] = {0, 1, unk};
      const double dm = exact ? 0.0 : kMargin;
      // Grid columns met by each raster column's closed square (dilated by dm).
      std::vector<int> ga(rw), gb(rw), gc(rw);
      int gmin = std::numeric_limits<int>::max(), gmax = std::numeric_limits<int>::min();
      for (int u = 0; u < rw; ++u) {
        const double a = rorigin.x() + u * s - dm, b = rorigin.x() + (u + 1) * s + dm;
        if (exact) {  // aligned: raster cell u is exactly grid column gc
          ga[u] = gb[u] = static_cast<int>(std::floor((rorigin.x() + (u + 0.5) * s - gox) / gr));
        } else {
          ga[u] = static_cast<int>(std::ceil((a - gox) / gr - 1.0));
          gb[u] = static_cast<int>(std::floor((b - gox) / gr));
        }
        gc[u] = static_cast<int>(std::floor((rorigin.x() + (u + 0.5) * s - gox) / gr));
        gmin = std::min({gmin, ga[u], gc[u]});
        gmax = std::max({gmax, gb[u], gc[u]});
      }
      const int span = gmax - gmin + 1;
      std::vector<std::uint8_t> rowOr(span);
      std::vector<int> prefix(span + 1);
      auto blockedAt = [&](int gx, int gy) -> std::uint8_t {
        if (!g.inside(gx, gy)) return outside;
        return lut[g.data()[g.index(gx, gy)]];
      };
      int polled = 0;
      for (; row < rh; ++row) {
        if ((++polled & 15) == 0 && stop()) return false;
        const int v = row;
        const double a = rorigin.y() + v * s - dm, b = rorigin.y() + (v + 1) * s + dm;
        int gya, gyb;
        const double cy = rorigin.y() + (v + 0.5) * s;
        const int gcy = static_cast<int>(std::floor((cy - goy) / gr));
        if (exact) {
          gya = gyb = gcy;
        } else {
          gya = static_cast<int>(std::ceil((a - goy) / gr - 1.0));
          gyb = static_cast<int>(std::floor((b - goy) / gr));
        }
        std::fill(rowOr.begin(), rowOr.end(), 0);
        for (int gy = gya; gy <= gyb; ++gy) {
          if (gy < 0 || gy >= g.height()) {
            if (outside) std::fill(rowOr.begin(), rowOr.end(), 1);
            continue;
          }
          const std::uint8_t* data = g.data().data() + g.index(0, gy);
          for (int i = 0; i < span; ++i) {
            const int gx = gmin + i;
            rowOr[i] |= (gx < 0 || gx >= g.width()) ? outside : lut[data[gx]];
          }
        }
        prefix[0] = 0;
        for (int i = 0; i < span; ++i) prefix[i + 1] = prefix[i] + rowOr[i];
        std::uint8_t* trow = touch.data() + std::size_t(v) * rw;
        std::uint8_t* irow = inside.data() + std::size_t(v) * rw;
        // Centre of the raster cell in the grid cell, at depth >= kMargin from its sides.
        const double fy = (cy - goy) / gr - gcy;
        const bool yDeep = exact || (fy * gr >= kMargin && (1.0 - fy) * gr >= kMargin);
        for (int u = 0; u < rw; ++u) {
          trow[u] = (prefix[gb[u] - gmin + 1] - prefix[ga[u] - gmin]) > 0;
          if (yDeep && blockedAt(gc[u], gcy)) {
            const double fx = (rorigin.x() + (u + 0.5) * s - gox) / gr - gc[u];
            if (exact || (fx * gr >= kMargin && (1.0 - fx) * gr >= kMargin)) irow[u] = 1;
          }
        }
      }
    }
    phase = 2;
    piece = 0;
  }
  if (phase == 2) {  // polygons -> touch / inside rasters, obstacle by obstacle
    const double d = kMargin / s;
    std::vector<Run> runs;
    for (; piece < obstacles.size(); ++piece) {
      if (stop()) return false;
      Polygon p = obstacles[piece];
      p.normalise();
      for (const Polygon& c : convexDecomposition(p)) {
        std::vector<V2> v;
        for (const V2& q : c.vertices()) v.push_back((q - rorigin) / s);
        v = ccw(std::move(v));
        runs.clear();
        rasterConvex(v, d, runs);
        for (const Run& r : runs) {
          if (r.y < 0 || r.y >= rh) continue;
          const int x0 = std::max(0, r.x0), x1 = std::min(rw - 1, r.x1);
          for (int x = x0; x <= x1; ++x) touch[std::size_t(r.y) * rw + x] = 1;
        }
        runs.clear();
        rasterCentres(v, d, runs);
        for (const Run& r : runs) {
          if (r.y < 0 || r.y >= rh) continue;
          const int x0 = std::max(0, r.x0), x1 = std::min(rw - 1, r.x1);
          for (int x = x0; x <= x1; ++x) inside[std::size_t(r.y) * rw + x] = 1;
        }
      }
    }
    phase = 3;
    row = 0;
    satT.w = satI.w = rw;
    satT.h = satI.h = rh;
    satT.s.assign(std::size_t(rw + 1) * (rh + 1), 0);
    satI.s.assign(std::size_t(rw + 1) * (rh + 1), 0);
  }
  if (phase == 3) {  // summed-area tables
    const std::size_t W = std::size_t(rw) + 1;
    int polled = 0;
    for (; row < rh; ++row) {
      if ((++polled & 63) == 0 && stop()) return false;
      std::uint32_t st = 0, si = 0;
      const std::uint8_t* trow = touch.data() + std::size_t(row) * rw;
      const std::uint8_t* irow = inside.data() + std::size_t(row) * rw;
      std::uint32_t* t0 = satT.s.data() + std::size_t(row) * W;
      std::uint32_t* t1 = t0 + W;
      std::uint32_t* i0 = satI.s.data() + std::size_t(row) * W;
      std::uint32_t* i1 = i0 + W;
      for (int u = 0; u < rw; ++u) {
        st += trow[u];
        si += irow[u];
        t1[u + 1] = t0[u + 1] + st;
        i1[u + 1] = i0[u + 1] + si;
      }
    }
    std::vector<std::uint8_t>().swap(touch);
    std::vector<std::uint8_t>().swap(inside);
    phase = 4;
  }
  return true;
}

HeadingCSpace::HeadingCSpace(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                             const Lattice& lattice, int headings, std::size_t maxBytes)
    : HeadingCSpace(scene, std::move(world), lattice, headings, Options{maxBytes, 0}) {}

HeadingCSpace::HeadingCSpace(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                             const Lattice& lattice, int headings, const Options& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (!world) throw InvalidArgument("HeadingCSpace: null collision world");
  if (lattice.width <= 0 || lattice.height <= 0 || !(lattice.resolution > 0.0))
    throw InvalidArgument("HeadingCSpace: empty lattice (" + std::to_string(lattice.width) + " x " +
                          std::to_string(lattice.height) + " cells)");
  m.hs = HeadingSet(headings);  // throws for headings not 8/16/32
  m.lat = lattice;
  m.world = std::move(world);
  m.maxBytes = options.maxBytes;
  m.obstacles = scene.obstacles;
  m.grid = scene.grid;
  const double r = lattice.resolution;
  const Polygon& fp = m.world->footprint();
  // Exact case: point robot, grid only, lattice cells = grid cells.
  if (m.grid && m.obstacles.empty() && fp.empty() &&
      std::abs(m.grid->resolution() - r) <= 1e-9 * r) {
    const double fx = (lattice.origin.x() - m.grid->origin().x()) / r;
    const double fy = (lattice.origin.y() - m.grid->origin().y()) / r;
    m.exact = std::abs(fx - std::round(fx)) < 1e-6 && std::abs(fy - std::round(fy)) < 1e-6;
  }
  if (options.rasterSubdivision < 0 || options.rasterSubdivision > 16)
    throw InvalidArgument("HeadingCSpace: rasterSubdivision must be 0 (auto) .. 16, got " +
                          std::to_string(options.rasterSubdivision));
  m.k = m.exact ? 1 : (options.rasterSubdivision > 0 ? options.rasterSubdivision : 1);
  m.s = r / m.k;
  m.buildMasks(fp);
  int ext = 0;
  for (const auto* set : {&m.poseMask, &m.moveMask, &m.turnMask})
    for (const Mask& mk : *set) {
      if (mk.empty()) continue;
      ext = std::max({ext, -mk.xmin, -mk.ymin, mk.xmax - m.k + 1, mk.ymax - m.k + 1});
    }
  m.pad = ext + 1;
  const double rwD = double(lattice.width) * m.k + 2.0 * m.pad;
  const double rhD = double(lattice.height) * m.k + 2.0 * m.pad;
  m.tilesW = (lattice.width + kTile - 1) / kTile;
  m.tilesH = (lattice.height + kTile - 1) / kTile;
  // Worst case: both summed-area tables, the build rasters, the chunk directory and every chunk.
  const double layers = (rwD + 1.0) * (rhD + 1.0) * 8.0 + rwD * rhD * 2.0;
  const double dir = double(m.tilesW) * m.tilesH * (sizeof(void*) + 4.0);
  const double cache = double(m.tilesW) * m.tilesH * double(m.chunkBytes());
  const double total = layers + dir + cache;
  if (rwD * rhD >= 4.0e9 || total > double(m.maxBytes))
    throw InvalidArgument("HeadingCSpace: a " + std::to_string(lattice.width) + " x " +
                          std::to_string(lattice.height) + " lattice with " +
                          std::to_string(headings) + " headings needs up to " +
                          std::to_string(static_cast<long long>(total / 1048576.0)) +
                          " MiB (raster " + std::to_string(static_cast<long long>(rwD)) + " x " +
                          std::to_string(static_cast<long long>(rhD)) +
                          "), more than maxBytes = " + std::to_string(m.maxBytes / 1048576) +
                          " MiB; use a coarser lattice or raise maxBytes");
  m.rw = static_cast<int>(rwD);
  m.rh = static_cast<int>(rhD);
  m.rorigin = lattice.origin - V2(m.pad * m.s, m.pad * m.s);
  m.chunks.resize(std::size_t(m.tilesW) * m.tilesH);
  m.chunkGen.assign(m.chunks.size(), 0);
}

HeadingCSpace::~HeadingCSpace() = default;
HeadingCSpace::HeadingCSpace(HeadingCSpace&&) noexcept = default;
HeadingCSpace& HeadingCSpace::operator=(HeadingCSpace&&) noexcept = default;

bool HeadingCSpace::build(const std::function<bool()>& terminate) {
  Impl& m = *impl_;
  if (m.phase == 4) return true;
  const double t0 = cpuNow();
  const bool done = m.step(terminate);
  m.buildCpu += cpuNow() - t0;
  return done;
}

bool HeadingCSpace::built() const { return impl_->phase == 4; }
double HeadingCSpace::buildSeconds() const { return impl_->buildCpu; }
const Lattice& HeadingCSpace::lattice() const { return impl_->lat; }
const HeadingSet& HeadingCSpace::headings() const { return impl_->hs; }
const CollisionWorld& HeadingCSpace::world() const { return *impl_->world; }
int HeadingCSpace::rasterSubdivision() const { return impl_->k; }
bool HeadingCSpace::exact() const { return impl_->exact; }

namespace {
void requireBuilt(bool b) {
  if (!b) throw InvalidArgument("HeadingCSpace: query before build() completed");
}
}  // namespace

HeadingCSpace::Class HeadingCSpace::poseClass(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 4);
  if (!m.lat.inside(x, y)) return Class::Blocked;
  return m.poseLayer(x, y, h);
}

HeadingCSpace::Class HeadingCSpace::moveClass(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 4);
  return m.moveLayer(x, y, h);
}

HeadingCSpace::Class HeadingCSpace::turnClass(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 4);
  return m.turnLayer(x, y, h);
}

bool HeadingCSpace::poseFree(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 4);
  if (!m.lat.inside(x, y)) return false;
  const Class c = m.poseLayer(x, y, h);
  if (c != Class::Uncertain) return c == Class::Free;
  std::uint16_t& e = m.entry(x, y, h);
  if (e & kPoseKnown) return (e & kPoseOk) != 0;
  ++m.checks;
  const bool ok = !m.world->inCollision(m.pose(x, y, h));
  e |= kPoseKnown | (ok ? kPoseOk : 0);
  return ok;
}

bool HeadingCSpace::moveFree(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 4);
  const Class c = m.moveLayer(x, y, h);
  if (c != Class::Uncertain) return c == Class::Free;
  std::uint16_t& e = m.entry(x, y, h);
  if (e & kMoveKnown) return (e & kMoveOk) != 0;
  ++m.checks;
  const bool ok =
      !m.world->motionInCollision(m.pose(x, y, h), m.pose(x + m.hs.dx(h), y + m.hs.dy(h), h));
  e |= kMoveKnown | (ok ? kMoveOk : 0);
  return ok;
}

bool HeadingCSpace::turnFree(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 4);
  const Class c = m.turnLayer(x, y, h);
  if (c != Class::Uncertain) return c == Class::Free;
  std::uint16_t& e = m.entry(x, y, h);
  if (e & kTurnKnown) return (e & kTurnOk) != 0;
  ++m.checks;
  const bool ok = !m.world->motionInCollision(m.pose(x, y, h), m.pose(x, y, m.hs.next(h)));
  e |= kTurnKnown | (ok ? kTurnOk : 0);
  return ok;
}

void HeadingCSpace::clearCaches() {
  Impl& m = *impl_;
  if (++m.gen == 0) {  // wrapped: make every chunk stale explicitly
    std::fill(m.chunkGen.begin(), m.chunkGen.end(), 0);
    m.gen = 1;
  }
  m.checks = 0;
}

std::uint64_t HeadingCSpace::exactChecks() const { return impl_->checks; }

std::size_t HeadingCSpace::memoryBytes() const {
  const Impl& m = *impl_;
  std::size_t b = (m.satT.s.size() + m.satI.s.size()) * sizeof(std::uint32_t);
  b += m.touch.capacity() + m.inside.capacity();
  b += m.chunks.size() * sizeof(void*) + m.chunkGen.size() * sizeof(std::uint32_t);
  b += m.chunkCount * m.chunkBytes();
  for (const auto* set : {&m.poseMask, &m.coreMask, &m.moveMask, &m.turnMask})
    for (const auto& mk : *set) b += mk.runs.capacity() * sizeof(Run);
  return b;
}

}  // namespace wmrnav
