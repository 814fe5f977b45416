#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "wmrnav/core/Error.h"
#include "wmrnav/tuning/GaConfig.h"
#include "wmrnav/tuning/GaLog.h"

using namespace wmrnav;

namespace {
std::string parseError(const std::string& yaml, bool genes) {
  const YAML::Node n = YAML::Load(yaml);
  try {
    if (genes)
      GaConfig::parseGenes(n["genes"], "t.yaml");
    else
      GaConfig::parseParams(n["ga"], "t.yaml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(GaConfig, ParsesGenesAndParams) {
  const YAML::Node n = YAML::Load(R"(
genes:
  - {name: K_d, bits: 8, min: 0.2, max: 5}
  - {name: K_v, bits: 10, min: 0.1, max: 1.0}
ga:
  preset: elitist
  population: 12
  generations: 7
  crossover: 0.6
  mutation: 0.02
  mutation_mode: per_bit
  seed: 99
  threads: 2
  cache: run
)");
  const auto genes = GaConfig::parseGenes(n["genes"], "t.yaml");
  ASSERT_EQ(genes.size(), 2U);
  EXPECT_EQ(genes[1].name, "K_v");
  EXPECT_EQ(genes[1].bits, 10);
  EXPECT_DOUBLE_EQ(genes[0].lower, 0.2);
  EXPECT_DOUBLE_EQ(genes[0].upper, 5.0);
  const GaParams p = GaConfig::parseParams(n["ga"], "t.yaml");
  EXPECT_EQ(p.elitism, 1U);  // from the preset
  EXPECT_EQ(p.population, 12U);
  EXPECT_EQ(p.generations, 7U);
  EXPECT_DOUBLE_EQ(p.crossoverProbability, 0.6);
  EXPECT_DOUBLE_EQ(p.mutationProbability, 0.02);
  EXPECT_EQ(p.mutationMode, MutationMode::PerBit);
  EXPECT_EQ(p.seed, 99U);
  EXPECT_EQ(p.threads, 2U);
  EXPECT_EQ(p.cache, FitnessCache::Run);
}

TEST(GaConfig, ErrorsNameFileAndPosition) {
  EXPECT_EQ(
      parseError("genes:\n  - {name: a, bits: 0, min: 0, max: 1}\n", true).rfind("t.yaml:2:", 0),
      0U);
  EXPECT_NE(parseError("genes:\n  - {name: a, bits: 4, min: 2, max: 1}\n", true).find("min < max"),
            std::string::npos);
  EXPECT_NE(parseError("genes:\n  - {name: a, bits: 4, min: 0}\n", true).find("missing 'max'"),
            std::string::npos);
  EXPECT_NE(parseError("genes:\n  - {name: a, bits: 4, min: 0, max: 1}\n  - {name: a, bits: 4, "
                       "min: 0, max: 1}\n",
                       true)
                .find("duplicate"),
            std::string::npos);
  EXPECT_NE(parseError("genes: []\n", true), "");
  const std::string e = parseError("ga:\n  population: 10\n  mutation: 1.5\n", false);
  EXPECT_EQ(e.rfind("t.yaml:3:", 0), 0U) << e;
  EXPECT_NE(parseError("ga:\n  mutaton: 0.1\n", false).find("unknown key 'mutaton'"),
            std::string::npos);
  EXPECT_NE(parseError("ga:\n  mutation_mode: sometimes\n", false)
                .find("ga.mutation_mode: expected per_chromosome or per_bit, got 'sometimes'"),
            std::string::npos);
  EXPECT_NE(parseError("ga:\n  cache: always\n", false)
                .find("ga.cache: expected none, generation or run, got 'always'"),
            std::string::npos);
  EXPECT_NE(parseError("ga:\n  preset: fast\n", false)
                .find("ga.preset: expected paper or elitist, got 'fast'"),
            std::string::npos);
  EXPECT_NE(parseError("ga:\n  population: 4\n  elitism: 4\n", false), "");
  EXPECT_NE(parseError("ga:\n  generations: ten\n", false).find("integer"), std::string::npos);
}

TEST(GaCsvLog, HeaderAndRows) {
  const BinaryEncoding enc({{"K_d", 4, 0, 15}, {"K_v", 2, 0, 3}});
  GaParams p;
  p.population = 6;
  p.generations = 4;
  const GaResult r =
      BinaryGA(enc, p).minimize([](const std::vector<double>& x) { return x[0] + x[1]; });
  std::ostringstream out;
  writeGaCsv(out, enc, r);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "generation,best,average,worst,cost,K_d,K_v,best_ever,evaluations,chromosome");
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    const auto& s = r.history[static_cast<std::size_t>(rows - 1)];
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 10U) << line;
    EXPECT_EQ(std::stoi(f[0]), rows);
    EXPECT_NEAR(std::stod(f[1]), s.bestFitness, 1e-9);
    EXPECT_NEAR(std::stod(f[4]), s.bestCost, 1e-9);
    EXPECT_NEAR(std::stod(f[5]), s.bestGenes[0], 1e-9);
    EXPECT_EQ(f[9], enc.toString(s.bestChromosome).erase(4, 1));
  }
  EXPECT_EQ(rows, 4);
}
