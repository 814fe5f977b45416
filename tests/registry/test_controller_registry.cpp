// ControllerRegistry: the built-in trackers by name and alias, a plugin's tracker, parameter
// files through create(); unknown names list the known ones.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "wmrnav/control/ControllerRegistry.h"
#include "wmrnav/control/PurePursuit.h"
#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/core/Error.h"

TEST(ControllerRegistry, BuiltInTrackersByNameAndAlias) {
  auto& r = wmrnav::ControllerRegistry::instance();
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

TEST(ControllerRegistry, ParameterFileAndPluginController) {
  auto& r = wmrnav::ControllerRegistry::instance();
  const std::string file = ::testing::TempDir() + "wmrnav_registry_pp.yaml";
  std::ofstream(file) << "desired_speed: 0.3\n";
  wmrnav::RobotDescription robot;
  EXPECT_DOUBLE_EQ(r.create("pure_pursuit", robot, file)->nominalSpeed(), 0.3);
  // makeController is the same lookup.
  EXPECT_DOUBLE_EQ(wmrnav::makeController("pure_pursuit", robot, file)->nominalSpeed(), 0.3);
  // (parameter files are cached per process and path: a new path for the bad one)
  const std::string bad = ::testing::TempDir() + "wmrnav_registry_bad.yaml";
  std::ofstream(bad) << "desired_speed: 0.3\nbogus: 1\n";
  try {
    r.create("pure_pursuit", robot, bad);
    FAIL() << "expected ParseError";
  } catch (const wmrnav::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("wmrnav_registry_bad.yaml:2"), std::string::npos)
        << e.what();
  }
  // A plugin's controller, found on the plugin path (plugins/wmrnav_example).
  r.loadPlugins();
  ASSERT_TRUE(r.contains("example::SlowPurePursuit"));
  EXPECT_DOUBLE_EQ(r.create("example::SlowPurePursuit", robot)->nominalSpeed(),
                   0.5 * wmrnav::PurePursuitOptions().desiredSpeed);
  EXPECT_DOUBLE_EQ(r.create("example::SlowPurePursuit", robot, file)->nominalSpeed(), 0.15);
  std::remove(file.c_str());
  std::remove(bad.c_str());
}
