// Convex decomposition and grid rectangle merging.
#include <gtest/gtest.h>

#include <random>

#include "SceneFixtures.h"
#include "wmrnav/collision/ConvexDecomposition.h"
#include "wmrnav/core/Error.h"

namespace wmrnav::test {
namespace {

TEST(ConvexDecomposition, StarPolygonsAreCoveredExactly) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    const int n = 4 + i % 30;
    const Polygon poly(randomStar(rng, {1.0, -2.0}, 0.2, 3.0, n));
    const auto tris = triangulate(poly);
    EXPECT_EQ(tris.size(), static_cast<std::size_t>(n - 2));
    double area = 0;
    for (const auto& t : tris) {
      EXPECT_GT(t.signedArea(), 0.0);
      area += t.area();
    }
    EXPECT_NEAR(area, poly.area(), 1e-9 * poly.area());

    const auto pieces = convexDecomposition(poly);
    EXPECT_LE(pieces.size(), tris.size());
    area = 0;
    for (const auto& p : pieces) {
      EXPECT_TRUE(p.isConvex());
      EXPECT_TRUE(p.isCounterClockwise());
      area += p.area();
    }
    EXPECT_NEAR(area, poly.area(), 1e-9 * poly.area());
    // Points inside the polygon lie in some piece, points outside in none.
    std::uniform_real_distribution<double> u(-3, 3);
    for (int k = 0; k < 50; ++k) {
      const Polygon::Point q(1.0 + u(rng), -2.0 + u(rng));
      int inside = 0;
      for (const auto& p : pieces) inside += p.contains(q);
      if (poly.boundaryDistance(q) < 1e-9) continue;
      if (poly.contains(q))
        EXPECT_GE(inside, 1);
      else
        EXPECT_EQ(inside, 0);
    }
  }
}

TEST(ConvexDecomposition, ConvexInputAndErrors) {
  // Clockwise convex input comes back as one CCW piece; collinear vertices are fine.
  const Polygon cw({{0, 0}, {0, 1}, {1, 1}, {2, 1}, {2, 0}});
  const auto pieces = convexDecomposition(cw);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_TRUE(pieces[0].isCounterClockwise());
  // L shape: two pieces.
  EXPECT_EQ(convexDecomposition(Polygon(lFootprint().outline)).size(), 2u);
  // Collinear vertices along a concave outline.
  const Polygon u({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  double area = 0;
  for (const auto& p : convexDecomposition(u)) area += p.area();
  EXPECT_NEAR(area, u.area(), 1e-12);
  EXPECT_THROW(convexDecomposition(Polygon({{0, 0}, {1, 1}})), GeometryError);
  EXPECT_THROW(triangulate(Polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}})), GeometryError);
}

TEST(BlockedRectangles, CoverBlockedCellsExactlyOnce) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0, 1);
  for (bool unknownBlocked : {true, false}) {
    OccupancyGrid g(57, 33, 0.1);
    g.setUnknownIsOccupied(unknownBlocked);
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x) {
        const double r = u(rng);
        // Blobs: runs make merging matter.
        const bool wall = (x / 7 + y / 5) % 3 == 0;
        g.set(x, y,
              wall || r < 0.1 ? CellState::Occupied
                              : (r < 0.2 ? CellState::Unknown : CellState::Free));
      }
    std::vector<int> cover(g.cellCount(), 0);
    const auto rects = blockedRectangles(g);
    for (const auto& r : rects) {
      ASSERT_LT(r.x0, r.x1);
      ASSERT_LT(r.y0, r.y1);
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) ++cover[g.index(x, y)];
    }
    std::size_t blocked = 0;
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x) {
        blocked += g.blocked(x, y);
        EXPECT_EQ(cover[g.index(x, y)], g.blocked(x, y) ? 1 : 0) << x << ", " << y;
      }
    EXPECT_LT(rects.size(), blocked / 2);  // merging actually merges
  }
  OccupancyGrid full(10, 8, 1.0, {0, 0}, CellState::Occupied);
  EXPECT_EQ(blockedRectangles(full).size(), 1u);
  EXPECT_TRUE(blockedRectangles(OccupancyGrid(10, 8, 1.0)).empty());
}

}  // namespace
}  // namespace wmrnav::test
