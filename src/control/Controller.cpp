#include "wmrnav/control/Controller.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {
// Docking (the final approach when the tracker passed the goal off tolerance): drive only when
// the goal is within this bearing of the nose (or tail), at most this fast.
constexpr double kDockTurnAngle = 0.3;  // [rad]
constexpr double kDockSpeed = 0.1;      // [m/s]
}  // namespace

Controller::Controller(const RobotDescription& robot, const TrackerOptions& options)
    : drive_(robot), options_(options) {}

Controller::~Controller() = default;

void Controller::setPath(std::shared_ptr<const ReferencePath> path) {
  if (!path) throw InvalidArgument("Controller::setPath: null path");
  path_ = std::move(path);
  legs_ = splitAtCusps(path_);
  reset();
}

void Controller::setPath(const ReferencePath& path) {
  setPath(std::make_shared<const ReferencePath>(path));
}

void Controller::reset() {
  progress_ = 0.0;
  leg_ = 0;
  legStarted_ = turning_ = docking_ = false;
  proj_ = {};
  lastProj_ = {};
  phase_ = TrackingPhase::kTracking;
  onReset();
}

double Controller::alignRate(const Pose2&, double yawError) {
  return std::clamp(options_.alignGain * yawError, -options_.maxAlignRate, options_.maxAlignRate);
}

WheelSpeeds Controller::computeCommand(const Pose2& pose, double t) {
  if (!path_) throw InvalidArgument(name() + ": computeCommand without a path");
  if (!pose.isFinite()) throw InvalidArgument(name() + ": pose is not finite");
  // The virtual forward vehicle of a reverse leg: same position, heading flipped.
  auto virtualPose = [&] {
    return gear() > 0 ? pose : Pose2(pose.x, pose.y, wrapAngle(pose.yaw + M_PI));
  };
  Pose2 vpose = virtualPose();
  proj_ = pathRef().project(vpose.position(), progress_, options_.projectionWindow);
  progress_ = proj_.s;

  if (phase_ == TrackingPhase::kTracking) {
    while (true) {
      const ReferencePath& leg = pathRef();
      const Pose2& end = leg.back();
      const double dist = std::hypot(end.x - pose.x, end.y - pose.y);
      const double remaining = leg.length() - proj_.s;
      // Done with position when close to the end near the leg's end, or when the robot has
      // gone past the end's perpendicular (projection clamped to the end, end behind it).
      const bool close = dist <= options_.goalPositionTolerance && remaining <= 0.5;
      const bool passed = remaining <= 1e-9 && end.inverseTransform(vpose.position()).x() >= 0.0;
      if (!(close || passed)) break;
      if (leg_ + 1 < legs_.size()) {  // at a cusp: change gear, start the next leg
        ++leg_;
        legStarted_ = false;
        progress_ = 0.0;
        onReset();
        vpose = virtualPose();
        proj_ = pathRef().project(vpose.position(), progress_, options_.projectionWindow);
        progress_ = proj_.s;
        continue;
      }
      // Past the goal but not within tolerance (a tracker that cut the final hook): dock, i.e.
      // turn towards the goal and drive to it straight, forwards or backwards, then align.
      // (Not on a path without headings: the navigation loop judges its goal itself.)
      if (!close && dist > options_.goalPositionTolerance && path_->hasHeadings()) {
        docking_ = true;
        break;
      }
      phase_ = options_.alignFinalYaw ? TrackingPhase::kAligning : TrackingPhase::kDone;
      break;
    }
  }
  if (phase_ == TrackingPhase::kTracking && docking_) {
    const Pose2& goal = path_->back();
    const double dist = std::hypot(goal.x - pose.x, goal.y - pose.y);
    lastProj_ = proj_;
    lastProj_.s += legs_[leg_].s0;
    if (dist <= options_.goalPositionTolerance) {
      docking_ = false;
      phase_ = options_.alignFinalYaw ? TrackingPhase::kAligning : TrackingPhase::kDone;
    } else {
      const double bearing = angleDiff(std::atan2(goal.y - pose.y, goal.x - pose.x), pose.yaw);
      const bool back = std::abs(bearing) > 0.5 * M_PI;  // goal behind: reverse to it
      const double e = back ? angleDiff(bearing, M_PI) : bearing;
      const double w =
          std::clamp(options_.alignGain * e, -options_.maxAlignRate, options_.maxAlignRate);
      const double v = std::abs(e) > kDockTurnAngle
                           ? 0.0
                           : std::max(options_.minApproachSpeed,
                                      std::sqrt(2.0 * options_.approachDecel * dist)) *
                                 std::cos(e);
      return drive_.toWheelsSaturated(
          Twist{back ? -std::min(v, kDockSpeed) : std::min(v, kDockSpeed), w});
    }
  }
  if (phase_ == TrackingPhase::kTracking) {
    const GearLeg& leg = legs_[leg_];
    const double legYaw = leg.gear > 0 ? leg.path->front().yaw : leg.path->front().yaw + M_PI;
    const double e = angleDiff(legYaw, pose.yaw);
    if (!legStarted_) {
      legStarted_ = true;
      // After a cusp or corner the robot is at rest at the leg's start: any heading error beyond
      // the tolerance is turned away on the spot (a corner is a turn the path asks for there).
      // A path without headings (fromPoints) asks for none at its start.
      turning_ =
          (leg_ > 0 || path_->hasHeadings()) &&
          std::abs(e) > (leg_ == 0 ? options_.turnInPlaceAngle : options_.turnInPlaceTolerance);
    }
    if (turning_ && std::abs(e) <= options_.turnInPlaceTolerance) {
      turning_ = false;
      onReset();  // the tracker starts its leg now (Kanayama's reference, pure pursuit's speed)
    }
    if (turning_) {
      lastProj_ = proj_;
      lastProj_.s += leg.s0;
      return drive_.toWheelsSaturated(Twist{0.0, alignRate(pose, e)});
    }
  }
  lastProj_ = proj_;
  lastProj_.s += legs_[leg_].s0;
  Twist tw;
  if (phase_ == TrackingPhase::kTracking) {
    tw = track(vpose, proj_, t);
    const double remaining = pathRef().length() - proj_.s;
    const double vmax = std::max(options_.minApproachSpeed, std::sqrt(2.0 * options_.approachDecel *
                                                                      std::max(0.0, remaining)));
    if (tw.v > vmax) {
      const double k = vmax / tw.v;
      tw.v *= k;
      tw.omega *= k;
    }
    if (gear() < 0) tw.v = -tw.v;
  }
  if (phase_ == TrackingPhase::kAligning) {
    const double e = angleDiff(path_->back().yaw, pose.yaw);
    if (std::abs(e) <= options_.goalYawTolerance)
      phase_ = TrackingPhase::kDone;
    else
      tw = Twist{0.0, alignRate(pose, e)};
  }
  if (phase_ == TrackingPhase::kDone) tw = Twist{};
  return drive_.toWheelsSaturated(tw);
}

}  // namespace wmrnav
