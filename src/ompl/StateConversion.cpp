#include "wmrnav/ompl/StateConversion.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace wmrnav {
bool isSE2Space(const ob::StateSpace& space) { return space.getType() == ob::STATE_SPACE_SE2; }
bool isRealVector2Space(const ob::StateSpace& space) {
  return space.getType() == ob::STATE_SPACE_REAL_VECTOR && space.getDimension() == 2;
}

Pose2 stateToPose(const ob::StateSpace& space, const ob::State* state) {
  if (isSE2Space(space)) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return {s->getX(), s->getY(), s->getYaw()};
  }
  if (isRealVector2Space(space)) {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    return {s->values[0], s->values[1], 0.0};
  }
  throw InvalidArgument("wmrnav: state space '" + space.getName() +
                        "' is neither SE2 nor 2-D RealVector");
}

void poseToState(const ob::StateSpace& space, const Pose2& pose, ob::State* state) {
  if (isSE2Space(space)) {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(pose.x, pose.y);
    // OMPL's SO2 range is [-pi, pi); wrapAngle gives (-pi, pi].
    double yaw = wrapAngle(pose.yaw);
    if (yaw >= kPi) yaw -= 2.0 * kPi;
    s->setYaw(yaw);
    return;
  }
  if (isRealVector2Space(space)) {
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    s->values[0] = pose.x;
    s->values[1] = pose.y;
    return;
  }
  throw InvalidArgument("wmrnav: state space '" + space.getName() +
                        "' is neither SE2 nor 2-D RealVector");
}

std::vector<Pose2> pathToPoses(const og::PathGeometric& path) {
  const auto& space = *path.getSpaceInformation()->getStateSpace();
  std::vector<Pose2> out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    out.push_back(stateToPose(space, path.getState(i)));
  return out;
}

og::PathGeometric posesToPath(const ob::SpaceInformationPtr& si, const std::vector<Pose2>& poses) {
  og::PathGeometric path(si);
  ob::State* s = si->allocState();
  for (const auto& p : poses) {
    poseToState(*si->getStateSpace(), p, s);
    path.append(s);  // append copies the state
  }
  si->freeState(s);
  return path;
}

}  // namespace wmrnav
