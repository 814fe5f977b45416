#include "wmrnav/smoothing/GearSplitter.h"

#include <cmath>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/geometry/Path.h"

namespace wmrnav {

std::vector<GearStretch> splitAtCusps(const std::vector<Pose2>& raw, double endTurnThreshold) {
  const std::vector<int> g = travelDirections(raw);
  std::vector<GearStretch> stretches;
  std::size_t lo = 0;
  int cur = kTurnOnSpot;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g[i] == kTurnOnSpot || g[i] == cur) continue;
    if (cur == kTurnOnSpot) {
      cur = g[i];
      continue;
    }
    // Cusp at raw[i]'s position: the previous stretch ends at the first pose there.
    std::size_t e = i;
    while (e > lo && g[e - 1] == kTurnOnSpot) --e;
    stretches.push_back({lo, e, cur});
    if (e < i) stretches.push_back({e, i, kTurnOnSpot});
    lo = i;
    cur = g[i];
  }
  stretches.push_back({lo, raw.empty() ? 0 : raw.size() - 1, cur >= 0 ? kForward : kBackward});
  // A large turn on the spot at the very start or end of the input stays one: honouring the
  // start / goal yaw with the curve instead would swing out (a loop as long as the turn is
  // wide, too much on a short path, e.g. out of one parking bay into the next).
  auto samePos = [&](std::size_t i, std::size_t j) {
    return raw[i].x == raw[j].x && raw[i].y == raw[j].y;
  };
  auto big = [&](std::size_t i, std::size_t j) {
    return std::abs(angleDiff(raw[j].yaw, raw[i].yaw)) > endTurnThreshold;
  };
  GearStretch& first = stretches.front();
  std::size_t j = first.lo;
  while (j < first.hi && samePos(j + 1, first.lo)) ++j;
  if (j > first.lo && j < first.hi && big(first.lo, j)) {
    const GearStretch turn{first.lo, j, kTurnOnSpot};
    first.lo = j;
    stretches.insert(stretches.begin(), turn);
  }
  GearStretch& last = stretches.back();
  std::size_t e = last.hi;
  while (e > last.lo && samePos(e - 1, last.hi)) --e;
  if (last.gear != kTurnOnSpot && e < last.hi && e > last.lo && big(e, last.hi)) {
    const GearStretch turn{e, last.hi, kTurnOnSpot};
    last.hi = e;
    stretches.push_back(turn);
  }
  return stretches;
}

int driveFalseCuspsForwards(std::vector<Pose2>& path, const CollisionWorld& world) {
  const std::vector<int> g = travelDirections(path);
  std::vector<std::size_t> moves;  // translating segments, in order
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g[i] != kTurnOnSpot) moves.push_back(i);
  auto heading = [&](std::size_t i) {  // direction of motion of segment i
    return std::atan2(path[i + 1].y - path[i].y, path[i + 1].x - path[i].x);
  };
  auto corner = [&](std::size_t i, std::size_t j) {  // i then j turns the motion < 90 deg
    return std::abs(angleDiff(heading(j), heading(i))) < 0.5 * kPi;
  };
  std::vector<Pose2> out;
  out.reserve(path.size());
  std::size_t copied = 0;  // path[0, copied) is in out
  int changed = 0;
  for (std::size_t a = 0; a < moves.size();) {
    std::size_t b = a;  // moves[a..b]: one run of a gear
    while (b + 1 < moves.size() && g[moves[b + 1]] == g[moves[a]]) ++b;
    const bool interior = a > 0 && b + 1 < moves.size();
    if (g[moves[a]] == kBackward && interior && corner(moves[a - 1], moves[a]) &&
        corner(moves[b], moves[b + 1])) {
      // Forward motion into the joint ends at pose e0 = moves[a - 1] + 1; the run is poses
      // moves[a] .. moves[b] + 1; the next forward motion starts at pose s1 = moves[b + 1].
      const std::size_t e0 = moves[a - 1] + 1, r0 = moves[a], r1 = moves[b] + 1, s1 = moves[b + 1];
      std::vector<Pose2> run;
      run.push_back(path[e0]);
      for (std::size_t i = r0; i <= r1; ++i) {
        Pose2 p = path[i];
        p.yaw = wrapAngle(p.yaw + kPi);
        const Pose2& q = run.back();  // no turn left at the entry: one pose
        if (p.x != q.x || p.y != q.y || std::abs(angleDiff(p.yaw, q.yaw)) > 1e-12) run.push_back(p);
      }
      run.push_back(path[s1]);
      bool free = true;
      for (std::size_t i = 1; free && i + 1 < run.size(); ++i) free = world.isValid(run[i]);
      for (std::size_t i = 0; free && i + 1 < run.size(); ++i)
        free = !world.motionInCollision(run[i], run[i + 1]);
      if (free) {
        out.insert(out.end(), path.begin() + static_cast<long>(copied),
                   path.begin() + static_cast<long>(e0));
        out.insert(out.end(), run.begin(), run.end() - 1);  // path[s1] is copied next
        copied = s1;
        ++changed;
      }
    }
    a = b + 1;
  }
  if (changed == 0) return 0;
  out.insert(out.end(), path.begin() + static_cast<long>(copied), path.end());
  path.swap(out);
  return changed;
}

}  // namespace wmrnav
