// A path of poses with the direction of travel of each segment: what a planner produces, the
// smoother splits at cusps (smoothing/GearSplitter.h) and the tracker follows
// (control/ReferencePath::directions()).
#pragma once

#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

/// Direction of travel of a motion between two poses.
enum Gear : int { kBackward = -1, kTurnOnSpot = 0, kForward = 1 };

/// A translation counts as driven along (or against) the yaw when both ends' yaw is within this
/// [rad] of its direction (or the opposite): a chord of an arc differs by half its turn.
constexpr double kGearTolerance = 0.35;

/// Direction of travel of each motion poses[i] -> poses[i + 1] (size: poses.size() - 1):
/// kForward (displacement along the yaw), kBackward, kTurnOnSpot (same position). Decoded only
/// for inputs that drive along their yaw, i.e. every translation within kGearTolerance of the
/// yaw or its opposite at both ends (lattice planners with reversing, Reeds-Shepp and
/// control-based paths). Geometric SE2 planners interpolate the yaw independently of the
/// motion (sideways driving); for them the yaw says nothing about the direction of travel, so
/// every translation counts as forwards.
std::vector<int> travelDirections(const std::vector<Pose2>& poses);

struct Path {
  std::vector<Pose2> poses;
  std::vector<int> directions;  ///< per segment, travelDirections(poses)

  static Path fromPoses(std::vector<Pose2> poses);
  /// Whether any segment is driven backwards.
  bool reverses() const;
};

}  // namespace wmrnav
