// Conversions between OMPL states / paths and wmrnav poses, in one place for every adapter
// (validity checkers, A*, the smoothing wrapper, benchmarks). SE2StateSpace (x, y, yaw) and 2-D
// RealVectorStateSpace (x, y; yaw 0: a point robot) only.
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

/// The two state spaces wmrnav plans in: SE2 (x, y, yaw) and the 2-D RealVector (x, y).
bool isSE2Space(const ompl::base::StateSpace& space);
bool isRealVector2Space(const ompl::base::StateSpace& space);

/// Reads a Pose2 from an SE2 state (x, y, yaw) or a 2-D RealVector state (x, y; yaw 0 = point
/// robot). Throws InvalidArgument for any other state space.
Pose2 stateToPose(const ompl::base::StateSpace& space, const ompl::base::State* state);
/// Writes a Pose2 into an SE2 or 2-D RealVector state (yaw dropped for RealVector; SE2 yaw in
/// OMPL's [-pi, pi)).
void poseToState(const ompl::base::StateSpace& space, const Pose2& pose, ompl::base::State* state);

/// The poses of a path's states, in order.
std::vector<Pose2> pathToPoses(const ompl::geometric::PathGeometric& path);
/// A path through the given poses (states are copies).
ompl::geometric::PathGeometric posesToPath(const ompl::base::SpaceInformationPtr& si,
                                           const std::vector<Pose2>& poses);

}  // namespace wmrnav
