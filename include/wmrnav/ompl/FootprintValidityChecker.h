// OMPL state validity for the robot's real footprint (the OMPL adapter of CollisionWorld).
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <memory>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/ompl/StateConversion.h"  // stateToPose / poseToState (moved there)
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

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
