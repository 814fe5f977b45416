#include "wmrnav/control/Controller.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {

Controller::Controller(const RobotDescription& robot, const TrackerOptions& options)
    : drive_(robot), options_(options) {}

Controller::~Controller() = default;

void Controller::setPath(std::shared_ptr<const ReferencePath> path) {
  if (!path) throw InvalidArgument("Controller::setPath: null path");
  path_ = std::move(path);
  reset();
}

void Controller::setPath(const ReferencePath& path) {
  setPath(std::make_shared<const ReferencePath>(path));
}

void Controller::reset() {
  progress_ = 0.0;
  proj_ = {};
  phase_ = TrackingPhase::kTracking;
  onReset();
}

double Controller::alignRate(const Pose2&, double yawError) {
  return std::clamp(options_.alignGain * yawError, -options_.maxAlignRate, options_.maxAlignRate);
}

WheelSpeeds Controller::computeCommand(const Pose2& pose, double t) {
  if (!path_) throw InvalidArgument(name() + ": computeCommand without a path");
  if (!pose.isFinite()) throw InvalidArgument(name() + ": pose is not finite");
  const ReferencePath& path = *path_;
  proj_ = path.project(pose.position(), progress_, options_.projectionWindow);
  progress_ = proj_.s;
  const Pose2& goal = path.back();
  const double dist = std::hypot(goal.x - pose.x, goal.y - pose.y);
  const double remaining = path.length() - proj_.s;

  if (phase_ == TrackingPhase::kTracking) {
    // Done with position when close to the goal near the path's end, or when the robot has gone
    // past the goal's perpendicular (projection clamped to the end, goal behind the robot).
    const bool close = dist <= options_.goalPositionTolerance && remaining <= 0.5;
    const bool passed = remaining <= 1e-9 && goal.inverseTransform(pose.position()).x() >= 0.0;
    if (close || passed)
      phase_ = options_.alignFinalYaw ? TrackingPhase::kAligning : TrackingPhase::kDone;
  }
  Twist tw;
  if (phase_ == TrackingPhase::kTracking) {
    tw = track(pose, proj_, t);
    const double vmax = std::max(options_.minApproachSpeed, std::sqrt(2.0 * options_.approachDecel *
                                                                      std::max(0.0, remaining)));
    if (tw.v > vmax) {
      const double k = vmax / tw.v;
      tw.v *= k;
      tw.omega *= k;
    }
  }
  if (phase_ == TrackingPhase::kAligning) {
    const double e = angleDiff(goal.yaw, pose.yaw);
    if (std::abs(e) <= options_.goalYawTolerance)
      phase_ = TrackingPhase::kDone;
    else
      tw = Twist{0.0, alignRate(pose, e)};
  }
  if (phase_ == TrackingPhase::kDone) tw = Twist{};
  return drive_.toWheelsSaturated(tw);
}

}  // namespace wmrnav
