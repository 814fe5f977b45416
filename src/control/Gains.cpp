#include "wmrnav/control/Gains.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/Yaml.h"

namespace wmrnav {

const std::pair<const char*, double Gains::*> Gains::kFields[5] = {
    {"K_d", &Gains::Kd},
    {"K_theta", &Gains::Ktheta},
    {"K_vartheta", &Gains::Kvartheta},
    {"K_v", &Gains::Kv},
    {"K_omega", &Gains::Komega}};

double* Gains::byName(const std::string& name) {
  for (const auto& [n, member] : kFields)
    if (name == n) return &(this->*member);
  return nullptr;
}

std::string Gains::invalidReason() const {
  for (const auto& [name, member] : kFields)
    if (!(this->*member > 0.0) || !std::isfinite(this->*member))
      return std::string(name) + " must be positive and finite";
  return {};
}

Gains Gains::fromYamlFile(const std::string& path) {
  return fromYamlString(readWholeFile(path), path);
}

Gains Gains::fromYamlString(const std::string& yaml, const std::string& source) {
  const YAML::Node root = parseYaml(yaml, source);
  Gains g;
  if (root.IsNull()) return g;
  if (!root.IsMap()) throw ParseError(source, 1, "gains: expected a map of K_* values");
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const int keyLine = kv.first.Mark().is_null() ? 0 : kv.first.Mark().line + 1;
    if (!kv.first.IsScalar())
      throw ParseError(source, keyLine, "gains: a key must be a name (K_d, ...), not a list");
    const std::string key = kv.first.Scalar();
    // yaml-cpp keeps both entries of a repeated key; "last wins" would hide a typo.
    if (!seen.insert(key).second) throw ParseError(source, keyLine, "duplicate key '" + key + "'");
    // Read by FuzzyParams (the same file may carry the tuned look-ahead, membership functions
    // and rule consequents).
    if (key == "lookahead" || key == "membership" || key == "rules") continue;
    double* dst = g.byName(key);
    const int line = kv.first.Mark().is_null() ? 0 : kv.first.Mark().line + 1;
    if (!dst)
      throw ParseError(
          source, line,
          "unknown key '" + key +
              "' (K_d, K_theta, K_vartheta, K_v, K_omega, lookahead, membership, rules)");
    if (!kv.second.IsScalar()) throw ParseError(source, line, key + ": expected a number");
    try {
      *dst = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw ParseError(source, line, key + ": expected a number");
    }
    if (!(*dst > 0.0) || !std::isfinite(*dst))
      throw ParseError(source, line, key + " must be positive and finite");
  }
  return g;
}

std::string Gains::toYaml() const {
  // %.17g round-trips doubles exactly.
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "# Fuzzy tracker scaling factors (wmrnav::Gains)\n"
                "K_d: %.17g         # [1/m]   distance -> d_e in [0, 1]\n"
                "K_theta: %.17g     # [1/rad] heading error -> theta_e in [-1, 1]\n"
                "K_vartheta: %.17g  # [1/rad] line-of-sight angle -> vartheta_e in [-1, 1]\n"
                "K_v: %.17g         # [m/s]   ds1 -> linear velocity\n"
                "K_omega: %.17g     # [rad/s] ds2 -> angular velocity\n",
                Kd, Ktheta, Kvartheta, Kv, Komega);
  return buf;
}

void Gains::saveYaml(const std::string& path) const {
  std::ofstream out(path);
  out << toYaml();
  if (!out) throw InvalidArgument("Gains::saveYaml: cannot write " + path);
}

}  // namespace wmrnav
