// ReferencePath carries the direction of travel of each segment (geometry/Path.h), decoded the
// same way the smoother splits at cusps.
#include <gtest/gtest.h>

#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/core/Angle.h"

namespace wmrnav {

TEST(ReferencePathDirections, ForwardAndBackwardSegments) {
  const ReferencePath fwd({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  EXPECT_EQ(fwd.directions(), (std::vector<int>{kForward, kForward}));
  EXPECT_FALSE(fwd.reverses());
  // Backing up along -x with the yaw pointing +x.
  const ReferencePath back({{2, 0, 0}, {1, 0, 0}, {0, 0, 0}});
  EXPECT_EQ(back.directions(), (std::vector<int>{kBackward, kBackward}));
  EXPECT_TRUE(back.reverses());
  // Samples closer than 1e-9 m merge first: one segment per distinct pair of positions.
  const ReferencePath merged({{0, 0, 0}, {0, 0, 0.1}, {1, 0, 0}});
  EXPECT_EQ(merged.directions().size(), merged.size() - 1);
}

}  // namespace wmrnav
