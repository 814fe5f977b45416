// Path-tracking controller interface and the phase logic all trackers share: track the path,
// then (optionally) turn on the spot to the goal yaw, then stop.
//
// computeCommand() projects the robot onto the path (windowed, monotone), lets the derived class
// compute a twist, limits the speed on the approach (v <= sqrt(2 a d_remaining), scaling omega by
// the same factor so the commanded curvature is kept) and returns saturated wheel speeds.
// Gears: a path with cusps (a parking manoeuvre of the reversing A* lattice) is tracked one leg
// at a time (splitAtCusps). On a reverse leg the derived class sees the virtual forward vehicle
// (yaw + pi, the leg's flipped poses) and its v is negated; the approach limit brings the robot
// to the cusp slowly, and the next leg starts when the leg's end is reached (the same test as
// the goal's position). A leg whose start heading is far from the robot's (a rotation in place
// of the lattice path, or a start pose off the path's heading) begins with a turn on the spot.
// A robot that passes the goal outside the position tolerance docks (docking()) before aligning.
// Instances are not thread-safe; use one per thread (clone()).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/robot/DiffDrive.h"
#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/RobotDescription.h"

namespace wmrnav {

/// Options every tracker shares.
struct TrackerOptions {
  double goalPositionTolerance = 0.05;  ///< [m] position phase done within this distance
  double goalYawTolerance = 0.05;       ///< [rad] alignment done within this yaw error
  bool alignFinalYaw = true;            ///< turn on the spot to the goal yaw at the end
  double approachDecel = 0.5;           ///< [m/s^2] approach speed limit sqrt(2 a d)
  double minApproachSpeed = 0.05;       ///< [m/s] floor of that limit, so the goal is reached
  double projectionWindow = 1.0;        ///< [m] searched ahead of the last progress
  double alignGain = 2.0;               ///< [1/s] default rotate-to-heading law omega = k e
  double maxAlignRate = 1.5;            ///< [rad/s] its limit
  /// At the path's start the robot first turns on the spot (alignRate) when its heading is off
  /// the path's by more than this [rad], until within turnInPlaceTolerance; smaller errors are
  /// left to the tracker. At the start of a later leg (after a cusp or corner) it turns whenever
  /// the error exceeds turnInPlaceTolerance.
  double turnInPlaceAngle = 0.5;
  double turnInPlaceTolerance = 0.1;  ///< [rad]
};

enum class TrackingPhase { kTracking, kAligning, kDone };

class Controller {
 public:
  Controller(const RobotDescription& robot, const TrackerOptions& options);
  virtual ~Controller();

  /// Sets the path to follow and resets progress. The shared_ptr overload avoids a copy.
  void setPath(std::shared_ptr<const ReferencePath> path);
  void setPath(const ReferencePath& path);
  const ReferencePath* path() const { return path_.get(); }

  /// Wheel-speed command for the measured pose at time t [s]. Throws InvalidArgument without a
  /// path or for a non-finite pose.
  WheelSpeeds computeCommand(const Pose2& pose, double t);
  bool goalReached() const { return phase_ == TrackingPhase::kDone; }
  TrackingPhase phase() const { return phase_; }
  /// Back to the start of the path (keeps the path and the parameters).
  virtual void reset();

  virtual std::string name() const = 0;
  /// Independent copy (same parameters and path, fresh progress), for parallel simulations.
  virtual std::unique_ptr<Controller> clone() const = 0;
  /// Speed [m/s] this controller aims at on a straight path; the simulator's ideal wheel speeds
  /// use it unless SimOptions give one.
  virtual double nominalSpeed() const = 0;

  /// Projection of the last pose passed to computeCommand() (s: on the whole path; the other
  /// fields on the current leg, whose poses are flipped on a reverse leg).
  const ReferencePath::Projection& lastProjection() const { return lastProj_; }
  /// The path's gears (one leg when it has no cusp) and the one being tracked.
  const std::vector<GearLeg>& legs() const { return legs_; }
  std::size_t legIndex() const { return leg_; }
  /// True while turning on the spot at the start of a leg (see TrackerOptions::turnInPlaceAngle).
  bool turningInPlace() const { return turning_; }
  /// True while docking: the tracker passed the goal outside the position tolerance, and the
  /// robot turns towards the goal and drives to it on a straight line (forwards or backwards).
  bool docking() const { return docking_; }
  /// +1 forwards, -1 reversing (the current leg's).
  int gear() const { return legs_.empty() ? 1 : legs_[leg_].gear; }
  const DiffDrive& drive() const { return drive_; }
  const TrackerOptions& trackerOptions() const { return options_; }
  void setTrackerOptions(const TrackerOptions& o) { options_ = o; }

 protected:
  Controller(const Controller&) = default;
  Controller& operator=(const Controller&) = default;

  /// Twist for the tracking phase.
  virtual Twist track(const Pose2& pose, const ReferencePath::Projection& proj, double t) = 0;
  /// Yaw rate for the alignment phase (yawError = wrap(goal.yaw - pose.yaw)); default: clamped
  /// proportional law.
  virtual double alignRate(const Pose2& pose, double yawError);
  /// Called by setPath() and reset().
  virtual void onReset() {}

  /// The leg being tracked (the whole path when it has no cusp), in the virtual forward frame.
  const ReferencePath& pathRef() const { return *legs_[leg_].path; }

 private:
  DiffDrive drive_;
  TrackerOptions options_;
  std::shared_ptr<const ReferencePath> path_;
  std::vector<GearLeg> legs_;
  std::size_t leg_ = 0;
  bool legStarted_ = false, turning_ = false, docking_ = false;
  ReferencePath::Projection proj_, lastProj_;
  double progress_ = 0.0;
  TrackingPhase phase_ = TrackingPhase::kTracking;
};

}  // namespace wmrnav
