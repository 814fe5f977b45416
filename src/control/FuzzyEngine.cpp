#include "wmrnav/control/FuzzyEngine.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "FllLoad.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

// fuzzylite compares with a tolerance of fuzzylite::macheps() (1e-6 by default); mirror it so
// memberships agree at the vertices too.
constexpr double kMachEps = 1e-6;
inline bool eq(double a, double b) { return a == b || std::abs(a - b) < kMachEps; }
inline bool lt(double a, double b) { return !eq(a, b) && a < b; }
inline bool gt(double a, double b) { return !eq(a, b) && a > b; }
inline bool le(double a, double b) { return eq(a, b) || a < b; }
inline bool ge(double a, double b) { return eq(a, b) || a > b; }

// agg[k] = max(agg[k], min(degree, term[k])): Mamdani min implication, max aggregation. Written
// with plain comparisons on non-aliasing pointers so the compiler vectorises it.
inline void clipMax(double* __restrict agg, const double* __restrict term, double degree, int n) {
  for (int k = 0; k < n; ++k) {
    const double v = term[k] < degree ? term[k] : degree;
    agg[k] = agg[k] < v ? v : agg[k];
  }
}

// Centroid sums with four independent accumulators (the single dependent chain of fuzzylite's
// loop is latency-bound); differs from fuzzylite's sum only in rounding.
inline void weightedSums(const double* __restrict m, const double* __restrict x, int n, double& num,
                         double& den) {
  double a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
  int k = 0;
  for (; k + 4 <= n; k += 4)
    for (int j = 0; j < 4; ++j) {
      a[j] += m[k + j] * x[k + j];
      b[j] += m[k + j];
    }
  for (; k < n; ++k) {
    a[0] += m[k] * x[k];
    b[0] += m[k];
  }
  num = (a[0] + a[1]) + (a[2] + a[3]);
  den = (b[0] + b[1]) + (b[2] + b[3]);
}

}  // namespace

double CompiledFuzzyEngine::MembershipFunction::operator()(double x) const {
  const double h = height;
  switch (type) {
    case Type::kTriangle: {
      const double a = p[0], b = p[1], c = p[2];
      if (lt(x, a) || gt(x, c)) return 0.0;
      if (eq(x, b)) return h;
      if (lt(x, b)) return a == -INFINITY ? h : h * (x - a) / (b - a);
      return c == INFINITY ? h : h * (c - x) / (c - b);
    }
    case Type::kTrapezoid: {
      const double a = p[0], b = p[1], c = p[2], d = p[3];
      if (lt(x, a) || gt(x, d)) return 0.0;
      if (lt(x, b)) return a == -INFINITY ? h : h * (x - a) / (b - a);
      if (le(x, c)) return h;
      if (lt(x, d)) return d == INFINITY ? h : h * (d - x) / (d - c);
      return d == INFINITY ? h : 0.0;
    }
    case Type::kRamp: {
      const double s = p[0], e = p[1];
      if (eq(s, e)) return 0.0;
      if (lt(s, e)) {
        if (le(x, s)) return 0.0;
        if (ge(x, e)) return h;
        return h * (x - s) / (e - s);
      }
      if (ge(x, s)) return 0.0;
      if (le(x, e)) return h;
      return h * (s - x) / (s - e);
    }
    case Type::kRectangle:
      return (ge(x, p[0]) && le(x, p[1])) ? h : 0.0;
  }
  return 0.0;
}

int CompiledFuzzyEngine::Variable::termIndex(const std::string& term) const {
  for (std::size_t i = 0; i < termNames.size(); ++i)
    if (termNames[i] == term) return static_cast<int>(i);
  return -1;
}

int CompiledFuzzyEngine::inputIndex(const std::string& n) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    if (inputs_[i].name == n) return static_cast<int>(i);
  return -1;
}

int CompiledFuzzyEngine::outputIndex(const std::string& n) const {
  for (std::size_t i = 0; i < outputs_.size(); ++i)
    if (outputs_[i].name == n) return static_cast<int>(i);
  return -1;
}

/// Reads an fl::Engine into a CompiledFuzzyEngine, rejecting what the evaluator does not model.
struct FllCompiler {
  const std::string& source;
  CompiledFuzzyEngine& out;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw ParseError(source, where, what);
  }

  CompiledFuzzyEngine::MembershipFunction term(const fl::Term* t, const std::string& where) {
    using MF = CompiledFuzzyEngine::MembershipFunction;
    MF mf;
    mf.height = t->getHeight();
    if (auto* tri = dynamic_cast<const fl::Triangle*>(t)) {
      mf.type = MF::Type::kTriangle;
      mf.p[0] = tri->getVertexA();
      mf.p[1] = tri->getVertexB();
      mf.p[2] = tri->getVertexC();
    } else if (auto* tr = dynamic_cast<const fl::Trapezoid*>(t)) {
      mf.type = MF::Type::kTrapezoid;
      mf.p[0] = tr->getVertexA();
      mf.p[1] = tr->getVertexB();
      mf.p[2] = tr->getVertexC();
      mf.p[3] = tr->getVertexD();
    } else if (auto* r = dynamic_cast<const fl::Ramp*>(t)) {
      mf.type = MF::Type::kRamp;
      mf.p[0] = r->getStart();
      mf.p[1] = r->getEnd();
    } else if (auto* re = dynamic_cast<const fl::Rectangle*>(t)) {
      mf.type = MF::Type::kRectangle;
      mf.p[0] = re->getStart();
      mf.p[1] = re->getEnd();
    } else {
      fail(where, "term type " + t->className() +
                      " is not supported by the compiled engine (Triangle, Trapezoid, Ramp, "
                      "Rectangle)");
    }
    for (double v : mf.p)
      if (std::isnan(v)) fail(where, "term parameters must be numbers");
    if (!std::isfinite(mf.height)) fail(where, "term height must be finite");
    return mf;
  }

  template <class V>
  CompiledFuzzyEngine::Variable variable(const V* v, const std::string& kind) {
    CompiledFuzzyEngine::Variable var;
    var.name = v->getName();
    const std::string where = kind + ": " + var.name;
    if (!v->isEnabled()) fail(where, "disabled variables are not supported");
    var.min = v->getMinimum();
    var.max = v->getMaximum();
    if (!std::isfinite(var.min) || !std::isfinite(var.max) || !(var.min < var.max))
      fail(where, "range must be finite with min < max");
    for (std::size_t i = 0; i < v->numberOfTerms(); ++i) {
      const fl::Term* t = v->getTerm(i);
      var.termNames.push_back(t->getName());
      var.terms.push_back(term(t, where + " term " + t->getName()));
    }
    if (var.terms.empty()) fail(where, "variable has no terms");
    return var;
  }

  static std::string cls(const fl::Norm* n) { return n ? n->className() : "none"; }

  int flatInput(const fl::Proposition* p, const std::string& where) {
    if (!p->hedges.empty()) fail(where, "hedges are not supported by the compiled engine");
    const int vi = out.inputIndex(p->variable->getName());
    if (vi < 0) fail(where, "antecedent variable " + p->variable->getName() + " is not an input");
    const int ti = out.inputs_[vi].termIndex(p->term->getName());
    return out.inputOffset_[vi] + ti;
  }

  void expression(const fl::Expression* e, std::vector<CompiledFuzzyEngine::Node>& prog, int depth,
                  const std::string& where) {
    using Node = CompiledFuzzyEngine::Node;
    out.maxStack_ = std::max(out.maxStack_, depth + 1);
    if (e->type() == fl::Expression::Proposition) {
      prog.push_back({Node::kProp, flatInput(static_cast<const fl::Proposition*>(e), where)});
      return;
    }
    const auto* op = static_cast<const fl::Operator*>(e);
    expression(op->left, prog, depth, where);
    expression(op->right, prog, depth + 1, where);
    if (op->name == fl::Rule::andKeyword())
      prog.push_back({Node::kAnd, 0});
    else if (op->name == fl::Rule::orKeyword())
      prog.push_back({Node::kOr, 0});
    else
      fail(where, "unknown operator " + op->name);
  }

  void run(const fl::Engine& e) {
    out.name_ = e.getName();
    for (std::size_t i = 0; i < e.numberOfInputVariables(); ++i) {
      out.inputOffset_.push_back(static_cast<int>(out.numInputTerms_));
      out.inputs_.push_back(variable(e.getInputVariable(i), "InputVariable"));
      out.numInputTerms_ += out.inputs_.back().terms.size();
    }
    for (std::size_t i = 0; i < e.numberOfOutputVariables(); ++i) {
      const fl::OutputVariable* ov = e.getOutputVariable(i);
      out.outputOffset_.push_back(static_cast<int>(out.numOutputTerms_));
      out.outputs_.push_back(variable(ov, "OutputVariable"));
      const CompiledFuzzyEngine::Variable& var = out.outputs_.back();
      out.numOutputTerms_ += var.terms.size();
      const std::string where = "OutputVariable: " + var.name;
      if (cls(ov->getAggregation()) != "Maximum")
        fail(where, "aggregation must be Maximum, not " + cls(ov->getAggregation()));
      const auto* centroid = dynamic_cast<const fl::Centroid*>(ov->getDefuzzifier());
      if (!centroid) fail(where, "defuzzifier must be Centroid");
      if (ov->isLockPreviousValue()) fail(where, "lock-previous is not supported");
      CompiledFuzzyEngine::OutputData od;
      od.resolution = centroid->getResolution();
      if (od.resolution < 1 || od.resolution > CompiledFuzzyEngine::kMaxResolution)
        fail(where, "Centroid resolution must be in [1, " +
                        std::to_string(CompiledFuzzyEngine::kMaxResolution) + "]");
      od.defaultValue = ov->getDefaultValue();
      od.lockRange = ov->isLockValueInRange();
      out.outs_.push_back(std::move(od));
      out.rebuildOutput(out.outs_.size() - 1);
    }
    if (out.inputs_.empty() || out.outputs_.empty())
      fail("", "engine needs at least one input and one output variable");
    for (std::size_t b = 0; b < e.numberOfRuleBlocks(); ++b) {
      const fl::RuleBlock* rb = e.getRuleBlock(b);
      if (!rb->isEnabled()) continue;
      const std::string where = "RuleBlock: " + rb->getName();
      if (cls(rb->getConjunction()) != "Minimum" && rb->getConjunction())
        fail(where, "conjunction must be Minimum");
      if (cls(rb->getDisjunction()) != "Maximum" && rb->getDisjunction())
        fail(where, "disjunction must be Maximum");
      if (cls(rb->getImplication()) != "Minimum")
        fail(where, "implication must be Minimum (Mamdani)");
      if (rb->getActivation() && rb->getActivation()->className() != "General")
        fail(where, "activation must be General");
      for (std::size_t r = 0; r < rb->numberOfRules(); ++r) {
        const fl::Rule* rule = rb->getRule(r);
        if (!rule->isEnabled()) continue;
        const std::string rwhere =
            where + " rule " + std::to_string(r + 1) + " '" + rule->getText() + "'";
        if (!rule->isLoaded()) fail(rwhere, "rule is not loaded");
        CompiledFuzzyEngine::Rule cr;
        cr.weight = rule->getWeight();
        expression(rule->getAntecedent()->getExpression(), cr.program, 0, rwhere);
        for (const fl::Proposition* p : rule->getConsequent()->conclusions()) {
          if (!p->hedges.empty()) fail(rwhere, "hedges are not supported by the compiled engine");
          const int vi = out.outputIndex(p->variable->getName());
          if (vi < 0) fail(rwhere, p->variable->getName() + " is not an output variable");
          cr.consequents.push_back(out.outputOffset_[vi] +
                                   out.outputs_[vi].termIndex(p->term->getName()));
        }
        out.rules_.push_back(std::move(cr));
      }
    }
    if (out.rules_.empty()) fail("", "engine has no enabled rules");
    if (out.numInputTerms_ > CompiledFuzzyEngine::kMaxTerms ||
        out.numOutputTerms_ > CompiledFuzzyEngine::kMaxTerms)
      fail("", "too many terms for the compiled engine");
    if (out.maxStack_ > CompiledFuzzyEngine::kMaxDepth) fail("", "rule antecedents nest too deep");
  }
};

void CompiledFuzzyEngine::rebuildOutput(std::size_t o) {
  const Variable& var = outputs_[o];
  OutputData& od = outs_[o];
  od.xs.clear();
  od.table.clear();
  od.support.clear();
  const double dx = (var.max - var.min) / od.resolution;
  for (int k = 0; k < od.resolution; ++k) od.xs.push_back(var.min + (k + 0.5) * dx);
  for (const auto& mf : var.terms) {
    // Sample range where the term is non-zero: aggregation only needs to visit it.
    int b = od.resolution, e = 0;
    for (int k = 0; k < od.resolution; ++k) {
      const double m = mf(od.xs[k]);
      od.table.push_back(m);
      if (m != 0.0) {
        b = std::min(b, k);
        e = k + 1;
      }
    }
    od.support.push_back({std::min(b, e), e});
  }
  // Calibration: centroid of each term alone at degree 1; lowest and highest.
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t t = 0; t < var.terms.size(); ++t) {
    double num = 0.0, den = 0.0;
    for (int k = 0; k < od.resolution; ++k) {
      const double m = std::min(1.0, od.table[t * od.resolution + k]);
      num += m * od.xs[k];
      den += m;
    }
    if (den > 0.0) {
      lo = std::min(lo, num / den);
      hi = std::max(hi, num / den);
    }
  }
  // A single term (or identical centroids) leaves nothing to stretch: identity mapping.
  od.calLow = hi > lo ? lo : var.min;
  od.calHigh = hi > lo ? hi : var.max;
}

void CompiledFuzzyEngine::setTerms(bool output, std::size_t var,
                                   const std::vector<MembershipFunction>& terms) {
  std::vector<Variable>& vars = output ? outputs_ : inputs_;
  if (var >= vars.size()) throw InvalidArgument("CompiledFuzzyEngine::setTerms: no such variable");
  if (terms.size() != vars[var].terms.size())
    throw InvalidArgument("CompiledFuzzyEngine::setTerms: " + vars[var].name + " has " +
                          std::to_string(vars[var].terms.size()) + " terms");
  vars[var].terms = terms;
  if (output) rebuildOutput(var);
}

CompiledFuzzyEngine::RuleView CompiledFuzzyEngine::rule(std::size_t r) const {
  const Rule& rule = rules_.at(r);
  RuleView v;
  v.weight = rule.weight;
  auto split = [](const std::vector<int>& offsets, int flat) {
    int var = 0;
    while (var + 1 < static_cast<int>(offsets.size()) && offsets[var + 1] <= flat) ++var;
    return std::make_pair(var, flat - offsets[var]);
  };
  for (const Node& n : rule.program) {
    if (n.kind == Node::kProp)
      v.antecedent.push_back(split(inputOffset_, n.index));
    else if (n.kind == Node::kOr)
      v.conjunctive = false;
  }
  for (int c : rule.consequents) v.consequent.push_back(split(outputOffset_, c));
  return v;
}

void CompiledFuzzyEngine::setConsequent(std::size_t r, std::size_t output, int term) {
  Rule& rule = rules_.at(r);
  if (output >= outputs_.size() || term < 0 ||
      term >= static_cast<int>(outputs_[output].terms.size()))
    throw InvalidArgument("CompiledFuzzyEngine::setConsequent: no such output term");
  const int base = outputOffset_[output];
  const int end = base + static_cast<int>(outputs_[output].terms.size());
  for (int& c : rule.consequents)
    if (c >= base && c < end) {
      c = base + term;
      return;
    }
  throw InvalidArgument("CompiledFuzzyEngine::setConsequent: rule " + std::to_string(r + 1) +
                        " does not conclude on " + outputs_[output].name);
}

CompiledFuzzyEngine CompiledFuzzyEngine::fromFllFile(const std::string& path) {
  return fromFllString(detail::readTextFile(path), path);
}

CompiledFuzzyEngine CompiledFuzzyEngine::fromFllString(const std::string& fll,
                                                       const std::string& source) {
  const std::unique_ptr<fl::Engine> engine = detail::importFll(fll, source);
  CompiledFuzzyEngine out;
  FllCompiler{source, out}.run(*engine);
  return out;
}

void CompiledFuzzyEngine::evaluate(const double* in, double* outv) const {
  // Sizes are small (tens of terms); fixed stack buffers keep this allocation-free.
  double mu[kMaxTerms];
  double deg[kMaxTerms];
  double stack[kMaxDepth];
  for (std::size_t v = 0; v < inputs_.size(); ++v) {
    const Variable& var = inputs_[v];
    double* m = mu + inputOffset_[v];
    for (std::size_t t = 0; t < var.terms.size(); ++t) m[t] = var.terms[t](in[v]);
  }
  std::fill(deg, deg + numOutputTerms_, 0.0);
  for (const Rule& r : rules_) {
    int sp = 0;
    for (const Node& n : r.program) {
      if (n.kind == Node::kProp) {
        stack[sp++] = mu[n.index];
      } else {
        --sp;
        stack[sp - 1] = n.kind == Node::kAnd ? std::min(stack[sp - 1], stack[sp])
                                             : std::max(stack[sp - 1], stack[sp]);
      }
    }
    const double w = r.weight * stack[0];
    // fuzzylite fires a rule only when its degree exceeds 0 by more than macheps.
    if (!gt(w, 0.0)) continue;
    for (int c : r.consequents) deg[c] = std::max(deg[c], w);
  }
  double agg[kMaxResolution];
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const OutputData& od = outs_[o];
    const std::size_t nt = outputs_[o].terms.size();
    const int n = od.resolution;
    const double* d = deg + outputOffset_[o];
    int lo = n, hi = 0;  // union of the active terms' supports
    for (std::size_t t = 0; t < nt; ++t) {
      if (d[t] == 0.0) continue;
      lo = std::min(lo, od.support[t].first);
      hi = std::max(hi, od.support[t].second);
    }
    double value = od.defaultValue;
    if (lo < hi) {
      std::fill(agg + lo, agg + hi, 0.0);
      for (std::size_t t = 0; t < nt; ++t) {
        if (d[t] == 0.0) continue;
        clipMax(agg + od.support[t].first, od.table.data() + t * n + od.support[t].first, d[t],
                od.support[t].second - od.support[t].first);
      }
      double num = 0.0, den = 0.0;
      weightedSums(agg + lo, od.xs.data() + lo, hi - lo, num, den);
      if (den > 0.0) value = num / den;
    }
    if (od.lockRange && std::isfinite(value))
      value = std::clamp(value, outputs_[o].min, outputs_[o].max);
    outv[o] = value;
  }
}

double CompiledFuzzyEngine::calibrate(std::size_t o, double raw) const {
  const OutputData& od = outs_.at(o);
  const Variable& v = outputs_[o];
  const double y = v.min + (raw - od.calLow) * (v.max - v.min) / (od.calHigh - od.calLow);
  return std::clamp(y, v.min, v.max);
}

}  // namespace wmrnav
