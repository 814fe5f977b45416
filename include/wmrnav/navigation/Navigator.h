// The closed navigation loop a mobile robot runs (Nav2's planner / controller split, in small):
//
//   every control step (rate Hz)     move the true obstacles; scan at the sensor rate
//                                    (RangeSensorModel) and fuse it (ObstacleTracker); reveal
//                                    unknown static obstacles the scan sees (KnownMap, permanent)
//   on a map change, every           D* Lite (DStarLite) repairs the known-map plan from the
//   replanPeriod s, or when the      robot's cell; the space-time check walks the plan at the
//   governor stops the robot         nominal speed and, where a predicted obstacle (mean +
//                                    sigmaScale * sigma(t), plus its radius) will be when the
//                                    robot gets there, draws that predicted disc into the
//                                    temporary layer and repairs again (<= maxSpaceTimeIterations);
//                                    a track passed head-on keeps the side the plan passed it
//                                    on (a wall of discs across the other side, unless clearly
//                                    longer): no flipping between equal ways round it;
//                                    the plan is string-pulled on the bitmap and handed to the
//                                    tracker (fuzzy, pure_pursuit or kanayama, unchanged)
//   every control step               SpeedGovernor: fuzzy (gap, closing speed) -> wheel-speed
//                                    scale; slows, stops and resumes the tracker
//   every control step               safety layer (SafetyLayer.h), a minimal-intervention
//                                    filter on the command: (a) static: the command for one step
//                                    followed by full braking must stay clear of every known
//                                    obstacle (exact swept footprint, CollisionWorld of the known
//                                    map), so the robot can always stop before static contact; (b)
//                                    moving: the command held for safetyHorizon s (wheel
//                                    acceleration limits) must keep the robot's disc clear of
//                                    every track's predicted region: the disc of radius +
//                                    sigmaScale sigma(t) + the track's manoeuvre term
//                                    0.5 a_obs t^2 (ObstacleTracker) around the predicted
//                                    mean, intersected with the reachable disc (speed + 2 sigma
//                                    of it) x t around where it is now, plus safetyClearance.
//                                    If the
//                                    tracker's command fails, the passing candidate (v, omega)
//                                    closest to it is driven (slow, stop, swerve or back off);
//                                    if none passes, the statically safe one with the largest
//                                    predicted clearance (a fall-back, counted in the notes)
//
// Without prediction (usePrediction = false, the baseline of docs/results/navigation.md) the
// plan avoids discs at the tracks' current positions only and the governor sees the current gap
// with closing speed 0: plain replanning on the current sensor picture.
//
// The truth (collision, minimum distance) is the robot footprint against the true obstacles:
// static ones with CollisionWorld (the known map plus the unknown obstacles), moving ones as
// polygons, at every control step.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "wmrnav/navigation/DynamicScenario.h"
#include "wmrnav/navigation/ObstacleTracker.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

struct NavigatorOptions {
  std::string controller = "fuzzy";  ///< fuzzy, pure_pursuit, kanayama (ControllerFactory)
  std::uint64_t seed = 1;            ///< sensor noise and random walkers
  bool usePrediction = true;
  double rate = 20.0;         ///< control and simulation rate [Hz]
  double resolution = 0.1;    ///< planning lattice [m]
  double safetyMargin = 0.1;  ///< added to the footprint's circumscribed radius [m]
  double replanPeriod = 1.0;  ///< [s] (Nav2 replans at 1 Hz too)
  double nominalSpeed = 0.0;  ///< robot speed assumed by the space-time check; 0: tracker's
  double horizon = 6.0;       ///< space-time check look-ahead [s]
  double sigmaScale = 2.0;    ///< predicted disc = radius + min(sigmaScale sigma, cap) + margin
  /// Cap of the uncertainty term [m]: far-ahead predictions would otherwise close every
  /// passage (the plan is repaired every replanPeriod, long before then).
  double maxSigmaInflation = 0.4;
  int maxSpaceTimeIterations = 4;
  double governorHorizon = 1.5;  ///< look-ahead of the governor's predicted gap [s]
  /// Reactive safety layer (see the header comment); off only to measure what it adds.
  bool safetyLayer = true;
  double safetyHorizon = 1.5;     ///< moving-obstacle look-ahead of the safety layer [s]
  double safetyClearance = 0.05;  ///< required predicted clearance to moving obstacles [m]
  double staticClearance = 0.02;  ///< required clearance to known static obstacles [m]
  /// Reachable disc of a track coasting out of view around its last-seen position
  /// (ObstacleTracker::reachRadius) instead of around its spreading prediction. Off: measured
  /// worse (blocked_aisle fuzzy 8/20 vs 14/20 at the time); kept to reproduce that.
  bool tightCoastingReach = false;
  /// A track coasting out of the sensor's view within this of the robot is not dropped [m].
  double coastKeepDistance = 1.0;
  double goalTolerance = 0.2;  ///< success: reference point within this of the goal [m]
  /// Empty: the scenario's timeout.
  double timeout = 0.0;
  /// Governor FLL; empty: config/navigation/speed_governor.fll.
  std::string governorFll;
  /// Record a frame every this many seconds for the animation (0 = none).
  double frameInterval = 0.0;
  /// Record the robot pose and obstacle poses at every step (independent checks).
  bool recordTrace = false;
};

/// One recorded moment for the animation.
struct NavFrame {
  double t = 0.0;
  Pose2 robot;
  std::vector<Polygon> obstacles;  ///< moving obstacles, world frame
  std::vector<bool> revealed;      ///< per unknown obstacle
  struct TrackView {
    Eigen::Vector2d position, velocity;
    double radius = 0.0;
    std::vector<Prediction> predictions;  ///< at 1, 2, 3 s
  };
  std::vector<TrackView> tracks;
  std::vector<Eigen::Vector2d> plan;
  double speedScale = 1.0;
};

struct NavResult {
  bool success = false;
  bool collided = false;
  std::string reason;  ///< empty on success, else "collision", "blocked" or "time-out"
  double timeToGoal = std::numeric_limits<double>::quiet_NaN();
  double time = 0.0;  ///< simulated time at the end [s]
  /// Smallest footprint distance to any obstacle (static or moving) over the run [m].
  double minObstacleDistance = std::numeric_limits<double>::infinity();
  double minStaticDistance = std::numeric_limits<double>::infinity();
  double minMovingDistance = std::numeric_limits<double>::infinity();
  int replans = 0;
  double replanTime = 0.0;  ///< thread CPU time spent planning [s]
  std::uint64_t replanExpansions = 0;
  int revealed = 0;             ///< unknown obstacles seen
  int blockedSteps = 0;         ///< control steps without a plan
  int safetyInterventions = 0;  ///< control steps where the safety layer replaced the command
  double pathLength = 0.0;
  int steps = 0;
  std::vector<std::string> notes;  ///< adjusted values and fall-backs, for the JSON
  // recordTrace
  std::vector<double> traceTime;
  std::vector<Pose2> traceRobot;
  std::vector<std::vector<Pose2>> traceObstacles;
  std::vector<NavFrame> frames;
};

/// Runs one closed-loop navigation. Throws InvalidArgument for a scenario without start or
/// goal or bad options. Start or goal in a blocked cell of the known map: reason "blocked".
NavResult navigate(const DynamicScenario& scenario, const NavigatorOptions& options = {});

}  // namespace wmrnav
