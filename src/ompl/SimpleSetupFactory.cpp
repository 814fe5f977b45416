#include "wmrnav/ompl/SimpleSetupFactory.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/FootprintMotionValidator.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/StateConversion.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace wmrnav {

std::shared_ptr<og::SimpleSetup> makeSimpleSetup(std::shared_ptr<const Scene> scene,
                                                 const SimpleSetupOptions& options,
                                                 std::shared_ptr<const CollisionWorld> world) {
  if (!scene) throw InvalidArgument("makeSimpleSetup: null scene");
  if (const std::string r = scene->invalidReason(); !r.empty())
    throw InvalidArgument("makeSimpleSetup: scene '" + scene->name + "': " + r);
  if (!world) world = std::make_shared<const CollisionWorld>(*scene);

  ob::RealVectorBounds b(2);
  b.setLow(0, scene->bounds.xmin);
  b.setHigh(0, scene->bounds.xmax);
  b.setLow(1, scene->bounds.ymin);
  b.setHigh(1, scene->bounds.ymax);

  ob::StateSpacePtr space;
  if (options.realVector) {
    auto rv = std::make_shared<ob::RealVectorStateSpace>(2);
    rv->setBounds(b);
    space = rv;
  } else {
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    se2->setBounds(b);
    space = se2;
  }
  auto ss = std::make_shared<og::SimpleSetup>(space);
  const auto& si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<FootprintValidityChecker>(si, scene, world));
  si->setMotionValidator(std::make_shared<FootprintMotionValidator>(si, world));
  // Interpolated states (OMPL's path checks, PathSimplifier) still step at a fine resolution;
  // correctness of edges comes from the exact motion validator above.
  si->setStateValidityCheckingResolution(0.005);

  if (options.setStartAndGoal && scene->start && scene->goal) {
    ob::ScopedState<> start(space), goal(space);
    poseToState(*space, *scene->start, start.get());
    poseToState(*space, *scene->goal, goal.get());
    ss->setStartAndGoalStates(start, goal, options.goalThreshold);
  }
  return ss;
}

std::shared_ptr<og::SimpleSetup> makeSimpleSetup(const Scene& scene,
                                                 const SimpleSetupOptions& options) {
  return makeSimpleSetup(std::make_shared<const Scene>(scene), options, nullptr);
}

const FootprintValidityChecker* footprintChecker(const ob::SpaceInformation& si) {
  return dynamic_cast<const FootprintValidityChecker*>(si.getStateValidityChecker().get());
}

}  // namespace wmrnav
