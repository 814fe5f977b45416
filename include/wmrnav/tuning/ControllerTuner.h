// Whole-controller tuning with the binary GA: fuzzy (the paper's FLC), fuzzy_ff, pure pursuit
// and Kanayama, with the same budget, cost and paths (docs/control.md, "Chromosome layout").
//
// ControllerSpace maps a decoded chromosome onto a controller:
//   parameters  the controller's named parameters (fuzzy: K_d K_theta K_vartheta K_v K_omega
//               lookahead; pure pursuit: desired_speed, lookahead_time, min/max_lookahead;
//               Kanayama: k_x k_y k_theta), each one eq. (27) gene. For fuzzy these are the
//               "scaling" group.
//   membership  (fuzzy only) per listed variable, the gaps between adjacent peaks of its
//               triangular partition, one gene each in [min, max]; the peaks are the normalised
//               cumulative gaps, so they are strictly ordered, start at the range's min and end
//               at its max whatever the bits. Symmetric variables (range [-a, a], odd number of
//               terms, symmetric peaks) get genes for the positive half only and are mirrored.
//   rules       (fuzzy only) each rule's consequent term per output, one gene of
//               ceil(log2(n_terms)) bits on [0, n_terms - 1] rounded to the nearest index, so
//               every bit pattern is a valid term. With symmetric rules only one rule of each
//               mirror pair has genes (the mirror gets the mirrored term), and a self-mirrored
//               rule keeps the zero term on a symmetric output.
// With only the scaling group on and the paper's genes, decoding equals the old FuzzyTuner
// (applyGenes), which the tests check.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/FuzzyParams.h"
#include "wmrnav/tuning/BinaryGA.h"
#include "wmrnav/tuning/TrackingCost.h"
#include "wmrnav/tuning/TuningConfig.h"

namespace wmrnav {

class ControllerSpace {
 public:
  enum class Group { kParameters, kMembership, kRules };
  struct GeneInfo {
    Group group;
    std::string target;  ///< parameter name, variable name or "output:rule"
  };

  /// `engine` is the FLL the fuzzy groups start from (ignored for the other controllers).
  ControllerSpace(const TuningConfig& config, std::shared_ptr<const CompiledFuzzyEngine> engine);

  const std::string& controller() const { return controller_; }
  const std::vector<GeneSpec>& genes() const { return genes_; }
  const std::vector<GeneInfo>& info() const { return info_; }
  /// One line per group: gene count, bits and what they encode.
  std::string layout() const;

  /// Fuzzy parameters of decoded genes (fuzzy and fuzzy_ff only).
  FuzzyParams fuzzyParams(const std::vector<double>& genes) const;
  /// The controller maker for decoded genes; the engine (if modified) is built once here.
  ControllerMaker maker(const std::vector<double>& genes) const;
  /// Parameter file text (config/gains format, readable by makeController(name, robot, file)).
  std::string paramsYaml(const std::vector<double>& genes) const;

  /// Triangular-partition peaks from gap genes (ordered and in range by construction).
  static std::vector<double> peaksFromGaps(const std::vector<double>& gaps, double min, double max,
                                           bool symmetric);

 private:
  struct MfVar {
    std::string name;
    bool output;
    int index;
    bool symmetric;
    double min, max;
    std::size_t firstGene, geneCount;
  };
  struct RuleGene {
    std::size_t rule;
    int output;
    int mirrorRule;  // -1: none
    bool mirrorFlips;
  };
  std::string controller_;
  std::vector<GeneSpec> genes_;
  std::vector<GeneInfo> info_;
  std::shared_ptr<const CompiledFuzzyEngine> engine_;
  Gains baseGains_;
  double baseLookahead_ = 0.5;
  double referenceSpeed_ = 0.5;
  std::vector<std::size_t> paramGenes_;
  std::vector<MfVar> mf_;
  std::vector<std::pair<std::size_t, RuleGene>> ruleGenes_;  // gene index, rule gene
  std::vector<std::pair<std::size_t, int>> fixedZero_;       // (rule, output) forced to mid term
};

class ControllerTuner {
 public:
  /// Loads the engine, base gains, disturbance profile and the training and validation cases.
  explicit ControllerTuner(TuningConfig config);

  const TuningConfig& config() const { return config_; }
  const ControllerSpace& space() const { return *space_; }
  const BinaryEncoding& encoding() const { return encoding_; }
  const TrackingCost& training() const { return *training_; }
  /// Null without validation cases.
  const TrackingCost* validation() const { return validation_.get(); }

  double cost(const std::vector<double>& genes) const;  ///< training; +inf if invalid
  double validationCost(const std::vector<double>& genes) const;
  GaResult run(const BinaryGA::Observer& observer = {}) const;

  struct Selection {
    std::size_t generation = 0;  ///< whose best chromosome was selected
    std::vector<double> genes;
    double trainingCost = 0.0, validationCost = 0.0;
  };
  /// Among the per-generation best chromosomes of generations 1..upTo, the one with the lowest
  /// validation cost (ties: the earlier generation). Without validation cases: the best training
  /// chromosome up to that generation. Validation costs are cached by chromosome.
  Selection select(const GaResult& run, std::size_t upTo) const;

 private:
  TuningConfig config_;
  std::unique_ptr<ControllerSpace> space_;
  BinaryEncoding encoding_;
  std::unique_ptr<TrackingCost> training_, validation_;
  mutable std::map<std::string, double> validationCache_;
};

}  // namespace wmrnav
