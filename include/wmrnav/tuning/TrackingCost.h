// The GA's objective for the fuzzy tracker: a tracking cost over a set of reference paths, from
// closed-loop simulations (control/Simulator.h).
//
// Per case (path in a scene), with T_ref = path length / reference speed:
//   cost = w_u * rms(u_applied - u_ideal)          [rad/s]  wheel speeds vs the ideal profile
//        + w_d * rms(cross-track error)            [m]
//        + w_m * max |cross-track error|           [m]  peaks are what collide in narrow gaps
//        + w_t * max(0, T / T_ref - 1)             lateness (T = time to goal; time-out on failure)
//        + penalties on failure: collision (or leaving the bounds), time-out, or stopping
//          outside the goal tolerance, each plus w_r * (distance left to the goal) / length so
//          that among failures the GA still prefers the ones that got further.
// The ideal profile is the simulator's v_ref (1 +- kappa L) / r at the projection with v_ref the
// configured reference speed, NOT the controller's own nominal speed: otherwise a controller
// could lower its error by simply driving slower. Only lateness counts, not speed: a first version
// rewarded T / T_ref itself, and the GA then bought a few percent of time with faster, looser
// tracking that failed the 0.42 m slot of the held-out narrow passage. The training cost is the
// mean over the cases.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "wmrnav/control/Controller.h"
#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

class CollisionWorld;

/// What the GA minimises per case: the composite cost below, or the paper's implied fitness,
/// the RMS wheel-speed error against the reference's ideal wheel speeds (plus the same failure
/// penalties, so a crash is never "good tracking").
enum class CostObjective { kComposite, kWheelSpeed };

struct TrackingCostWeights {
  CostObjective objective = CostObjective::kComposite;
  double wheelSpeed = 0.5;     ///< w_u [s/rad]
  double crossTrack = 20.0;    ///< w_d [1/m]
  double maxCrossTrack = 0.0;  ///< w_m [1/m]
  double time = 1.0;           ///< w_t, on lateness
  double collision = 100.0;    ///< collision or reference point out of bounds
  double timeout = 50.0;
  double notReached = 50.0;  ///< stopped, but outside the goal tolerance
  double remaining = 10.0;   ///< w_r, failures only
};

struct TrackingSimSettings {
  double rate = 50.0;           ///< control rate [Hz]
  double referenceSpeed = 0.5;  ///< v_ref [m/s] of the ideal wheel-speed profile and of T_ref
  double timeoutFactor = 3.0;   ///< time-out = factor * T_ref + slack
  double timeoutSlack = 10.0;   ///< [s]
  double goalPositionTolerance = 0.1;  ///< [m]
  double goalYawTolerance = 0.1;       ///< [rad]
  /// Early abort of hopeless runs (SimOptions::abortCrossTrack / abortStallTime); an aborted
  /// run is a failure ("not reached" penalty plus the remaining-distance term).
  double abortCrossTrack = std::numeric_limits<double>::infinity();  ///< [m]
  double abortStallTime = std::numeric_limits<double>::infinity();   ///< [s]
  /// Realistic-robot disturbances; case `name` uses seed disturbances.seed ^ FNV-1a(name) (the same
  /// noise for every chromosome: common random numbers make their costs comparable).
  SimDisturbances disturbances;
};

/// One reference path in one scene. world may be null (no obstacles, no collision checks).
struct TrackingCase {
  std::string name;
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const CollisionWorld> world;
  std::shared_ptr<const ReferencePath> path;
  RobotDescription robot;
};

/// Dense reference path along a clamped uniform B-spline (order `order`) over control points,
/// sampled every `spacing` metres of arc length with tangent yaw. Throws InvalidArgument.
ReferencePath bsplineReferencePath(const std::vector<Eigen::Vector2d>& controlPoints, int order = 4,
                                   double spacing = 0.02);

/// Builds a case; the path must be collision-free for the scene's robot (swept between samples)
/// and inside the bounds, else GeometryError naming the case and the first bad arc length.
TrackingCase makeTrackingCase(const std::string& name, std::shared_ptr<const Scene> scene,
                              ReferencePath path);

/// Makes the controller to evaluate for a robot (one per simulation, so calls may run in
/// parallel).
using ControllerMaker = std::function<std::unique_ptr<Controller>(const RobotDescription&)>;

struct CaseOutcome {
  std::string name;
  TrackingMetrics metrics;
  double referenceTime = 0.0;  ///< T_ref [s]
  double cost = 0.0;
};

class TrackingCost {
 public:
  /// Throws InvalidArgument for no cases, negative weights or bad settings.
  TrackingCost(std::vector<TrackingCase> cases, TrackingCostWeights weights = {},
               TrackingSimSettings sim = {});

  const std::vector<TrackingCase>& cases() const { return cases_; }
  const TrackingCostWeights& weights() const { return weights_; }
  const TrackingSimSettings& settings() const { return sim_; }

  /// Simulates every case (sequentially; thread-safe, so several evaluations may run at once).
  std::vector<CaseOutcome> evaluate(const ControllerMaker& make) const;
  /// Mean case cost.
  double cost(const ControllerMaker& make) const;
  /// The documented per-case formula.
  double caseCost(const TrackingMetrics& m, double referenceTime, double pathLength) const;
  /// Simulation options used for a case (time-out from its length).
  SimOptions simOptions(const TrackingCase& c) const;

 private:
  std::vector<TrackingCase> cases_;
  TrackingCostWeights weights_;
  TrackingSimSettings sim_;
};

}  // namespace wmrnav
