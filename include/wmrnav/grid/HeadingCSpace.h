// Per-heading configuration space of a lattice for a footprint robot: for every cell centre and
// each of H lattice headings (HeadingSet: 8, 16 or 32), whether the footprint at that pose is
// certainly free, certainly blocked or uncertain, decided from map-derived layers (obstacle
// raster, distance transform, the footprint rotated per heading), so that almost every node and
// edge test of a lattice search is a table lookup. Only uncertain poses and motions get the exact
// CollisionWorld check (FCL), lazily, and its verdict is cached.
//
// Contract (what the searches rely on):
//  * Sound: poseFree / moveFree / turnFree never return true where the exact checker
//    (CollisionWorld::inCollision / motionInCollision) finds a collision. Blocked is only
//    returned where the exact checker collides (so it never hides a path the exact checker allows).
//  * Lazy: construction is cheap and bounded; work proportional to the map (raster, distance
//    transform) happens in build(), which polls `terminate` and can be resumed; per-cell layers
//    are filled on first touch, so a search pays only where it goes.
//  * Two kinds of state: map-derived layers (valid for every query on this scene and lattice) and
//    cached exact verdicts. clearCaches() forgets the verdicts (the OMPL planner's clear() calls
//    it); layers go only with the object.
//
// Poses: cell (x, y) centre (Lattice::centre) at yaw(h). Moves: from the centre of (x, y) to the
// centre of (x + dx(h), y + dy(h)) with the footprint at yaw(h) all along (a backward move of
// heading h from (x, y) is the same swept set as moveFree(x - dx(h), y - dy(h), h)). Turns: in place
// at the centre of (x, y), from yaw(h) counter-clockwise to yaw(next(h)).
// A point robot on an occupancy grid aligned with the lattice is classified exactly (no
// uncertain pose).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/grid/HeadingSet.h"
#include "wmrnav/grid/Lattice.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

class HeadingCSpace {
 public:
  enum class Class : std::uint8_t { Free = 0, Blocked = 1, Uncertain = 2 };

  /// Cheap: stores the scene, world and lattice. Throws InvalidArgument for an empty lattice, a
  /// null world, headings not 8/16/32, or a lattice whose tables would exceed `maxBytes`.
  HeadingCSpace(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                const Lattice& lattice, int headings, std::size_t maxBytes = std::size_t(8) << 30);
  ~HeadingCSpace();
  HeadingCSpace(HeadingCSpace&&) noexcept;
  HeadingCSpace& operator=(HeadingCSpace&&) noexcept;

  /// Builds the map-derived layers. Polls `terminate` (if set) often enough to return within a
  /// few ms of it turning true; returns false then (call again to resume). True once built.
  /// Every query below requires built().
  bool build(const std::function<bool()>& terminate = {});
  bool built() const;
  /// CPU seconds spent in build() so far.
  double buildSeconds() const;

  const Lattice& lattice() const;
  const HeadingSet& headings() const;
  const CollisionWorld& world() const;

  /// The layers' verdict for the pose (no exact check).
  Class poseClass(int x, int y, int h);
  /// Exact verdicts: layers first, CollisionWorld only where they are uncertain; cached.
  /// Cells outside the lattice are not free.
  bool poseFree(int x, int y, int h);
  bool moveFree(int x, int y, int h);
  bool turnFree(int x, int y, int h);

  /// Forgets the cached exact verdicts (not the layers).
  void clearCaches();
  /// Exact CollisionWorld queries run since construction or the last clearCaches().
  std::uint64_t exactChecks() const;
  /// Bytes held (layers + caches).
  std::size_t memoryBytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmrnav
