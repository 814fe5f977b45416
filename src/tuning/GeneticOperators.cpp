#include "wmrnav/tuning/GeneticOperators.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {

RouletteWheel::RouletteWheel(const std::vector<double>& fitness) {
  if (fitness.empty()) throw InvalidArgument("RouletteWheel: no individuals");
  cumulative_.reserve(fitness.size());
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    const double f = fitness[i];
    if (!std::isfinite(f) || f < 0.0)
      throw InvalidArgument("RouletteWheel: fitness " + std::to_string(i) +
                            " must be finite and >= 0");
    total_ += f;
    cumulative_.push_back(total_);
  }
}

double RouletteWheel::probability(std::size_t i) const {
  if (i >= cumulative_.size()) throw InvalidArgument("RouletteWheel::probability: index out of range");
  if (total_ <= 0.0) return 1.0 / static_cast<double>(cumulative_.size());
  const double lo = i == 0 ? 0.0 : cumulative_[i - 1];
  return (cumulative_[i] - lo) / total_;
}

std::size_t RouletteWheel::spin(Rng& rng) const {
  if (total_ <= 0.0) return static_cast<std::size_t>(rng.below(cumulative_.size()));
  const double u = rng.uniform() * total_;
  // First slot whose cumulative sum exceeds u; a zero-width slot can never be hit.
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
  if (it == cumulative_.end()) --it;  // u rounded up to total_
  while (it != cumulative_.begin() && *it == *(it - 1)) --it;  // never return an empty slot
  return static_cast<std::size_t>(it - cumulative_.begin());
}

void singlePointCrossover(Chromosome& a, Chromosome& b, std::size_t cut) {
  if (a.size() != b.size()) throw InvalidArgument("singlePointCrossover: lengths differ");
  if (cut < 1 || cut >= a.size())
    throw InvalidArgument("singlePointCrossover: cut " + std::to_string(cut) + " not in [1, " +
                          std::to_string(a.size()) + ")");
  std::swap_ranges(a.begin() + static_cast<std::ptrdiff_t>(cut), a.end(),
                   b.begin() + static_cast<std::ptrdiff_t>(cut));
}

std::size_t mutate(Chromosome& c, MutationMode mode, double pm, Rng& rng) {
  if (!(pm >= 0.0 && pm <= 1.0)) throw InvalidArgument("mutate: P_m must be in [0, 1]");
  if (c.empty()) return 0;
  if (mode == MutationMode::PerChromosome) {
    if (!rng.bernoulli(pm)) return 0;
    c[rng.below(c.size())] ^= 1U;
    return 1;
  }
  std::size_t flips = 0;
  for (auto& bit : c)
    if (rng.bernoulli(pm)) {
      bit ^= 1U;
      ++flips;
    }
  return flips;
}

Chromosome randomChromosome(std::size_t bits, Rng& rng) {
  Chromosome c(bits);
  std::uint64_t word = 0;
  for (std::size_t k = 0; k < bits; ++k) {
    if (k % 64 == 0) word = rng.next();
    c[k] = static_cast<std::uint8_t>(word & 1U);
    word >>= 1;
  }
  return c;
}

}  // namespace wmrnav
