#include "wmrnav/tuning/GaConfig.h"

#include <limits>

#include "YamlRead.h"

namespace wmrnav {
using namespace tuning_detail;

const char* toString(MutationMode m) {
  return m == MutationMode::PerBit ? "per_bit" : "per_chromosome";
}

const char* toString(FitnessCache c) {
  return c == FitnessCache::None ? "none" : c == FitnessCache::Run ? "run" : "generation";
}

std::vector<GeneSpec> GaConfig::parseGenes(const YAML::Node& genes, const std::string& file) {
  if (!genes.IsSequence() || genes.size() == 0)
    fail(file, genes, "genes: expected a non-empty list of {name, bits, min, max}");
  std::vector<GeneSpec> out;
  for (const auto& g : genes) {
    requireMap(file, g, "genes[]", {"name", "bits", "min", "max"});
    for (const char* k : {"name", "bits", "min", "max"})
      if (!g[k]) fail(file, g, std::string("genes[]: missing '") + k + "'");
    GeneSpec s;
    s.name = string(file, g["name"], "genes[].name");
    for (const auto& o : out)
      if (o.name == s.name) fail(file, g["name"], "genes: duplicate gene '" + s.name + "'");
    s.bits = static_cast<int>(
        integer(file, g["bits"], "genes[" + s.name + "].bits", 1, BinaryEncoding::kMaxBits));
    s.lower = number(file, g["min"], "genes[" + s.name + "].min");
    s.upper = number(file, g["max"], "genes[" + s.name + "].max");
    if (!(s.lower < s.upper)) fail(file, g, "genes[" + s.name + "]: need min < max");
    out.push_back(s);
  }
  return out;
}

GaParams GaConfig::parseParams(const YAML::Node& ga, const std::string& file) {
  requireMap(file, ga, "ga",
             {"preset", "population", "generations", "crossover", "mutation", "mutation_mode",
              "elitism", "seed", "threads", "cache"});
  GaParams p;
  if (ga["preset"]) {
    const std::string v = string(file, ga["preset"], "ga.preset");
    if (v == "paper")
      p = GaParams::paper();
    else if (v == "elitist")
      p = GaParams::elitist();
    else
      fail(file, ga["preset"], "ga.preset: expected paper or elitist, got '" + v + "'");
  }
  constexpr long long kBig = 1000000;
  if (ga["population"])
    p.population = static_cast<std::size_t>(integer(file, ga["population"], "ga.population", 2, kBig));
  if (ga["generations"])
    p.generations =
        static_cast<std::size_t>(integer(file, ga["generations"], "ga.generations", 1, kBig));
  auto prob = [&](const char* key) {
    const double v = number(file, ga[key], std::string("ga.") + key);
    if (v < 0.0 || v > 1.0) fail(file, ga[key], std::string("ga.") + key + ": must be in [0, 1]");
    return v;
  };
  if (ga["crossover"]) p.crossoverProbability = prob("crossover");
  if (ga["mutation"]) p.mutationProbability = prob("mutation");
  if (ga["mutation_mode"]) {
    const std::string v = string(file, ga["mutation_mode"], "ga.mutation_mode");
    if (v == "per_chromosome")
      p.mutationMode = MutationMode::PerChromosome;
    else if (v == "per_bit")
      p.mutationMode = MutationMode::PerBit;
    else
      fail(file, ga["mutation_mode"],
           "ga.mutation_mode: expected per_chromosome or per_bit, got '" + v + "'");
  }
  if (ga["elitism"])
    p.elitism = static_cast<std::size_t>(integer(file, ga["elitism"], "ga.elitism", 0, kBig));
  if (ga["seed"])
    p.seed = static_cast<std::uint64_t>(
        integer(file, ga["seed"], "ga.seed", 0, std::numeric_limits<long long>::max()));
  if (ga["threads"])
    p.threads = static_cast<unsigned>(integer(file, ga["threads"], "ga.threads", 0, 1024));
  if (ga["cache"]) {
    const std::string v = string(file, ga["cache"], "ga.cache");
    if (v == "none")
      p.cache = FitnessCache::None;
    else if (v == "generation")
      p.cache = FitnessCache::Generation;
    else if (v == "run")
      p.cache = FitnessCache::Run;
    else
      fail(file, ga["cache"], "ga.cache: expected none, generation or run, got '" + v + "'");
  }
  if (p.elitism >= p.population) fail(file, ga, "ga.elitism must be < ga.population");
  return p;
}

}  // namespace wmrnav
