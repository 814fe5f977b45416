// Tuning configuration (config/tuning/default.yaml): what the GA tunes, how, and on which paths.
//
//   fuzzy: ../fuzzy/path_tracker.fll     # optional; default FuzzyController::defaultEngine()
//   base_gains: ../gains/default.yaml    # optional; genes not listed keep these values
//   lookahead: 0.5                       # [m] FuzzyControllerOptions::lookahead
//   genes:  [{name: K_d, bits: 8, min: 0.2, max: 5.0}, ...]   # names: K_d K_theta K_vartheta K_v
//   K_omega ga:     {population: 30, generations: 100, ...}           # see GaConfig.h simulation:
//   {rate, reference_speed, timeout_factor, timeout_slack, goal_tolerance, yaw_tolerance} cost:
//   {wheel_speed, cross_track, max_cross_track, time, collision, timeout, not_reached,
//            remaining}
//   training: [{name, scene, waypoints: [[x, y], ...], order}]  # B-spline control points
//             or [{name, scene, poses: [[x, y, yaw], ...]}]    # a dense path (e.g. A* + B-spline)
//             optional footprint: "LxW" or a polygon file (maps without a robot, e.g. ROS maps)
//   validation: [...]                 # same form: selects the reported gains (ControllerTuner)
//   held_out: [...]                   # same form, for evaluation only
// Extensions of the whole-controller tuning (docs/control.md, "Chromosome layout"):
//   controller: fuzzy | fuzzy_ff | pure_pursuit | kanayama      # default fuzzy
//   genes: a list (for `controller`) or a map controller -> list; names: K_* and lookahead
//          (fuzzy, fuzzy_ff), desired_speed lookahead_time min_lookahead max_lookahead
//          (pure_pursuit), k_x k_y k_theta (kanayama)
//   groups: {scaling: true, membership: false, rules: false}    # fuzzy gene groups
//   membership: {bits: 6, min: 0.1, max: 1.0, variables: [d_e, vartheta_e, ds1, ds2]}
//   rules: {symmetric: true}
//   simulation: {..., disturbances: ideal | realistic | FILE}
//   cost: {..., objective: composite | wheel_speed}
// Relative file names resolve against the config file's folder. Errors: ParseError.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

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
  std::vector<Pose2> poses;  ///< when set: the path itself (waypoints unused)
  std::string footprint;     ///< optional override: "LxW" rectangle or a resolved polygon file
  std::string position;      ///< "file:line:col" of the entry, for error messages
};

/// The fuzzy gene groups and their settings.
struct FuzzyGeneGroups {
  bool scaling = true;
  bool membership = false;
  bool rules = false;
  int membershipBits = 6;
  double gapMin = 0.1, gapMax = 1.0;  ///< relative width of each gap between adjacent peaks
  std::vector<std::string> membershipVariables = {"d_e", "vartheta_e", "ds1", "ds2"};
  bool symmetricRules = true;
};

struct TuningConfig {
  std::string source;
  std::string controller = "fuzzy";
  /// Genes per controller (the `genes` list or map); `genes` below is the one for `controller`.
  std::map<std::string, std::vector<GeneSpec>> controllerGenes;
  FuzzyGeneGroups groups;
  std::string disturbances = "ideal";  ///< ideal, realistic or a profile file
  std::string fuzzyFile;               ///< empty: default engine
  std::string baseGainsFile;           ///< empty: Gains()
  double lookahead = 0.5;
  std::vector<GeneSpec> genes;
  GaParams ga;
  TrackingSimSettings sim;
  TrackingCostWeights cost;
  std::vector<TrackingCaseSpec> training;
  std::vector<TrackingCaseSpec> validation;
  std::vector<TrackingCaseSpec> heldOut;

  /// Switches to another controller's genes (InvalidArgument when the config has none for it).
  void selectController(const std::string& name);

  static TuningConfig fromYamlFile(const std::string& path);
  /// `source` names the text in errors and is the base for relative file names.
  static TuningConfig fromYamlString(const std::string& yaml, const std::string& source);
  /// config/tuning/default.yaml under FuzzyController's config directory.
  static std::string defaultPath();
};

/// Parameter gene names per controller (fuzzy, fuzzy_ff: the gains plus lookahead).
const std::vector<std::string>& tunableParameterNames(const std::string& controller);
/// Base gains with the named genes replaced. Throws InvalidArgument for an unknown name.
Gains applyGenes(const Gains& base, const std::vector<GeneSpec>& genes,
                 const std::vector<double>& values);
/// Loads the scenes (each file once) and builds validated cases; errors name the case.
std::vector<TrackingCase> loadTrackingCases(const std::vector<TrackingCaseSpec>& specs);

}  // namespace wmrnav
