#include "wmrnav/grid/HeadingCSpace.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <optional>
#include <stdexcept>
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
// Runs are grouped in bands of kBandRows rows with their bounding boxes: a set that meets no T
// cell is confirmed with one rectangle test per band, and only bands whose box meets one are
// tested run by run (a footprint near an obstacle touches few bands).
constexpr int kBandRows = 8;
struct Band {
  int y0, y1, x0, x1;
  std::uint32_t r0, r1;  // runs [r0, r1)
};
struct Mask {
  std::vector<Run> runs;
  std::vector<Band> bands;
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
    bands.clear();
    for (std::uint32_t i = 0; i < runs.size(); ++i) {
      const Run& r = runs[i];
      if (bands.empty() || (r.y - ymin) / kBandRows != (bands.back().y0 - ymin) / kBandRows)
        bands.push_back({r.y, r.y, r.x0, r.x1, i, i});
      Band& b = bands.back();
      b.y1 = std::max(b.y1, r.y);
      b.x0 = std::min(b.x0, r.x0);
      b.x1 = std::max(b.x1, r.x1);
      b.r1 = i + 1;
    }
  }
};

// For every integer j, the x-extent of (convex P) ∩ {j + lo <= y <= j + hi} (lo <= hi), by
// walking each edge over the strips it crosses: O(vertices + rows), not O(vertices x rows).
// Rows j0.. with xa[j - j0] <= xb[j - j0] where the intersection is non-empty. P may be a
// point or a segment.
struct StripExtents {
  int j0 = 0;
  std::vector<double> xa, xb;
};
void stripExtents(const std::vector<V2>& P, double lo, double hi, StripExtents& out) {
  out.xa.clear();
  out.xb.clear();
  if (P.empty()) return;
  double ymin = kInf, ymax = -kInf;
  for (const V2& p : P) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  out.j0 = static_cast<int>(std::ceil(ymin - hi));
  const int j1 = static_cast<int>(std::floor(ymax - lo));
  if (j1 < out.j0) return;
  out.xa.assign(std::size_t(j1 - out.j0 + 1), kInf);
  out.xb.assign(out.xa.size(), -kInf);
  auto put = [&](int j, double x0, double x1) {
    if (j < out.j0 || j > j1) return;
    const std::size_t i = std::size_t(j - out.j0);
    out.xa[i] = std::min(out.xa[i], std::min(x0, x1));
    out.xb[i] = std::max(out.xb[i], std::max(x0, x1));
  };
  const std::size_t n = P.size();
  for (std::size_t e = 0; e < n; ++e) {
    const V2& p = P[e];
    const V2& q = P[(e + 1) % n];  // n == 1: the point itself
    const double ya = std::min(p.y(), q.y()), yb = std::max(p.y(), q.y());
    const int ja = static_cast<int>(std::ceil(ya - hi)), jb = static_cast<int>(std::floor(yb - lo));
    for (int j = ja; j <= jb; ++j) {
      if (p.y() == q.y()) {
        put(j, p.x(), q.x());
        continue;
      }
      // Parameters where the edge is at the strip's bottom and top, clamped to the edge.
      const double inv = 1.0 / (q.y() - p.y());
      double t0 = (j + lo - p.y()) * inv, t1 = (j + hi - p.y()) * inv;
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::clamp(t0, 0.0, 1.0);
      t1 = std::clamp(t1, 0.0, 1.0);
      if (t0 > t1) continue;
      const double x0 = t0 == 0.0 ? p.x() : t0 == 1.0 ? q.x() : p.x() + t0 * (q.x() - p.x());
      const double x1 = t1 == 0.0 ? p.x() : t1 == 1.0 ? q.x() : p.x() + t1 * (q.x() - p.x());
      put(j, x0, x1);
    }
  }
}

// Cells (i, j) = [i, i+1] x [j, j+1] (raster units) whose closed square meets convex P
// dilated by a square of half-size d: a superset of the cells P dilated by a disc meets.
void rasterConvex(const std::vector<V2>& P, double d, std::vector<Run>& out) {
  thread_local StripExtents se;
  stripExtents(P, -d, 1.0 + d, se);
  for (std::size_t i = 0; i < se.xa.size(); ++i) {
    if (!(se.xa[i] <= se.xb[i])) continue;
    out.push_back({se.j0 + int(i), static_cast<int>(std::ceil(se.xa[i] - d - 1.0)),
                   static_cast<int>(std::floor(se.xb[i] + d))});
  }
}

// Cells whose centre (i + 0.5, j + 0.5) is certainly inside convex P at depth >= e: the square
// of half-size e around it lies in P (its corners do: P is convex), so the disc of radius e
// does. From P's extents on the lines y = j + 0.5 -+ e.
void rasterCentres(const std::vector<V2>& P, double e, std::vector<Run>& out) {
  if (P.size() < 3) return;
  thread_local StripExtents lower, upper;
  stripExtents(P, 0.5 - e, 0.5 - e, lower);
  stripExtents(P, 0.5 + e, 0.5 + e, upper);
  for (std::size_t i = 0; i < lower.xa.size(); ++i) {
    const int j = lower.j0 + int(i);
    const long k = long(j) - upper.j0;
    if (k < 0 || k >= long(upper.xa.size())) continue;
    const double xa = std::max(lower.xa[i], upper.xa[std::size_t(k)]) + e;
    const double xb = std::min(lower.xb[i], upper.xb[std::size_t(k)]) - e;
    if (!(xa <= xb)) continue;
    const int i0 = static_cast<int>(std::ceil(xa - 0.5));
    const int i1 = static_cast<int>(std::floor(xb - 0.5));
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

// Summed-area table over a w x h bit raster: s[v (w + 1) + u] = set cells (< u, < v). Unsigned
// arithmetic modulo 2^bits is exact for any rectangle of fewer than 2^bits cells, so 16-bit
// entries serve whenever every queried rectangle (mask boxes, runs) is smaller than 65,536
// cells: half the memory of 32 bits, and the build writes each entry once.
template <class T>
struct SatT {
  int w = 0, h = 0;
  std::unique_ptr<T[]> s;
  std::size_t stride() const { return std::size_t(w) + 1; }
  T rect(int u0, int u1, int v0, int v1) const {  // inclusive, inside the raster
    const std::size_t W = stride();
    const T* a = s.get() + std::size_t(v0) * W;
    const T* b = s.get() + std::size_t(v1 + 1) * W;
    return static_cast<T>(b[u1 + 1] - a[u1 + 1] - b[u0] + a[u0]);
  }
  bool any(const Mask& m, int bx, int by) const {
    if (m.empty()) return false;
    if (rect(m.xmin + bx, m.xmax + bx, m.ymin + by, m.ymax + by) == 0) return false;
    const std::size_t W = stride();
    const bool oneBand = m.bands.size() == 1;
    for (const Band& band : m.bands) {
      if (!oneBand && rect(band.x0 + bx, band.x1 + bx, band.y0 + by, band.y1 + by) == 0) continue;
      for (std::uint32_t i = band.r0; i < band.r1; ++i) {
        const Run& r = m.runs[i];
        const T* a = s.get() + std::size_t(r.y + by) * W;
        const T* b = a + W;
        const int u0 = r.x0 + bx, u1 = r.x1 + bx + 1;
        if (static_cast<T>(b[u1] - a[u1] - b[u0] + a[u0]) != 0) return true;
      }
    }
    return false;
  }
  void allocate(int w_, int h_) {
    w = w_;
    h = h_;
    s.reset(new T[stride() * (std::size_t(h) + 1)]);  // written once by the sweep
    std::fill(s.get(), s.get() + stride(), T(0));
  }
  // Row v of the raster (bits in `row`, w bytes) -> table row v + 1.
  void addRow(int v, const std::uint8_t* row) {
    const std::size_t W = stride();
    const T* a = s.get() + std::size_t(v) * W;
    T* b = s.get() + std::size_t(v + 1) * W;
    T run = 0;
    b[0] = 0;
    for (int u = 0; u < w; ++u) {
      run = static_cast<T>(run + row[u]);
      b[u + 1] = static_cast<T>(a[u + 1] + run);
    }
  }
  std::size_t bytes() const { return s ? stride() * (std::size_t(h) + 1) * sizeof(T) : 0; }
};

struct Sat {
  bool wide = false;
  SatT<std::uint16_t> narrow;
  SatT<std::uint32_t> full;
  bool any(const Mask& m, int bx, int by) const {
    return wide ? full.any(m, bx, by) : narrow.any(m, bx, by);
  }
  void allocate(int w, int h) { wide ? full.allocate(w, h) : narrow.allocate(w, h); }
  void addRow(int v, const std::uint8_t* row) {
    wide ? full.addRow(v, row) : narrow.addRow(v, row);
  }
  std::size_t bytes() const { return full.bytes() + narrow.bytes(); }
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
  // Cores of the motions: cells whose centre the swept set contains at depth >= kMargin.
  std::vector<Mask> moveCore, turnCore;

  // Build state.
  // Build state: phase 0 rasterises the footprint per heading (maskNext), phase 1 the polygons
  // into runs (piece = next obstacle), phase 2 sweeps the rows (row = next row), 3 = built.
  int phase = 0;
  int row = 0;
  std::size_t piece = 0;
  double buildCpu = 0.0;
  std::vector<Run> tRuns, iRuns;  // polygon cells, sorted by row once complete
  std::size_t tNext = 0, iNext = 0;
  bool wide = false;  // 32-bit tables needed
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

  static unsigned setIfUnknown(unsigned e, unsigned shift, Class c) {
    return ((e >> shift) & 3u) == 3u ? (e & ~(3u << shift)) | (unsigned(c) << shift) : e;
  }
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
    // A Blocked pose blocks the move and the turn out of it (their cores contain its core).
    if (r == Class::Blocked) e = static_cast<std::uint16_t>(setIfUnknown(e, kMoveShift, r));
    if (r == Class::Blocked) e = static_cast<std::uint16_t>(setIfUnknown(e, kTurnShift, r));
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
    e = static_cast<std::uint16_t>((e & ~(3u << kMoveShift)) | (unsigned(r) << kMoveShift));
    // A Free move frees its start pose (the move's mask contains the pose's).
    if (r == Class::Free) e = static_cast<std::uint16_t>(setIfUnknown(e, kPoseShift, r));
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
    else if (exact || satI.any(turnCore[h], bx(x), by(y)))
      r = Class::Blocked;
    else
      r = Class::Uncertain;
    e = static_cast<std::uint16_t>((e & ~(3u << kTurnShift)) | (unsigned(r) << kTurnShift));
    if (r == Class::Free) {  // and a Free turn both end poses
      e = static_cast<std::uint16_t>(setIfUnknown(e, kPoseShift, r));
      std::uint16_t& n = entry(x, y, hs.next(h));
      n = static_cast<std::uint16_t>(setIfUnknown(n, kPoseShift, r));
    }
    return r;
  }

  // Footprint as convex pieces (robot frame [m], CCW; one point for a point robot).
  std::vector<std::vector<V2>> pieces;
  bool pointRobot = false;
  double fpRadius = 0.0;
  int maskNext = 0;  // build phase 0: next heading to rasterise

  void preparePieces(const Polygon& footprint);
  void maskHeading(int h);
  void finishMasks();
  bool step(const std::function<bool()>& terminate);
};

void HeadingCSpace::Impl::preparePieces(const Polygon& footprint) {
  const int H = hs.size();
  poseMask.assign(H, {});
  coreMask.assign(H, {});
  moveMask.assign(H, {});
  turnMask.assign(H, {});
  moveCore.assign(H, {});
  turnCore.assign(H, {});
  pointRobot = footprint.empty();
  fpRadius = footprint.empty() ? 0.0 : footprint.circumscribedRadius();
  if (footprint.empty()) {
    pieces.push_back({V2(0, 0)});
  } else {
    Polygon f = footprint;
    f.normalise();
    for (const Polygon& p : convexDecomposition(f)) pieces.push_back(ccw(p.vertices()));
  }
}

void HeadingCSpace::Impl::maskHeading(int h) {
  const double d = kMargin / s;
  const bool fpEmpty = pointRobot;
  const V2 c0(0.5 * k, 0.5 * k);  // lattice cell centre in raster units, relative to base cell
  auto place = [&](const std::vector<V2>& piece, double yaw, const V2& shift) {
    const double cs = std::cos(yaw), sn = std::sin(yaw);
    std::vector<V2> out;
    out.reserve(piece.size());
    for (const V2& p : piece)
      out.push_back(c0 + shift + V2(cs * p.x() - sn * p.y(), sn * p.x() + cs * p.y()) / s);
    return out;
  };
  {
    const double yaw = hs.yaw(h);
    const V2 step(double(hs.dx(h)) * k, double(hs.dy(h)) * k);
    const double turn = hs.turnAngle(h);
    for (const auto& piece : pieces) {
      const std::vector<V2> at = place(piece, yaw, V2(0, 0));
      rasterConvex(at, d, poseMask[h].runs);
      if (!fpEmpty) rasterCentres(at, d, coreMask[h].runs);
      std::vector<V2> sweep = at;
      for (const V2& p : place(piece, yaw, step)) sweep.push_back(p);
      const std::vector<V2> hull = hullOf(sweep);
      rasterConvex(hull, d, moveMask[h].runs);
      if (!fpEmpty) rasterCentres(hull, d, moveCore[h].runs);
      // Turn: hulls of consecutive rotated copies; the arcs bulge past their chords by at most
      // rho (1 - cos(delta / 2)). motionInCollision's conservative advancement may give up
      // (report a collision) when the sweep grazes an obstacle closer than about
      // R * turn / kMaxAdvanceSteps: keep twice that clear as well.
      double rho = 0.0;
      for (const V2& p : piece) rho = std::max(rho, p.norm());
      int m = 1;
      while (m < 64 && rho * (1.0 - std::cos(turn / m / 2.0)) > 0.25 * s) ++m;
      const double delta = turn / m;
      const double graze = 2.0 * fpRadius * turn / CollisionWorld::kMaxAdvanceSteps;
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
    if (fpEmpty && k % 2 == 1) {
      // The point itself is the centre of raster cell (k / 2, k / 2): if that centre is an
      // obstacle point, the robot is in it.
      coreMask[h].runs.push_back({k / 2, k / 2, k / 2});
      moveCore[h].runs.push_back({k / 2, k / 2, k / 2});
      moveCore[h].runs.push_back(
          {k / 2 + k * hs.dy(h), k / 2 + k * hs.dx(h), k / 2 + k * hs.dx(h)});
      turnCore[h].runs.push_back({k / 2, k / 2, k / 2});
    }

    poseMask[h].finish();
    coreMask[h].finish();
    moveMask[h].finish();
    turnMask[h].finish();
    moveCore[h].finish();
  }
}

void HeadingCSpace::Impl::finishMasks() {
  const int H = hs.size();
  // A turn passes through both end poses: their cores are certainly in its swept set.
  for (int h = 0; h < H; ++h) {
    for (const Run& r : coreMask[h].runs) turnCore[h].runs.push_back(r);
    for (const Run& r : coreMask[hs.next(h)].runs) turnCore[h].runs.push_back(r);
    turnCore[h].finish();
  }
  // The raster pad was bounded from the footprint's radius; the masks must lie within it.
  int ext = 0;
  wide = rw >= 65535;
  for (const auto* set : {&poseMask, &coreMask, &moveMask, &turnMask, &moveCore, &turnCore})
    for (const Mask& mk : *set) {
      if (mk.empty()) continue;
      ext = std::max({ext, -mk.xmin, -mk.ymin, mk.xmax - k + 1, mk.ymax - k + 1});
      // 16-bit tables unless a queried rectangle could hold 2^16 cells.
      if (double(mk.xmax - mk.xmin + 1) * (mk.ymax - mk.ymin + 1) >= 65535.0) wide = true;
    }
  if (ext >= pad)
    throw std::logic_error("HeadingCSpace: footprint mask beyond the raster pad (" +
                           std::to_string(ext) + " >= " + std::to_string(pad) + ")");
}

bool HeadingCSpace::Impl::step(const std::function<bool()>& terminate) {
  auto stop = [&]() { return terminate && terminate(); };
  if (phase == 0) {  // footprint masks, heading by heading
    for (; maskNext < hs.size(); ++maskNext) {
      if (stop()) return false;
      maskHeading(maskNext);
    }
    finishMasks();
    phase = 1;
    piece = 0;
  }
  if (phase == 1) {  // polygons -> runs of T and I cells, obstacle by obstacle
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
        for (int which = 0; which < 2; ++which) {
          runs.clear();
          if (which == 0)
            rasterConvex(v, d, runs);
          else
            rasterCentres(v, d, runs);
          for (const Run& r : runs) {
            if (r.y < 0 || r.y >= rh) continue;
            const int x0 = std::max(0, r.x0), x1 = std::min(rw - 1, r.x1);
            if (x0 <= x1) (which == 0 ? tRuns : iRuns).push_back({r.y, x0, x1});
          }
        }
      }
    }
    for (auto* runsOf : {&tRuns, &iRuns})
      std::sort(runsOf->begin(), runsOf->end(),
                [](const Run& a, const Run& b) { return a.y < b.y; });
    satT.wide = satI.wide = wide;
    satT.allocate(rw, rh);
    satI.allocate(rw, rh);
    phase = 2;
    row = 0;
    tNext = iNext = 0;
  }
  if (phase == 2) {  // row sweep: grid + polygon runs -> summed-area tables
    std::vector<std::uint8_t> rowT(rw), rowI(rw);
    // Grid geometry per raster column: the grid columns its square overlaps with positive area
    // (up to kEps grid cells; a blocked cell's points all lie in, or within kEps gr << kMargin
    // of, the squares overlapping it, and the footprint masks are dilated by kMargin), its
    // centre's grid column and whether the centre is kMargin deep in it.
    constexpr double kEps = 1e-9;
    const OccupancyGrid* g = grid ? &*grid : nullptr;
    const double gr = g ? g->resolution() : 1.0;
    const double gox = g ? g->origin().x() : 0.0, goy = g ? g->origin().y() : 0.0;
    const std::uint8_t outside = g && g->unknownIsOccupied() ? 1 : 0;
    const std::uint8_t lut[3] = {0, 1, outside};
    std::vector<int> ga, gb, gc;
    std::vector<std::uint8_t> deepX;
    int gmin = 0, span = 0;
    bool narrowCols = true;
    if (g) {
      ga.resize(rw);
      gb.resize(rw);
      gc.resize(rw);
      deepX.resize(rw);
      int gmax = std::numeric_limits<int>::min();
      gmin = std::numeric_limits<int>::max();
      for (int u = 0; u < rw; ++u) {
        const double cx = (rorigin.x() + (u + 0.5) * s - gox) / gr;
        gc[u] = static_cast<int>(std::floor(cx));
        if (exact) {  // aligned: raster column u is grid column gc[u]
          ga[u] = gb[u] = gc[u];
        } else {
          ga[u] = static_cast<int>(std::floor((rorigin.x() + u * s - gox) / gr + kEps));
          gb[u] = static_cast<int>(std::ceil((rorigin.x() + (u + 1) * s - gox) / gr - kEps)) - 1;
        }
        const double fx = cx - gc[u];
        deepX[u] = exact || (fx * gr >= kMargin && (1.0 - fx) * gr >= kMargin);
        gmin = std::min({gmin, ga[u], gc[u]});
        gmax = std::max({gmax, gb[u], gc[u]});
      }
      span = gmax - gmin + 1;
      for (int u = 0; u < rw; ++u) narrowCols = narrowCols && gb[u] - ga[u] < 4;
    }
    // Grid rows converted to blocked bytes over columns gmin.., each once (rows come in order).
    const int ringSize = g ? static_cast<int>(std::ceil(s / gr)) + 4 : 0;
    std::vector<std::vector<std::uint8_t>> ring(ringSize, std::vector<std::uint8_t>(span));
    std::vector<int> ringRow(ringSize, std::numeric_limits<int>::min());
    std::vector<std::uint8_t> outsideRow(span, outside);
    auto gridRow = [&](int gy) -> const std::uint8_t* {
      if (gy < 0 || gy >= g->height()) return outsideRow.data();
      const int slot = gy % ringSize;
      std::vector<std::uint8_t>& r = ring[slot];
      if (ringRow[slot] != gy) {
        const std::uint8_t* data = g->data().data() + g->index(0, gy);
        std::uint8_t* out = r.data();
        const int gw = g->width();
        const int in0 = std::clamp(-gmin, 0, span), in1 = std::clamp(gw - gmin, in0, span);
        const std::uint8_t l0 = lut[0], l1 = lut[1], l2 = lut[2];
        std::fill(out, out + in0, outside);
        const std::uint8_t* src = data + (gmin + in0);
        for (int i = in0; i < in1; ++i, ++src) {
          const std::uint8_t c = *src;
          out[i] = c == 0 ? l0 : c == 1 ? l1 : l2;
        }
        std::fill(out + in1, out + span, outside);
        ringRow[slot] = gy;
      }
      return r.data();
    };
    std::vector<std::uint8_t> rowOr(span);
    std::vector<int> prefix(span + 1);
    int polled = 0;
    for (; row < rh; ++row) {
      if ((++polled & 15) == 0 && stop()) return false;
      const int v = row;
      std::fill(rowT.begin(), rowT.end(), 0);
      std::fill(rowI.begin(), rowI.end(), 0);
      if (g) {
        const double cy = (rorigin.y() + (v + 0.5) * s - goy) / gr;
        const int gcy = static_cast<int>(std::floor(cy));
        int gya = gcy, gyb = gcy;
        if (!exact) {
          gya = static_cast<int>(std::floor((rorigin.y() + v * s - goy) / gr + kEps));
          gyb = static_cast<int>(std::ceil((rorigin.y() + (v + 1) * s - goy) / gr - kEps)) - 1;
        }
        std::fill(rowOr.begin(), rowOr.end(), 0);
        for (int gy = gya; gy <= gyb; ++gy) {
          const std::uint8_t* src = gridRow(gy);
          for (int i = 0; i < span; ++i) rowOr[i] |= src[i];
        }
        if (narrowCols) {  // each raster column meets a few grid columns: OR them directly
          const std::uint8_t* o = rowOr.data() - gmin;
          for (int u = 0; u < rw; ++u) {
            std::uint8_t t = 0;
            for (int gx = ga[u]; gx <= gb[u]; ++gx) t |= o[gx];
            rowT[u] = t;
          }
        } else {
          prefix[0] = 0;
          for (int i = 0; i < span; ++i) prefix[i + 1] = prefix[i] + rowOr[i];
          for (int u = 0; u < rw; ++u)
            rowT[u] = (prefix[gb[u] - gmin + 1] - prefix[ga[u] - gmin]) > 0;
        }
        const double fy = cy - gcy;
        if (exact || (fy * gr >= kMargin && (1.0 - fy) * gr >= kMargin)) {
          const std::uint8_t* c = gridRow(gcy);
          for (int u = 0; u < rw; ++u) rowI[u] = deepX[u] & c[gc[u] - gmin];
        }
      }
      for (; tNext < tRuns.size() && tRuns[tNext].y == v; ++tNext)
        std::fill(rowT.begin() + tRuns[tNext].x0, rowT.begin() + tRuns[tNext].x1 + 1, 1);
      for (; iNext < iRuns.size() && iRuns[iNext].y == v; ++iNext)
        std::fill(rowI.begin() + iRuns[iNext].x0, rowI.begin() + iRuns[iNext].x1 + 1, 1);
      satT.addRow(v, rowT.data());
      satI.addRow(v, rowI.data());
    }
    std::vector<Run>().swap(tRuns);
    std::vector<Run>().swap(iRuns);
    // The scene copies served the raster only.
    std::vector<Polygon>().swap(obstacles);
    grid.reset();
    phase = 3;
  }
  return true;
}

HeadingCSpace::HeadingCSpace(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                             const Lattice& lattice, int headings, std::size_t maxBytes)
    : HeadingCSpace(scene, std::move(world), lattice, headings, [maxBytes] {
        Options o;
        o.maxBytes = maxBytes;
        return o;
      }()) {}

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
  if (m.exact) {
    m.k = 1;
  } else if (options.rasterSubdivision > 0) {
    m.k = options.rasterSubdivision;
  } else {
    // Automatic: the finest raster (up to 4 per lattice cell, cells >= 2 cm) whose padded size
    // stays within autoRasterCells, so build() stays a few ms. Finer rasters halve the uncertain
    // band per doubling (fewer exact checks, each 20-70 us) at a few tens of ns per lookup.
    const double reach = m.world->circumscribedRadius() + 5.0 * r;
    m.k = 1;
    for (int k = 4; k >= 2; --k) {
      const double padEst = std::ceil(reach * k / r) + 2.0;
      const double cells =
          (double(lattice.width) * k + 2.0 * padEst) * (double(lattice.height) * k + 2.0 * padEst);
      const double budget = options.autoRasterCells > 0 ? double(options.autoRasterCells)
                            : m.grid                    ? double(1u << 20)
                                                        : double(6u << 20);
      if (r / k >= 0.02 && cells <= budget) {
        m.k = k;
        break;
      }
    }
  }
  m.preparePieces(fp);
  const bool autoK = !m.exact && options.rasterSubdivision == 0;
  double maxStep = 0.0;
  for (int h = 0; h < m.hs.size(); ++h) maxStep = std::max(maxStep, m.hs.length(h));
  m.tilesW = (lattice.width + kTile - 1) / kTile;
  m.tilesH = (lattice.height + kTile - 1) / kTile;
  double rwD = 0.0, rhD = 0.0, total = 0.0;
  for (;; --m.k) {
    m.s = r / m.k;
    // Every mask lies within R + the longest step (+ the turn bulge, <= 1/4 cell, and the
    // rasterisation's one cell) of the lattice cell's centre.
    m.pad = static_cast<int>(std::ceil(0.5 * m.k + (m.fpRadius + maxStep * r) / m.s + 2.0)) + 1;
    rwD = double(lattice.width) * m.k + 2.0 * m.pad;
    rhD = double(lattice.height) * m.k + 2.0 * m.pad;
    // Worst case: both summed-area tables, the chunk directory and every chunk. 16-bit tables
    // unless a mask box could hold 2^16 cells (decided from the masks in build(); here the
    // bound from the pad).
    const double box = 2.0 * m.pad + m.k;
    const bool wideBound = rwD >= 65535.0 || box * box >= 65535.0;
    const double layers = (rwD + 1.0) * (rhD + 1.0) * (wideBound ? 8.0 : 4.0);
    const double dir = double(m.tilesW) * m.tilesH * (sizeof(void*) + 4.0);
    const double cache = double(m.tilesW) * m.tilesH * double(m.chunkBytes());
    total = layers + dir + cache;
    const bool fits = rwD * rhD < 4.0e9 && total <= double(m.maxBytes);
    if (fits || !autoK || m.k == 1) break;  // the automatic choice gives way to maxBytes
  }
  if (rwD * rhD >= 4.0e9 || total > double(m.maxBytes))
    throw InvalidArgument("HeadingCSpace: a " + std::to_string(lattice.width) + " x " +
                          std::to_string(lattice.height) + " lattice with " +
                          std::to_string(headings) + " headings needs up to " +
                          std::to_string(static_cast<long long>(total / 1048576.0)) +
                          " MiB (raster " + std::to_string(static_cast<long long>(rwD)) + " x " +
                          std::to_string(static_cast<long long>(rhD)) +
                          "), more than maxBytes = " + std::to_string(m.maxBytes) +
                          " bytes; use a coarser lattice or raise maxBytes");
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
  if (m.phase == 3) return true;
  const double t0 = cpuNow();
  const bool done = m.step(terminate);
  m.buildCpu += cpuNow() - t0;
  return done;
}

bool HeadingCSpace::built() const { return impl_->phase == 3; }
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
  requireBuilt(m.phase == 3);
  if (!m.lat.inside(x, y)) return Class::Blocked;
  return m.poseLayer(x, y, h);
}

HeadingCSpace::Class HeadingCSpace::moveClass(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
  return m.moveLayer(x, y, h);
}

HeadingCSpace::Class HeadingCSpace::turnClass(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
  return m.turnLayer(x, y, h);
}

bool HeadingCSpace::poseFree(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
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
  requireBuilt(m.phase == 3);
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
  requireBuilt(m.phase == 3);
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
  std::size_t b = m.satT.bytes() + m.satI.bytes();
  b += (m.tRuns.capacity() + m.iRuns.capacity()) * sizeof(Run);
  b += m.chunks.size() * sizeof(void*) + m.chunkGen.size() * sizeof(std::uint32_t);
  b += m.chunkCount * m.chunkBytes();
  for (const auto* set : {&m.poseMask, &m.coreMask, &m.moveMask, &m.turnMask})
    for (const auto& mk : *set) b += mk.runs.capacity() * sizeof(Run);
  return b;
}

}  // namespace wmrnav
