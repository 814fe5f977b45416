#include "wmrnav/tuning/BinaryEncoding.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {
double levels(int bits) { return std::ldexp(1.0, bits) - 1.0; }  // 2^l - 1, exact for l <= 53
}  // namespace

BinaryEncoding::BinaryEncoding(std::vector<GeneSpec> genes) : genes_(std::move(genes)) {
  if (genes_.empty()) throw InvalidArgument("BinaryEncoding: no genes");
  for (std::size_t i = 0; i < genes_.size(); ++i) {
    const GeneSpec& g = genes_[i];
    const std::string who = "BinaryEncoding: gene " + std::to_string(i) + " '" + g.name + "'";
    if (g.bits < 1 || g.bits > kMaxBits)
      throw InvalidArgument(who + ": bits must be in [1, " + std::to_string(kMaxBits) + "], got " +
                            std::to_string(g.bits));
    if (!std::isfinite(g.lower) || !std::isfinite(g.upper) || !(g.lower < g.upper))
      throw InvalidArgument(who + ": need finite lower < upper");
    offsets_.push_back(totalBits_);
    totalBits_ += static_cast<std::size_t>(g.bits);
  }
}

double BinaryEncoding::resolution(std::size_t i) const {
  const GeneSpec& g = genes_.at(i);
  return (g.upper - g.lower) / levels(g.bits);
}

void BinaryEncoding::check(const Chromosome& c) const {
  if (c.size() != totalBits_)
    throw InvalidArgument("BinaryEncoding: chromosome has " + std::to_string(c.size()) +
                          " bits, expected " + std::to_string(totalBits_));
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c[k] > 1)
      throw InvalidArgument("BinaryEncoding: bit " + std::to_string(k) + " is not 0 or 1");
}

std::uint64_t BinaryEncoding::binaryToDecimal(const Chromosome& c, std::size_t first,
                                              std::size_t count) {
  if (count > 64 || first + count > c.size())
    throw InvalidArgument("binaryToDecimal: bit range out of the chromosome");
  std::uint64_t v = 0;
  for (std::size_t k = first; k < first + count; ++k) v = (v << 1) | (c[k] & 1U);
  return v;
}

double BinaryEncoding::decodeGene(const Chromosome& c, std::size_t i) const {
  check(c);
  const GeneSpec& g = genes_.at(i);
  const double b2d = static_cast<double>(binaryToDecimal(c, offsets_[i], g.bits));
  // Eq. (27). The ends are returned exactly so that all-ones is UB despite rounding.
  if (b2d == levels(g.bits)) return g.upper;
  return b2d * (g.upper - g.lower) / levels(g.bits) + g.lower;
}

std::vector<double> BinaryEncoding::decode(const Chromosome& c) const {
  std::vector<double> x(genes_.size());
  for (std::size_t i = 0; i < genes_.size(); ++i) x[i] = decodeGene(c, i);
  return x;
}

Chromosome BinaryEncoding::encode(const std::vector<double>& values, Quantization q) const {
  if (values.size() != genes_.size())
    throw InvalidArgument("BinaryEncoding::encode: " + std::to_string(values.size()) +
                          " values for " + std::to_string(genes_.size()) + " genes");
  Chromosome c(totalBits_, 0);
  for (std::size_t i = 0; i < genes_.size(); ++i) {
    const GeneSpec& g = genes_[i];
    if (!std::isfinite(values[i]))
      throw InvalidArgument("BinaryEncoding::encode: gene '" + g.name + "' is not finite");
    const double x = std::clamp(values[i], g.lower, g.upper);
    const double scaled = (x - g.lower) / (g.upper - g.lower) * levels(g.bits);
    const double level =
        std::min(levels(g.bits), q == Quantization::Nearest ? std::round(scaled) : std::floor(scaled));
    auto v = static_cast<std::uint64_t>(level);
    for (int k = g.bits - 1; k >= 0; --k) {
      c[offsets_[i] + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(v & 1U);
      v >>= 1;
    }
  }
  return c;
}

std::string BinaryEncoding::toString(const Chromosome& c) const {
  check(c);
  std::string s;
  for (std::size_t i = 0; i < genes_.size(); ++i) {
    if (i) s += ' ';
    for (int k = 0; k < genes_[i].bits; ++k) s += c[offsets_[i] + static_cast<std::size_t>(k)] ? '1' : '0';
  }
  return s;
}

}  // namespace wmrnav
