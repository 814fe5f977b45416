// Binary genetic algorithm of the paper's section 4, generic over the objective.
//
// One generation: evaluate every chromosome (in parallel), record statistics, then breed the next
// population: optional elites are copied unchanged, the rest come in pairs of roulette-selected
// parents (eq. 28) that undergo single-point crossover with probability P_c and then mutation
// (P_m, per chromosome or per bit). All random draws happen on the calling thread in a fixed
// order, so a seed gives the same run whatever the number of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "wmrnav/tuning/BinaryEncoding.h"
#include "wmrnav/tuning/GeneticOperators.h"

namespace wmrnav {

/// Which identical chromosomes share one objective call. Results never depend on it (the
/// objective must be deterministic for seeded runs anyway); only the evaluation count does.
enum class FitnessCache {
  None,        ///< every chromosome is evaluated
  Generation,  ///< duplicates within a generation are evaluated once (default)
  Run          ///< every distinct chromosome is evaluated once per run
};

/// GA parameters. The default-constructed value is the paper-faithful preset (see paper()).
struct GaParams {
  std::size_t population = 30;   ///< N, chromosomes per generation (>= 2)
  std::size_t generations = 20;  ///< G, evaluated populations; generation 1 is the random one
  double crossoverProbability = 0.8;  ///< P_c (the paper gives no value; 0.8 is the usual choice)
  double mutationProbability = 0.08;  ///< P_m; the paper recommends [0.01, 0.08]
  MutationMode mutationMode = MutationMode::PerChromosome;
  std::size_t elitism = 0;        ///< best chromosomes copied unchanged into the next generation
  std::uint64_t seed = 1;
  unsigned threads = 1;           ///< evaluation threads incl. the caller; 0 = all cores
  FitnessCache cache = FitnessCache::Generation;

  /// The paper as written: roulette, single-point crossover P_c = 0.8, per-chromosome mutation
  /// P_m = 0.08, no elitism. This is the default: it is what the paper describes and, because the
  /// GA returns the best chromosome ever evaluated, elitism is not needed for a correct result.
  /// Without elitism the best fitness of a generation can drop (Fig. 15 b/d shows such curves).
  static GaParams paper();
  /// Paper operators plus one elite, so the per-generation best never decreases and good
  /// chromosomes keep breeding. Usually converges faster on smooth problems.
  static GaParams elitist();

  /// @throws InvalidArgument for population < 2, generations < 1, probabilities outside [0, 1]
  ///         or elitism >= population.
  void validate() const;
};

/// Statistics of one evaluated generation.
struct GenerationStats {
  std::size_t generation = 0;  ///< 1-based
  double bestFitness = 0.0;
  double averageFitness = 0.0;
  double worstFitness = 0.0;
  /// Cost of this generation's best chromosome (NaN when the objective is a raw fitness).
  double bestCost = std::numeric_limits<double>::quiet_NaN();
  Chromosome bestChromosome;
  std::vector<double> bestGenes;  ///< bestChromosome decoded by eq. (27)
  double bestEverFitness = 0.0;   ///< best fitness over generations 1..generation
  std::size_t evaluations = 0;    ///< objective calls in this generation (after caching)
};

/// Outcome of a run: the best chromosome ever evaluated and the per-generation history.
struct GaResult {
  Chromosome best;
  std::vector<double> bestGenes;
  double bestFitness = 0.0;
  double bestCost = std::numeric_limits<double>::quiet_NaN();
  std::size_t bestGeneration = 0;  ///< generation in which `best` first appeared
  std::vector<GenerationStats> history;
  std::vector<Chromosome> finalPopulation;
  std::size_t evaluations = 0;  ///< total objective calls
};

/// Binary GA over a BinaryEncoding.
class BinaryGA {
 public:
  /// Cost of decoded genes, >= 0, minimised. Fitness f = 1 / (1 + cost) maps [0, inf) onto (0, 1],
  /// positive as roulette selection requires and monotone, so maximising f minimises the cost.
  /// A cost of +inf or NaN (e.g. a diverged simulation) gets fitness 0. Called concurrently from
  /// several threads: it must be thread-safe.
  using CostFunction = std::function<double(const std::vector<double>& genes)>;
  /// Raw fitness of a chromosome, >= 0, maximised (e.g. the paper's Fig. 5: the number of ones).
  /// Same threading rule as CostFunction.
  using FitnessFunction = std::function<double(const Chromosome& c)>;
  /// Called on the calling thread after every generation (progress display, logging).
  using Observer = std::function<void(const GenerationStats&)>;

  /// @throws InvalidArgument when params.validate() fails.
  BinaryGA(BinaryEncoding encoding, GaParams params = GaParams{});

  const BinaryEncoding& encoding() const { return encoding_; }
  const GaParams& params() const { return params_; }

  /// Minimises `cost`. @throws InvalidArgument if the cost function returns a negative value;
  /// any exception thrown by `cost` is propagated.
  GaResult minimize(const CostFunction& cost, const Observer& observer = {}) const;
  /// Maximises a raw fitness. @throws InvalidArgument for a negative or infinite fitness.
  GaResult maximize(const FitnessFunction& fitness, const Observer& observer = {}) const;

  /// Fitness of a cost: 1 / (1 + cost); 0 for +inf or NaN.
  static double fitnessOfCost(double cost);

 private:
  struct Evaluation {
    double fitness;
    double cost;
  };
  using Evaluator = std::function<Evaluation(const Chromosome&)>;
  GaResult run(const Evaluator& evaluate, const Observer& observer) const;

  BinaryEncoding encoding_;
  GaParams params_;
};

}  // namespace wmrnav
