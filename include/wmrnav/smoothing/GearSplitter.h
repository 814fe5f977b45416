// Step 1 of the smoother: split a path at its cusps (changes of the direction of travel,
// geometry/Path.h) into stretches driven in one gear, each smoothed on its own; the robot stops
// at a cusp (and turns on the spot there if the input does).
#pragma once

#include <cstddef>
#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class CollisionWorld;

struct GearStretch {
  std::size_t lo = 0, hi = 0;  ///< indices into the path, inclusive
  int gear = 1;                ///< kForward / kBackward, or kTurnOnSpot between stretches
};

/// Stretches covering the path in order (consecutive ones share their end pose). A turn on the
/// spot at the very start or end larger than `endTurnThreshold` [rad] is its own stretch
/// (BSplineSmootherOptions::endTurnThreshold says why). A path without cusps is one stretch.
std::vector<GearStretch> splitAtCusps(const std::vector<Pose2>& path, double endTurnThreshold);

/// Step 0: false cusps. A backward run between two forward ones that the input enters and
/// leaves by turning on the spot while its positions go on without a cusp (the direction of
/// motion turns by less than 90 deg at both joints) is a lattice artefact, not a manoeuvre: a
/// heading lattice with free turns on the spot may turn round, reverse one move and turn round
/// again where driving that move forwards is the same motion in the plane (seen with the
/// clearance cost on maps/default.yaml: five such U-turn pairs, 134.7 s of tracking instead
/// of 73 s). Such a run is driven forwards instead (yaw + pi, the joints' turns on the spot
/// replaced by the direct turn), provided every changed motion passes
/// world.motionInCollision and every changed pose world.isValid; otherwise the run stays as
/// it is. Runs at the very start or end (the start / goal yaw asks for them) and real cusps
/// are never changed. Returns how many runs were changed; `path` is rewritten in place.
int driveFalseCuspsForwards(std::vector<Pose2>& path, const CollisionWorld& world);

}  // namespace wmrnav
