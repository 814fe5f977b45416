// YAML form of the GA's genes and parameters (the `genes:` and `ga:` sections of a tuning
// config, config/tuning/default.yaml).
#pragma once

#include <string>
#include <vector>

#include "wmrnav/tuning/BinaryGA.h"

namespace YAML {
class Node;
}

namespace wmrnav {

/// genes: a list of {name, bits, min, max}. ga: a map with optional keys
///   preset: paper | elitist        (base values, default paper; see GaParams)
///   population, generations, crossover (P_c), mutation (P_m),
///   mutation_mode: per_chromosome | per_bit, elitism, seed, threads (0 = all cores),
///   cache: none | generation | run
/// Errors are ParseError("file", "line:column", ...).
struct GaConfig {
  std::vector<GeneSpec> genes;
  GaParams params;

  static std::vector<GeneSpec> parseGenes(const YAML::Node& genes, const std::string& file);
  static GaParams parseParams(const YAML::Node& ga, const std::string& file);
};

/// Names used in YAML for the enums.
const char* toString(MutationMode m);
const char* toString(FitnessCache c);

}  // namespace wmrnav
