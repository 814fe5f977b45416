// Closed-loop simulation of a tracker on the differential-drive model at a fixed control rate.
//
// Each step: the controller sees the pose (plus seeded Gaussian pose noise, if set), its command
// is saturated (at a fraction of the wheel limit, if set) and acceleration limited (the setpoint
// ramp of the drive), passed through a first-order motor lag (if set), disturbed on the ground
// (seeded wheel-speed noise, mean and per-wheel random slip), held constant for one period and
// integrated exactly (or RK4). Metrics always use the true pose. The footprint is checked between
// consecutive poses with CollisionWorld::motionInCollision; checks are skipped while the distance
// the footprint can have moved (|dp| + R |dtheta| summed since the last check) stays below the last
// clearance, which is exact (cannot miss a contact) and cheap in open space. Between two 50 Hz
// samples the executed arc and the checked straight segment differ by less than v^2 dt^2 |kappa| /
// 8 (~0.1 mm at 1 m/s, kappa = 2).
//
// Stateless free functions; safe to call from many threads at once with distinct controllers
// (one CollisionWorld may be shared).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "wmrnav/control/Controller.h"
#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/robot/DiffDrive.h"
#include "wmrnav/robot/DisturbanceProfile.h"

namespace wmrnav {

class CollisionWorld;

struct SimDisturbances {
  std::uint64_t seed = 1;
  double wheelSpeedNoise = 0.0;  ///< std-dev of additive Gaussian noise per wheel and step [rad/s]
  double slip = 0.0;             ///< fraction of wheel speed lost to slip, both wheels, [0, 1)
  double slipStd = 0.0;          ///< per-wheel random slip added every step (std-dev)
  double maxWheelAccel = std::numeric_limits<double>::infinity();  ///< [rad/s^2], min with robot's
  double motorTimeConstant = 0.0;      ///< [s] first-order lag of the wheel speeds; 0: none
  double wheelSpeedLimitFactor = 1.0;  ///< saturation at this fraction of maxWheelSpeed
  double posePositionNoise = 0.0;      ///< [m] std-dev per axis of the pose the controller sees
  double poseYawNoise = 0.0;           ///< [rad]
  /// A realistic-robot profile (robot/DisturbanceProfile.h); keeps the initial-offset fields.
  void apply(const DisturbanceProfile& p);
  Pose2 initialOffset;              ///< deterministic start offset, in the path start frame
  double initialPositionStd = 0.0;  ///< random start offset std-dev per axis [m]
  double initialYawStd = 0.0;       ///< random start yaw std-dev [rad]
};

/// Ceiling on rate x timeout (control steps of one simulation): simulateTrace refuses more.
constexpr long long kMaxSimSteps = 10'000'000;

struct SimOptions {
  double rate = 50.0;      ///< control rate [Hz]
  double timeout = 120.0;  ///< [s] of simulated time
  Integrator integrator = Integrator::kExactArc;
  bool checkCollisions = true;         ///< when a CollisionWorld is given
  double goalPositionTolerance = 0.1;  ///< [m] success criterion
  double goalYawTolerance = 0.1;       ///< [rad] success criterion (ignored if alignFinalYaw off)
  /// Speed for the ideal wheel speeds; <= 0: the controller's nominalSpeed().
  double nominalSpeed = 0.0;
  /// Plant model; empty: the controller's robot (a different one simulates model mismatch).
  std::optional<RobotDescription> robot;
  /// Start pose; empty: the path's first pose (plus disturbances.initialOffset and noise).
  std::optional<Pose2> start;
  bool recordTrace = true;
  bool stopOnCollision = true;
  /// Give up (a failure, TrackingMetrics::aborted) once |cross-track| exceeds this [m], or when
  /// progress along the path stays within 5 cm for `abortStallTime` [s] in the tracking phase.
  /// Off by default; the GA uses them so hopeless chromosomes do not simulate to the time-out.
  double abortCrossTrack = std::numeric_limits<double>::infinity();
  double abortStallTime = std::numeric_limits<double>::infinity();
  SimDisturbances disturbances;
};

struct TrackingSample {
  double t = 0.0;
  Pose2 pose;               ///< at the start of the step
  WheelSpeeds command;      ///< controller output
  WheelSpeeds applied;      ///< after saturation, acceleration limit and disturbances
  WheelSpeeds ideal;        ///< v (1 +- kappa L) / r at the projection, saturated; 0 after tracking
  double crossTrack = 0.0;  ///< signed, left of the path > 0 [m]
  double headingError = 0.0;  ///< wrap(path yaw - yaw) [rad]
  double s = 0.0;             ///< progress along the path [m]
};

struct TrackingMetrics {
  bool success = false;      ///< goal within tolerance, no collision, no time-out
  bool goalReached = false;  ///< the controller reported the goal reached
  bool collided = false;
  bool leftBounds = false;  ///< reference point left the scene bounds (also a failure)
  bool timedOut = false;
  bool aborted = false;  ///< SimOptions::abortCrossTrack / abortStallTime hit
  double timeToGoal = std::numeric_limits<double>::quiet_NaN();  ///< [s], NaN unless reached
  double collisionTime = std::numeric_limits<double>::quiet_NaN();
  double rmsCrossTrack = 0.0, maxCrossTrack = 0.0;  ///< [m]
  double rmsHeadingError = 0.0;                     ///< [rad]
  double rmsWheelSpeedError = 0.0;  ///< rms over steps and both wheels of applied - ideal [rad/s]
  double controlEffort = 0.0;       ///< integral of u_R^2 + u_L^2 dt [rad^2/s]
  double rmsJerk = 0.0;             ///< rms linear jerk of the executed motion [m/s^3]
  double pathLength = 0.0;          ///< executed distance [m]
  double finalPositionError = 0.0;  ///< [m] to the path's last pose
  double finalYawError = 0.0;       ///< [rad]
  int steps = 0;
};

/// Why a tracking run failed, in the words of the reports (bench-track CSV, Python, the report
/// tools); empty on success. The checks go in the order the simulator ends a run. "final
/// error": stopped, but off the goal by more than the tolerance (finalPositionError).
inline const char* failureReason(const TrackingMetrics& m) {
  if (m.success) return "";
  if (m.collided) return "collision";
  if (m.leftBounds) return "left bounds";
  if (m.timedOut) return "time-out";
  return "final error";
}

struct SimResult {
  TrackingMetrics metrics;
  std::vector<TrackingSample> trace;  ///< empty unless SimOptions::recordTrace
  Pose2 finalPose;
};

/// Full run with optional obstacles (world may be null: no collision checks). Sets the path on
/// the controller and resets it. Throws InvalidArgument for bad options.
SimResult simulateTrace(const ReferencePath& path, Controller& controller,
                        const SimOptions& options = SimOptions(),
                        const CollisionWorld* world = nullptr);

/// Metrics only (no trace recorded), with collision checks against `world`.
TrackingMetrics simulate(const CollisionWorld& world, const ReferencePath& path,
                         Controller& controller, const SimOptions& options = SimOptions());
/// Metrics only, obstacle-free.
TrackingMetrics simulate(const ReferencePath& path, Controller& controller,
                         const SimOptions& options = SimOptions());

}  // namespace wmrnav
