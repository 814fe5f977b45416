// Step 1 of the smoother: split a path at its cusps (changes of the direction of travel,
// geometry/Path.h) into stretches driven in one gear, each smoothed on its own; the robot stops
// at a cusp (and turns on the spot there if the input does).
#pragma once

#include <cstddef>
#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

struct GearStretch {
  std::size_t lo = 0, hi = 0;  ///< indices into the path, inclusive
  int gear = 1;                ///< kForward / kBackward, or kTurnOnSpot between stretches
};

/// Stretches covering the path in order (consecutive ones share their end pose). A turn on the
/// spot at the very start or end larger than `endTurnThreshold` [rad] is its own stretch
/// (BSplineSmootherOptions::endTurnThreshold says why). A path without cusps is one stretch.
std::vector<GearStretch> splitAtCusps(const std::vector<Pose2>& path, double endTurnThreshold);

}  // namespace wmrnav
