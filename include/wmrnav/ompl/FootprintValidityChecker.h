// OMPL state validity for the robot's real footprint (the OMPL adapter of CollisionWorld).
#pragma once

#include <memory>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

/// Reads a Pose2 from an SE2 state (x, y, yaw) or a 2-D RealVector state (x, y; yaw 0 = point robot).
/// Throws InvalidArgument for any other state space.
Pose2 stateToPose(const ompl::base::StateSpace& space, const ompl::base::State* state);
/// Writes a Pose2 into an SE2 or 2-D RealVector state (yaw dropped for RealVector).
void poseToState(const ompl::base::StateSpace& space, const Pose2& pose, ompl::base::State* state);

/// ompl::base::StateValidityChecker for SE2StateSpace and 2-D RealVectorStateSpace.
/// Valid = reference point within the scene bounds and footprint collision-free
/// (CollisionWorld::isValid). clearance() is the footprint's FCL distance to the nearest obstacle.
///
/// Planners that know wmrnav (the A* fast path) detect this checker with dynamic_cast and use
/// scene()/world() directly instead of per-state virtual calls.
class FootprintValidityChecker : public ompl::base::StateValidityChecker {
 public:
  FootprintValidityChecker(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const Scene> scene,
                           std::shared_ptr<const CollisionWorld> world);
  /// Builds the collision world from the scene.
  FootprintValidityChecker(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const Scene> scene);

  bool isValid(const ompl::base::State* state) const override;
  double clearance(const ompl::base::State* state) const override;

  const Scene& scene() const { return *scene_; }
  const CollisionWorld& world() const { return *world_; }
  std::shared_ptr<const Scene> scenePtr() const { return scene_; }
  std::shared_ptr<const CollisionWorld> worldPtr() const { return world_; }

 private:
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const CollisionWorld> world_;
};

}  // namespace wmrnav
