// The GA's operators (paper, section 4): roulette-wheel selection (eq. 28), single-point
// crossover (Fig. 7) and bit-flip mutation (Fig. 8). Free functions so they can be tested alone.
#pragma once

#include <cstddef>
#include <vector>

#include "wmrnav/tuning/BinaryEncoding.h"
#include "wmrnav/tuning/Rng.h"

namespace wmrnav {

/// How the mutation probability P_m is applied.
enum class MutationMode {
  /// The paper's reading: each chromosome is mutated with probability P_m, and a mutated
  /// chromosome gets exactly one uniformly chosen bit flipped ("100 chromosomes, P_m = 0.08:
  /// about eight mutated, one random bit each").
  PerChromosome,
  /// The textbook alternative: every bit flips independently with probability P_m.
  PerBit
};

/// Roulette wheel over non-negative fitness values: p_i = f_i / sum_j f_j (eq. 28).
class RouletteWheel {
 public:
  /// @throws InvalidArgument when empty or a value is negative or not finite. If every fitness is
  ///         zero the wheel is uniform (no individual is better than another).
  explicit RouletteWheel(const std::vector<double>& fitness);

  std::size_t size() const { return cumulative_.size(); }
  /// Selection probability of individual i.
  double probability(std::size_t i) const;
  /// Spins once: index i with probability p_i (one uniform draw).
  std::size_t spin(Rng& rng) const;

 private:
  std::vector<double> cumulative_;
  double total_ = 0.0;
};

/// Swaps the tails of a and b after `cut`: afterwards a = a[0, cut) + b[cut, L), b likewise.
/// @throws InvalidArgument when the lengths differ or cut is not in [1, L-1].
void singlePointCrossover(Chromosome& a, Chromosome& b, std::size_t cut);

/// Mutates c in place according to `mode` with probability pm; returns the number of bits flipped.
/// @throws InvalidArgument when pm is outside [0, 1].
std::size_t mutate(Chromosome& c, MutationMode mode, double pm, Rng& rng);

/// A uniformly random chromosome of `bits` bits.
Chromosome randomChromosome(std::size_t bits, Rng& rng);

}  // namespace wmrnav
