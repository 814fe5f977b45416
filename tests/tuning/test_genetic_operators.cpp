#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "wmrnav/core/Error.h"
#include "wmrnav/tuning/GeneticOperators.h"

using namespace wmrnav;

TEST(Rng, SameSeedSameStreamAndUniformRange) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs |= x != c.next();
  }
  EXPECT_TRUE(differs);
  for (int i = 0; i < 10000; ++i) {
    const double u = a.uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_LT(a.below(7), 7U);
  }
}

TEST(RouletteWheel, ProbabilitiesFollowEq28) {
  // The paper's example: f = (4, 3, 3, 2), p_i = f_i / 12.
  const RouletteWheel w({4, 3, 3, 2});
  EXPECT_DOUBLE_EQ(w.probability(0), 4.0 / 12);
  EXPECT_DOUBLE_EQ(w.probability(1), 3.0 / 12);
  EXPECT_DOUBLE_EQ(w.probability(2), 3.0 / 12);
  EXPECT_DOUBLE_EQ(w.probability(3), 2.0 / 12);
}

TEST(RouletteWheel, SelectionFrequenciesMatchChiSquare) {
  const std::vector<double> f = {4, 3, 3, 2, 0, 0.5, 7};
  const RouletteWheel w(f);
  Rng rng(2024);
  const int draws = 200000;
  std::vector<int> count(f.size(), 0);
  for (int i = 0; i < draws; ++i) ++count[w.spin(rng)];
  EXPECT_EQ(count[4], 0);  // zero fitness is never selected
  double chi2 = 0.0;
  const double total = std::accumulate(f.begin(), f.end(), 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f[i] == 0) continue;
    const double expected = draws * f[i] / total;
    chi2 += (count[i] - expected) * (count[i] - expected) / expected;
  }
  // 5 degrees of freedom (6 non-empty bins); the 0.999 quantile is 20.52.
  EXPECT_LT(chi2, 20.52);
}

TEST(RouletteWheel, AllZeroIsUniformAndBadInputThrows) {
  const RouletteWheel w({0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(w.probability(2), 0.25);
  Rng rng(1);
  std::vector<int> count(4, 0);
  const int draws = 40000;
  for (int i = 0; i < draws; ++i) ++count[w.spin(rng)];
  for (int c : count) EXPECT_NEAR(c, draws / 4.0, 5 * std::sqrt(draws * 0.25 * 0.75));
  EXPECT_THROW(RouletteWheel({}), InvalidArgument);
  EXPECT_THROW(RouletteWheel({1, -1}), InvalidArgument);
  EXPECT_THROW(RouletteWheel({1, NAN}), InvalidArgument);
}

TEST(Crossover, SwapsExactlyTheTails) {
  const std::size_t L = 12;
  Chromosome a0(L), b0(L);
  for (std::size_t k = 0; k < L; ++k) {
    a0[k] = static_cast<std::uint8_t>(k % 2);
    b0[k] = static_cast<std::uint8_t>((k / 3) % 2);
  }
  for (std::size_t cut = 1; cut < L; ++cut) {
    Chromosome a = a0, b = b0;
    singlePointCrossover(a, b, cut);
    ASSERT_EQ(a.size(), L);
    ASSERT_EQ(b.size(), L);
    for (std::size_t k = 0; k < L; ++k) {
      EXPECT_EQ(a[k], k < cut ? a0[k] : b0[k]) << cut << ' ' << k;
      EXPECT_EQ(b[k], k < cut ? b0[k] : a0[k]) << cut << ' ' << k;
    }
  }
  Chromosome a = a0, b = b0;
  EXPECT_THROW(singlePointCrossover(a, b, 0), InvalidArgument);
  EXPECT_THROW(singlePointCrossover(a, b, L), InvalidArgument);
  Chromosome shortOne(L - 1, 0);
  EXPECT_THROW(singlePointCrossover(a, shortOne, 3), InvalidArgument);
}

TEST(Mutation, PerChromosomeFlipsExactlyOneBitAtRateP) {
  Rng rng(99);
  const double pm = 0.08;
  const int trials = 20000;
  int mutated = 0;
  std::vector<int> position(40, 0);
  for (int t = 0; t < trials; ++t) {
    const Chromosome before = randomChromosome(40, rng);
    Chromosome c = before;
    const std::size_t flips = mutate(c, MutationMode::PerChromosome, pm, rng);
    ASSERT_EQ(c.size(), before.size());
    std::size_t diff = 0;
    for (std::size_t k = 0; k < c.size(); ++k)
      if (c[k] != before[k]) {
        ++diff;
        ++position[k];
      }
    EXPECT_EQ(diff, flips);
    EXPECT_LE(diff, 1U);
    mutated += static_cast<int>(diff);
  }
  // Binomial(20000, 0.08): mean 1600, sd 38.4; 5 sd bounds.
  EXPECT_NEAR(mutated, trials * pm, 5 * std::sqrt(trials * pm * (1 - pm)));
  // The flipped bit is uniform over the 40 positions (each ~40 hits; none should be empty).
  for (int p : position) EXPECT_GT(p, 10);
}

TEST(Mutation, PerBitRateIsP) {
  Rng rng(5);
  const double pm = 0.03;
  const std::size_t L = 100;
  const int trials = 3000;
  std::size_t flips = 0;
  for (int t = 0; t < trials; ++t) {
    const Chromosome before = randomChromosome(L, rng);
    Chromosome c = before;
    const std::size_t f = mutate(c, MutationMode::PerBit, pm, rng);
    std::size_t diff = 0;
    for (std::size_t k = 0; k < L; ++k) diff += c[k] != before[k];
    ASSERT_EQ(diff, f);
    flips += f;
  }
  const double n = static_cast<double>(trials * L);
  EXPECT_NEAR(static_cast<double>(flips), n * pm, 5 * std::sqrt(n * pm * (1 - pm)));
}

TEST(Mutation, ZeroAndOneProbabilities) {
  Rng rng(3);
  Chromosome c(16, 0);
  EXPECT_EQ(mutate(c, MutationMode::PerBit, 0.0, rng), 0U);
  EXPECT_EQ(mutate(c, MutationMode::PerChromosome, 0.0, rng), 0U);
  EXPECT_EQ(mutate(c, MutationMode::PerBit, 1.0, rng), 16U);
  EXPECT_EQ(c, Chromosome(16, 1));
  EXPECT_THROW(mutate(c, MutationMode::PerBit, 1.5, rng), InvalidArgument);
}
