// Step 2 of the smoother (as og::PathSimplifier's reduceVertices / shortcutPath): the control
// polygon's vertices — collinear runs dropped, then optionally shortcut by straight chords the
// footprint can translate along.
#pragma once

#include <cstddef>
#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class CollisionWorld;

/// Indices of the vertices of `raw` that remain when every vertex within `tolerance` [m] of the
/// chord spanning its run is dropped; consecutive duplicates collapse (the last pose is kept
/// for the goal's yaw). First and last index are always kept. One pass, O(n).
std::vector<std::size_t> removeCollinear(const std::vector<Pose2>& raw, double tolerance);

/// Greedy shortcut of `verts` (indices into `raw`): from each kept vertex, the farthest later
/// one whose chord the footprint can translate along with heading chord + `flip` (0: forwards,
/// pi: backwards) keeping `clearance` [m] (exact swept-hull query). First and last are kept.
std::vector<std::size_t> shortcutVertices(const std::vector<Pose2>& raw,
                                          const std::vector<std::size_t>& verts,
                                          const CollisionWorld& world, double flip,
                                          double clearance);

}  // namespace wmrnav
