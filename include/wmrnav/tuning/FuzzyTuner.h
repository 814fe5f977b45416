// The paper's GA + FLC combination: a binary GA over the fuzzy tracker's scaling factors,
// minimising TrackingCost on the training paths of a TuningConfig.
#pragma once

#include <memory>
#include <vector>

#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/tuning/BinaryGA.h"
#include "wmrnav/tuning/TrackingCost.h"
#include "wmrnav/tuning/TuningConfig.h"

namespace wmrnav {

class FuzzyTuner {
 public:
  /// Loads the FLL, the base gains and the training cases (ParseError / GeometryError).
  explicit FuzzyTuner(TuningConfig config);

  const TuningConfig& config() const { return config_; }
  const BinaryEncoding& encoding() const { return encoding_; }
  const TrackingCost& training() const { return *training_; }
  std::shared_ptr<const CompiledFuzzyEngine> engine() const { return engine_; }

  Gains gainsOf(const std::vector<double>& genes) const;
  /// Fuzzy controllers with these gains (and the config's look-ahead).
  ControllerMaker fuzzyMaker(const Gains& gains) const;
  /// Training cost of decoded genes; invalid gains (non-positive) cost +inf. Thread-safe.
  double cost(const std::vector<double>& genes) const;
  /// Runs the GA with config().ga.
  GaResult run(const BinaryGA::Observer& observer = {}) const;

 private:
  TuningConfig config_;
  BinaryEncoding encoding_;
  std::shared_ptr<const CompiledFuzzyEngine> engine_;
  Gains base_;
  std::unique_ptr<TrackingCost> training_;
};

}  // namespace wmrnav
