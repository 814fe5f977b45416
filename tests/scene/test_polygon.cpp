#include <gtest/gtest.h>

#include "wmrnav/core/Error.h"
#include "wmrnav/scene/Polygon.h"

using wmrnav::Polygon;

TEST(Polygon, BufferedRectangleStaysRectangle) {
  const Polygon r = Polygon::rectangle(0.5, 0.4).buffered(0.1);
  const auto b = r.bounds();
  EXPECT_NEAR(b.xmin, -0.35, 1e-12);
  EXPECT_NEAR(b.xmax, 0.35, 1e-12);
  EXPECT_NEAR(b.ymin, -0.3, 1e-12);
  EXPECT_NEAR(b.ymax, 0.3, 1e-12);
  EXPECT_NEAR(r.area(), 0.7 * 0.6, 1e-12);
  EXPECT_TRUE(r.isCounterClockwise());
}

TEST(Polygon, BufferedTriangleOffsetsEveryEdge) {
  const Polygon t({{0, 0}, {2, 0}, {0, 2}});
  const Polygon g = t.buffered(0.05);
  // Every original vertex is 0.05 inside the grown polygon's boundary or more.
  for (const auto& v : t.vertices()) {
    EXPECT_TRUE(g.contains(v));
    EXPECT_GE(g.boundaryDistance(v), 0.05 - 1e-9);
  }
  EXPECT_GT(g.area(), t.area());
  EXPECT_EQ(t.buffered(0.0).size(), 3u);
  EXPECT_THROW(t.buffered(-1.0), wmrnav::InvalidArgument);
}
