// Internal to src/grid: HeadingCSpace's implementation state (layers, masks, lazy caches) shared by
// its build (HeadingCSpaceBuild.cpp), its queries (HeadingCSpace.cpp) and the exact grid
// classifier (HeadingCSpaceGrid.cpp). Not installed.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "CSpaceRaster.h"
#include "wmrnav/grid/HeadingCSpace.h"

namespace wmrnav {
namespace cspace_detail {

// Per-(cell, heading) entry: layer classes (2 bits each, 3 = not yet computed) and cached exact
// verdicts (known / ok bits).
constexpr std::uint16_t kPoseShift = 0, kMoveShift = 2, kTurnShift = 4;
constexpr std::uint16_t kLayerBits = 0x3F;  // all three classes "not computed"
constexpr std::uint16_t kPoseKnown = 1u << 6, kPoseOk = 1u << 7;
constexpr std::uint16_t kMoveKnown = 1u << 8, kMoveOk = 1u << 9;
constexpr std::uint16_t kTurnKnown = 1u << 10, kTurnOk = 1u << 11;
constexpr int kTile = 8;  // chunks are 8 x 8 cells x all headings

}  // namespace cspace_detail

// Internal header of src/grid only: the helpers are used unqualified by the Impl and its sources.
using namespace cspace_detail;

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

  // Exact grid classifier (scenes whose only obstacles are an occupancy grid): an Uncertain
  // layer verdict is decided against the grid's cells themselves before FCL is asked
  // (HeadingCSpaceGrid.cpp). -1 = free, +1 = collides, 0 = undecided (FCL decides).
  bool gridExact = false;
  std::uint64_t gridDecided = 0;
  bool gridMeets(const std::vector<V2>& worldPolygon, double dilation) const;
  int gridPose(int x, int y, int h) const;
  int gridMove(int x, int y, int h) const;
  int gridTurn(int x, int y, int h) const;

  void preparePieces(const Polygon& footprint);
  void maskHeading(int h);
  void finishMasks();
  bool step(const std::function<bool()>& terminate);
};

}  // namespace wmrnav
