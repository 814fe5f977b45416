// The navigation loop's reactive safety layer (Navigator.h, docs/results/navigation.md): a
// minimal-intervention filter on the wheel command, run every control step after the governor.
//   (a) static: the command for one step followed by full braking must stay clear of every
//       known static obstacle (exact swept footprint, CollisionWorld of the known map), so the
//       robot can always stop before static contact;
//   (b) moving: the command held for safetyHorizon s (wheel acceleration limits) must keep the
//       robot's disc clear of every track's predicted region (the disc of radius + sigmaScale
//       sigma(t) + the manoeuvre term around the predicted mean, intersected with the
//       reachable disc around where the obstacle is now), plus safetyClearance.
// A failing command is replaced by the passing candidate (v, omega) closest to it and to where
// the plan wants the robot; if none passes, the statically safe one with the largest predicted
// clearance (a fall-back, reported). It only uses what the robot knows: the known static world
// and the tracks, never the ground truth.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/navigation/Navigator.h"
#include "wmrnav/navigation/ObstacleTracker.h"
#include "wmrnav/robot/DiffDrive.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

class SafetyLayer {
 public:
  using Fallback = std::function<void(const std::string& what, double t)>;
  using TrackFilter = std::function<bool(const Track&)>;

  /// options: safetyHorizon, safetyClearance, staticClearance, sigmaScale, usePrediction,
  /// tightCoastingReach, rate. The drive, tracker and callbacks must outlive the layer;
  /// planningTrack says which tracks the sensor sees now (tightCoastingReach), fallback
  /// records a fall-back for the run's notes.
  SafetyLayer(const NavigatorOptions& options, const DiffDrive& drive,
              const ObstacleTracker& tracker, TrackFilter planningTrack, Fallback fallback);

  /// Nominal speed of the tracker [m/s] and the footprint's circumscribed radius [m].
  void setRobot(double nominalSpeed, double circumscribedRadius) {
    vnom_ = nominalSpeed;
    rr_ = circumscribedRadius;
  }
  /// The known static world (initial map + revealed obstacles).
  void setKnownWorld(const Scene& known) { knownWorld_ = std::make_unique<CollisionWorld>(known); }

  /// The command to drive instead of cmd (cmd itself when it is safe). applied: the wheel
  /// speeds driven in the last step; planAhead: where the plan wants the robot after the
  /// horizon (nullptr without a plan). setKnownWorld must have been called.
  WheelSpeeds filter(double t, const Pose2& pose, const WheelSpeeds& applied,
                     const WheelSpeeds& cmd, const Eigen::Vector2d* planAhead);

  /// Control steps in which the command was replaced.
  int interventions() const { return interventions_; }

 private:
  using Vec = Eigen::Vector2d;
  bool staticSafe(const Pose2& pose, double c0, const WheelSpeeds& applied,
                  const WheelSpeeds& cmd) const;
  double movingClearance(const Pose2& pose, const WheelSpeeds& applied, const WheelSpeeds& target,
                         Pose2* end = nullptr) const;
  void predictForSafety(double t, const Pose2& pose);

  NavigatorOptions o_;
  const DiffDrive& drive_;
  const ObstacleTracker* tracker_;
  TrackFilter planningTrack_;
  Fallback fallback_;
  double vnom_ = 0.5, rr_ = 0.0;
  std::unique_ptr<CollisionWorld> knownWorld_;
  int interventions_ = 0;
  /// Per relevant track: predicted centre and exclusion radius (robot disc + obstacle + its
  /// uncertainty) at the layer's samples k * kSafetyStep, k = 1..n.
  struct SafetyPrediction {
    std::vector<Vec> mean;
    std::vector<double> radius;
    /// Reachable-set bound: the obstacle stays within reach[k] of `now` (speed-bounded).
    Vec now = Vec::Zero();
    std::vector<double> reach;
  };
  std::vector<SafetyPrediction> safetyPred_;
  static constexpr double kSafetyStep = 0.1;
  /// Deadlock recovery (Nav2's "back up" behaviour, in small): when the layer has held the
  /// robot still for kStuckTime although the tracker asks it to move (e.g. nose to a wall with
  /// a plan that turns in place), it drives, for kRecoveryTime, the safe candidate that gains
  /// the most clearance to the known static obstacles.
  static constexpr double kStuckTime = 1.0, kRecoveryTime = 1.5;
  double heldSince_ = -1.0, recoverUntil_ = -1.0;
};

}  // namespace wmrnav
