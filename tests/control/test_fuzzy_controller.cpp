#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "TestData.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/FuzzyParams.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

std::shared_ptr<const CompiledFuzzyEngine> literalEngine() {
  static const auto e =
      std::make_shared<const CompiledFuzzyEngine>(CompiledFuzzyEngine::fromFllFile(
          (test::sourceDir() / "config/fuzzy/path_tracker_literal.fll").string()));
  return e;
}

// Raw evaluation on normalised inputs (d, theta, vartheta) -> calibrated (ds1, ds2).
std::pair<double, double> eval(const CompiledFuzzyEngine& e, double d, double th, double vt) {
  const double in[3] = {d, th, vt};
  double out[2];
  e.evaluate(in, out);
  return {e.calibrate(0, out[0]), e.calibrate(1, out[1])};
}

TEST(FuzzyController, ErrorsFollowEquation31) {
  // Robot at (1, 1) facing +y (its left is -x); target at (0, 2): 1 m ahead, 1 m left.
  const auto e = FuzzyController::errors(Pose2(0, 2, kPi), Pose2(1, 1, kPi / 2));
  EXPECT_NEAR(e.d, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(e.vartheta, kPi / 4, 1e-12);  // ahead-left
  EXPECT_NEAR(e.theta, kPi / 2, 1e-12);
  const auto b = FuzzyController::errors(Pose2(-1, 0, 0.1), Pose2(0, 0, 0));
  EXPECT_NEAR(b.vartheta, kPi, 1e-12);  // straight behind: wrapped to +pi
  EXPECT_NEAR(b.theta, 0.1, 1e-12);
  EXPECT_EQ(FuzzyController::errors(Pose2(0, 0, 0), Pose2(0, 0, 0)).vartheta, 0.0);
}

TEST(FuzzyController, DefaultRuleBaseIsMirrorSymmetric) {
  const auto& e = *FuzzyController::defaultEngine();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0, 1), u11(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const double d = u01(rng), th = u11(rng), vt = u11(rng);
    const auto a = eval(e, d, th, vt), b = eval(e, d, -th, -vt);
    ASSERT_NEAR(a.first, b.first, 1e-9);
    ASSERT_NEAR(a.second, -b.second, 1e-9);
  }
  // The literal table is not: (vartheta PS, d ZE) gives ZE where NS gives NS.
  const auto& l = *literalEngine();
  EXPECT_NEAR(eval(l, 0.0, 0.0, 0.1).second, 0.0, 1e-9);
  EXPECT_LT(eval(l, 0.0, 0.0, -0.1).second, -0.1);
}

TEST(FuzzyController, NearTheTargetOnlyTurnsWithThetaSituationS2) {
  const auto& e = *FuzzyController::defaultEngine();
  for (double th : {-1.0, -0.5, -0.2, 0.2, 0.5, 1.0}) {
    const auto o = eval(e, 0.0, th, 0.0);
    EXPECT_NEAR(o.first, 0.0, 1e-12) << th;  // ds1 -> 0
    EXPECT_GT(o.second * th, 0.0) << th;     // ds2 follows theta_e
  }
  EXPECT_GT(eval(e, 0.0, 1.0, 0.0).second, eval(e, 0.0, 0.3, 0.0).second);
  // S1: target ahead and aligned: full forward, no turning, speed grows with d_e (S5).
  const auto near = eval(e, 0.5, 0.0, 0.0), far = eval(e, 1.0, 0.0, 0.0);
  EXPECT_NEAR(near.second, 0.0, 1e-12);
  EXPECT_GT(far.first, near.first);
  EXPECT_NEAR(far.first, 1.0, 1e-12);
}

TEST(FuzzyController, NoDeadZoneTargetFarBehindStillTurns) {
  const auto& e = *FuzzyController::defaultEngine();
  for (double vt : {-1.0, -0.95, 0.95, 1.0})
    for (double th : {-1.0, 0.0, 1.0})
      for (double d : {0.8, 1.0}) {
        const auto o = eval(e, d, th, vt);
        EXPECT_GT(std::abs(o.second), 0.1) << "d=" << d << " theta=" << th << " vartheta=" << vt;
        // Turns towards the target side (theta_e opposing can only weaken it).
        if (th == 0.0) {
          EXPECT_GT(o.second * vt, 0.0);
        }
      }
  // Tracking regime (d_e at or beyond PM): the robot never stands still.
  for (double d = 0.67; d <= 1.0; d += 0.0825)
    for (double th = -1.0; th <= 1.0; th += 0.1)
      for (double vt = -1.0; vt <= 1.0; vt += 0.05) {
        const auto o = eval(e, d, th, vt);
        EXPECT_GT(std::abs(o.first) + std::abs(o.second), 0.05) << d << " " << th << " " << vt;
      }
  // The literal table has the dead zone: far and straight behind, theta_e Z: no turning.
  EXPECT_NEAR(eval(*literalEngine(), 1.0, 0.0, 1.0).second, 0.0, 1e-9);
}

TEST(FuzzyController, GainsScaleAndClampInputs) {
  RobotDescription robot;
  Gains g;
  g.Kv = 0.8;
  g.Komega = 3.0;
  FuzzyController c(robot, FuzzyController::defaultEngine(), g);
  const Twist far = c.fuzzyTwist({100.0, 0.0, 0.0});  // clamped to d_e = 1 -> PB -> K_v
  EXPECT_NEAR(far.v, 0.8, 1e-12);
  EXPECT_NEAR(far.omega, 0.0, 1e-12);
  const Twist turn = c.fuzzyTwist({0.0, 50.0, 0.0});  // clamped theta_e = 1
  EXPECT_NEAR(turn.v, 0.0, 1e-12);
  EXPECT_GT(turn.omega, 0.0);
  EXPECT_LE(turn.omega, 3.0);
  EXPECT_NEAR(c.nominalSpeed(), c.fuzzyTwist({0.5, 0.0, 0.0}).v, 1e-15);
  Gains bad;
  bad.Kd = -1.0;
  EXPECT_THROW(c.setGains(bad), InvalidArgument);
}

TEST(Gains, YamlRoundTripAndDefaultsFile) {
  Gains g;
  g.Kd = 1.0 / 3.0;
  g.Komega = 2.718281828459045;
  EXPECT_EQ(Gains::fromYamlString(g.toYaml()), g);
  // The hand-set gains (config/gains/default.yaml holds the GA-tuned shipped defaults).
  const Gains file = Gains::fromYamlFile(FuzzyController::configPath("gains/paper_hand_set.yaml"));
  EXPECT_EQ(file, Gains()) << "config/gains/paper_hand_set.yaml and Gains{} defaults disagree";
  // The shipped default parses (gains plus tuned membership functions).
  const FuzzyParams shipped =
      FuzzyParams::fromYamlFile(FuzzyController::configPath("gains/default.yaml"));
  EXPECT_NO_THROW(shipped.apply(FuzzyController::defaultEngine()));
  const std::string tmp = ::testing::TempDir() + "/wmrnav_gains.yaml";
  g.saveYaml(tmp);
  EXPECT_EQ(Gains::fromYamlFile(tmp), g);
  std::remove(tmp.c_str());
}

TEST(Gains, BadYamlNamesFileAndLine) {
  try {
    Gains::fromYamlString("K_d: 1.0\nK_v: fast\n", "g.yaml");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "g.yaml");
    EXPECT_EQ(e.position(), "2");
  }
  EXPECT_THROW(Gains::fromYamlString("K_d: 1.0\nK_x: 2\n", "g.yaml"), ParseError);
  EXPECT_THROW(Gains::fromYamlString("K_d: -1.0\n", "g.yaml"), ParseError);
  EXPECT_THROW(Gains::fromYamlString("[1, 2]", "g.yaml"), ParseError);
  EXPECT_THROW(Gains::fromYamlString("K_d: [1\n", "g.yaml"), ParseError);
  EXPECT_THROW(Gains::fromYamlFile("/nonexistent/g.yaml"), ParseError);
}

TEST(FuzzyController, RejectsEngineWithoutTrackerVariables) {
  const auto other =
      std::make_shared<const CompiledFuzzyEngine>(CompiledFuzzyEngine::fromFllString(R"(Engine: x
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
  rule: if a is LO then y is LO
)"));
  EXPECT_THROW(FuzzyController(RobotDescription(), other), InvalidArgument);
}

TEST(Gains, ByNameReachesEachGainOfTheFileFormat) {
  // kFields is the one name table (YAML reader, GA genes, Python): each name reaches its own
  // member, and the YAML writer and reader agree with it.
  Gains g;
  double v = 1.0;
  for (const auto& [name, member] : Gains::kFields) {
    double* p = g.byName(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_EQ(p, &(g.*member)) << name;
    *p = (v += 0.25);
  }
  EXPECT_EQ(g.Kd, 1.25);
  EXPECT_EQ(g.Komega, 2.25);
  EXPECT_EQ(g.byName("K_x"), nullptr);
  EXPECT_EQ(g.byName("Kd"), nullptr);
  EXPECT_EQ(Gains::fromYamlString(g.toYaml()), g);
  g.Kvartheta = 0.0;
  EXPECT_NE(g.invalidReason().find("K_vartheta"), std::string::npos) << g.invalidReason();
}

}  // namespace
}  // namespace wmrnav
