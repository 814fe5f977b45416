// Configuration-space classification of a lattice for a footprint robot, built once per scene
// and lattice, plus lazily cached exact checks for the cells in between (the A* fast path).
//
// Each cell centre c is classified from two Euclidean distance transforms of the obstacles
// rasterised on the lattice (padded beyond it, so obstacles past the edge count):
//   Free      lower bound of dist(c, obstacles) > R_circ + res * sqrt(2): the footprint at ANY
//             heading anywhere within half a diagonal step of c is collision-free, so every
//             rotation at c and every half-move out of c is free. Lower bound = distance to the
//             nearest cell whose square may touch an obstacle, minus half a cell diagonal.
//   Blocked   c inside an obstacle, or an upper bound of dist(c, obstacles) < R_in (the
//             inscribed disc then overlaps the obstacle at any heading). Upper bound = distance
//             to the nearest cell centre that lies inside an obstacle.
//   Uncertain everything else: moveFree / rotationFree run CollisionWorld::motionInCollision
//             for the real footprint, heading along the move, once per (cell, direction) and
//             per (cell, 45 degree sector), and cache the answer (4 bytes per cell).
// For a point robot on an occupancy grid aligned with the lattice (MovingAI maps), the
// classification is exact (no Uncertain cells): Blocked = the grid's blocked cells.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/grid/Lattice.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

class ConfigurationGrid {
 public:
  enum class CellClass : std::uint8_t { Free = 0, Blocked = 1, Uncertain = 2 };

  /// Thrown by the constructor when `terminate` returned true (the build is abandoned).
  struct Cancelled : Error {
    Cancelled() : Error("ConfigurationGrid: build cancelled by the termination condition") {}
  };
  /// Throws InvalidArgument for an empty lattice or a null world. The build (O(map)) polls
  /// `terminate` once per raster row / distance-transform line and throws Cancelled.
  ConfigurationGrid(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                    const Lattice& lattice, const std::function<bool()>& terminate = {});

  const Lattice& lattice() const { return lattice_; }
  const CollisionWorld& world() const { return *world_; }
  CellClass cellClass(int x, int y) const {
    return static_cast<CellClass>(cls_[lattice_.index(x, y)]);
  }
  /// Row-major bitmap, 1 = Blocked (the CellLatticeSearch map).
  const std::vector<std::uint8_t>& blockedBitmap() const { return blocked_; }
  /// True when Free/Blocked is exact for every cell and move (no Uncertain cell).
  bool exact() const { return uncertain_ == 0; }
  std::size_t count(CellClass c) const;

  /// Pose at cell centre with the heading of lattice direction d (griddir, d * pi/4).
  Pose2 pose(int x, int y, int dir) const;
  /// Footprint heading along direction d swept from centre (x, y) to the neighbour's centre
  /// (both ends included) is collision-free. Both cells must be inside the lattice.
  bool moveFree(int x, int y, int dir);
  /// Rotation in place at centre (x, y) from heading fromDir to toDir, the shorter way (CCW
  /// for a half turn, as Pose2 interpolate) is collision-free.
  bool rotationFree(int x, int y, int fromDir, int toDir);
  /// Forgets the cached exact verdicts (the classification stays): the planner's clear().
  void clearCaches();
  /// Padded raster ceiling [cells] (the lattice plus the footprint's reach on every side);
  /// beyond it no cell is classified Free (every non-Blocked cell gets exact checks).
  static constexpr std::size_t kMaxPaddedCells = std::size_t(1) << 26;
  /// Exact collision queries run so far by moveFree/rotationFree.
  std::uint64_t collisionChecks() const { return checks_; }

 private:
  bool sectorFree(std::size_t i, int x, int y, int k);

  Lattice lattice_;
  std::shared_ptr<const CollisionWorld> world_;
  std::vector<std::uint8_t> cls_, blocked_;
  // Per cell: move known / move free (bit d), sector known / sector free (bit k = k..k+1).
  std::vector<std::uint8_t> moveKnown_, moveOk_, rotKnown_, rotOk_;
  std::size_t uncertain_ = 0;
  std::uint64_t checks_ = 0;
};

}  // namespace wmrnav
