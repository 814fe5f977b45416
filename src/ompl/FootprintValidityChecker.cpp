#include "wmrnav/ompl/FootprintValidityChecker.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "wmrnav/core/Error.h"

namespace ob = ompl::base;

namespace wmrnav {
namespace {
bool isSE2(const ob::StateSpace& space) { return space.getType() == ob::STATE_SPACE_SE2; }
bool isRealVector2(const ob::StateSpace& space) {
  return space.getType() == ob::STATE_SPACE_REAL_VECTOR && space.getDimension() == 2;
}
}  // namespace

Pose2 stateToPose(const ob::StateSpace& space, const ob::State* state) {
  if (isSE2(space)) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return {s->getX(), s->getY(), s->getYaw()};
  }
  if (isRealVector2(space)) {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    return {s->values[0], s->values[1], 0.0};
  }
  throw InvalidArgument("wmrnav: state space '" + space.getName() +
                        "' is neither SE2 nor 2-D RealVector");
}

void poseToState(const ob::StateSpace& space, const Pose2& pose, ob::State* state) {
  if (isSE2(space)) {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(pose.x, pose.y);
    // OMPL's SO2 range is [-pi, pi); wrapAngle gives (-pi, pi].
    double yaw = wrapAngle(pose.yaw);
    if (yaw >= kPi) yaw -= 2.0 * kPi;
    s->setYaw(yaw);
    return;
  }
  if (isRealVector2(space)) {
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    s->values[0] = pose.x;
    s->values[1] = pose.y;
    return;
  }
  throw InvalidArgument("wmrnav: state space '" + space.getName() +
                        "' is neither SE2 nor 2-D RealVector");
}

FootprintValidityChecker::FootprintValidityChecker(const ob::SpaceInformationPtr& si,
                                                   std::shared_ptr<const Scene> scene,
                                                   std::shared_ptr<const CollisionWorld> world)
    : ob::StateValidityChecker(si), scene_(std::move(scene)), world_(std::move(world)) {
  if (!scene_) throw InvalidArgument("FootprintValidityChecker: null scene");
  if (!world_) world_ = std::make_shared<const CollisionWorld>(*scene_);
  // Validate the space once here so isValid() can stay branch-light.
  const auto& space = *si->getStateSpace();
  if (!isSE2(space) && !isRealVector2(space))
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
