#include "wmrnav/collision/PathClearance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {

double pathClearance(const std::vector<Pose2>& path, const CollisionWorld& world,
                     double maxDistance) {
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!path[i].isFinite())
      throw InvalidArgument("pathClearance: pose " + std::to_string(i) + " of " +
                            std::to_string(path.size()) + " is not finite");
  double best = maxDistance;
  if (path.size() == 1) return std::min(best, world.clearance(path[0], maxDistance));
  const double R = world.circumscribedRadius();
  for (std::size_t i = 0; i + 1 < path.size() && best > 0.0; ++i) {
    const Pose2 &a = path[i], &b = path[i + 1];
    const double turn = std::abs(angleDiff(b.yaw, a.yaw));
    if (turn == 0.0 || R == 0.0) {
      best = std::min(best, world.sweptHullClearance(a, b, best));
      continue;
    }
    // Conservative advancement: from parameter t with clearance c, every footprint point
    // moves at most move * d up to t + d, so the clearance stays >= best - tol while
    // c - move * d >= best - tol. Steps are >= tol / move, long where the turn is far away.
    const double move = std::hypot(b.x - a.x, b.y - a.y) + R * turn;
    const double tol = 0.5 * kPathClearanceStep;
    double lo = best;  // minimum seen on this motion (before the tolerance)
    for (double t = 0.0;;) {
      const double c = world.clearance(interpolate(a, b, t), maxDistance);
      lo = std::min(lo, c);
      if (t >= 1.0 || lo <= 0.0) break;
      t = std::min(1.0, t + std::max(c - lo + tol, tol) / move);
    }
    if (lo < best) best = std::max(0.0, lo - tol);
  }
  return std::max(0.0, best);
}

}  // namespace wmrnav
