// Plugin wmrnav_planners: wmrnav's own planners and the post-processing wrappers.
#include <boost/config.hpp>

#include "wmrnav/ompl/PlannerRegistry.h"
#include "wmrnav/ompl/SmoothedPlanner.h"
#include "wmrnav/ompl/AStar.h"

namespace ob = ompl::base;

extern "C" BOOST_SYMBOL_EXPORT void wmrnav_register_planners(wmrnav::PlannerRegistry& registry) {
  registry.add(
      "wmrnav::AStar",
      [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
        return std::make_shared<wmrnav::AStar>(si);
      },
      "A* on a lattice over the bounds (paper section 3.1); footprint fast path with "
      "makeSimpleSetup");
  registry.addWrapper(
      "wmrnav::Simplified",
      [](const ob::SpaceInformationPtr& si, ob::PlannerPtr inner) -> ob::PlannerPtr {
        return std::make_shared<wmrnav::SmoothedPlanner>(
            si, std::move(inner), wmrnav::SmoothedPlanner::Options{true, false});
      },
      "inner planner + OMPL PathSimplifier::simplifyMax");
  registry.addWrapper(
      "wmrnav::Smoothed",
      [](const ob::SpaceInformationPtr& si, ob::PlannerPtr inner) -> ob::PlannerPtr {
        return std::make_shared<wmrnav::SmoothedPlanner>(
            si, std::move(inner), wmrnav::SmoothedPlanner::Options{false, true});
      },
      "inner planner + wmrnav B-spline smoother (footprint-verified; needs makeSimpleSetup)");
}
