// Tuning configuration (config/tuning/*.yaml): what the GA tunes (the genes of one controller,
// for the fuzzy ones also membership functions and rules), how (GaConfig), on which paths
// (training, validation, held-out cases) and with which simulation and cost. Every key:
// docs/control.md, "Tuning configuration". Relative file names resolve against the
// config file's folder. Errors: ParseError with file and line.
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
