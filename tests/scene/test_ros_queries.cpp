// scene/RosMapQueries.h is a copy of benchmarks/configs/exp3_ros.yaml's scenes and queries for
// the programs that run them outside the YAML sweep: it must stay equal to the config.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "TestData.h"
#include "wmrnav/scene/RosMapQueries.h"

using namespace wmrnav;

TEST(RosMapQueries, EqualTheExp3RosConfig) {
  const YAML::Node cfg =
      YAML::LoadFile((test::sourceDir() / "benchmarks" / "configs" / "exp3_ros.yaml").string());
  const auto& table = rosmaps::rosQueries();
  std::size_t k = 0;
  for (const auto& scene : cfg["scenes"]) {
    const std::string file = scene["file"].as<std::string>();
    const auto size = scene["footprint"]["rectangle"].as<std::vector<double>>();
    ASSERT_EQ(size.size(), 2u) << file;
    EXPECT_EQ(size[0], rosmaps::kFootprintSide) << file;
    EXPECT_EQ(size[1], rosmaps::kFootprintSide) << file;
    int index = 0;
    for (const auto& q : scene["queries"]) {
      ASSERT_LT(k, table.size()) << "more queries in the config than in RosMapQueries.h";
      const auto& row = table[k++];
      EXPECT_EQ(file, "${WMRNAV_DATA_DIR}/ros/" + std::string(row.map) + ".yaml");
      EXPECT_EQ(row.index, index++) << row.map;
      const auto s = q["start"].as<std::vector<double>>();
      const auto g = q["goal"].as<std::vector<double>>();
      ASSERT_EQ(s.size(), 3u);
      ASSERT_EQ(g.size(), 3u);
      EXPECT_EQ(s[0], row.start.x) << row.map << " " << row.index;
      EXPECT_EQ(s[1], row.start.y) << row.map << " " << row.index;
      EXPECT_EQ(s[2], row.start.yaw) << row.map << " " << row.index;
      EXPECT_EQ(g[0], row.goal.x) << row.map << " " << row.index;
      EXPECT_EQ(g[1], row.goal.y) << row.map << " " << row.index;
      EXPECT_EQ(g[2], row.goal.yaw) << row.map << " " << row.index;
    }
  }
  EXPECT_EQ(k, table.size()) << "RosMapQueries.h has queries the config does not";
}
