// The minimum footprint clearance along a whole pose path (linear x, y; shortest-angle yaw
// between consecutive poses, as CollisionWorld::motionInCollision reads it), not only at its
// states: what the smoother must keep (BSplineSmootherOptions::keepClearance) and what the
// clearance benchmark compares.
#pragma once

#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class CollisionWorld;

/// Footprint points move at most this far between the samples of a turning motion [m].
inline constexpr double kPathClearanceStep = 0.005;

/// The footprint's minimum clearance over the whole path, capped at maxDistance, within
/// kPathClearanceStep / 2 of the true (capped) minimum. Pure translations are exact (one
/// swept-hull query: a translating convex piece sweeps exactly the hull of its two ends);
/// motions that turn by conservative advancement with that tolerance (clearance is 1-Lipschitz
/// in the footprint's displacement). 0 when the path touches an obstacle. @throws
/// InvalidArgument for a non-finite pose.
double pathClearance(const std::vector<Pose2>& path, const CollisionWorld& world,
                     double maxDistance);

}  // namespace wmrnav
