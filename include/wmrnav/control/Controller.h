// Path-tracking controller interface and the phase logic all trackers share: track the path,
// then (optionally) turn on the spot to the goal yaw, then stop.
//
// computeCommand() projects the robot onto the path (windowed, monotone), lets the derived class
// compute a twist, limits the speed on the approach (v <= sqrt(2 a d_remaining), scaling omega by
// the same factor so the commanded curvature is kept) and returns saturated wheel speeds.
// Instances are not thread-safe; use one per thread (clone()).
#pragma once

#include <memory>
#include <string>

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

  /// Projection of the last pose passed to computeCommand().
  const ReferencePath::Projection& lastProjection() const { return proj_; }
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

  const ReferencePath& pathRef() const { return *path_; }

 private:
  DiffDrive drive_;
  TrackerOptions options_;
  std::shared_ptr<const ReferencePath> path_;
  ReferencePath::Projection proj_;
  double progress_ = 0.0;
  TrackingPhase phase_ = TrackingPhase::kTracking;
};

}  // namespace wmrnav
