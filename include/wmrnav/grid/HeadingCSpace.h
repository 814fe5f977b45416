// Per-heading configuration space of a lattice for a footprint robot: for every cell centre and
// each of H lattice headings (HeadingSet: 8, 16 or 32), whether the footprint at that pose is
// certainly free, certainly blocked or uncertain, decided from map-derived layers (obstacle
// rasters as summed-area tables, the footprint rasterised per heading), so that almost every node
// and edge test of a lattice search is a table lookup. Only uncertain poses and motions get the
// exact CollisionWorld check (FCL), lazily, and its verdict is cached.
//
// Contract (what the searches rely on):
//  * Sound: poseFree / moveFree / turnFree never return true where the exact checker
//    (CollisionWorld::inCollision / motionInCollision) finds a collision. Blocked is only
//    returned where the exact checker collides (so it never hides a path the exact checker allows).
//  * Lazy: construction is cheap and bounded; work proportional to the map (rasters, tables)
//    happens in build(), which polls `terminate` and can be resumed; per-cell layers
//    are filled on first touch, so a search pays only where it goes.
//  * Two kinds of state: map-derived layers (valid for every query on this scene and lattice) and
//    cached exact verdicts. clearCaches() forgets the verdicts (the OMPL planner's clear() calls
//    it); layers go only with the object.
//
// Poses: cell (x, y) centre (Lattice::centre) at yaw(h). Moves: from the centre of (x, y) to the
// centre of (x + dx(h), y + dy(h)) with the footprint at yaw(h) all along (a backward move of
// heading h from (x, y) is the same swept set as moveFree(x - dx(h), y - dy(h), h)). Turns: in
// place at the centre of (x, y), from yaw(h) counter-clockwise to yaw(next(h)). A point robot on an
// occupancy grid aligned with the lattice is classified exactly (no uncertain pose).
//
// Why rasters and summed-area tables rather than a distance transform: every test is "does this
// footprint-derived cell set meet a map-derived cell set", exact for the raster (no radius
// bounds), so a long car is certain-free right up to the raster cell next to an obstacle at any
// heading. The layers, the classes and the caches in detail: docs/bench/cspace.md, "Design".
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/grid/HeadingSet.h"
#include "wmrnav/grid/Lattice.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

class HeadingCSpace {
 public:
  enum class Class : std::uint8_t { Free = 0, Blocked = 1, Uncertain = 2 };

  struct Options {
    /// Ceiling for everything this object may allocate (layers and a fully touched cache),
    /// checked in the constructor; the automatic subdivision is lowered to fit it.
    std::size_t maxBytes = std::size_t(8) << 30;
    /// Raster cells per lattice cell and axis, 1..16 (0 = automatic: the largest k <= 4 with
    /// raster cells >= 2 cm and at most autoRasterCells padded raster cells). Finer rasters
    /// narrow the uncertain band around obstacles (fewer exact checks) for k^2 the layer memory
    /// and build time and ~k times the cost of computing a class. Ignored (1) in the exact
    /// point-robot case.
    int rasterSubdivision = 0;
    /// Raster size limit of the automatic subdivision (about 4 bytes and, measured, 5-10 ns of
    /// build() per cell). 0 = 6 Mi cells for polygon-only scenes, 1 Mi with an occupancy grid:
    /// exact checks against polygons cost 20-80 us (Bench-MR, docs/bench/cspace.md), so a finer
    /// raster pays for itself there; against grids with small robots 5-9 us, so it does not.
    std::size_t autoRasterCells = 0;
  };

  /// Cheap: stores the scene (copies its obstacles and grid), world and lattice, decomposes the
  /// footprint and checks the memory bound; all rasterising happens in build(). Throws
  /// InvalidArgument for an empty lattice, a null world, headings not 8/16/32, or a lattice whose
  /// tables would exceed `maxBytes`. The scene must be the one `world` was built from (its
  /// obstacles and grid are rasterised).
  HeadingCSpace(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                const Lattice& lattice, int headings, std::size_t maxBytes = std::size_t(8) << 30);
  HeadingCSpace(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                const Lattice& lattice, int headings, const Options& options);
  ~HeadingCSpace();
  HeadingCSpace(HeadingCSpace&&) noexcept;
  HeadingCSpace& operator=(HeadingCSpace&&) noexcept;

  /// Builds the footprint masks per heading, then the map-derived layers. Polls `terminate` (if
  /// set) often enough to return within a few ms of it turning true; returns false then (call again
  /// to resume). True once built. Every query below requires built().
  bool build(const std::function<bool()>& terminate = {});
  bool built() const;
  /// CPU seconds spent in build() so far.
  double buildSeconds() const;

  const Lattice& lattice() const;
  const HeadingSet& headings() const;
  const CollisionWorld& world() const;

  /// The layers' verdict for the pose (no exact check). Cells outside the lattice: Blocked (not
  /// part of the space; the exact checker is not asked).
  Class poseClass(int x, int y, int h);
  /// The layers' verdict for the move / turn of moveFree / turnFree (no exact check). A move
  /// leaving the lattice: Blocked (as above).
  Class moveClass(int x, int y, int h);
  Class turnClass(int x, int y, int h);
  /// Exact verdicts: layers first, then (grid-only scenes) the exact grid classifier, then
  /// CollisionWorld only where both are undecided; cached.
  /// Cells outside the lattice are not free.
  bool poseFree(int x, int y, int h);
  bool moveFree(int x, int y, int h);
  bool turnFree(int x, int y, int h);

  /// The footprint translated from a to b at a.yaw (a.yaw == b.yaw) meets no T raster cell:
  /// certainly free (as moveClass's Free, margin 1 um). False = undecided (or leaving the
  /// raster). No exact check; O(rows of the swept hulls). Requires built().
  bool translationLayersFree(const Pose2& a, const Pose2& b) const;
  /// Row-major lattice bitmap (width x height): 1 where the cell's closed square may touch an
  /// obstacle (it holds a T raster cell), so every obstacle point inside the lattice lies in a
  /// marked cell's square: the raster for a conservative DistanceField (any-angle line of
  /// sight). O(cells), one summed-area lookup each. Requires built().
  std::vector<std::uint8_t> obstacleBitmap() const;
  /// The obstacle raster itself (width x height raster cells of cell [m], row-major, the lattice
  /// plus its pad: 1 where the raster cell's square may touch an obstacle). Lattice cell (x, y)'s
  /// centre lies at raster-centre coordinates (offset + k x, offset + k y), k =
  /// rasterSubdivision(): the input of DistanceField::buildSampled (a k times tighter bound than
  /// obstacleBitmap() gives). O(raster cells). Requires built().
  std::vector<std::uint8_t> obstacleRaster(int& width, int& height, double& cell,
                                           double& offset) const;

  /// Forgets the cached exact verdicts (not the layers).
  void clearCaches();
  /// Exact CollisionWorld queries run since construction or the last clearCaches().
  std::uint64_t exactChecks() const;
  /// Uncertain verdicts decided by the exact grid classifier instead (grid-only scenes: the
  /// shape against the grid's own cells, dilated / eroded by 1 um; no FCL), since construction or
  /// the last clearCaches().
  std::uint64_t gridDecisions() const;
  /// Whether the exact grid classifier is in use (the scene's only obstacles are a grid).
  bool gridClassifier() const;
  /// Bytes held (layers + caches).
  std::size_t memoryBytes() const;
  /// Raster cells per lattice cell and axis in use.
  int rasterSubdivision() const;
  /// Point robot on an aligned grid: the layers are exact, no exact check ever runs.
  bool exact() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmrnav
