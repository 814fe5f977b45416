#include "wmrnav/ompl/FootprintValidityChecker.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/StateConversion.h"

namespace ob = ompl::base;

namespace wmrnav {
FootprintValidityChecker::FootprintValidityChecker(const ob::SpaceInformationPtr& si,
                                                   std::shared_ptr<const Scene> scene,
                                                   std::shared_ptr<const CollisionWorld> world)
    : ob::StateValidityChecker(si), scene_(std::move(scene)), world_(std::move(world)) {
  if (!scene_) throw InvalidArgument("FootprintValidityChecker: null scene");
  if (!world_) world_ = std::make_shared<const CollisionWorld>(*scene_);
  // Validate the space once here so isValid() can stay branch-light.
  const auto& space = *si->getStateSpace();
  if (!isSE2Space(space) && !isRealVector2Space(space))
    throw InvalidArgument("FootprintValidityChecker: state space '" + space.getName() +
                          "' is neither SE2 nor 2-D RealVector");
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

FootprintValidityChecker::FootprintValidityChecker(const ob::SpaceInformationPtr& si,
                                                   std::shared_ptr<const Scene> scene)
    : FootprintValidityChecker(si, std::move(scene), nullptr) {}

bool FootprintValidityChecker::isValid(const ob::State* state) const {
  const Pose2 p = stateToPose(*si_->getStateSpace(), state);
  if (!p.isFinite()) return false;
  return world_->isValid(p);
}

double FootprintValidityChecker::clearance(const ob::State* state) const {
  const Pose2 p = stateToPose(*si_->getStateSpace(), state);
  return world_->clearance(p);
}

}  // namespace wmrnav
