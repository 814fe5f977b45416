#include "wmrnav/smoothing/GearSplitter.h"

#include <cmath>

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

}  // namespace wmrnav
