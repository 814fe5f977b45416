#include "wmrnav/tuning/GaConfig.h"

#include <initializer_list>
#include <limits>
#include <string>
#include <utility>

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

namespace {
// The value named by the string at `n` ("<what>: expected a, b or c, got 'v'" otherwise).
template <class T>
T choice(const YamlFile& f, const YAML::Node& n, const std::string& what,
         std::initializer_list<std::pair<const char*, T>> options) {
  const std::string v = f.string(n, what);
  std::string names;
  std::size_t i = 0;
  for (const auto& [name, value] : options) {
    if (v == name) return value;
    if (i > 0) names += i + 1 == options.size() ? " or " : ", ";
    names += name;
    ++i;
  }
  f.fail(n, what + ": expected " + names + ", got '" + v + "'");
}
}  // namespace

GaParams GaConfig::parseParams(const YAML::Node& ga, const std::string& file) {
  const YamlFile f(file, ga);
  f.requireMap(ga, "ga",
               {"preset", "population", "generations", "crossover", "mutation", "mutation_mode",
                "elitism", "seed", "threads", "cache"});
  GaParams p;
  if (ga["preset"]) {
    p = choice<GaParams (*)()>(f, ga["preset"], "ga.preset",
                               {{"paper", &GaParams::paper}, {"elitist", &GaParams::elitist}})();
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
  if (ga["mutation_mode"])
    p.mutationMode = choice<MutationMode>(
        f, ga["mutation_mode"], "ga.mutation_mode",
        {{"per_chromosome", MutationMode::PerChromosome}, {"per_bit", MutationMode::PerBit}});
  if (ga["elitism"])
    p.elitism = static_cast<std::size_t>(f.integer(ga["elitism"], "ga.elitism", 0, kBig));
  if (ga["seed"])
    p.seed = static_cast<std::uint64_t>(
        f.integer(ga["seed"], "ga.seed", 0, std::numeric_limits<long long>::max()));
  if (ga["threads"])
    p.threads = static_cast<unsigned>(f.integer(ga["threads"], "ga.threads", 0, 1024));
  if (ga["cache"])
    p.cache = choice<FitnessCache>(f, ga["cache"], "ga.cache",
                                   {{"none", FitnessCache::None},
                                    {"generation", FitnessCache::Generation},
                                    {"run", FitnessCache::Run}});
  if (p.elitism >= p.population) f.fail(ga, "ga.elitism must be < ga.population");
  return p;
}

}  // namespace wmrnav
