#include "wmrnav/tuning/BinaryGA.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <unordered_map>

#include "wmrnav/core/Error.h"
#include "wmrnav/tuning/ThreadPool.h"

namespace wmrnav {

GaParams GaParams::paper() { return GaParams{}; }

GaParams GaParams::elitist() {
  GaParams p;
  p.elitism = 1;
  return p;
}

void GaParams::validate() const {
  if (population < 2) throw InvalidArgument("GA: population must be >= 2");
  if (generations < 1) throw InvalidArgument("GA: generations must be >= 1");
  if (!(crossoverProbability >= 0.0 && crossoverProbability <= 1.0))
    throw InvalidArgument("GA: crossover probability must be in [0, 1]");
  if (!(mutationProbability >= 0.0 && mutationProbability <= 1.0))
    throw InvalidArgument("GA: mutation probability must be in [0, 1]");
  if (elitism >= population) throw InvalidArgument("GA: elitism must be < population");
}

BinaryGA::BinaryGA(BinaryEncoding encoding, GaParams params)
    : encoding_(std::move(encoding)), params_(params) {
  params_.validate();
}

double BinaryGA::fitnessOfCost(double cost) {
  if (std::isnan(cost) || cost == std::numeric_limits<double>::infinity()) return 0.0;
  return 1.0 / (1.0 + cost);
}

GaResult BinaryGA::minimize(const CostFunction& cost, const Observer& observer) const {
  if (!cost) throw InvalidArgument("GA: empty cost function");
  return run(
      [&](const Chromosome& c) {
        const double v = cost(encoding_.decode(c));
        if (v < 0.0) throw InvalidArgument("GA: cost function returned a negative value");
        return Evaluation{fitnessOfCost(v), v};
      },
      observer);
}

GaResult BinaryGA::maximize(const FitnessFunction& fitness, const Observer& observer) const {
  if (!fitness) throw InvalidArgument("GA: empty fitness function");
  return run(
      [&](const Chromosome& c) {
        const double f = fitness(c);
        if (!(f >= 0.0) || !std::isfinite(f))
          throw InvalidArgument("GA: fitness must be finite and >= 0");
        return Evaluation{f, std::numeric_limits<double>::quiet_NaN()};
      },
      observer);
}

namespace {
std::string keyOf(const Chromosome& c) { return std::string(c.begin(), c.end()); }
}  // namespace

GaResult BinaryGA::run(const Evaluator& evaluate, const Observer& observer) const {
  const std::size_t n = params_.population;
  const std::size_t bits = encoding_.totalBits();
  Rng rng(params_.seed);
  ThreadPool pool(params_.threads);

  GaResult result;
  std::vector<Chromosome> population(n);
  for (auto& c : population) c = randomChromosome(bits, rng);

  std::unordered_map<std::string, Evaluation> runCache;
  std::vector<Evaluation> eval(n);
  std::vector<Evaluation> eliteEval;  // elites keep their evaluation: no second objective call

  for (std::size_t gen = 1; gen <= params_.generations; ++gen) {
    // --- evaluation: collect the distinct chromosomes that need an objective call ---
    std::unordered_map<std::string, std::size_t> slotOf;  // key -> index into `todo`
    std::vector<std::size_t> todo;                        // population index of first occurrence
    std::vector<std::size_t> slot(n, SIZE_MAX);
    std::vector<bool> known(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      if (i < eliteEval.size() && params_.cache != FitnessCache::None) {
        eval[i] = eliteEval[i];
        known[i] = true;
        continue;
      }
      if (params_.cache == FitnessCache::None) {
        slot[i] = todo.size();
        todo.push_back(i);
        continue;
      }
      std::string key = keyOf(population[i]);
      if (params_.cache == FitnessCache::Run) {
        if (auto it = runCache.find(key); it != runCache.end()) {
          eval[i] = it->second;
          known[i] = true;
          continue;
        }
      }
      auto [it, inserted] = slotOf.emplace(std::move(key), todo.size());
      if (inserted) todo.push_back(i);
      slot[i] = it->second;
    }
    std::vector<Evaluation> computed(todo.size());
    pool.parallelFor(todo.size(),
                     [&](std::size_t k) { computed[k] = evaluate(population[todo[k]]); });
    for (std::size_t i = 0; i < n; ++i)
      if (!known[i]) eval[i] = computed[slot[i]];
    if (params_.cache == FitnessCache::Run)
      for (std::size_t k = 0; k < todo.size(); ++k)
        runCache.emplace(keyOf(population[todo[k]]), computed[k]);
    result.evaluations += todo.size();

    // --- statistics (ties go to the lowest index so the record is deterministic) ---
    GenerationStats st;
    st.generation = gen;
    st.evaluations = todo.size();
    std::size_t best = 0, worst = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      sum += eval[i].fitness;
      if (eval[i].fitness > eval[best].fitness) best = i;
      if (eval[i].fitness < eval[worst].fitness) worst = i;
    }
    st.bestFitness = eval[best].fitness;
    st.worstFitness = eval[worst].fitness;
    st.averageFitness = sum / static_cast<double>(n);
    st.bestCost = eval[best].cost;
    st.bestChromosome = population[best];
    st.bestGenes = encoding_.decode(population[best]);
    if (result.history.empty() || st.bestFitness > result.bestFitness) {
      result.best = st.bestChromosome;
      result.bestGenes = st.bestGenes;
      result.bestFitness = st.bestFitness;
      result.bestCost = st.bestCost;
      result.bestGeneration = gen;
    }
    st.bestEverFitness = result.bestFitness;
    result.history.push_back(st);
    if (observer) observer(result.history.back());
    if (gen == params_.generations) break;

    // --- breeding: elites, then roulette-selected pairs with crossover and mutation ---
    std::vector<double> fitness(n);
    for (std::size_t i = 0; i < n; ++i) fitness[i] = eval[i].fitness;
    std::vector<Chromosome> next;
    next.reserve(n);
    eliteEval.clear();
    if (params_.elitism > 0) {
      std::vector<std::size_t> order(n);
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
      for (std::size_t e = 0; e < params_.elitism; ++e) {
        next.push_back(population[order[e]]);
        eliteEval.push_back(eval[order[e]]);
      }
    }
    const RouletteWheel wheel(fitness);
    while (next.size() < n) {
      Chromosome a = population[wheel.spin(rng)];
      Chromosome b = population[wheel.spin(rng)];
      if (bits >= 2 && rng.bernoulli(params_.crossoverProbability))
        singlePointCrossover(a, b, 1 + static_cast<std::size_t>(rng.below(bits - 1)));
      mutate(a, params_.mutationMode, params_.mutationProbability, rng);
      mutate(b, params_.mutationMode, params_.mutationProbability, rng);
      next.push_back(std::move(a));
      if (next.size() < n) next.push_back(std::move(b));
    }
    population = std::move(next);
  }
  result.finalPopulation = std::move(population);
  return result;
}

}  // namespace wmrnav
