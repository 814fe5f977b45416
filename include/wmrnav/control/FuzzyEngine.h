// A Mamdani fuzzy engine compiled from a fuzzylite FLL definition into a fast, allocation-free
// evaluator. The FLL file stays the definition (editable with fuzzylite's tools); this class reads
// its membership functions and rules once and evaluates them without fuzzylite's virtual-call and
// allocation overhead (~13 us per inference in fuzzylite, well under 1 us here).
//
// Supported subset (anything else is rejected with ParseError at load time): Mamdani rule blocks
// with Minimum conjunction and implication, Maximum disjunction and aggregation, General
// activation, rules of `and`/`or` propositions without hedges (weights allowed); terms Triangle,
// Trapezoid, Ramp, Rectangle (with height); Centroid defuzzification. Results equal fuzzylite's
// to rounding: the centroid uses fuzzylite's own midpoint rule with the file's resolution.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace wmrnav {

class CompiledFuzzyEngine {
 public:
  struct MembershipFunction {
    enum class Type { kTriangle, kTrapezoid, kRamp, kRectangle };
    Type type = Type::kTriangle;
    double p[4] = {0.0, 0.0, 0.0, 0.0};  ///< vertices (Triangle a b c, Trapezoid a b c d, ...)
    double height = 1.0;
    /// Membership degree at x, as fuzzylite computes it.
    double operator()(double x) const;
  };
  struct Variable {
    std::string name;
    double min = 0.0, max = 1.0;
    std::vector<std::string> termNames;
    std::vector<MembershipFunction> terms;
    int termIndex(const std::string& term) const;  ///< -1 when absent
  };

  /// Loads an FLL file with fuzzylite's FllImporter and compiles it. Throws ParseError naming the
  /// file (and the variable/rule at fault) for syntax errors and unsupported features.
  static CompiledFuzzyEngine fromFllFile(const std::string& path);
  /// Same from FLL text; `source` names it in error messages.
  static CompiledFuzzyEngine fromFllString(const std::string& fll,
                                           const std::string& source = "<fll>");

  const std::string& name() const { return name_; }
  std::size_t numInputs() const { return inputs_.size(); }
  std::size_t numOutputs() const { return outputs_.size(); }
  std::size_t numRules() const { return rules_.size(); }
  const Variable& input(std::size_t i) const { return inputs_.at(i); }
  const Variable& output(std::size_t i) const { return outputs_.at(i); }
  int inputIndex(const std::string& name) const;   ///< -1 when absent
  int outputIndex(const std::string& name) const;  ///< -1 when absent

  /// Raw Mamdani inference, equal to fuzzylite's Engine::process(): inputs[numInputs()] (finite),
  /// outputs[numOutputs()]. An output no rule fires gets the FLL `default:` value. Thread-safe.
  void evaluate(const double* inputs, double* outputs) const;

  /// Centroid defuzzification can never reach the ends of an output's range (the centroid of the
  /// outermost term alone lies inside it). calibrate() maps the centroids of the lowest and the
  /// highest term, each fired alone at degree 1, affinely onto [min, max] of the output range and
  /// clamps, so "ZE alone" means exactly 0 for a [0, 1] speed output. Symmetric outputs keep 0.
  /// Identity (plus clamping) when all terms share one centroid.
  double calibrate(std::size_t output, double raw) const;
  /// The centroids mapped to min and max by calibrate().
  double calibrationLow(std::size_t output) const { return outs_.at(output).calLow; }
  double calibrationHigh(std::size_t output) const { return outs_.at(output).calHigh; }

  /// A rule's structure: (variable, term) of every antecedent proposition and consequent.
  struct RuleView {
    std::vector<std::pair<int, int>> antecedent;  ///< (input variable, term), in rule order
    std::vector<std::pair<int, int>> consequent;  ///< (output variable, term)
    bool conjunctive = true;                      ///< only `and` operators
    double weight = 1.0;
  };
  RuleView rule(std::size_t r) const;

  /// Replaces the terms of an input (output = false) or output variable (same count); output
  /// sample tables and calibration are rebuilt. For tuning: copy an engine, then edit the copy.
  void setTerms(bool output, std::size_t var, const std::vector<MembershipFunction>& terms);
  /// Sets rule r's conclusion on `output` to term index `term`. Throws InvalidArgument when the
  /// rule does not conclude on that output or the term does not exist.
  void setConsequent(std::size_t r, std::size_t output, int term);

  /// Maximum number of centroid samples an output may use (FLL `Centroid <resolution>`).
  static constexpr int kMaxResolution = 4096;
  /// Limits of the fixed evaluation buffers (checked at load time).
  static constexpr std::size_t kMaxTerms = 256;
  static constexpr int kMaxDepth = 32;

 private:
  struct Node {  // postfix program of a rule's antecedent
    enum Kind { kProp, kAnd, kOr } kind;
    int index;  // kProp: flat input-term index
  };
  struct Rule {
    std::vector<Node> program;
    double weight = 1.0;
    std::vector<int> consequents;  // flat output-term indices
  };
  struct OutputData {
    int resolution = 100;
    double defaultValue = 0.0;
    bool lockRange = false;
    double calLow = 0.0, calHigh = 1.0;
    std::vector<double> xs;                    // sample abscissae
    std::vector<double> table;                 // terms x resolution membership samples
    std::vector<std::pair<int, int>> support;  // per term: [first, last) non-zero sample
  };
  void rebuildOutput(std::size_t o);

  std::string name_;
  std::vector<Variable> inputs_, outputs_;
  std::vector<int> inputOffset_, outputOffset_;  // flat term index bases
  std::vector<OutputData> outs_;
  std::vector<Rule> rules_;
  std::size_t numInputTerms_ = 0, numOutputTerms_ = 0;
  int maxStack_ = 1;
  friend struct FllCompiler;
};

}  // namespace wmrnav
