#include "wmrnav/ompl/FootprintMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/StateConversion.h"

namespace ob = ompl::base;

namespace wmrnav {

FootprintMotionValidator::FootprintMotionValidator(const ob::SpaceInformationPtr& si,
                                                   std::shared_ptr<const CollisionWorld> world)
    : ob::MotionValidator(si), world_(std::move(world)) {
  if (!world_) throw InvalidArgument("FootprintMotionValidator: null collision world");
}

bool FootprintMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const auto& space = *si_->getStateSpace();
  const Pose2 a = stateToPose(space, s1);
  const Pose2 b = stateToPose(space, s2);
  // OMPL's contract: s1 is assumed valid, s2 must be checked. The swept test covers both ends
  // and everything between; bounds are checked at s2 (the segment is convex in x, y, so the
  // reference point stays inside the bounds box when both ends are).
  const bool ok = si_->satisfiesBounds(s2) && world_->isValid(b) && !world_->motionInCollision(a, b);
  if (ok) ++valid_;
  else ++invalid_;
  return ok;
}

bool FootprintMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& lastValid) const {
  if (checkMotion(s1, s2)) return true;
  const auto& space = *si_->getStateSpace();
  const Pose2 a = stateToPose(space, s1);
  const Pose2 b = stateToPose(space, s2);
  // Bisect on the exact swept query for the largest fraction whose sub-motion is free.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 30 && hi - lo > 1e-6; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Pose2 m = interpolate(a, b, mid);
    if (world_->isValid(m) && !world_->motionInCollision(a, m)) lo = mid;
    else hi = mid;
  }
  if (lastValid.first != nullptr) space.interpolate(s1, s2, lo, lastValid.first);
  lastValid.second = lo;
  return false;
}

}  // namespace wmrnav
