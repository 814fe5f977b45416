#include "wmrnav/tuning/GaConfig.h"

#include <limits>

#include "wmrnav/core/Yaml.h"

namespace wmrnav {

const char* toString(MutationMode m) {
  return m == MutationMode::PerBit ? "per_bit" : "per_chromosome";
}

const char* toString(FitnessCache c) {
  return c == FitnessCache::None ? "none" : c == FitnessCache::Run ? "run" : "generation";
}

std::vector<GeneSpec> GaConfig::parseGenes(const YAML::Node& genes, const std::string& file) {
  const YamlFile f(file, genes);
  if (!genes.IsSequence() || genes.size() == 0)
    f.fail(genes, "genes: expected a non-empty list of {name, bits, min, max}");
  std::vector<GeneSpec> out;
  for (const auto& g : genes) {
    f.requireMap(g, "genes[]", {"name", "bits", "min", "max"});
    for (const char* k : {"name", "bits", "min", "max"})
      if (!g[k]) f.fail(g, std::string("genes[]: missing '") + k + "'");
    GeneSpec s;
    s.name = f.string(g["name"], "genes[].name");
    for (const auto& o : out)
      if (o.name == s.name) f.fail(g["name"], "genes: duplicate gene '" + s.name + "'");
    s.bits = static_cast<int>(
        f.integer(g["bits"], "genes[" + s.name + "].bits", 1, BinaryEncoding::kMaxBits));
    s.lower = f.number(g["min"], "genes[" + s.name + "].min");
    s.upper = f.number(g["max"], "genes[" + s.name + "].max");
    if (!(s.lower < s.upper)) f.fail(g, "genes[" + s.name + "]: need min < max");
    out.push_back(s);
  }
  return out;
}

GaParams GaConfig::parseParams(const YAML::Node& ga, const std::string& file) {
  const YamlFile f(file, ga);
  f.requireMap(ga, "ga",
               {"preset", "population", "generations", "crossover", "mutation", "mutation_mode",
                "elitism", "seed", "threads", "cache"});
  GaParams p;
  if (ga["preset"]) {
    const std::string v = f.string(ga["preset"], "ga.preset");
    if (v == "paper")
      p = GaParams::paper();
    else if (v == "elitist")
      p = GaParams::elitist();
    else
      f.fail(ga["preset"], "ga.preset: expected paper or elitist, got '" + v + "'");
  }
  constexpr long long kBig = 1000000;
  if (ga["population"])
    p.population = static_cast<std::size_t>(f.integer(ga["population"], "ga.population", 2, kBig));
  if (ga["generations"])
    p.generations =
        static_cast<std::size_t>(f.integer(ga["generations"], "ga.generations", 1, kBig));
  auto prob = [&](const char* key) {
    const double v = f.number(ga[key], std::string("ga.") + key);
    if (v < 0.0 || v > 1.0) f.fail(ga[key], std::string("ga.") + key + ": must be in [0, 1]");
    return v;
  };
  if (ga["crossover"]) p.crossoverProbability = prob("crossover");
  if (ga["mutation"]) p.mutationProbability = prob("mutation");
  if (ga["mutation_mode"]) {
    const std::string v = f.string(ga["mutation_mode"], "ga.mutation_mode");
    if (v == "per_chromosome")
      p.mutationMode = MutationMode::PerChromosome;
    else if (v == "per_bit")
      p.mutationMode = MutationMode::PerBit;
    else
      f.fail(ga["mutation_mode"],
             "ga.mutation_mode: expected per_chromosome or per_bit, got '" + v + "'");
  }
  if (ga["elitism"])
    p.elitism = static_cast<std::size_t>(f.integer(ga["elitism"], "ga.elitism", 0, kBig));
  if (ga["seed"])
    p.seed = static_cast<std::uint64_t>(
        f.integer(ga["seed"], "ga.seed", 0, std::numeric_limits<long long>::max()));
  if (ga["threads"])
    p.threads = static_cast<unsigned>(f.integer(ga["threads"], "ga.threads", 0, 1024));
  if (ga["cache"]) {
    const std::string v = f.string(ga["cache"], "ga.cache");
    if (v == "none")
      p.cache = FitnessCache::None;
    else if (v == "generation")
      p.cache = FitnessCache::Generation;
    else if (v == "run")
      p.cache = FitnessCache::Run;
    else
      f.fail(ga["cache"], "ga.cache: expected none, generation or run, got '" + v + "'");
  }
  if (p.elitism >= p.population) f.fail(ga, "ga.elitism must be < ga.population");
  return p;
}

}  // namespace wmrnav
