// The one footprint-spec parser (scene files, bench configs, the CLI's --footprint).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "wmrnav/core/Error.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/scene/YamlSceneLoader.h"

using namespace wmrnav;

TEST(FootprintSpec, TextForms) {
  EXPECT_TRUE(footprintFromSpec("point").empty());
  const Polygon r = footprintFromSpec("0.5x0.4");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_NEAR(r.area(), 0.2, 1e-12);
  const auto lw = parseRectangleSpec("2X1.5");
  ASSERT_TRUE(lw);
  EXPECT_DOUBLE_EQ(lw->first, 2.0);
  EXPECT_DOUBLE_EQ(lw->second, 1.5);
  for (const char* bad : {"0x0.4", "-1x1", "1x", "x1", "1x1x1", "nanx1", "1e300x1", "1 by 1"})
    EXPECT_FALSE(parseRectangleSpec(bad)) << bad;
  // Anything else is a file name: its loader's error names it.
  try {
    footprintFromSpec("no_such_footprint.svg");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_footprint.svg"), std::string::npos) << e.what();
  }
}

TEST(FootprintSpec, YamlFormsAndErrorsWithPosition) {
  const YAML::Node doc = YAML::Load(
      "a: [[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]]\n"
      "b: {rectangle: [1.0, 0.5]}\n"
      "c: point\n"
      "d: 0.6x0.4\n"
      "e: {rectangle: [1.0, -0.5]}\n"
      "f: {circle: 1}\n");
  EXPECT_NEAR(footprintFromYaml(doc["a"], "cfg.yaml", "a").area(), 0.24, 1e-12);
  EXPECT_NEAR(footprintFromYaml(doc["b"], "cfg.yaml", "b").area(), 0.5, 1e-12);
  EXPECT_TRUE(footprintFromYaml(doc["c"], "cfg.yaml", "c").empty());
  EXPECT_NEAR(footprintFromYaml(doc["d"], "cfg.yaml", "d").area(), 0.24, 1e-12);
  for (const auto& [key, where] : {std::pair{"e", "cfg.yaml:5:"}, {"f", "cfg.yaml:6:"}}) {
    try {
      footprintFromYaml(doc[key], "cfg.yaml", key);
      FAIL() << key << ": accepted";
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  }
}
