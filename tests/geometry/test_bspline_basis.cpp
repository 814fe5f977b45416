// Basis functions of wmrnav::BSpline: the paper's Table 1 example (k = 3, n = 4) in closed form,
// partition of unity, non-negativity and support for several orders and knot vectors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "wmrnav/core/Error.h"
#include "wmrnav/geometry/BSpline.h"

namespace wmrnav {
namespace {

using P = Eigen::Vector2d;

std::vector<P> line(int count) {
  std::vector<P> v;
  for (int i = 0; i < count; ++i) v.emplace_back(i, 0.5 * i * i);
  return v;
}

// Piecewise closed forms derived by hand from eqs. (24)-(25) with knots {0,0,0,1,2,3,3,3}.
double N1(int i, double u) {  // half-open intervals [t_i, t_i+1); t_4 interval closed at u = 3
  switch (i) {
    case 2: return (u >= 0 && u < 1) ? 1 : 0;
    case 3: return (u >= 1 && u < 2) ? 1 : 0;
    case 4: return (u >= 2 && u <= 3) ? 1 : 0;
    default: return 0;  // i = 0, 1, 5, 6: empty intervals
  }
}
double N2(int i, double u) {
  switch (i) {
    case 1: return (u >= 0 && u < 1) ? 1 - u : 0;
    case 2: return (u >= 0 && u < 1) ? u : (u >= 1 && u < 2) ? 2 - u : 0;
    case 3: return (u >= 1 && u < 2) ? u - 1 : (u >= 2 && u <= 3) ? 3 - u : 0;
    case 4: return (u >= 2 && u <= 3) ? u - 2 : 0;
    default: return 0;  // i = 0, 5: both denominators vanish (0/0 = 0)
  }
}
double N3(int i, double u) {
  if (u < 0 || u > 3) return 0;
  switch (i) {
    case 0: return u < 1 ? (1 - u) * (1 - u) : 0;
    case 1: return u < 1 ? u * (4 - 3 * u) / 2 : u < 2 ? (2 - u) * (2 - u) / 2 : 0;
    case 2: return u < 1 ? u * u / 2 : u < 2 ? (-2 * u * u + 6 * u - 3) / 2 : (3 - u) * (3 - u) / 2;
    case 3: return u < 1 ? 0 : u < 2 ? (u - 1) * (u - 1) / 2 : (-3 * u * u + 14 * u - 15) / 2;
    case 4: return u < 2 ? 0 : (u - 2) * (u - 2);
    default: return 0;
  }
}

TEST(BSplineBasis, PaperTable1KnotsAreEq26) {
  const auto t = BSpline::clampedUniformKnots(3, 5);
  const std::vector<double> expect = {0, 0, 0, 1, 2, 3, 3, 3};
  EXPECT_EQ(t, expect);
  BSpline c(3, line(5));
  EXPECT_EQ(c.knots(), expect);
  EXPECT_DOUBLE_EQ(c.tMin(), 0.0);
  EXPECT_DOUBLE_EQ(c.tMax(), 3.0);
}

TEST(BSplineBasis, PaperTable1ClosedForms) {
  BSpline c(3, line(5));
  for (int s = 0; s <= 300; ++s) {
    const double u = 0.01 * s;
    for (int i = 0; i <= 6; ++i) EXPECT_NEAR(c.basis(i, 1, u), N1(i, u), 1e-14) << i << " " << u;
    for (int i = 0; i <= 5; ++i) EXPECT_NEAR(c.basis(i, 2, u), N2(i, u), 1e-14) << i << " " << u;
    for (int i = 0; i <= 4; ++i) EXPECT_NEAR(c.basis(i, 3, u), N3(i, u), 1e-14) << i << " " << u;
  }
  // A few hand-checked values, independent of the closed forms above.
  EXPECT_DOUBLE_EQ(c.basis(2, 3, 1.5), 0.75);
  EXPECT_DOUBLE_EQ(c.basis(3, 3, 2.5), 0.625);
  EXPECT_DOUBLE_EQ(c.basis(1, 3, 0.5), 0.625);
  EXPECT_DOUBLE_EQ(c.basis(0, 3, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(c.basis(4, 3, 3.0), 1.0);
}

TEST(BSplineBasis, BasisFunctionsMatchRecursion) {
  BSpline c(3, line(5));
  double out[3];
  for (int s = 0; s <= 300; ++s) {
    const double u = 0.01 * s;
    const int mu = c.basisFunctions(u, out);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(out[j], c.basis(mu - 2 + j, 3, u), 1e-14);
  }
}

struct Case {
  int k;
  std::vector<double> knots;  // empty = eq. (26)
  int np;
};

std::vector<Case> cases() {
  std::vector<Case> cs;
  for (int k = 2; k <= 6; ++k)
    for (int np : {k, k + 1, k + 4, 12}) cs.push_back({k, {}, np});
  // Non-uniform, with a double interior knot (k = 4: continuity drops to C^1 there).
  cs.push_back({4, {0, 0, 0, 0, 0.3, 1.0, 1.0, 2.5, 4, 4, 4, 4}, 8});
  cs.push_back({3, {-1, -1, -1, -0.2, 0.1, 0.9, 2, 2, 2}, 6});
  return cs;
}

TEST(BSplineBasis, PartitionOfUnityNonNegativityAndSupport) {
  std::mt19937 rng(7);
  for (const auto& cs : cases()) {
    std::vector<P> pts(cs.np, P(0, 0));
    BSpline c = cs.knots.empty() ? BSpline(cs.k, pts) : BSpline(cs.k, pts, cs.knots);
    const auto& t = c.knots();
    std::uniform_real_distribution<double> U(c.tMin(), c.tMax());
    std::vector<double> us = {c.tMin(), c.tMax()};
    for (double v : t) us.push_back(v);
    for (int s = 0; s < 400; ++s) us.push_back(U(rng));
    for (double u : us) {
      double sum = 0;
      for (int i = 0; i < cs.np; ++i) {
        const double b = c.basis(i, cs.k, u);
        EXPECT_GE(b, 0.0);
        if (u < t[i] || u > t[i + cs.k]) {
          EXPECT_EQ(b, 0.0) << "support of N_" << i;
        }
        sum += b;
      }
      EXPECT_NEAR(sum, 1.0, 1e-13) << "k=" << cs.k << " np=" << cs.np << " u=" << u;
      // Lower levels are also partitions of unity over their (larger) index ranges.
      for (int level = 1; level < cs.k; ++level) {
        double sl = 0;
        for (int i = 0; i + level < static_cast<int>(t.size()); ++i) {
          const double b = c.basis(i, level, u);
          EXPECT_GE(b, 0.0);
          sl += b;
        }
        EXPECT_NEAR(sl, 1.0, 1e-13) << "level " << level;
      }
      std::vector<double> out(cs.k);
      const int mu = c.basisFunctions(u, out.data());
      EXPECT_LE(t[mu], std::clamp(u, c.tMin(), c.tMax()));
      for (int j = 0; j < cs.k; ++j) EXPECT_NEAR(out[j], c.basis(mu - cs.k + 1 + j, cs.k, u), 1e-13);
    }
  }
}

TEST(BSplineBasis, SpanLookup) {
  BSpline c(3, line(5));
  EXPECT_EQ(c.spanOf(0.0), 2);
  EXPECT_EQ(c.spanOf(0.999), 2);
  EXPECT_EQ(c.spanOf(1.0), 3);
  EXPECT_EQ(c.spanOf(2.5), 4);
  EXPECT_EQ(c.spanOf(3.0), 4);   // closed at the end
  EXPECT_EQ(c.spanOf(-5.0), 2);  // clamped
  EXPECT_EQ(c.spanOf(9.0), 4);
  EXPECT_EQ(c.spans(), (std::vector<int>{2, 3, 4}));
  EXPECT_THROW(c.spanOf(std::nan("")), InvalidArgument);
}

TEST(BSplineBasis, RejectsBadInput) {
  EXPECT_THROW(BSpline(1, line(4)), InvalidArgument);
  EXPECT_THROW(BSpline(BSpline::kMaxOrder + 1, line(40)), InvalidArgument);
  EXPECT_THROW(BSpline(4, line(3)), InvalidArgument);
  EXPECT_THROW(BSpline(3, line(4), {0, 0, 0, 1, 1, 1}), InvalidArgument);           // count
  EXPECT_THROW(BSpline(3, line(4), {0, 0, 0, 2, 1, 2, 2}), InvalidArgument);        // decreasing
  EXPECT_THROW(BSpline(3, line(4), {0, 0, 0, 0, 0, 0, 0}), InvalidArgument);        // empty range
  EXPECT_THROW(BSpline(3, line(4), {0, 0, 0, 1, std::nan(""), 2, 2}), InvalidArgument);
  EXPECT_THROW(BSpline(2, line(5), {0, 0, 1, 1, 1, 2, 2}), InvalidArgument);        // mult > k
  auto pts = line(4);
  pts[2].x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BSpline(3, pts), InvalidArgument);
  BSpline c(3, line(5));
  EXPECT_THROW(c.basis(0, 4, 0.5), InvalidArgument);
  EXPECT_THROW(c.basis(6, 2, 0.5), InvalidArgument);
  EXPECT_THROW(c.evaluate(std::nan("")), InvalidArgument);
  EXPECT_THROW(c.derivative(0.5, 3), InvalidArgument);
  BSpline e;
  EXPECT_TRUE(e.empty());
  EXPECT_THROW(e.evaluate(0.0), InvalidArgument);
}

}  // namespace
}  // namespace wmrnav
