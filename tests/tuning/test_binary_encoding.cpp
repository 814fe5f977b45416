#include <gtest/gtest.h>

#include <cmath>

#include "wmrnav/core/Error.h"
#include "wmrnav/tuning/BinaryEncoding.h"
#include "wmrnav/tuning/Rng.h"

using namespace wmrnav;

namespace {
Chromosome bitsOf(const std::string& s) {
  Chromosome c;
  for (char ch : s)
    if (ch == '0' || ch == '1') c.push_back(static_cast<std::uint8_t>(ch - '0'));
  return c;
}
}  // namespace

TEST(BinaryEncoding, PaperExampleEq27) {
  // Section 4: UB = 100, LB = 0, l = 8, 0111 1110 -> B2D = 126 -> 49.412.
  const BinaryEncoding enc({{"x", 8, 0.0, 100.0}});
  const Chromosome c = bitsOf("0111 1110");
  EXPECT_EQ(BinaryEncoding::binaryToDecimal(c, 0, 8), 126U);
  EXPECT_NEAR(enc.decodeGene(c, 0), 126.0 * 100.0 / 255.0, 1e-12);
  EXPECT_NEAR(enc.decodeGene(c, 0), 49.412, 5e-4);
  EXPECT_EQ(BinaryEncoding::binaryToDecimal(bitsOf("1101"), 0, 4), 13U);  // the paper's B2D example
}

TEST(BinaryEncoding, PaperQuantizationExampleTruncates) {
  // Section 4: 7 bits on [0, 100]; 50 -> fix(0.5 * 127) = 63 = 011 1111 -> 49.606.
  const BinaryEncoding enc({{"x", 7, 0.0, 100.0}});
  const Chromosome c = enc.encode({50.0}, Quantization::Truncate);
  EXPECT_EQ(c, bitsOf("011 1111"));
  EXPECT_NEAR(enc.decode(c)[0], 49.606, 5e-4);
  // 0.5 * 127 = 63.5 is a tie: Nearest rounds up to 64 (50.394), the same distance away. In
  // general Nearest is within half a step, Truncate within one.
  EXPECT_NEAR(enc.decode(enc.encode({50.0}))[0], 50.0, enc.resolution(0) / 2 + 1e-12);
}

TEST(BinaryEncoding, EndsMapToBounds) {
  const BinaryEncoding enc({{"a", 5, -2.5, 7.25}, {"b", 53, 1e-3, 1e3}, {"c", 1, 0.0, 1.0}});
  ASSERT_EQ(enc.totalBits(), 59U);
  const std::vector<double> lo = enc.decode(Chromosome(enc.totalBits(), 0));
  const std::vector<double> hi = enc.decode(Chromosome(enc.totalBits(), 1));
  for (std::size_t i = 0; i < enc.geneCount(); ++i) {
    EXPECT_EQ(lo[i], enc.genes()[i].lower) << i;
    EXPECT_EQ(hi[i], enc.genes()[i].upper) << i;
  }
}

TEST(BinaryEncoding, GenesAreMsbFirstAndConcatenated) {
  const BinaryEncoding enc({{"a", 4, 0.0, 15.0}, {"b", 3, 0.0, 7.0}});
  EXPECT_EQ(enc.offset(1), 4U);
  const Chromosome c = bitsOf("1000 011");
  const auto x = enc.decode(c);
  EXPECT_DOUBLE_EQ(x[0], 8.0);
  EXPECT_DOUBLE_EQ(x[1], 3.0);
  EXPECT_EQ(enc.toString(c), "1000 011");
}

TEST(BinaryEncoding, RoundTripWithinQuantization) {
  const BinaryEncoding enc({{"kd", 10, 0.1, 5.0}, {"kt", 6, -3.0, 3.0}, {"kv", 16, 0.0, 1.0}});
  Rng rng(7);
  for (int t = 0; t < 2000; ++t) {
    std::vector<double> x(3);
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& g = enc.genes()[i];
      x[i] = g.lower + rng.uniform() * (g.upper - g.lower);
    }
    const auto nearest = enc.decode(enc.encode(x));
    const auto trunc = enc.decode(enc.encode(x, Quantization::Truncate));
    for (std::size_t i = 0; i < 3; ++i) {
      const double step = enc.resolution(i);
      EXPECT_LE(std::abs(nearest[i] - x[i]), step / 2 * (1 + 1e-9)) << i;
      EXPECT_LE(trunc[i], x[i] + 1e-12 * step);
      EXPECT_LT(x[i] - trunc[i], step * (1 + 1e-9));
    }
  }
  // Decoding then encoding a chromosome gives it back exactly.
  for (int t = 0; t < 200; ++t) {
    Chromosome c(enc.totalBits());
    for (auto& b : c) b = static_cast<std::uint8_t>(rng.below(2));
    EXPECT_EQ(enc.encode(enc.decode(c)), c);
  }
}

TEST(BinaryEncoding, EncodeClampsOutOfRange) {
  const BinaryEncoding enc({{"x", 8, 0.0, 100.0}});
  EXPECT_EQ(enc.encode({-5.0}), Chromosome(8, 0));
  EXPECT_EQ(enc.encode({1e9}), Chromosome(8, 1));
  EXPECT_THROW(enc.encode({std::nan("")}), InvalidArgument);
  EXPECT_THROW(enc.encode({1.0, 2.0}), InvalidArgument);
}

TEST(BinaryEncoding, RejectsBadSpecsAndChromosomes) {
  EXPECT_THROW(BinaryEncoding({}), InvalidArgument);
  EXPECT_THROW(BinaryEncoding({{"x", 0, 0.0, 1.0}}), InvalidArgument);
  EXPECT_THROW(BinaryEncoding({{"x", 54, 0.0, 1.0}}), InvalidArgument);
  EXPECT_THROW(BinaryEncoding({{"x", 8, 1.0, 1.0}}), InvalidArgument);
  EXPECT_THROW(BinaryEncoding({{"x", 8, 0.0, INFINITY}}), InvalidArgument);
  const BinaryEncoding enc({{"x", 8, 0.0, 1.0}});
  EXPECT_THROW(enc.decode(Chromosome(7, 0)), InvalidArgument);
  Chromosome bad(8, 0);
  bad[3] = 2;
  EXPECT_THROW(enc.decode(bad), InvalidArgument);
}
