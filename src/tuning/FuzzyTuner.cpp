#include "wmrnav/tuning/FuzzyTuner.h"

#include <limits>

#include "wmrnav/core/Error.h"

namespace wmrnav {

FuzzyTuner::FuzzyTuner(TuningConfig config)
    : config_(std::move(config)), encoding_(config_.genes) {
  engine_ = config_.fuzzyFile.empty()
                ? FuzzyController::defaultEngine()
                : std::make_shared<const CompiledFuzzyEngine>(
                      CompiledFuzzyEngine::fromFllFile(config_.fuzzyFile));
  base_ = config_.baseGainsFile.empty() ? Gains() : Gains::fromYamlFile(config_.baseGainsFile);
  training_ = std::make_unique<TrackingCost>(loadTrackingCases(config_.training), config_.cost,
                                             config_.sim);
}

Gains FuzzyTuner::gainsOf(const std::vector<double>& genes) const {
  return applyGenes(base_, config_.genes, genes);
}

ControllerMaker FuzzyTuner::fuzzyMaker(const Gains& gains) const {
  FuzzyControllerOptions opt;
  opt.lookahead = config_.lookahead;
  auto engine = engine_;
  return [engine, gains, opt](const RobotDescription& robot) -> std::unique_ptr<Controller> {
    return std::make_unique<FuzzyController>(robot, engine, gains, opt);
  };
}

double FuzzyTuner::cost(const std::vector<double>& genes) const {
  const Gains g = gainsOf(genes);
  if (!g.invalidReason().empty()) return std::numeric_limits<double>::infinity();
  return training_->cost(fuzzyMaker(g));
}

GaResult FuzzyTuner::run(const BinaryGA::Observer& observer) const {
  const BinaryGA ga(encoding_, config_.ga);
  return ga.minimize([this](const std::vector<double>& x) { return cost(x); }, observer);
}

}  // namespace wmrnav
