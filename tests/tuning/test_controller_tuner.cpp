#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "TestData.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/tuning/ControllerTuner.h"
#include "wmrnav/tuning/FuzzyTuner.h"
#include "wmrnav/tuning/Rng.h"
#include "wmrnav/tuning/TuningConfig.h"

using namespace wmrnav;

namespace {
std::string configDir() { return (test::sourceDir() / "config" / "tuning").string(); }

std::string config(const std::string& extra) {
  return R"(
genes:
  - {name: K_v,     bits: 6, min: 0.2, max: 1.0}
  - {name: K_omega, bits: 6, min: 0.5, max: 4.0}
ga: {population: 6, generations: 3, elitism: 1, seed: 4, cache: run, threads: 1}
training:
  - name: east
    scene: ../../maps/default.yaml
    waypoints: [[15.2, 5.5], [15.2, 7.5], [15.2, 10.0], [16.0, 11.2], [19.0, 11.2]]
)" + extra;
}

std::vector<double> randomGenes(const ControllerSpace& s, Rng& rng) {
  std::vector<double> x;
  for (const auto& g : s.genes()) {
    const double levels = std::ldexp(1.0, g.bits) - 1.0;
    x.push_back(g.lower + std::floor(rng.uniform() * (levels + 1)) * (g.upper - g.lower) / levels);
  }
  return x;
}
}  // namespace

TEST(ControllerSpace, PeaksFromGapsAreOrderedAndSpanTheRange) {
  const auto p = ControllerSpace::peaksFromGaps({0.1, 1.0, 0.4}, 0.0, 1.0, false);
  ASSERT_EQ(p.size(), 4U);
  EXPECT_EQ(p.front(), 0.0);
  EXPECT_EQ(p.back(), 1.0);
  EXPECT_NEAR(p[1], 0.1 / 1.5, 1e-15);
  const auto s = ControllerSpace::peaksFromGaps({0.2, 0.2, 0.6}, -1.0, 1.0, true);
  ASSERT_EQ(s.size(), 7U);
  EXPECT_EQ(s.front(), -1.0);
  EXPECT_EQ(s[3], 0.0);
  EXPECT_EQ(s.back(), 1.0);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(s[i], -s[6 - i]);
  EXPECT_THROW(ControllerSpace::peaksFromGaps({0.0, 1.0}, 0, 1, false), InvalidArgument);
}

TEST(ControllerSpace, MembershipGenesKeepEveryPartitionOrderedAndInRange) {
  const TuningConfig cfg =
      TuningConfig::fromYamlString(config("groups: {scaling: true, membership: true}\n"
                                          "membership: {bits: 4, min: 0.1, max: 1.0}\n"),
                                   configDir() + "/t.yaml");
  const auto engine = FuzzyController::defaultEngine();
  const ControllerSpace space(cfg, engine);
  // d_e, ds1: 3 gaps each; vartheta_e, ds2 (symmetric, 7 terms): 3 each; + 2 scaling genes.
  EXPECT_EQ(space.genes().size(), 2U + 3 + 3 + 3 + 3);
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    // Extreme bit patterns too: all genes at a bound.
    std::vector<double> x = randomGenes(space, rng);
    if (trial < 2)
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = trial == 0 ? space.genes()[i].lower : space.genes()[i].upper;
    const FuzzyParams p = space.fuzzyParams(x);
    ASSERT_EQ(p.peaks.size(), 4U);
    for (const auto& [name, peaks] : p.peaks) {
      int vi = engine->inputIndex(name);
      const auto& var = vi >= 0 ? engine->input(vi) : engine->output(engine->outputIndex(name));
      ASSERT_EQ(peaks.size(), var.terms.size()) << name;
      EXPECT_EQ(peaks.front(), var.min) << name;
      EXPECT_EQ(peaks.back(), var.max) << name;
      for (std::size_t i = 1; i < peaks.size(); ++i) EXPECT_LT(peaks[i - 1], peaks[i]) << name;
    }
    // The engine accepts them and every output stays inside its range.
    const auto e = p.apply(engine);
    double in[3] = {rng.uniform(), 2 * rng.uniform() - 1, 2 * rng.uniform() - 1}, out[2];
    e->evaluate(in, out);
    for (int o = 0; o < 2; ++o) {
      EXPECT_GE(out[o], e->output(o).min);
      EXPECT_LE(out[o], e->output(o).max);
    }
  }
}

TEST(ControllerSpace, RuleGenesMapToValidTermsAndKeepTheMirrorSymmetry) {
  const TuningConfig cfg = TuningConfig::fromYamlString(
      config("groups: {scaling: false, rules: true}\n"), configDir() + "/t.yaml");
  const auto engine = FuzzyController::defaultEngine();
  const ControllerSpace space(cfg, engine);
  for (const auto& g : space.genes()) {
    EXPECT_EQ(g.lower, 0.0);
    EXPECT_GE(std::ldexp(1.0, g.bits), g.upper + 1.0);  // enough bits for every term
  }
  Rng rng(5);
  const int ds2 = engine->outputIndex("ds2");
  for (int trial = 0; trial < 100; ++trial) {
    const FuzzyParams p = space.fuzzyParams(randomGenes(space, rng));
    ASSERT_EQ(p.consequents.size(), 2U);
    for (const auto& [out, terms] : p.consequents) {
      ASSERT_EQ(terms.size(), engine->numRules());
      const auto& var = engine->output(engine->outputIndex(out));
      for (const auto& t : terms) EXPECT_GE(var.termIndex(t), 0) << t;
    }
    // Mirror symmetry of the default rule base survives: ds2(mirrored input) = -ds2(input).
    const auto e = p.apply(engine);
    double a[3] = {0.3, 0.4, -0.25}, b[3] = {0.3, -0.4, 0.25}, oa[2], ob[2];
    e->evaluate(a, oa);
    e->evaluate(b, ob);
    EXPECT_NEAR(oa[ds2], -ob[ds2], 1e-9);
    EXPECT_NEAR(oa[1 - ds2], ob[1 - ds2], 1e-9);
  }
  // The params file round-trips into the same engine behaviour.
  const std::vector<double> x = randomGenes(space, rng);
  const FuzzyParams p = space.fuzzyParams(x);
  const FuzzyParams q = FuzzyParams::fromYamlString(p.toYaml());
  EXPECT_EQ(p.consequents, q.consequents);
  EXPECT_EQ(p.gains, q.gains);
}

TEST(ControllerTuner, PaperPresetReproducesTheScalingFactorGa) {
  // Scaling factors only (the paper's experiment): same genes, same costs, same GA run as the
  // original FuzzyTuner (eq. 27 decoding of the five gains).
  const TuningConfig cfg = TuningConfig::fromYamlString(config(""), configDir() + "/t.yaml");
  const FuzzyTuner paper(cfg);
  const ControllerTuner tuner(cfg);
  ASSERT_EQ(tuner.space().genes().size(), 2U);
  EXPECT_EQ(tuner.encoding().totalBits(), paper.encoding().totalBits());
  EXPECT_EQ(tuner.cost({0.6, 2.5}), paper.cost({0.6, 2.5}));
  const GaResult a = paper.run(), b = tuner.run();
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.bestCost, b.bestCost);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g)
    EXPECT_EQ(a.history[g].averageFitness, b.history[g].averageFitness);
  // The shipped paper preset still parses and decodes to the five gains.
  const ControllerSpace s(TuningConfig::fromYamlFile(configDir() + "/default.yaml"),
                          FuzzyController::defaultEngine());
  EXPECT_EQ(s.genes().size(), 5U);
}

TEST(ControllerTuner, SelectionUsesValidationCostsAndNeverLooksPastTheCheckpoint) {
  const TuningConfig cfg = TuningConfig::fromYamlString(config(R"(validation:
  - name: west
    scene: ../../maps/default.yaml
    waypoints: [[4.5, 1.0], [4.5, 3.5], [4.6, 5.0], [4.6, 7.5], [3.0, 8.5]]
)"),
                                                        configDir() + "/t.yaml");
  const ControllerTuner tuner(cfg);
  const GaResult r = tuner.run();
  const auto s1 = tuner.select(r, 1), s3 = tuner.select(r, 3);
  EXPECT_EQ(s1.generation, 1U);
  EXPECT_LE(s3.validationCost, s1.validationCost);
  EXPECT_EQ(s3.validationCost, tuner.validationCost(s3.genes));
  for (std::size_t g = 0; g < 3; ++g)
    EXPECT_LE(s3.validationCost, tuner.validationCost(r.history[g].bestGenes));
}

TEST(ControllerTuner, TunesTheBaselinesWithTheSameMachinery) {
  // A list of genes is for the configured controller: fuzzy gains are not Kanayama's.
  EXPECT_THROW(
      TuningConfig::fromYamlString(config("controller: kanayama\n"), configDir() + "/t.yaml"),
      ParseError);
  const std::string yaml = R"(
controller: kanayama
genes:
  kanayama: [{name: k_x, bits: 4, min: 1, max: 10}, {name: k_y, bits: 4, min: 5, max: 50},
             {name: k_theta, bits: 4, min: 1, max: 10}]
  pure_pursuit: [{name: desired_speed, bits: 4, min: 0.3, max: 0.8},
                 {name: lookahead_time, bits: 4, min: 0.5, max: 3}]
ga: {population: 4, generations: 2, seed: 2, threads: 1}
training:
  - name: east
    scene: ../../maps/default.yaml
    waypoints: [[15.2, 5.5], [15.2, 7.5], [15.2, 10.0], [16.0, 11.2], [19.0, 11.2]]
)";
  TuningConfig k = TuningConfig::fromYamlString(yaml, configDir() + "/t.yaml");
  const ControllerTuner kt(k);
  const std::vector<double> x = {5.0, 20.0, 4.0};
  const KanayamaOptions o = kanayamaOptionsFromYaml(kt.space().paramsYaml(x), "<k>");
  EXPECT_EQ(o.Kx, 5.0);
  EXPECT_EQ(o.Ky, 20.0);
  EXPECT_EQ(o.Ktheta, 4.0);
  EXPECT_TRUE(std::isfinite(kt.cost(x)));
  k.selectController("pure_pursuit");
  const ControllerTuner pt(k);
  const PurePursuitOptions p = purePursuitOptionsFromYaml(pt.space().paramsYaml({0.4, 2.0}), "<p>");
  EXPECT_EQ(p.desiredSpeed, 0.4);
  EXPECT_EQ(p.lookaheadTime, 2.0);
  EXPECT_THROW(k.selectController("fuzzy_ff"), InvalidArgument);
}

TEST(ControllerSpace, ParameterGenesAreParameterFileFields) {
  // The tuner decodes parameter genes through numberFields: every tunable name must be one.
  const auto names = [](auto&& fields) {
    std::set<std::string> out;
    for (const auto& f : fields) out.insert(f.first);
    return out;
  };
  PurePursuitOptions pp;
  KanayamaOptions kan;
  const auto ppNames = names(numberFields(pp)), kanNames = names(numberFields(kan));
  for (const auto& n : tunableParameterNames("pure_pursuit")) EXPECT_TRUE(ppNames.count(n)) << n;
  for (const auto& n : tunableParameterNames("kanayama")) EXPECT_TRUE(kanNames.count(n)) << n;
  Gains g;
  for (const auto& n : tunableParameterNames("fuzzy"))
    EXPECT_TRUE(n == "lookahead" || g.byName(n) != nullptr) << n;
}
