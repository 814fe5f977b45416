// Scaling factors of the fuzzy tracker: input gains map physical errors onto the normalised
// universes of the FLL (clamped), output gains map the normalised outputs back to SI. These are
// what the binary GA tunes (paper section 6).
#pragma once

#include <string>
#include <utility>

namespace wmrnav {

struct Gains {
  double Kd = 1.4;         ///< [1/m]   d_e        -> [0, 1]
  double Ktheta = 1.0;     ///< [1/rad] theta_e    -> [-1, 1]
  double Kvartheta = 1.5;  ///< [1/rad] vartheta_e -> [-1, 1]
  double Kv = 0.7;         ///< [m/s]   ds1 (calibrated, [0, 1])  -> linear velocity
  double Komega = 2.0;     ///< [rad/s] ds2 (calibrated, [-1, 1]) -> angular velocity

  /// Each gain's name in gains files and tuning configs (K_d, K_theta, K_vartheta, K_v, K_omega),
  /// in declaration order, with its member: the one name table for YAML, genes and Python.
  static const std::pair<const char*, double Gains::*> kFields[5];
  /// The gain called `name` (as in kFields), or nullptr when there is none.
  double* byName(const std::string& name);

  /// Empty when all gains are positive and finite, else the reason.
  std::string invalidReason() const;

  /// Reads a YAML map with keys K_d, K_theta, K_vartheta, K_v, K_omega (missing keys keep the
  /// defaults above; unknown keys are an error). Throws ParseError with file and line.
  static Gains fromYamlFile(const std::string& path);
  static Gains fromYamlString(const std::string& yaml, const std::string& source = "<yaml>");
  /// YAML text that fromYamlString reads back to the same values (round-trip exact).
  std::string toYaml() const;
  /// Writes toYaml() to path; throws InvalidArgument when the file cannot be written.
  void saveYaml(const std::string& path) const;

  bool operator==(const Gains& o) const {
    return Kd == o.Kd && Ktheta == o.Ktheta && Kvartheta == o.Kvartheta && Kv == o.Kv &&
           Komega == o.Komega;
  }
  bool operator!=(const Gains& o) const { return !(*this == o); }
};

}  // namespace wmrnav
