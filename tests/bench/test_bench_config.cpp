// Benchmark config parsing (typed errors with positions) and the deterministic shard split.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "TestData.h"
#include "wmrnav/bench/BenchmarkConfig.h"
#include "wmrnav/core/Error.h"

namespace fs = std::filesystem;

namespace {

// Writes `text` to a config file next to the project's maps so relative paths resolve.
std::string writeConfig(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(wmrnav::test::binaryDir()) / "tests" / "bench" / "configs";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string maps() { return (wmrnav::test::sourceDir() / "maps").string(); }

std::string base(const std::string& scenes) {
  return "name: t\nruns: 3\ntime_limit: [0.5, 2]\nplanner_configs:\n"
         "  A: {type: geometric::RRTConnect, range: 0.5}\n"
         "  B: {type: geometric::PRMstar}\n"
         "scenes:\n" +
         scenes;
}

std::string errorOf(const std::string& text) {
  try {
    wmrnav::loadBenchmarkConfig(writeConfig("bad.yaml", text));
  } catch (const wmrnav::ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BenchmarkConfig, ReadsPlannersScenesQueriesAndLimits) {
  const auto c = wmrnav::loadBenchmarkConfig(
      writeConfig("ok.yaml", base("  - file: " + maps() +
                                  "/office.yaml\n"
                                  "    name: office_box\n"
                                  "    footprint: {rectangle: [0.6, 0.5]}\n"
                                  "    queries:\n"
                                  "      - {start: [2, 2, 0], goal: [23, 17, 1.5708]}\n"
                                  "      - {start: [2, 10, 0], goal: [23, 10, 3.5]}\n"
                                  "  - file: " +
                                  maps() + "/default.yaml\n")));
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.runs, 3u);
  ASSERT_EQ(c.timeLimits.size(), 2u);
  EXPECT_DOUBLE_EQ(c.timeLimits[1], 2.0);
  ASSERT_EQ(c.planners.size(), 2u);
  EXPECT_EQ(c.planners[0].name, "A");
  EXPECT_EQ(c.planners[0].type, "geometric::RRTConnect");
  EXPECT_EQ(c.planners[0].params.at("range"), "0.5");
  ASSERT_EQ(c.scenes.size(), 2u);
  EXPECT_EQ(c.scenes[0].name, "office_box");
  EXPECT_NEAR(c.scenes[0].scene.robot.footprint.area(), 0.3, 1e-12);
  ASSERT_EQ(c.scenes[0].queries.size(), 2u);
  // Yaw is wrapped to (-pi, pi].
  EXPECT_NEAR(c.scenes[0].queries[1].goal.yaw, 3.5 - 2 * M_PI, 1e-12);
  // No queries: the scene's own start and goal.
  ASSERT_EQ(c.scenes[1].queries.size(), 1u);
  EXPECT_DOUBLE_EQ(c.scenes[1].queries[0].start.x, 1.5);
  EXPECT_EQ(wmrnav::benchmarkTasks(c).size(), (2u + 1u) * 2u * 2u);
}

TEST(BenchmarkConfig, ErrorsNameFileAndPosition) {
  const std::string scene = "  - file: " + maps() + "/office.yaml\n";
  std::string e = errorOf(base(scene) + "colour: red\n");
  EXPECT_NE(e.find("bad.yaml:9:1: benchmark config: unknown key 'colour'"), std::string::npos) << e;
  e = errorOf(base("  - file: " + maps() +
                   "/office.yaml\n    queries:\n"
                   "      - {start: [8.1, 4.0, 0], goal: [23, 17, 0]}\n"));
  EXPECT_NE(e.find("is out of bounds or in collision"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.yaml:10:"), std::string::npos) << e;
  e = errorOf(base("  - file: nowhere.yaml\n"));
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  std::string fractional = base(scene);
  fractional.replace(fractional.find("runs: 3"), 7, "runs: 2.5");
  e = errorOf(fractional);
  EXPECT_NE(e.find("runs: expected a positive integer"), std::string::npos) << e;
  e = errorOf("planner_configs: {}\nscenes: []\n");
  EXPECT_NE(e.find("planner_configs"), std::string::npos) << e;
  e = errorOf(base(scene) + "planners: [A, C]\n");
  EXPECT_NE(e.find("'C' is not in planner_configs"), std::string::npos) << e;
  e = errorOf(base("  - file: ${WMRNAV_SURELY_UNSET_VAR}/x.yaml\n"));
  EXPECT_NE(e.find("WMRNAV_SURELY_UNSET_VAR is not set"), std::string::npos) << e;
  e = errorOf("scenes: [\n");
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
}

TEST(BenchmarkConfig, ShardsPartitionTheTasks) {
  wmrnav::BenchmarkConfig c;
  c.timeLimits = {1.0, 5.0};
  c.planners.resize(7);
  c.scenes.resize(3);
  for (auto& s : c.scenes) s.queries.resize(2);
  const auto all = wmrnav::benchmarkTasks(c);
  ASSERT_EQ(all.size(), 3u * 2u * 2u * 7u);
  for (unsigned n : {1u, 2u, 5u, 100u}) {
    std::multiset<std::tuple<std::size_t, std::size_t, std::size_t, std::size_t>> seen;
    for (unsigned i = 0; i < n; ++i)
      for (const auto& t : wmrnav::shardTasks(all, i, n))
        seen.insert({t.scene, t.query, t.timeLimit, t.planner});
    EXPECT_EQ(seen.size(), all.size()) << n;
    for (const auto& t : all) EXPECT_EQ(seen.count({t.scene, t.query, t.timeLimit, t.planner}), 1u);
  }
  // Deterministic: the same call gives the same slice.
  const auto a = wmrnav::shardTasks(all, 1, 4), b = wmrnav::shardTasks(all, 1, 4);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].planner, b[k].planner);
  EXPECT_THROW(wmrnav::shardTasks(all, 4, 4), wmrnav::InvalidArgument);
  EXPECT_THROW(wmrnav::shardTasks(all, 0, 0), wmrnav::InvalidArgument);
}
