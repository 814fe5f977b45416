#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "wmrnav/core/Error.h"
#include "wmrnav/tuning/BinaryGA.h"
#include "wmrnav/tuning/ThreadPool.h"

using namespace wmrnav;

namespace {
double onesCount(const Chromosome& c) {
  double n = 0;
  for (auto b : c) n += b;
  return n;
}

// Smooth 2-D bowl with its minimum 0 at (1.3, -2.1), on [-5, 5]^2.
double bowl(const std::vector<double>& x) {
  return (x[0] - 1.3) * (x[0] - 1.3) + 2.0 * (x[1] + 2.1) * (x[1] + 2.1);
}

BinaryEncoding bowlEncoding() { return BinaryEncoding({{"x", 14, -5, 5}, {"y", 14, -5, 5}}); }

void expectSameHistory(const GaResult& a, const GaResult& b) {
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    EXPECT_EQ(a.history[g].bestFitness, b.history[g].bestFitness) << g;
    EXPECT_EQ(a.history[g].averageFitness, b.history[g].averageFitness) << g;
    EXPECT_EQ(a.history[g].worstFitness, b.history[g].worstFitness) << g;
    EXPECT_EQ(a.history[g].bestChromosome, b.history[g].bestChromosome) << g;
  }
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.finalPopulation, b.finalPopulation);
}
}  // namespace

TEST(ThreadPool, RunsEveryIndexOnceAndPropagatesExceptions) {
  for (unsigned t : {1U, 2U, 4U}) {
    ThreadPool pool(t);
    EXPECT_EQ(pool.size(), t);
    for (int rep = 0; rep < 20; ++rep) {
      std::vector<std::atomic<int>> hits(257);
      pool.parallelFor(hits.size(), [&](std::size_t i) { hits[i].fetch_add(1); });
      for (auto& h : hits) ASSERT_EQ(h.load(), 1);
    }
    EXPECT_THROW(pool.parallelFor(50,
                                  [](std::size_t i) {
                                    if (i == 17) throw std::runtime_error("boom");
                                  }),
                 std::runtime_error);
    // The pool is still usable after an exception.
    std::atomic<int> sum{0};
    pool.parallelFor(10, [&](std::size_t i) { sum += static_cast<int>(i); });
    EXPECT_EQ(sum.load(), 45);
  }
}

TEST(GaParams, PresetsAndValidation) {
  const GaParams p = GaParams::paper();
  EXPECT_EQ(p.elitism, 0U);
  EXPECT_EQ(p.mutationMode, MutationMode::PerChromosome);
  EXPECT_DOUBLE_EQ(p.mutationProbability, 0.08);
  EXPECT_EQ(GaParams::elitist().elitism, 1U);
  GaParams bad;
  bad.population = 1;
  EXPECT_THROW(bad.validate(), InvalidArgument);
  bad = GaParams{};
  bad.mutationProbability = -0.1;
  EXPECT_THROW(BinaryGA(bowlEncoding(), bad), InvalidArgument);
  bad = GaParams{};
  bad.elitism = bad.population;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

TEST(BinaryGA, FitnessOfCostMap) {
  EXPECT_DOUBLE_EQ(BinaryGA::fitnessOfCost(0.0), 1.0);
  EXPECT_DOUBLE_EQ(BinaryGA::fitnessOfCost(3.0), 0.25);
  EXPECT_EQ(BinaryGA::fitnessOfCost(INFINITY), 0.0);
  EXPECT_EQ(BinaryGA::fitnessOfCost(NAN), 0.0);
}

TEST(BinaryGA, HistoryStatisticsAreConsistent) {
  GaParams p;
  p.population = 20;
  p.generations = 15;
  p.seed = 11;
  const BinaryGA ga(bowlEncoding(), p);
  const GaResult r = ga.minimize(bowl);
  ASSERT_EQ(r.history.size(), 15U);
  double bestEver = 0;
  for (std::size_t g = 0; g < r.history.size(); ++g) {
    const auto& s = r.history[g];
    EXPECT_EQ(s.generation, g + 1);
    EXPECT_LE(s.worstFitness, s.averageFitness);
    EXPECT_LE(s.averageFitness, s.bestFitness);
    EXPECT_DOUBLE_EQ(s.bestFitness, 1.0 / (1.0 + s.bestCost));
    EXPECT_DOUBLE_EQ(s.bestCost, bowl(s.bestGenes));
    EXPECT_EQ(s.bestGenes, ga.encoding().decode(s.bestChromosome));
    EXPECT_GE(s.evaluations, 1U);
    EXPECT_LE(s.evaluations, p.population);
    bestEver = std::max(bestEver, s.bestFitness);
    EXPECT_EQ(s.bestEverFitness, bestEver);
  }
  EXPECT_EQ(r.bestFitness, bestEver);
  EXPECT_DOUBLE_EQ(r.bestCost, bowl(r.bestGenes));
  EXPECT_EQ(r.finalPopulation.size(), p.population);
}

TEST(BinaryGA, SameSeedSameRunAcrossThreadCounts) {
  for (auto mode : {MutationMode::PerChromosome, MutationMode::PerBit}) {
    GaParams p = GaParams::elitist();
    p.population = 24;
    p.generations = 25;
    p.mutationMode = mode;
    p.mutationProbability = mode == MutationMode::PerBit ? 0.02 : 0.08;
    p.seed = 123456789;
    // Uneven evaluation times shuffle the completion order between threads.
    auto slowBowl = [](const std::vector<double>& x) {
      if (x[0] > 0) std::this_thread::sleep_for(std::chrono::microseconds(50));
      return bowl(x);
    };
    p.threads = 1;
    const GaResult r1 = BinaryGA(bowlEncoding(), p).minimize(slowBowl);
    p.threads = 2;
    const GaResult r2 = BinaryGA(bowlEncoding(), p).minimize(slowBowl);
    p.threads = 4;
    const GaResult r4 = BinaryGA(bowlEncoding(), p).minimize(slowBowl);
    expectSameHistory(r1, r2);
    expectSameHistory(r1, r4);
    p.seed = 987654321;
    const GaResult other = BinaryGA(bowlEncoding(), p).minimize(bowl);
    EXPECT_NE(other.history.front().bestChromosome, r1.history.front().bestChromosome);
  }
}

TEST(BinaryGA, CacheScopeChangesOnlyTheEvaluationCount) {
  GaParams p = GaParams::elitist();
  p.population = 30;
  p.generations = 40;
  p.seed = 8;
  std::atomic<std::size_t> calls{0};
  auto counted = [&](const std::vector<double>& x) {
    ++calls;
    return bowl(x);
  };
  std::vector<GaResult> runs;
  std::vector<std::size_t> callCounts;
  for (auto cache : {FitnessCache::None, FitnessCache::Generation, FitnessCache::Run}) {
    p.cache = cache;
    calls = 0;
    runs.push_back(BinaryGA(bowlEncoding(), p).minimize(counted));
    callCounts.push_back(calls.load());
    EXPECT_EQ(runs.back().evaluations, calls.load());
  }
  expectSameHistory(runs[0], runs[1]);
  expectSameHistory(runs[0], runs[2]);
  EXPECT_EQ(callCounts[0], p.population * p.generations);
  EXPECT_LT(callCounts[1], callCounts[0]);  // converged populations repeat chromosomes
  EXPECT_LE(callCounts[2], callCounts[1]);
}

TEST(BinaryGA, OneMaxPaperFig5Converges) {
  // The paper's example objective: fitness = number of ones (32 at best, ~16 at random).
  const BinaryEncoding enc({{"a", 16, 0, 1}, {"b", 16, 0, 1}});
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL, 4ULL}) {
    GaParams p = GaParams::paper();
    p.population = 40;
    p.generations = 150;
    p.seed = seed;
    const GaResult r = BinaryGA(enc, p).maximize(onesCount);
    EXPECT_TRUE(std::isnan(r.bestCost));
    // Roulette on f = ones has little pressure near the top, so the paper's GA gets close but
    // seldom to 32; the population average still climbs far above random.
    EXPECT_GE(r.bestFitness, 29.0) << seed;
    EXPECT_LT(r.history.front().averageFitness, 18.0) << seed;
    EXPECT_GT(r.history.back().averageFitness, 22.0) << seed;
    p = GaParams::elitist();
    p.population = 40;
    p.generations = 150;
    p.seed = seed;
    EXPECT_EQ(BinaryGA(enc, p).maximize(onesCount).bestFitness, 32.0) << seed;
  }
}

TEST(BinaryGA, SmoothBowlConvergesNearOptimum) {
  // Two elites and a per-bit rate of 1/L: reliably within ~0.05 of the optimum.
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL, 4ULL, 5ULL}) {
    GaParams p;
    p.population = 40;
    p.generations = 120;
    p.elitism = 2;
    p.mutationMode = MutationMode::PerBit;
    p.mutationProbability = 1.0 / 28;
    p.seed = seed;
    const GaResult r = BinaryGA(bowlEncoding(), p).minimize(bowl);
    EXPECT_NEAR(r.bestGenes[0], 1.3, 0.1) << seed;
    EXPECT_NEAR(r.bestGenes[1], -2.1, 0.07) << seed;
    EXPECT_LT(r.bestCost, 0.01) << seed;
  }
  // The paper's presets get stuck at Hamming cliffs of straight binary on some seeds (e.g.
  // y = -2.5 = 00111111111110 next to 01000000000000), so they are held to a looser bound.
  for (GaParams p : {GaParams::paper(), GaParams::elitist()}) {
    p.population = 40;
    p.generations = 120;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      p.seed = seed;
      const GaResult r = BinaryGA(bowlEncoding(), p).minimize(bowl);
      EXPECT_LT(r.bestCost, 0.35) << seed;
      // The whole population moves into the bowl: average fitness far above the random start.
      EXPECT_LT(r.history.front().averageFitness, 0.2) << seed;
      EXPECT_GT(r.history.back().averageFitness, 0.6) << seed;
    }
  }
}

TEST(BinaryGA, ElitismMakesBestMonotone) {
  GaParams p = GaParams::elitist();
  p.population = 16;
  p.generations = 60;
  p.seed = 17;
  const GaResult r = BinaryGA(bowlEncoding(), p).minimize(bowl);
  for (std::size_t g = 1; g < r.history.size(); ++g)
    EXPECT_GE(r.history[g].bestFitness, r.history[g - 1].bestFitness) << g;
}

TEST(BinaryGA, LongerRunExtendsShorterOne) {
  // The random stream does not depend on G, so G = 100 replays G = 20 and continues.
  GaParams p;
  p.population = 20;
  p.seed = 5;
  p.generations = 20;
  const GaResult shortRun = BinaryGA(bowlEncoding(), p).minimize(bowl);
  p.generations = 100;
  const GaResult longRun = BinaryGA(bowlEncoding(), p).minimize(bowl);
  for (std::size_t g = 0; g < 20; ++g)
    EXPECT_EQ(shortRun.history[g].bestChromosome, longRun.history[g].bestChromosome);
  EXPECT_GE(longRun.bestFitness, shortRun.bestFitness);
}

TEST(BinaryGA, ObjectiveErrorsPropagate) {
  GaParams p;
  p.threads = 2;
  p.generations = 3;
  const BinaryGA ga(bowlEncoding(), p);
  EXPECT_THROW(ga.minimize([](const std::vector<double>&) { return -1.0; }), InvalidArgument);
  EXPECT_THROW(ga.minimize([](const std::vector<double>&) -> double {
    throw std::runtime_error("simulator failed");
  }),
               std::runtime_error);
  EXPECT_THROW(ga.maximize([](const Chromosome&) { return INFINITY; }), InvalidArgument);
  // Infinite cost is allowed (fitness 0); an all-zero population selects uniformly.
  const GaResult r = ga.minimize([](const std::vector<double>&) { return INFINITY; });
  EXPECT_EQ(r.bestFitness, 0.0);
}
