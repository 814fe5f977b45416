// Plugin wmrnav_example: how a third party adds a planner and a controller to wmrnav's registries
// at run time (docs/plugins.md). The plugin carries its implementations; wmrnav's own planners
// and controllers are registered by the registries themselves and need no plugin.
//
//   example::StraightLine  — an OMPL planner that connects start and goal by one motion when
//                            si->checkMotion accepts it, and reports TIMEOUT otherwise.
//   example::SlowPurePursuit — wmrnav::PurePursuit at half its default speed (a parameter file,
//                            when given, is read as pure_pursuit's).
#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

#include <boost/config.hpp>

#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/ControllerRegistry.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/ompl/PlannerRegistry.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

class StraightLine : public ob::Planner {
 public:
  explicit StraightLine(const ob::SpaceInformationPtr& si) : ob::Planner(si, "StraightLine") {}

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    const ob::State* start = pis_.nextStart();
    if (!start) return ob::PlannerStatus::INVALID_START;
    auto* goal = dynamic_cast<ob::GoalState*>(pdef_->getGoal().get());
    if (!goal) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    if (!si_->isValid(goal->getState())) return ob::PlannerStatus::INVALID_GOAL;
    if (ptc() || !si_->checkMotion(start, goal->getState())) return ob::PlannerStatus::TIMEOUT;
    auto path = std::make_shared<og::PathGeometric>(si_, start, goal->getState());
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
};

}  // namespace

extern "C" BOOST_SYMBOL_EXPORT void wmrnav_register_planners(wmrnav::PlannerRegistry& registry) {
  registry.add(
      "example::StraightLine",
      [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
        return std::make_shared<StraightLine>(si);
      },
      "example plugin: start and goal joined by one checked motion");
}

extern "C" BOOST_SYMBOL_EXPORT void wmrnav_register_controllers(
    wmrnav::ControllerRegistry& registry) {
  registry.add(
      "example::SlowPurePursuit",
      [](const wmrnav::RobotDescription& robot, const std::string& paramsFile) {
        wmrnav::PurePursuitOptions o;
        if (!paramsFile.empty())
          o = wmrnav::purePursuitOptionsFromYaml(wmrnav::readWholeFile(paramsFile), paramsFile);
        o.desiredSpeed *= 0.5;
        return std::make_unique<wmrnav::PurePursuit>(robot, o);
      },
      "example plugin: pure pursuit at half speed");
}
