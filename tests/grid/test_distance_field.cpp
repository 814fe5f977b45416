// DistanceField: the exact transform against brute force on random rasters, the lower-bound
// property against the true distance to the blocked squares, and minAlong's soundness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "wmrnav/core/Error.h"
#include "wmrnav/grid/DistanceField.h"

using namespace wmrnav;

namespace {

struct Raster {
  int w, h;
  std::vector<std::uint8_t> b;
  bool blocked(int x, int y, bool outside) const {
    if (x < 0 || y < 0 || x >= w || y >= h) return outside;
    return b[std::size_t(y) * w + x] != 0;
  }
};

Raster randomRaster(std::mt19937& rng, int w, int h, double p) {
  Raster r{w, h, std::vector<std::uint8_t>(std::size_t(w) * h, 0)};
  std::bernoulli_distribution on(p);
  for (auto& c : r.b) c = on(rng) ? 1 : 0;
  return r;
}

// min over blocked cells (the ring outside when outsideBlocked) of |p - c_B| (cells).
double bruteCentre(const Raster& r, int x, int y, bool outside) {
  double best = std::numeric_limits<double>::infinity();
  const int ring = outside ? 1 : 0;
  for (int v = -ring; v < r.h + ring; ++v)
    for (int u = -ring; u < r.w + ring; ++u)
      if (r.blocked(u, v, outside)) best = std::min(best, std::hypot(u - x, v - y));
  return best;
}

// True distance (cells) from point (px, py) to the union of blocked squares (and the outside).
double bruteSquares(const Raster& r, double px, double py, bool outside) {
  double best = std::numeric_limits<double>::infinity();
  auto sq = [&](int u, int v) {
    const double dx = std::max(0.0, std::abs(px - u) - 0.5),
                 dy = std::max(0.0, std::abs(py - v) - 0.5);
    best = std::min(best, std::hypot(dx, dy));
  };
  for (int v = 0; v < r.h; ++v)
    for (int u = 0; u < r.w; ++u)
      if (r.blocked(u, v, false)) sq(u, v);
  if (outside) {
    const double e = std::min({px + 0.5, r.w - 0.5 - px, py + 0.5, r.h - 0.5 - py});
    best = std::min(best, std::max(0.0, e));
  }
  return best;
}

}  // namespace

TEST(DistanceField, MatchesBruteForceOnRandomRasters) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 1 + int(rng() % 23), h = 1 + int(rng() % 19);
    const double p = (trial % 4) * 0.08 + 0.01;
    const Raster r = randomRaster(rng, w, h, p);
    const bool outside = trial % 2 == 0;
    const double cell = 0.05 + 0.01 * (trial % 7);
    DistanceField f;
    f.build(w, h, r.b.data(), cell, outside);
    ASSERT_EQ(f.width(), w);
    ASSERT_EQ(f.height(), h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double c = bruteCentre(r, x, y, outside);
        double expect;
        if (r.blocked(x, y, outside))
          expect = 0.0;
        else if (!std::isfinite(c))
          expect = std::numeric_limits<double>::infinity();
        else
          expect = std::max(0.0, c * cell - cell * std::sqrt(0.5));
        if (std::isinf(expect)) {
          EXPECT_TRUE(std::isinf(f.at(x, y))) << x << "," << y;
        } else {
          EXPECT_NEAR(f.at(x, y), expect, 1e-5) << "trial " << trial << " cell " << x << "," << y;
          // The lower bound of the true distance to the blocked squares, and not far below it.
          const double truth = bruteSquares(r, x, y, outside) * cell;
          EXPECT_LE(f.at(x, y), truth + 1e-9);
          EXPECT_GE(f.at(x, y), truth - cell * std::sqrt(2.0) - 1e-6);
        }
      }
    EXPECT_EQ(f.at(-1, 0), 0.0f);
    EXPECT_EQ(f.at(w, h - 1), 0.0f);
  }
}

TEST(DistanceField, EmptyRasterIsInfiniteWithoutBlockedOutside) {
  std::vector<std::uint8_t> b(12, 0);
  DistanceField f;
  f.build(4, 3, b.data(), 0.1, false);
  EXPECT_TRUE(std::isinf(f.at(1, 1)));
  f.build(4, 3, b.data(), 0.1, true);
  EXPECT_NEAR(f.at(1, 1), 2 * 0.1 - 0.1 * std::sqrt(0.5), 1e-6);  // ring at x = -1 / y = -1
}

TEST(DistanceField, MinAlongIsASoundLowerBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const int w = 8 + int(rng() % 20), h = 8 + int(rng() % 20);
    const Raster r = randomRaster(rng, w, h, 0.04);
    const bool outside = trial % 3 != 0;
    DistanceField f;
    f.build(w, h, r.b.data(), 0.1, outside);
    for (int k = 0; k < 20; ++k) {
      const double x0 = u(rng) * (w - 1), y0 = u(rng) * (h - 1);
      const double x1 = u(rng) * (w - 1), y1 = u(rng) * (h - 1);
      const float m = f.minAlong(x0, y0, x1, y1);
      double truth = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= 400; ++i) {
        const double t = i / 400.0;
        truth = std::min(truth, bruteSquares(r, x0 + t * (x1 - x0), y0 + t * (y1 - y0), outside));
      }
      truth *= 0.1;
      EXPECT_LE(m, truth + 1e-9) << trial << "/" << k;
      EXPECT_GE(m, 0.0f);
      // Not vacuous: within ~1.7 cells of the truth where the segment stays inside.
      const bool inside =
          std::min({x0, x1, y0, y1}) >= 0 && std::max(x0, x1) <= w - 1 && std::max(y0, y1) <= h - 1;
      if (inside && std::isfinite(truth)) {
        EXPECT_GE(m, truth - 0.1 * 2.5) << trial << "/" << k;
      }
    }
  }
}

TEST(DistanceField, RejectsBadInput) {
  std::vector<std::uint8_t> b(4, 0);
  DistanceField f;
  EXPECT_THROW(f.build(0, 2, b.data(), 0.1), InvalidArgument);
  EXPECT_THROW(f.build(2, 2, nullptr, 0.1), InvalidArgument);
  EXPECT_THROW(f.build(2, 2, b.data(), 0.0), InvalidArgument);
}

// buildSampled: a fine raster evaluated at a coarse lattice's centres (k raster cells per lattice
// cell, as HeadingCSpace::obstacleRaster gives it) against brute force, a lower bound of the true
// distance to the blocked squares, and within a raster (not a lattice) cell's diagonal of it.
TEST(DistanceField, SampledFromAFinerRasterMatchesBruteForce) {
  std::mt19937 rng(34);
  for (int trial = 0; trial < 30; ++trial) {
    const int k = 1 + trial % 4, pad = trial % 3;
    const int lw = 1 + int(rng() % 9), lh = 1 + int(rng() % 7);
    const Raster r =
        randomRaster(rng, lw * k + 2 * pad, lh * k + 2 * pad, 0.02 + 0.03 * (trial % 3));
    const bool outside = trial % 2 == 1;
    const double rc = 0.05, cell = rc * k, off = pad + 0.5 * (k - 1);
    DistanceField f;
    f.buildSampled(r.w, r.h, r.b.data(), rc, lw, lh, cell, off, off, k, outside);
    ASSERT_EQ(f.width(), lw);
    ASSERT_DOUBLE_EQ(f.cell(), cell);
    for (int y = 0; y < lh; ++y)
      for (int x = 0; x < lw; ++x) {
        const double px = off + k * x, py = off + k * y;
        double best = std::numeric_limits<double>::infinity();
        const int ring = outside ? 1 : 0;
        for (int v = -ring; v < r.h + ring; ++v)
          for (int u = -ring; u < r.w + ring; ++u)
            if (r.blocked(u, v, outside)) best = std::min(best, std::hypot(u - px, v - py));
        if (!std::isfinite(best)) {
          EXPECT_TRUE(std::isinf(f.at(x, y)));
          continue;
        }
        const double expect = std::max(0.0, best * rc - rc * std::sqrt(0.5));
        EXPECT_NEAR(f.at(x, y), expect, 1e-5) << "trial " << trial << " cell " << x << "," << y;
        const double truth = bruteSquares(r, px, py, outside) * rc;
        EXPECT_LE(f.at(x, y), truth + 1e-9);
        EXPECT_GE(f.at(x, y), truth - rc * std::sqrt(2.0) - 1e-6);
      }
  }
  DistanceField f;
  EXPECT_THROW(f.buildSampled(2, 2, nullptr, 0.1, 1, 1, 0.2, 0.5, 0.5, 2), InvalidArgument);
}
