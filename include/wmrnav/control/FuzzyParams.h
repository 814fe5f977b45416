// Everything the GA may tune in the fuzzy tracker, on top of the FLL definition: the five scaling
// factors (Gains), the peaks of membership functions that form a triangular partition, and the
// consequent term of every rule. Stored as one YAML file (config/gains/*.yaml):
//
//   K_d: 1.4                 # Gains keys (Gains::fromYamlString)
//   ...
//   lookahead: 0.5           # optional, [m] FuzzyControllerOptions::lookahead
//   membership:              # optional: peaks of a variable's triangular partition
//     d_e: [0, 0.3, 0.7, 1]
//   rules:                   # optional: consequent term names, one per rule in file order
//     ds1: [ZE, ZE, PS, ...]
//     ds2: [PB, PM, ...]
//
// A triangular partition: terms T_0..T_{n-1} with peaks p_0 = min <= p_1 <= ... <= p_{n-1} = max,
// T_i = Triangle(p_{i-1}, p_i, p_{i+1}) (shoulders at the ends: p_{-1} = p_0, p_n = p_{n-1}).
// Every variable of config/fuzzy/path_tracker.fll is one.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wmrnav/control/FuzzyEngine.h"
#include "wmrnav/control/Gains.h"

namespace wmrnav {

struct FuzzyParams {
  Gains gains;
  std::optional<double> lookahead;
  std::map<std::string, std::vector<double>> peaks;             ///< variable -> peaks
  std::map<std::string, std::vector<std::string>> consequents;  ///< output -> term per rule

  bool modifiesEngine() const { return !peaks.empty() || !consequents.empty(); }
  /// `base` with the peaks and consequents applied (base itself when there are none). Throws
  /// InvalidArgument naming the variable/rule when they do not fit the engine (unknown names,
  /// wrong counts, peaks not ordered or not spanning the range, not a triangular partition).
  std::shared_ptr<const CompiledFuzzyEngine> apply(
      std::shared_ptr<const CompiledFuzzyEngine> base) const;

  /// Reads the file format above; ParseError with file and line.
  static FuzzyParams fromYamlFile(const std::string& path);
  static FuzzyParams fromYamlString(const std::string& yaml, const std::string& source = "<yaml>");
  /// Round-trips through fromYamlString (doubles with %.17g).
  std::string toYaml() const;
};

/// Peaks of a triangular partition; nullopt when the variable's terms are not one.
std::optional<std::vector<double>> partitionPeaks(const CompiledFuzzyEngine::Variable& v);
/// The triangle terms of a partition with these peaks (ordered, first = min, last = max).
std::vector<CompiledFuzzyEngine::MembershipFunction> partitionTerms(const std::vector<double>& p);

}  // namespace wmrnav
