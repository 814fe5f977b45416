#include "wmrnav/control/FuzzyParams.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"

namespace wmrnav {

std::optional<std::vector<double>> partitionPeaks(const CompiledFuzzyEngine::Variable& v) {
  using MF = CompiledFuzzyEngine::MembershipFunction;
  const std::size_t n = v.terms.size();
  if (n < 2) return std::nullopt;
  std::vector<double> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    const MF& t = v.terms[i];
    if (t.type != MF::Type::kTriangle || t.height != 1.0) return std::nullopt;
    p[i] = t.p[1];
  }
  constexpr double tol = 1e-9;
  if (std::abs(p.front() - v.min) > tol || std::abs(p.back() - v.max) > tol) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    const double left = i == 0 ? p[0] : p[i - 1], right = i + 1 == n ? p[n - 1] : p[i + 1];
    if (std::abs(v.terms[i].p[0] - left) > tol || std::abs(v.terms[i].p[2] - right) > tol)
      return std::nullopt;
    if (i > 0 && !(p[i] > p[i - 1])) return std::nullopt;
  }
  return p;
}

std::vector<CompiledFuzzyEngine::MembershipFunction> partitionTerms(const std::vector<double>& p) {
  using MF = CompiledFuzzyEngine::MembershipFunction;
  std::vector<MF> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    out[i].type = MF::Type::kTriangle;
    out[i].p[0] = i == 0 ? p[0] : p[i - 1];
    out[i].p[1] = p[i];
    out[i].p[2] = i + 1 == p.size() ? p[i] : p[i + 1];
  }
  return out;
}

std::shared_ptr<const CompiledFuzzyEngine> FuzzyParams::apply(
    std::shared_ptr<const CompiledFuzzyEngine> base) const {
  if (!base) throw InvalidArgument("FuzzyParams::apply: null engine");
  if (!modifiesEngine()) return base;
  auto e = std::make_shared<CompiledFuzzyEngine>(*base);
  for (const auto& [name, peaks] : peaks) {
    int idx = e->inputIndex(name);
    const bool output = idx < 0;
    if (output) idx = e->outputIndex(name);
    if (idx < 0) throw InvalidArgument("membership: engine has no variable '" + name + "'");
    const auto& var = output ? e->output(idx) : e->input(idx);
    if (!partitionPeaks(var))
      throw InvalidArgument("membership: " + name + " is not a triangular partition");
    if (peaks.size() != var.terms.size())
      throw InvalidArgument("membership: " + name + " needs " + std::to_string(var.terms.size()) +
                            " peaks");
    constexpr double tol = 1e-9;
    if (std::abs(peaks.front() - var.min) > tol || std::abs(peaks.back() - var.max) > tol)
      throw InvalidArgument("membership: " + name + ": first/last peak must be the range ends");
    for (std::size_t i = 1; i < peaks.size(); ++i)
      if (!(peaks[i] > peaks[i - 1]) || !std::isfinite(peaks[i]))
        throw InvalidArgument("membership: " + name + ": peaks must increase strictly");
    e->setTerms(output, static_cast<std::size_t>(idx), partitionTerms(peaks));
  }
  for (const auto& [name, terms] : consequents) {
    const int o = e->outputIndex(name);
    if (o < 0) throw InvalidArgument("rules: engine has no output '" + name + "'");
    if (terms.size() != e->numRules())
      throw InvalidArgument("rules: " + name + " needs " + std::to_string(e->numRules()) +
                            " terms (one per rule)");
    for (std::size_t r = 0; r < terms.size(); ++r) {
      const int t = e->output(o).termIndex(terms[r]);
      if (t < 0)
        throw InvalidArgument("rules: " + name + " has no term '" + terms[r] + "' (rule " +
                              std::to_string(r + 1) + ")");
      e->setConsequent(r, static_cast<std::size_t>(o), t);
    }
  }
  return e;
}

FuzzyParams FuzzyParams::fromYamlFile(const std::string& path) {
  return fromYamlString(readWholeFile(path), path);
}

FuzzyParams FuzzyParams::fromYamlString(const std::string& yaml, const std::string& source) {
  FuzzyParams f;
  f.gains = Gains::fromYamlString(yaml, source);  // also validates the YAML and the K_* keys
  const YAML::Node root = YAML::Load(yaml);
  if (!root.IsMap()) return f;
  auto line = [](const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; };
  try {
    if (root["lookahead"]) {
      f.lookahead = root["lookahead"].as<double>();
      if (!(*f.lookahead > 0.0) || !std::isfinite(*f.lookahead))
        throw ParseError(source, line(root["lookahead"]), "lookahead must be > 0");
    }
    if (const YAML::Node m = root["membership"]) {
      if (!m.IsMap()) throw ParseError(source, line(m), "membership: expected a map");
      for (const auto& kv : m)
        f.peaks[kv.first.as<std::string>()] = kv.second.as<std::vector<double>>();
    }
    if (const YAML::Node r = root["rules"]) {
      if (!r.IsMap()) throw ParseError(source, line(r), "rules: expected a map");
      for (const auto& kv : r)
        f.consequents[kv.first.as<std::string>()] = kv.second.as<std::vector<std::string>>();
    }
  } catch (const YAML::Exception& e) {
    throw ParseError(source, e.mark.is_null() ? 0 : e.mark.line + 1, e.msg);
  }
  return f;
}

std::string FuzzyParams::toYaml() const {
  std::ostringstream out;
  out << gains.toYaml();
  char buf[64];
  if (lookahead) {
    std::snprintf(buf, sizeof buf, "lookahead: %.17g  # [m]\n", *lookahead);
    out << buf;
  }
  if (!peaks.empty()) {
    out << "membership:  # peaks of each triangular partition\n";
    for (const auto& [name, p] : peaks) {
      out << "  " << name << ": [";
      for (std::size_t i = 0; i < p.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", p[i]);
        out << buf;
      }
      out << "]\n";
    }
  }
  if (!consequents.empty()) {
    out << "rules:  # consequent term of every rule, in the FLL's rule order\n";
    for (const auto& [name, t] : consequents) {
      out << "  " << name << ": [";
      for (std::size_t i = 0; i < t.size(); ++i) out << (i ? ", " : "") << t[i];
      out << "]\n";
    }
  }
  return out.str();
}

}  // namespace wmrnav
