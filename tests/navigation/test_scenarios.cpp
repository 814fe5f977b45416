// Acceptance: every shipped scenario (maps/dynamic/*.yaml), 20 seeds, fuzzy tracker with
// prediction. Collisions are checked independently of the code under test: the recorded robot
// and obstacle poses at every control step, footprint against every true obstacle polygon with
// the exact reference geometry of tests/collision/Reference.h (no FCL, no navigation code).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "../collision/Reference.h"
#include "TestData.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/navigation/DynamicScenario.h"
#include "wmrnav/navigation/Navigator.h"

namespace wmrnav {
namespace {

std::vector<std::string> scenarios() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() / "maps/dynamic"))
    if (e.path().extension() == ".yaml" &&
        e.path().filename().string().find(".scene.") == std::string::npos)
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(NavigationScenarios, ShipsTheSixScenarios) {
  const auto s = scenarios();
  EXPECT_GE(s.size(), 6u);
  for (const auto& p : s) EXPECT_NO_THROW(loadDynamicScenario(p)) << p;
}

// Acceptance, per (scenario, controller) with prediction, seeds 1..20: no collision in any
// seed (checked here, independently), goal reached in >= 95 % (19 of 20), and every failed
// run names its reason. Held-out seeds 21..40: NavigationHeldOut below.
struct Case {
  std::string scenario;  // file path
  std::string controller;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << std::filesystem::path(c.scenario).stem().string() << " / " << c.controller;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& s : scenarios())
    for (const char* c : {"fuzzy", "pure_pursuit", "kanayama"}) out.push_back({s, c});
  return out;
}

// Runs seeds first..first+n-1 of one case: no collision (checked independently), a reason
// for every failure, at least minReached goals.
void checkSeeds(const Case& c, int first, int n, int minReached) {
  const int kSeeds = n;
  const DynamicScenario sc = loadDynamicScenario(c.scenario);
  const std::string& controller = c.controller;
  std::vector<std::vector<ref::P>> statics;
  for (const Polygon& p : sc.trueStaticScene().obstacles) statics.push_back(p.vertices());
  const Polygon footprint =
      sc.scene.robot.isPoint() ? Polygon::rectangle(1e-6, 1e-6) : sc.scene.robot.footprint;
  int reached = 0;
  for (int seed = first; seed < first + kSeeds; ++seed) {
    NavigatorOptions o;
    o.controller = controller;
    o.seed = static_cast<std::uint64_t>(seed);
    o.recordTrace = true;
    const NavResult r = navigate(sc, o);
    ASSERT_EQ(r.traceRobot.size(), r.traceObstacles.size());
    ASSERT_FALSE(r.traceRobot.empty());
    // Independent check at the simulation rate: the footprint at every recorded step and at
    // the final pose against every true obstacle polygon (static, unknown and moving), with
    // the exact reference geometry (no FCL, no navigation code).
    bool hit = false;
    for (std::size_t k = 0; k < r.traceRobot.size() && !hit; ++k) {
      const auto fp = footprint.transformed(r.traceRobot[k]).vertices();
      for (const auto& s : statics) hit = hit || ref::intersects(fp, s);
      for (std::size_t i = 0; i < sc.moving.size(); ++i)
        hit = hit || ref::intersects(
                         fp, sc.moving[i].local.transformed(r.traceObstacles[k][i]).vertices());
      if (hit)
        ADD_FAILURE() << sc.name << " / " << controller << " seed " << seed
                      << ": collision at t = " << r.traceTime[k];
    }
    EXPECT_FALSE(r.collided) << sc.name << " / " << controller << " seed " << seed << ": "
                             << (r.notes.empty() ? "" : r.notes.front());
    if (r.success) {
      ++reached;
      EXPECT_TRUE(r.reason.empty());
      EXPECT_GT(r.timeToGoal, 0.0);
    } else {
      EXPECT_TRUE(r.reason == "blocked" || r.reason == "time-out" || r.reason == "collision")
          << r.reason;
      std::cout << "[ note ] " << sc.name << " / " << controller << " seed " << seed
                << " failed: " << r.reason << "\n";
    }
    EXPECT_GE(r.minObstacleDistance, 0.0);
    EXPECT_GE(r.replans, 1);
  }
  EXPECT_GE(reached, minReached) << sc.name << " / " << controller << ": " << reached << "/"
                                 << kSeeds;
  std::cout << "[ info ] " << sc.name << " / " << controller << " seeds " << first << ".."
            << first + kSeeds - 1 << ": goal reached " << reached << "/" << kSeeds << "\n";
}

class NavigationAcceptance : public ::testing::TestWithParam<Case> {};

TEST_P(NavigationAcceptance, TwentySeedsNoCollisionGoalReached) {
  checkSeeds(GetParam(), 1, 20, 19);  // >= 95 %
}

// Held-out seeds 21..40 (not tuned on): no collision either. Goals: >= 18/20, the measured
// worst cell (crowd, pure pursuit, 18/20; the crowd meets the 95 % over seeds 1..40
// and the three trackers, 114/120, but not in every cell of these 20 seeds:
// docs/results/navigation.md), so that a regression shows.
class NavigationHeldOut : public ::testing::TestWithParam<Case> {};

TEST_P(NavigationHeldOut, SeedsTwentyOneToFortyNoCollision) { checkSeeds(GetParam(), 21, 20, 18); }

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  std::string n =
      std::filesystem::path(info.param.scenario).stem().string() + "_" + info.param.controller;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllScenarios, NavigationAcceptance, ::testing::ValuesIn(cases()),
                         caseName);
INSTANTIATE_TEST_SUITE_P(AllScenarios, NavigationHeldOut, ::testing::ValuesIn(cases()), caseName);

// The held-out run that collided before the side commitment (corridor_oncoming, fuzzy, seed 21:
// the plan flipped between passing above and below the oncoming robot every replan and the
// robot stood in its lane): now it keeps to one side.
TEST(NavigationSideCommitment, CorridorSeed21) {
  const DynamicScenario sc =
      loadDynamicScenario((test::sourceDir() / "maps/dynamic/corridor_oncoming.yaml").string());
  NavigatorOptions o;
  o.seed = 21;
  const NavResult r = navigate(sc, o);
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_FALSE(r.collided);
  EXPECT_GT(r.minMovingDistance, 0.3);  // measured 0.61 m (0 before)
}

// The run that made the safety layer necessary (doorway_crossing, fuzzy, seed 17: without the
// layer the cart catches the robot from behind in its lane, docs/results/navigation.md): with
// the layer it intervenes and the robot gets through without contact.
TEST(NavigationSafetyLayer, DoorwaySeed17) {
  const DynamicScenario sc =
      loadDynamicScenario((test::sourceDir() / "maps/dynamic/doorway_crossing.yaml").string());
  NavigatorOptions o;
  o.seed = 17;
  const NavResult on = navigate(sc, o);
  EXPECT_TRUE(on.success) << on.reason;
  EXPECT_FALSE(on.collided);
  EXPECT_GT(on.safetyInterventions, 0);
  EXPECT_GT(on.minMovingDistance, 0.0);
  o.safetyLayer = false;
  const NavResult off = navigate(sc, o);
  EXPECT_EQ(off.safetyInterventions, 0);
  std::cout << "[ info ] without the safety layer: "
            << (off.collided ? "collision" : "no collision") << ", min moving distance "
            << off.minMovingDistance << " m (with: " << on.minMovingDistance << " m)\n";
}

TEST(NavigationScenarios, ParseErrorsNameFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "wmrnav_nav_test";
  std::filesystem::create_directories(dir);
  const auto scene = test::sourceDir() / "maps/dynamic/room.scene.yaml";
  const auto write = [&](const std::string& body) {
    const auto p = dir / "bad.yaml";
    std::ofstream(p) << "scene: " << scene.string() << "\n" << body;
    return p.string();
  };
  const auto expectError = [&](const std::string& body, const std::string& needle, int line) {
    try {
      loadDynamicScenario(write(body));
      ADD_FAILURE() << "no error for: " << body;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(e.position().substr(0, e.position().find(':')), std::to_string(line)) << e.what();
      EXPECT_NE(e.file().find("bad.yaml"), std::string::npos);
    }
  };
  expectError("moving:\n  - {disc: 0.3}\n", "exactly one motion", 3);
  expectError("moving:\n  - {disc: -1, velocity: {start: [1, 1], velocity: [0, 0]}}\n",
              "radius must be > 0", 3);
  expectError("moving:\n  - disc: 0.3\n    waypoints: [[0, 1, 1], [0, 2, 2]]\n",
              "times must increase", 4);
  expectError("sensor: {range: 0}\n", "sensor", 2);
  expectError("unknown:\n  - {rectangle: {center: [1, 1], size: [0, 1]}}\n", "size", 3);
  expectError("bogus: 1\n", "bogus", 2);
}

}  // namespace
}  // namespace wmrnav
