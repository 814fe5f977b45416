#include "wmrnav/geometry/Path.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Angle.h"

namespace wmrnav {

std::vector<int> travelDirections(const std::vector<Pose2>& poses) {
  std::vector<int> g(poses.empty() ? 0 : poses.size() - 1, kTurnOnSpot);
  bool consistent = true;
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const double dx = poses[i + 1].x - poses[i].x, dy = poses[i + 1].y - poses[i].y;
    if (dx == 0.0 && dy == 0.0) continue;
    const double dir = std::atan2(dy, dx);
    const double d0 = std::abs(angleDiff(dir, poses[i].yaw)),
                 d1 = std::abs(angleDiff(dir, poses[i + 1].yaw));
    if (std::max(d0, d1) <= kGearTolerance) {
      g[i] = kForward;
    } else if (std::min(d0, d1) >= kPi - kGearTolerance) {
      g[i] = kBackward;
    } else {
      consistent = false;
      break;
    }
  }
  if (!consistent)
    for (std::size_t i = 0; i + 1 < poses.size(); ++i)
      g[i] = poses[i + 1].x == poses[i].x && poses[i + 1].y == poses[i].y ? kTurnOnSpot : kForward;
  return g;
}

Path Path::fromPoses(std::vector<Pose2> poses) {
  Path p;
  p.directions = travelDirections(poses);
  p.poses = std::move(poses);
  return p;
}

bool Path::reverses() const {
  return std::find(directions.begin(), directions.end(), kBackward) != directions.end();
}

}  // namespace wmrnav
