// Portable, seedable random numbers for the GA. The standard distributions are
// implementation-defined (libstdc++ and libc++ give different streams for the same engine), so
// the GA draws everything from this generator to give the same run on every platform.
#pragma once

#include <cstdint>

namespace wmrnav {

/// xoshiro256** (Blackman & Vigna) seeded through SplitMix64. Not thread-safe: the GA owns one
/// instance and draws from it on the main thread only.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  /// Next raw 64-bit value.
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform integer in [0, n); n must be > 0 (unbiased, by rejection).
  std::uint64_t below(std::uint64_t n);
  /// true with probability p (p <= 0: never, p >= 1: always).
  bool bernoulli(double p);

 private:
  std::uint64_t s_[4];
};

}  // namespace wmrnav
