// Tuning configuration (config/tuning/default.yaml): what the GA tunes, how, and on which paths.
//
//   fuzzy: ../fuzzy/path_tracker.fll     # optional; default FuzzyController::defaultEngine()
//   base_gains: ../gains/default.yaml    # optional; genes not listed keep these values
//   lookahead: 0.5                       # [m] FuzzyControllerOptions::lookahead
//   genes:  [{name: K_d, bits: 8, min: 0.2, max: 5.0}, ...]   # names: K_d K_theta K_vartheta K_v K_omega
//   ga:     {population: 30, generations: 100, ...}           # see GaConfig.h
//   simulation: {rate, reference_speed, timeout_factor, timeout_slack, goal_tolerance, yaw_tolerance}
//   cost:   {wheel_speed, cross_track, max_cross_track, time, collision, timeout, not_reached,
//            remaining}
//   training: [{name, scene, waypoints: [[x, y], ...], order}]  # B-spline control points
//   held_out: [...]                                             # same form, for evaluation only
// Relative file names resolve against the config file's folder. Errors: ParseError.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "wmrnav/control/Gains.h"
#include "wmrnav/tuning/BinaryGA.h"
#include "wmrnav/tuning/TrackingCost.h"

namespace wmrnav {

/// A reference path given as B-spline control points in a scene file.
struct TrackingCaseSpec {
  std::string name;
  std::string scene;  ///< resolved path of the scene file
  std::vector<Eigen::Vector2d> waypoints;
  int order = 4;
  std::string position;  ///< "file:line:col" of the entry, for error messages
};

struct TuningConfig {
  std::string source;
  std::string fuzzyFile;      ///< empty: default engine
  std::string baseGainsFile;  ///< empty: Gains()
  double lookahead = 0.5;
  std::vector<GeneSpec> genes;
  GaParams ga;
  TrackingSimSettings sim;
  TrackingCostWeights cost;
  std::vector<TrackingCaseSpec> training;
  std::vector<TrackingCaseSpec> heldOut;

  static TuningConfig fromYamlFile(const std::string& path);
  /// `source` names the text in errors and is the base for relative file names.
  static TuningConfig fromYamlString(const std::string& yaml, const std::string& source);
  /// config/tuning/default.yaml under FuzzyController's config directory.
  static std::string defaultPath();
};

/// Gene names a tuning config may use (the fields of Gains).
const std::vector<std::string>& tunableGainNames();
/// Base gains with the named genes replaced. Throws InvalidArgument for an unknown name.
Gains applyGenes(const Gains& base, const std::vector<GeneSpec>& genes,
                 const std::vector<double>& values);
/// Loads the scenes (each file once) and builds validated cases; errors name the case.
std::vector<TrackingCase> loadTrackingCases(const std::vector<TrackingCaseSpec>& specs);

}  // namespace wmrnav
