// ControllerRegistry: the plugin's trackers by name and alias; unknown names list the known ones.
#include <gtest/gtest.h>

#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/ControllerRegistry.h"

TEST(ControllerRegistry, PluginTrackersByNameAndAlias) {
  auto& r = wmrnav::ControllerRegistry::instance();
  r.loadPlugins();
  wmrnav::RobotDescription robot;
  robot.footprint = wmrnav::Polygon::rectangle(0.5, 0.4);
  for (const char* n : {"wmrnav::FuzzyController", "fuzzy", "wmrnav::PurePursuit", "pure_pursuit",
                        "wmrnav::KanayamaController", "kanayama"}) {
    SCOPED_TRACE(n);
    ASSERT_TRUE(r.contains(n));
    auto c = r.create(n, robot);
    ASSERT_TRUE(c);
    // On a straight path ahead, every tracker drives forward: both wheels turn forward.
    c->setPath(wmrnav::ReferencePath({{0, 0, 0}, {2, 0, 0}, {4, 0, 0}}));
    const auto u = c->computeCommand({0.0, 0.0, 0.0}, 0.0);
    EXPECT_GT(u.uR, 0.0);
    EXPECT_GT(u.uL, 0.0);
    EXPECT_NEAR(u.uR, u.uL, 1e-6 + 0.05 * std::abs(u.uR));
  }
  // Alias and full name build the same kind of controller.
  EXPECT_EQ(r.create("fuzzy", robot)->name(), r.create("wmrnav::FuzzyController", robot)->name());
}

TEST(ControllerRegistry, UnknownNameListsAlternatives) {
  auto& r = wmrnav::ControllerRegistry::instance();
  try {
    r.create("fuzy", wmrnav::RobotDescription{});
    FAIL() << "expected InvalidArgument";
  } catch (const wmrnav::InvalidArgument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown controller 'fuzy'"), std::string::npos) << m;
    EXPECT_NE(m.find("wmrnav::PurePursuit"), std::string::npos) << m;
    EXPECT_NE(m.find("kanayama"), std::string::npos) << m;
  }
  wmrnav::ControllerRegistry local;
  EXPECT_THROW(local.addAlias("x", "missing"), wmrnav::InvalidArgument);
  EXPECT_THROW(local.add("", nullptr), wmrnav::InvalidArgument);
}
