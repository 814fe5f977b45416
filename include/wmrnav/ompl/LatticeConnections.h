// Start and goal connections of wmrnav::AStar: the straight drives between a continuous start /
// goal pose and lattice cell centres, for both lattices (one builder; the cell lattice uses the
// 3 x 3 cells forward only, the heading lattice also the heading line and backward drives).
//
// Start side: turn at the start to the drive yaw, drive to the cell centre. Goal side: drive from
// the cell centre to the goal position at the drive yaw, then turn to the goal's yaw. Forward:
// the drive yaw points along the direction of travel; backward: against it. The caller checks
// the motions (eagerly or lazily) and adds the turns to lattice headings.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "wmrnav/grid/Lattice.h"
#include "wmrnav/planning/CellLatticeSearch.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

struct LatticeConnection {
  GridCell cell;
  double yaw = 0.0;       ///< the drive's yaw (the pose's own yaw when it is at the centre)
  bool backward = false;  ///< driven backward
  double distance = 0.0;  ///< between the pose and the cell centre [m]
};

class LatticeConnections {
 public:
  enum class Side { Start, Goal };
  /// `usable(x, y)`: a candidate cell (inside, not certainly blocked).
  LatticeConnections(const Lattice& lattice, std::function<bool(int, int)> usable)
      : lattice_(lattice), usable_(std::move(usable)) {}

  /// The 3 x 3 cells around p and, with lineReach > 0, the cells whose centres lie within one
  /// cell of p's heading line up to lineReach [m] ahead and behind (second = on the line), each
  /// once, usable only.
  void cells(const Pose2& p, double lineReach, std::vector<std::pair<GridCell, bool>>& out) const;

  /// The connections of p: per cell, forward and (reverse) backward around p; along the heading
  /// line the smaller turn only. `yaws` = false (a 2-D space: no heading): forward only, yaw 0.
  std::vector<LatticeConnection> connections(const Pose2& p, Side side, bool reverse,
                                             double lineReach, bool yaws = true) const;

 private:
  const Lattice& lattice_;
  std::function<bool(int, int)> usable_;
};

}  // namespace wmrnav
