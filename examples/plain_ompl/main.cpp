// Plain OMPL with a planner from wmrnav's registry: SE(2) space, our own validity checker (a
// lambda: a 10 m x 6 m room with two round pillars and a wall), wmrnav::AStar created by name.
// Run-time plugins on the search path (docs/plugins.md) are loaded too and listed.
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <wmrnav/core/PluginLoader.h>
#include <wmrnav/ompl/PlannerRegistry.h>

#include <cmath>
#include <iostream>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char** argv) {
  const std::string plannerName = argc > 1 ? argv[1] : "wmrnav::AStar";
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, 10.0);
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, 6.0);
  space->setBounds(bounds);

  og::SimpleSetup ss(space);
  // A disc robot of radius 0.2 m: valid when 0.2 m away from the wall and the pillars.
  ss.setStateValidityChecker([](const ob::State* s) {
    const auto* p = s->as<ob::SE2StateSpace::StateType>();
    const double x = p->getX(), y = p->getY(), r = 0.2;
    if (x > 4.5 - r && x < 5.5 + r && y < 4.0 + r) return false;  // wall with a gap at the top
    if (std::hypot(x - 2.5, y - 3.0) < 0.8 + r) return false;     // pillars
    if (std::hypot(x - 7.5, y - 2.5) < 0.8 + r) return false;
    return true;
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(1.0, 1.0);
  start->setYaw(0.0);
  goal->setXY(9.0, 1.0);
  goal->setYaw(0.0);
  ss.setStartAndGoalStates(start, goal, 0.1);

  try {
    wmrnav::PlannerRegistry::instance().loadPlugins();  // third-party planners, if any
    ss.setPlanner(wmrnav::PlannerRegistry::instance().create(plannerName, ss.getSpaceInformation(),
                                                             {{"resolution", "0.1"}}));
  } catch (const std::exception& e) {
    std::cerr << "plain_ompl: " << e.what() << "\n";
    return 2;
  }
  for (const auto& p : wmrnav::PluginLoader::instance().loaded())
    std::cout << "plugin: " << p << "\n";
  const ob::PlannerStatus status = ss.solve(10.0);
  std::cout << "planner: " << ss.getPlanner()->getName() << "\nstatus: " << status.asString()
            << "\n";
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return 1;
  const og::PathGeometric& path = ss.getSolutionPath();
  std::cout << "states: " << path.getStateCount() << "\nlength: " << path.length()
            << "\nvalid: " << (path.check() ? "yes" : "no") << "\n";
  return path.check() ? 0 : 1;
}
