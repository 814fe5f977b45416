#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "TestData.h"
#include "wmrnav/control/FuzzyEngine.h"
#include "wmrnav/control/FuzzyliteEngine.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

std::string fll(const char* name) { return (test::sourceDir() / "config/fuzzy" / name).string(); }

// Compiled evaluator vs fuzzylite itself on uniformly random inputs over (slightly beyond) the
// input ranges: the brief allows 1 % of each output's range; we expect rounding-level agreement.
void compareWithFuzzylite(const std::string& path, int n, unsigned seed) {
  const CompiledFuzzyEngine compiled = CompiledFuzzyEngine::fromFllFile(path);
  FuzzyliteEngine reference = FuzzyliteEngine::fromFllFile(path);
  ASSERT_EQ(compiled.numInputs(), reference.numInputs());
  ASSERT_EQ(compiled.numOutputs(), reference.numOutputs());
  std::mt19937 rng(seed);
  std::vector<double> in(compiled.numInputs()), a(compiled.numOutputs()), b(a.size());
  std::vector<double> maxDiff(a.size(), 0.0);
  for (int k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto& v = compiled.input(i);
      const double pad = 0.05 * (v.max - v.min);
      in[i] = std::uniform_real_distribution<double>(v.min - pad, v.max + pad)(rng);
    }
    // A share of exact vertex values: ties at MF vertices are where implementations differ.
    if (k % 10 == 0) in[k % in.size()] = compiled.input(k % in.size()).min;
    compiled.evaluate(in.data(), a.data());
    reference.evaluate(in.data(), b.data());
    for (std::size_t o = 0; o < a.size(); ++o) {
      ASSERT_TRUE(std::isfinite(a[o]));
      ASSERT_TRUE(std::isfinite(b[o])) << "fuzzylite gave a non-finite output";
      maxDiff[o] = std::max(maxDiff[o], std::abs(a[o] - b[o]));
    }
  }
  for (std::size_t o = 0; o < a.size(); ++o) {
    const double range = compiled.output(o).max - compiled.output(o).min;
    EXPECT_LE(maxDiff[o], 0.01 * range) << compiled.output(o).name;
    EXPECT_LE(maxDiff[o], 1e-9 * range) << compiled.output(o).name << " (rounding level)";
  }
}

TEST(CompiledFuzzyEngine, MatchesFuzzyliteOnDefaultTracker) {
  compareWithFuzzylite(fll("path_tracker.fll"), 20000, 1);
}

TEST(CompiledFuzzyEngine, MatchesFuzzyliteOnLiteralTable) {
  compareWithFuzzylite(fll("path_tracker_literal.fll"), 10000, 2);
}

TEST(CompiledFuzzyEngine, ReadsTheTrackerDefinition) {
  const auto e = CompiledFuzzyEngine::fromFllFile(fll("path_tracker.fll"));
  ASSERT_EQ(e.numInputs(), 3u);
  ASSERT_EQ(e.numOutputs(), 2u);
  EXPECT_EQ(e.input(0).name, "d_e");
  EXPECT_EQ(e.input(0).terms.size(), 4u);
  EXPECT_EQ(e.input(1).terms.size(), 3u);
  EXPECT_EQ(e.input(2).terms.size(), 7u);
  EXPECT_EQ(e.output(1).terms.size(), 7u);
  EXPECT_EQ(e.numRules(), 28u + 12u);
  EXPECT_EQ(e.outputIndex("ds2"), 1);
  EXPECT_EQ(e.inputIndex("nope"), -1);
  // Calibration: the symmetric output keeps 0 and maps its outer centroids to +-1.
  EXPECT_NEAR(e.calibrationLow(1), -e.calibrationHigh(1), 1e-12);
  EXPECT_NEAR(e.calibrate(1, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(e.calibrate(1, e.calibrationHigh(1)), 1.0, 1e-12);
  EXPECT_NEAR(e.calibrate(0, e.calibrationLow(0)), 0.0, 1e-12);
  EXPECT_EQ(e.calibrate(0, -5.0), 0.0);
}

TEST(CompiledFuzzyEngine, SupportsOtherTermsOrAndWeights) {
  const std::string text = R"(Engine: mix
InputVariable: a
  enabled: true
  range: 0.000 10.000
  term: LO Ramp 5.000 0.000
  term: MID Trapezoid 2.000 4.000 6.000 8.000 0.8
  term: HI Ramp 5.000 10.000
InputVariable: b
  enabled: true
  range: -1.000 1.000
  term: NEG Rectangle -1.000 0.000
  term: POS Triangle 0.000 1.000 1.000
OutputVariable: y
  enabled: true
  range: -2.000 2.000
  aggregation: Maximum
  defuzzifier: Centroid 150
  default: 0.500
  term: DOWN Trapezoid -2.000 -2.000 -1.000 0.000
  term: FLAT Triangle -1.000 0.000 1.000
  term: UP Ramp 0.000 2.000
RuleBlock: r
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if a is LO or b is NEG then y is DOWN
  rule: if a is MID and (b is POS or b is NEG) then y is FLAT with 0.7
  rule: if a is HI and b is POS then y is UP
)";
  const auto c = CompiledFuzzyEngine::fromFllString(text, "mix.fll");
  FuzzyliteEngine f = FuzzyliteEngine::fromFllString(text, "mix.fll");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ua(-0.5, 10.5), ub(-1.1, 1.1);
  for (int k = 0; k < 5000; ++k) {
    const double in[2] = {ua(rng), ub(rng)};
    double a = 0, b = 0;
    c.evaluate(in, &a);
    f.evaluate(in, &b);
    ASSERT_NEAR(a, b, 1e-9) << in[0] << " " << in[1];
  }
}

TEST(CompiledFuzzyEngine, RejectsBadInputWithFileName) {
  try {
    CompiledFuzzyEngine::fromFllFile("/nonexistent/tracker.fll");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/tracker.fll");
  }
  const std::string hedge = R"(Engine: h
InputVariable: a
  range: 0 1
  term: LO Triangle 0 0 1
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: 0
  term: LO Triangle 0 0 1
RuleBlock: r
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if a is very LO then y is LO
)";
  try {
    CompiledFuzzyEngine::fromFllString(hedge, "hedge.fll");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "hedge.fll");
    EXPECT_NE(e.position().find("rule 1"), std::string::npos) << e.what();
  }
  std::string gauss = hedge;
  gauss.replace(gauss.find("Triangle 0 0 1"), 14, "Gaussian 0.5 0.2");
  EXPECT_THROW(CompiledFuzzyEngine::fromFllString(gauss, "g.fll"), ParseError);
  EXPECT_THROW(CompiledFuzzyEngine::fromFllString("Engine: x\nInputVariable: \n  range: a b\n"),
               ParseError);
}

}  // namespace
}  // namespace wmrnav
