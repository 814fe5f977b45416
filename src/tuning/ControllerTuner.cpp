#include "wmrnav/tuning/ControllerTuner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/robot/DisturbanceProfile.h"

namespace wmrnav {
namespace {

bool isFuzzy(const std::string& c) { return c == "fuzzy" || c == "fuzzy_ff"; }

// Symmetric partition: range [-a, a], odd term count, peaks mirror each other.
bool symmetricPartition(const CompiledFuzzyEngine::Variable& v) {
  const auto p = partitionPeaks(v);
  if (!p || p->size() % 2 == 0 || std::abs(v.min + v.max) > 1e-9) return false;
  for (std::size_t i = 0; i < p->size(); ++i)
    if (std::abs((*p)[i] + (*p)[p->size() - 1 - i]) > 1e-9) return false;
  return true;
}

int bitsFor(std::size_t n) {
  int b = 1;
  while ((std::size_t{1} << b) < n) ++b;
  return b;
}

}  // namespace

std::vector<double> ControllerSpace::peaksFromGaps(const std::vector<double>& gaps, double min,
                                                   double max, bool symmetric) {
  if (gaps.empty()) throw InvalidArgument("peaksFromGaps: no gaps");
  double total = 0.0;
  for (double g : gaps) {
    if (!(g > 0.0) || !std::isfinite(g)) throw InvalidArgument("peaksFromGaps: gaps must be > 0");
    total += g;
  }
  std::vector<double> half(gaps.size() + 1, 0.0);
  double acc = 0.0;
  const double lo = symmetric ? 0.0 : min;
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    acc += gaps[i];
    half[i + 1] = lo + (max - lo) * (acc / total);
  }
  half.front() = lo;
  half.back() = max;  // exactly, whatever the rounding of the sum
  if (!symmetric) return half;
  std::vector<double> full;
  for (std::size_t i = half.size() - 1; i >= 1; --i) full.push_back(-half[i]);
  for (double q : half) full.push_back(q);
  return full;
}

ControllerSpace::ControllerSpace(const TuningConfig& cfg,
                                 std::shared_ptr<const CompiledFuzzyEngine> engine)
    : controller_(cfg.controller), engine_(std::move(engine)) {
  baseLookahead_ = cfg.lookahead;
  referenceSpeed_ = cfg.sim.referenceSpeed;
  baseGains_ = cfg.baseGainsFile.empty() ? Gains() : Gains::fromYamlFile(cfg.baseGainsFile);
  const bool fuzzy = isFuzzy(controller_);
  if (!fuzzy || cfg.groups.scaling)
    for (const auto& g : cfg.genes) {
      paramGenes_.push_back(genes_.size());
      genes_.push_back(g);
      info_.push_back({Group::kParameters, g.name});
    }
  if (fuzzy && cfg.groups.membership) {
    if (!engine_) throw InvalidArgument("ControllerSpace: no fuzzy engine");
    for (const auto& name : cfg.groups.membershipVariables) {
      MfVar v;
      v.name = name;
      v.index = engine_->inputIndex(name);
      v.output = v.index < 0;
      if (v.output) v.index = engine_->outputIndex(name);
      if (v.index < 0) throw InvalidArgument("membership: engine has no variable '" + name + "'");
      const auto& var = v.output ? engine_->output(v.index) : engine_->input(v.index);
      if (!partitionPeaks(var))
        throw InvalidArgument("membership: " + name + " is not a triangular partition");
      v.symmetric = symmetricPartition(var);
      v.min = var.min;
      v.max = var.max;
      const std::size_t n = var.terms.size();
      v.geneCount = v.symmetric ? (n - 1) / 2 : n - 1;
      v.firstGene = genes_.size();
      for (std::size_t k = 0; k < v.geneCount; ++k) {
        genes_.push_back({"mf:" + name + ":gap" + std::to_string(k + 1), cfg.groups.membershipBits,
                          cfg.groups.gapMin, cfg.groups.gapMax});
        info_.push_back({Group::kMembership, name});
      }
      mf_.push_back(v);
    }
  }
  if (fuzzy && cfg.groups.rules) {
    if (!engine_) throw InvalidArgument("ControllerSpace: no fuzzy engine");
    const std::size_t nr = engine_->numRules();
    std::vector<bool> symIn(engine_->numInputs()), symOut(engine_->numOutputs());
    for (std::size_t i = 0; i < symIn.size(); ++i) symIn[i] = symmetricPartition(engine_->input(i));
    for (std::size_t i = 0; i < symOut.size(); ++i)
      symOut[i] = symmetricPartition(engine_->output(i));
    auto key = [&](std::size_t r, bool mirrored) {
      auto a = engine_->rule(r).antecedent;
      if (mirrored)
        for (auto& [var, term] : a)
          if (symIn[var]) term = static_cast<int>(engine_->input(var).terms.size()) - 1 - term;
      std::sort(a.begin(), a.end());
      return a;
    };
    for (std::size_t r = 0; r < nr; ++r) {
      const auto view = engine_->rule(r);
      int mirror = -1;
      if (cfg.groups.symmetricRules) {
        if (!view.conjunctive)
          throw InvalidArgument("rules: symmetric tuning needs `and` rules (rule " +
                                std::to_string(r + 1) + ")");
        const auto want = key(r, true);
        for (std::size_t q = 0; q < nr && mirror < 0; ++q)
          if (key(q, false) == want) mirror = static_cast<int>(q);
        if (mirror < 0)
          throw InvalidArgument("rules: rule " + std::to_string(r + 1) +
                                " has no mirror rule (set rules.symmetric: false)");
        if (mirror < static_cast<int>(r)) continue;  // genes live on the first of the pair
      }
      for (const auto& [o, term] : view.consequent) {
        (void)term;
        const std::size_t nt = engine_->output(o).terms.size();
        if (mirror == static_cast<int>(r) && symOut[o]) {
          fixedZero_.push_back({r, o});
          continue;
        }
        ruleGenes_.push_back({genes_.size(), RuleGene{r, o, mirror, symOut[o] != 0}});
        genes_.push_back({"rule" + std::to_string(r + 1) + ":" + engine_->output(o).name,
                          bitsFor(nt), 0.0, static_cast<double>(nt - 1)});
        info_.push_back({Group::kRules, engine_->output(o).name + ":" + std::to_string(r + 1)});
      }
    }
  }
  if (genes_.empty()) throw InvalidArgument("tuning: no genes (all groups off?)");
}

std::string ControllerSpace::layout() const {
  std::ostringstream out;
  std::size_t counts[3] = {0, 0, 0}, bits[3] = {0, 0, 0};
  for (std::size_t i = 0; i < genes_.size(); ++i) {
    const int g = static_cast<int>(info_[i].group);
    ++counts[g];
    bits[g] += static_cast<std::size_t>(genes_[i].bits);
  }
  const char* names[3] = {"parameters", "membership", "rules"};
  out << controller_ << ":";
  for (int g = 0; g < 3; ++g)
    if (counts[g]) out << " " << names[g] << " " << counts[g] << " genes/" << bits[g] << " bits;";
  return out.str();
}

FuzzyParams ControllerSpace::fuzzyParams(const std::vector<double>& x) const {
  if (x.size() != genes_.size()) throw InvalidArgument("ControllerSpace: gene count mismatch");
  FuzzyParams p;
  p.gains = baseGains_;
  double lookahead = baseLookahead_;
  for (std::size_t i : paramGenes_) {
    const std::string& n = genes_[i].name;
    if (n == "lookahead")
      lookahead = x[i];
    else
      p.gains = applyGenes(p.gains, {genes_[i]}, {x[i]});
  }
  p.lookahead = lookahead;
  for (const MfVar& v : mf_) {
    std::vector<double> gaps(x.begin() + static_cast<long>(v.firstGene),
                             x.begin() + static_cast<long>(v.firstGene + v.geneCount));
    p.peaks[v.name] = peaksFromGaps(gaps, v.min, v.max, v.symmetric);
  }
  if (!ruleGenes_.empty() || !fixedZero_.empty()) {
    std::map<int, std::vector<int>> terms;  // output -> term per rule
    for (std::size_t r = 0; r < engine_->numRules(); ++r)
      for (const auto& [o, t] : engine_->rule(r).consequent) {
        auto& v = terms[o];
        v.resize(engine_->numRules(), 0);
        v[r] = t;
      }
    for (const auto& [gi, rg] : ruleGenes_) {
      const int nt = static_cast<int>(engine_->output(rg.output).terms.size());
      const int t = std::clamp(static_cast<int>(std::lround(x[gi])), 0, nt - 1);
      terms[rg.output][rg.rule] = t;
      if (rg.mirrorRule >= 0 && rg.mirrorRule != static_cast<int>(rg.rule))
        terms[rg.output][static_cast<std::size_t>(rg.mirrorRule)] = rg.mirrorFlips ? nt - 1 - t : t;
    }
    for (const auto& [r, o] : fixedZero_)
      terms[o][r] = static_cast<int>(engine_->output(o).terms.size()) / 2;
    for (const auto& [o, v] : terms) {
      auto& names = p.consequents[engine_->output(o).name];
      for (int t : v) names.push_back(engine_->output(o).termNames[static_cast<std::size_t>(t)]);
    }
  }
  return p;
}

namespace {
// The decoded parameter genes of pure pursuit or Kanayama onto `o` (names as in config/gains
// files, numberFields).
template <class Options>
Options optionsFromGenes(Options o, const std::vector<GeneSpec>& genes,
                         const std::vector<std::size_t>& paramGenes, const std::vector<double>& x) {
  const auto fields = numberFields(o);
  for (std::size_t i : paramGenes) {
    auto it = std::find_if(fields.begin(), fields.end(),
                           [&](const auto& f) { return f.first == genes[i].name; });
    if (it == fields.end())
      throw InvalidArgument("ControllerSpace: no parameter '" + genes[i].name + "'");
    *it->second = x[i];
  }
  return o;
}

PurePursuitOptions purePursuitFromGenes(const std::vector<GeneSpec>& genes,
                                        const std::vector<std::size_t>& paramGenes,
                                        double referenceSpeed, const std::vector<double>& x) {
  PurePursuitOptions o;
  o.desiredSpeed = referenceSpeed;
  return optionsFromGenes(o, genes, paramGenes, x);
}

KanayamaOptions kanayamaFromGenes(const std::vector<GeneSpec>& genes,
                                  const std::vector<std::size_t>& paramGenes, double referenceSpeed,
                                  const std::vector<double>& x) {
  KanayamaOptions o;
  o.referenceSpeed = referenceSpeed;
  return optionsFromGenes(o, genes, paramGenes, x);
}
}  // namespace

ControllerMaker ControllerSpace::maker(const std::vector<double>& x) const {
  if (x.size() != genes_.size()) throw InvalidArgument("ControllerSpace: gene count mismatch");
  if (isFuzzy(controller_)) {
    const FuzzyParams p = fuzzyParams(x);
    auto engine = p.apply(engine_);
    FuzzyControllerOptions opt;
    opt.lookahead = *p.lookahead;
    opt.curvatureFeedForward = controller_ == "fuzzy_ff";
    opt.referenceSpeed = referenceSpeed_;
    const Gains g = p.gains;
    return [engine, g, opt](const RobotDescription& robot) -> std::unique_ptr<Controller> {
      return std::make_unique<FuzzyController>(robot, engine, g, opt);
    };
  }
  if (controller_ == "pure_pursuit") {
    const PurePursuitOptions o = purePursuitFromGenes(genes_, paramGenes_, referenceSpeed_, x);
    return [o](const RobotDescription& robot) -> std::unique_ptr<Controller> {
      return std::make_unique<PurePursuit>(robot, o);
    };
  }
  const KanayamaOptions o = kanayamaFromGenes(genes_, paramGenes_, referenceSpeed_, x);
  return [o](const RobotDescription& robot) -> std::unique_ptr<Controller> {
    return std::make_unique<KanayamaController>(robot, o);
  };
}

std::string ControllerSpace::paramsYaml(const std::vector<double>& x) const {
  if (isFuzzy(controller_)) return fuzzyParams(x).toYaml();
  if (controller_ == "pure_pursuit") {
    const PurePursuitOptions o = purePursuitFromGenes(genes_, paramGenes_, referenceSpeed_, x);
    return toYaml(o);
  }
  const KanayamaOptions o = kanayamaFromGenes(genes_, paramGenes_, referenceSpeed_, x);
  return toYaml(o);
}

// ---------------------------------------------------------------------------------------------

namespace {
std::shared_ptr<const CompiledFuzzyEngine> engineOf(const TuningConfig& c) {
  return c.fuzzyFile.empty() ? FuzzyController::defaultEngine()
                             : std::make_shared<const CompiledFuzzyEngine>(
                                   CompiledFuzzyEngine::fromFllFile(c.fuzzyFile));
}
TuningConfig withDisturbances(TuningConfig c) {
  c.sim.disturbances.apply(DisturbanceProfile::named(
      c.disturbances, FuzzyController::configPath("robots/realistic.yaml")));
  return c;
}
}  // namespace

ControllerTuner::ControllerTuner(TuningConfig config)
    : config_(withDisturbances(std::move(config))),
      space_(std::make_unique<ControllerSpace>(config_, engineOf(config_))),
      encoding_(space_->genes()) {
  training_ = std::make_unique<TrackingCost>(loadTrackingCases(config_.training), config_.cost,
                                             config_.sim);
  if (!config_.validation.empty())
    validation_ = std::make_unique<TrackingCost>(loadTrackingCases(config_.validation),
                                                 config_.cost, config_.sim);
}

double ControllerTuner::cost(const std::vector<double>& genes) const {
  try {
    return training_->cost(space_->maker(genes));
  } catch (const InvalidArgument&) {
    return std::numeric_limits<double>::infinity();  // e.g. min_lookahead > max_lookahead
  }
}

double ControllerTuner::validationCost(const std::vector<double>& genes) const {
  if (!validation_) throw InvalidArgument("tuning: no validation cases");
  try {
    return validation_->cost(space_->maker(genes));
  } catch (const InvalidArgument&) {
    return std::numeric_limits<double>::infinity();
  }
}

GaResult ControllerTuner::run(const BinaryGA::Observer& observer) const {
  const BinaryGA ga(encoding_, config_.ga);
  return ga.minimize([this](const std::vector<double>& x) { return cost(x); }, observer);
}

ControllerTuner::Selection ControllerTuner::select(const GaResult& run, std::size_t upTo) const {
  if (run.history.empty()) throw InvalidArgument("tuning: empty GA history");
  upTo = std::min(upTo, run.history.size());
  Selection best;
  bool have = false;
  for (std::size_t g = 0; g < upTo; ++g) {
    const GenerationStats& s = run.history[g];
    double v;
    if (validation_) {
      const std::string key(s.bestChromosome.begin(), s.bestChromosome.end());
      auto it = validationCache_.find(key);
      if (it == validationCache_.end())
        it = validationCache_.emplace(key, validationCost(s.bestGenes)).first;
      v = it->second;
    } else {
      v = s.bestCost;
    }
    if (!have || v < best.validationCost) {
      best.generation = s.generation;
      best.genes = s.bestGenes;
      best.trainingCost = s.bestCost;
      best.validationCost = v;
      have = true;
    }
  }
  return best;
}

}  // namespace wmrnav
