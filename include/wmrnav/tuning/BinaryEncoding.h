// Straight-binary encoding of real-valued genes (paper, section 4, eq. 27).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace wmrnav {

/// A chromosome: one entry per bit, each 0 or 1. Genes are concatenated in declaration order and
/// each gene is written most-significant bit first, so "0111 1110" reads as B2D = 126.
using Chromosome = std::vector<std::uint8_t>;

/// One real-valued gene: `bits` binary digits spanning [lower, upper].
struct GeneSpec {
  std::string name;
  int bits = 8;
  double lower = 0.0;
  double upper = 1.0;
};

/// How encode() maps a real value to the nearest representable level.
enum class Quantization {
  Nearest,  ///< round to the nearest level (error <= half a step); the default
  Truncate  ///< the paper's fix(): round towards LB (its example 50 -> 63 -> 49.606 on [0,100], l=7)
};

/// Encodes/decodes a chromosome made of several genes.
class BinaryEncoding {
 public:
  /// Maximum bits per gene: B2D must be exact in a double (2^53).
  static constexpr int kMaxBits = 53;

  /// @throws InvalidArgument for an empty gene list, bits outside [1, kMaxBits], non-finite bounds
  ///         or lower >= upper.
  explicit BinaryEncoding(std::vector<GeneSpec> genes);

  const std::vector<GeneSpec>& genes() const { return genes_; }
  std::size_t geneCount() const { return genes_.size(); }
  /// Chromosome length l_1 + ... + l_n.
  std::size_t totalBits() const { return totalBits_; }
  /// Index of the first bit of gene i in the chromosome.
  std::size_t offset(std::size_t i) const { return offsets_.at(i); }
  /// Quantisation step of gene i: (UB - LB) / (2^l - 1).
  double resolution(std::size_t i) const;

  /// Eq. (27): x = B2D * (UB - LB) / (2^l - 1) + LB, for every gene.
  /// @throws InvalidArgument when the chromosome length is not totalBits() or a bit is not 0/1.
  std::vector<double> decode(const Chromosome& c) const;
  /// Decodes gene i only (same checks as decode()).
  double decodeGene(const Chromosome& c, std::size_t i) const;
  /// Inverse of decode() up to quantisation; values are clamped to [LB, UB] first.
  /// @throws InvalidArgument on a size mismatch or a non-finite value.
  Chromosome encode(const std::vector<double>& values,
                    Quantization q = Quantization::Nearest) const;

  /// B2D of bits [first, first + count), MSB first.
  static std::uint64_t binaryToDecimal(const Chromosome& c, std::size_t first, std::size_t count);
  /// "0111 1110"-style text of a chromosome (a space between genes), for logs and messages.
  std::string toString(const Chromosome& c) const;

 private:
  void check(const Chromosome& c) const;

  std::vector<GeneSpec> genes_;
  std::vector<std::size_t> offsets_;
  std::size_t totalBits_ = 0;
};

}  // namespace wmrnav
