// HeadingCSpace's build job: footprint masks per heading, polygon runs, the row sweep into the
// summed-area tables (resumable under a termination callback).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "HeadingCSpaceImpl.h"
#include "wmrnav/collision/ConvexDecomposition.h"

namespace wmrnav {

using namespace cspace_detail;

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
    if (!gridExact) grid.reset();  // the exact grid classifier reads the grid's cells
    phase = 3;
  }
  return true;
}

}  // namespace wmrnav
