// One call from a wmrnav Scene to a ready og::SimpleSetup: SE2 space bounded by the scene (or 2-D
// RealVector for a point robot, on request), footprint validity checker, exact motion validator,
// start and goal from the scene.
#pragma once

#include <memory>
#include <ompl/geometric/SimpleSetup.h>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

struct SimpleSetupOptions {
  /// Use a 2-D RealVectorStateSpace (x, y) instead of SE2 — meaningful for point robots.
  bool realVector = false;
  /// Goal tolerance passed to setStartAndGoalStates (state-space distance).
  double goalThreshold = 1e-6;
  /// Set start/goal from the scene when present.
  bool setStartAndGoal = true;
};

/// Throws InvalidArgument when the scene is inconsistent (Scene::invalidReason()).
std::shared_ptr<ompl::geometric::SimpleSetup> makeSimpleSetup(
    std::shared_ptr<const Scene> scene, const SimpleSetupOptions& options = {},
    std::shared_ptr<const CollisionWorld> world = nullptr);
std::shared_ptr<ompl::geometric::SimpleSetup> makeSimpleSetup(
    const Scene& scene, const SimpleSetupOptions& options = {});

/// The wmrnav footprint checker of a SpaceInformation, or nullptr if it uses another checker.
class FootprintValidityChecker;
const FootprintValidityChecker* footprintChecker(const ompl::base::SpaceInformation& si);

}  // namespace wmrnav
