// Plugin wmrnav_controllers: the path trackers of the control module, by name.
#include <boost/config.hpp>

#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/ompl/ControllerRegistry.h"

namespace {
void addTracker(wmrnav::ControllerRegistry& r, const std::string& name, const std::string& alias,
                const std::string& description) {
  // makeController knows the control module's short names; the registry adds namespaced ones.
  r.add(
      name,
      [alias](const wmrnav::RobotDescription& robot) {
        return wmrnav::makeController(alias, robot);
      },
      description);
  r.addAlias(alias, name);
}
}  // namespace

extern "C" BOOST_SYMBOL_EXPORT void wmrnav_register_controllers(
    wmrnav::ControllerRegistry& registry) {
  addTracker(registry, "wmrnav::FuzzyController", "fuzzy",
             "Mamdani fuzzy tracker (paper Table 2, default gains)");
  addTracker(registry, "wmrnav::FuzzyFeedForwardController", "fuzzy_ff",
             "fuzzy tracker + curvature feed-forward (wmrnav extension)");
  addTracker(registry, "wmrnav::PurePursuit", "pure_pursuit", "regulated pure pursuit");
  addTracker(registry, "wmrnav::KanayamaController", "kanayama", "Kanayama tracking law");
}
