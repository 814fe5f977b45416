// The closed navigation loop among moving obstacles (Nav2's planner / controller split, in
// small): sense and track the obstacles, replan with D* Lite around their predicted positions,
// track the plan with an unchanged controller, slow down with a fuzzy speed governor and filter
// every command through a safety layer, so that the robot can always stop before static contact
// and keeps its disc clear of every track's predicted region.
//
// Why prediction: replanning on the current sensor picture alone (usePrediction = false, the
// baseline of docs/results/navigation.md) walks into obstacles that cross the plan later. The
// loop step by step, with the options that drive each part: docs/navigation.md. The truth
// (collision, minimum distance) is the footprint against the true obstacles at every step.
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
