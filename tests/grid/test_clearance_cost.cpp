// ClearanceCost: the layer follows its formula from the distance field, the floor forbids and
// exempt() lifts it, and segmentCost agrees with the lattice moves and integrates the layer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "wmrnav/core/Error.h"
#include "wmrnav/grid/ClearanceCost.h"

using namespace wmrnav;

namespace {
// A 30 x 12 corridor: walls in rows 0 and 11.
DistanceField corridor(double cell) {
  std::vector<std::uint8_t> b(30 * 12, 0);
  for (int x = 0; x < 30; ++x) b[x] = b[11 * 30 + x] = 1;
  DistanceField f;
  f.build(30, 12, b.data(), cell, false);
  return f;
}
}  // namespace

TEST(ClearanceCost, LayerFollowsTheFormula) {
  const DistanceField f = corridor(0.1);
  ClearanceCost::Params p;
  p.weight = 3.0;
  p.decay = 8.0;
  p.range = 0.3;
  p.inscribed = 0.12;
  ClearanceCost c;
  c.build(f, p);
  ASSERT_TRUE(c.active());
  ASSERT_NE(c.layer(), nullptr);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 30; ++x) {
      const double cl = f.at(x, y) - p.inscribed;
      const double expect = cl < p.range ? p.weight * std::exp(-p.decay * std::max(0.0, cl)) : 0.0;
      EXPECT_NEAR(c.at(x, y), expect, 1e-5) << x << "," << y;
    }
  // Centre rows cost less than rows by the walls; the far middle costs nothing.
  EXPECT_LT(c.at(10, 5), c.at(10, 2));
  EXPECT_EQ(c.forbiddenCells(), 0u);
}

TEST(ClearanceCost, InactiveWithZeroWeightAndFloor) {
  const DistanceField f = corridor(0.1);
  ClearanceCost c;
  c.build(f, ClearanceCost::Params{});
  EXPECT_FALSE(c.active());
  EXPECT_EQ(c.layer(), nullptr);
  EXPECT_DOUBLE_EQ(c.segmentCost(0, 0, 3, 4), 5.0);
}

TEST(ClearanceCost, FloorForbidsAndExemptLifts) {
  const DistanceField f = corridor(0.1);
  ClearanceCost::Params p;
  p.floor = 0.2;  // clearance d - 0 < 0.2 m: rows within ~2.7 cells of a wall
  ClearanceCost c;
  c.build(f, p);
  ASSERT_TRUE(c.active());
  std::size_t expect = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 30; ++x) {
      const bool forbidden = f.at(x, y) < 0.2;
      expect += forbidden;
      EXPECT_EQ(std::isinf(c.at(x, y)), forbidden) << x << "," << y;
      if (!forbidden) {
        EXPECT_EQ(c.at(x, y), 0.0f);
      }
    }
  EXPECT_EQ(c.forbiddenCells(), expect);
  EXPECT_TRUE(std::isinf(c.segmentCost(5, 2, 5, 6)));  // crosses the band by the wall
  EXPECT_DOUBLE_EQ(c.segmentCost(2, 5, 20, 6), std::hypot(18.0, 1.0));
  c.exempt(5, 1, 2.0);
  EXPECT_FALSE(std::isinf(c.at(5, 1)));
  EXPECT_FALSE(std::isinf(c.at(5, 3)));
  EXPECT_TRUE(std::isinf(c.at(5 + 3, 1)));
  EXPECT_LT(c.forbiddenCells(), expect);
}

TEST(ClearanceCost, SegmentCostMatchesMovesAndIntegratesTheLayer) {
  const DistanceField f = corridor(0.05);
  ClearanceCost::Params p;
  p.weight = 2.0;
  p.decay = 10.0;
  p.range = 0.5;
  p.inscribed = 0.05;
  ClearanceCost c;
  c.build(f, p);
  // 4-neighbour move: length x (1 + mean of both ends), as the lattice moves.
  for (int y = 1; y < 11; ++y) {
    EXPECT_NEAR(c.segmentCost(3, y, 4, y), 1.0 + 0.5 * (c.at(3, y) + c.at(4, y)), 1e-6);
    if (y < 10) {
      EXPECT_NEAR(c.segmentCost(3, y, 3, y + 1), 1.0 + 0.5 * (c.at(3, y) + c.at(3, y + 1)), 1e-6);
    }
  }
  // A long straight run along one row: length x (1 + that row's cost).
  EXPECT_NEAR(c.segmentCost(2, 3, 25, 3), 23.0 * (1.0 + c.at(10, 3)), 1e-4);
  // Always >= the length; symmetric; nearer the wall costs more.
  std::mt19937 rng(3);
  for (int k = 0; k < 200; ++k) {
    const int x0 = rng() % 30, y0 = 1 + rng() % 10, x1 = rng() % 30, y1 = 1 + rng() % 10;
    const double s = c.segmentCost(x0, y0, x1, y1);
    EXPECT_GE(s, std::hypot(x1 - x0, y1 - y0) - 1e-12);
    EXPECT_NEAR(s, c.segmentCost(x1, y1, x0, y0), 1e-9 * (1 + s));
  }
  EXPECT_GT(c.segmentCost(0, 2, 20, 2), c.segmentCost(0, 5, 20, 5));
}

// segmentCost skips the samples its zero-run distances prove 0: it must equal the plain
// trapezoidal sum over every sample (bilinear from at()) exactly, on a map with open space (zero
// cost), cost bands, forbidden cells and an exempted spot, for random long segments.
TEST(ClearanceCost, SegmentCostSkipsOnlyZeroSamples) {
  const int w = 90, h = 70;
  std::vector<std::uint8_t> b(std::size_t(w) * h, 0);
  std::mt19937 rng(11);
  for (int k = 0; k < 12; ++k) {  // random blocks
    const int x = rng() % (w - 6), y = rng() % (h - 6);
    for (int v = y; v < y + 1 + int(rng() % 5); ++v)
      for (int u = x; u < x + 1 + int(rng() % 5); ++u) b[std::size_t(v) * w + u] = 1;
  }
  DistanceField f;
  f.build(w, h, b.data(), 0.1, true);
  ClearanceCost c;  // weight 0.5, decay 10 /m, range 0.3 m, inscribed 0.1 m, floor 0.05 m
  c.build(f, ClearanceCost::Params{0.5, 10.0, 0.3, 0.1, 0.05});
  c.exempt(40, 35, 3.0);
  auto sample = [&](double x, double y) {
    const int ix = int(std::floor(x)), iy = int(std::floor(y));
    const double fx = x - ix, fy = y - iy, wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy};
    double v = 0.0;
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        if (wx[i] * wy[j] > 0.0) v += wx[i] * wy[j] * double(c.at(ix + i, iy + j));
    return v;
  };
  auto reference = [&](int x0, int y0, int x1, int y1) {
    const double len = std::hypot(double(x1 - x0), double(y1 - y0));
    if (len == 0.0) return len;
    const int n = std::max(1, int(std::ceil(len / 0.5 - 1e-9)));
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double t = double(k) / n;
      const double v = sample(x0 + t * (x1 - x0), y0 + t * (y1 - y0));
      if (!(v < std::numeric_limits<double>::infinity())) return v;
      sum += (k == 0 || k == n) ? 0.5 * v : v;
    }
    return len * (1.0 + sum / n);
  };
  int zeroExtra = 0, finiteExtra = 0;
  for (int k = 0; k < 3000; ++k) {
    const int x0 = rng() % w, y0 = rng() % h, x1 = rng() % w, y1 = rng() % h;
    const double want = reference(x0, y0, x1, y1), got = c.segmentCost(x0, y0, x1, y1);
    if (std::isinf(want)) {
      EXPECT_TRUE(std::isinf(got)) << x0 << "," << y0 << " -> " << x1 << "," << y1;
      continue;
    }
    EXPECT_EQ(got, want) << x0 << "," << y0 << " -> " << x1 << "," << y1;
    const double len = std::hypot(double(x1 - x0), double(y1 - y0));
    (want == len ? zeroExtra : finiteExtra) += 1;
  }
  EXPECT_GT(zeroExtra, 50);  // the map has open space and cost bands both
  EXPECT_GT(finiteExtra, 50);
}

TEST(ClearanceCost, RejectsBadParams) {
  const DistanceField f = corridor(0.1);
  ClearanceCost c;
  ClearanceCost::Params p;
  p.weight = -1.0;
  EXPECT_THROW(c.build(f, p), InvalidArgument);
  p.weight = 1.0;
  p.decay = std::numeric_limits<double>::infinity();
  EXPECT_THROW(c.build(f, p), InvalidArgument);
  EXPECT_THROW(c.build(DistanceField{}, ClearanceCost::Params{}), InvalidArgument);
}

// The bottleneck against brute force: the largest threshold whose cells connect a and b (BFS).
TEST(ClearanceCost, BottleneckMatchesThresholdSearch) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const int w = 10 + int(rng() % 25), h = 8 + int(rng() % 20);
    std::vector<std::uint8_t> b(std::size_t(w) * h, 0);
    std::bernoulli_distribution on(0.05 + 0.01 * (trial % 10));
    for (auto& c : b) c = on(rng) ? 1 : 0;
    DistanceField f;
    f.build(w, h, b.data(), 0.1, trial % 2 == 0);
    const int ax = int(rng() % w), ay = int(rng() % h), bx = int(rng() % w), by = int(rng() % h);
    const double cap = 0.3, inscribed = 0.05, exempt = trial % 3 == 0 ? 0.0 : 1.5;
    const double got = ClearanceCost::bottleneck(f, inscribed, cap, ax, ay, bx, by, exempt);
    auto value = [&](int x, int y) {
      if (std::hypot(x - ax, y - ay) <= exempt || std::hypot(x - bx, y - by) <= exempt) return cap;
      return std::min(cap, std::max(0.0, double(f.at(x, y)) - inscribed));
    };
    auto connects = [&](double t) {
      std::vector<std::uint8_t> seen(b.size(), 0);
      std::vector<std::pair<int, int>> stack;
      if (value(ax, ay) < t) return false;
      stack.push_back({ax, ay});
      seen[std::size_t(ay) * w + ax] = 1;
      while (!stack.empty()) {
        auto [x, y] = stack.back();
        stack.pop_back();
        if (x == bx && y == by) return true;
        const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
        for (int q = 0; q < 4; ++q) {
          if (nx[q] < 0 || ny[q] < 0 || nx[q] >= w || ny[q] >= h) continue;
          auto& s = seen[std::size_t(ny[q]) * w + nx[q]];
          if (s || value(nx[q], ny[q]) < t) continue;
          s = 1;
          stack.push_back({nx[q], ny[q]});
        }
      }
      return false;
    };
    // Exact maximin over the distinct values, then the 1/256 rounding down.
    double best = 0.0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (value(x, y) > best && connects(value(x, y))) best = value(x, y);
    EXPECT_LE(got, best + 1e-12) << trial;
    EXPECT_GE(got, best - cap / 256.0 - 1e-9) << trial;
    if (got > 0.0) {
      EXPECT_TRUE(connects(got)) << trial;
    }
  }
}
