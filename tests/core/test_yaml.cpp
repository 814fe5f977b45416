// core/Yaml: the shared YAML primitives name the source and the line of every problem.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/Yaml.h"

namespace wmrnav {
namespace {

std::string errorOf(const std::string& text) {
  double a = 1.0, b = 2.0;
  try {
    readNumberMap(parseYaml(text, "p.yaml"), "p.yaml", "params", {{"a", &a}, {"b", &b}},
                  [](const std::string&, double v) { return v >= 0 ? "" : "must be >= 0"; });
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(Yaml, NumberMapReadsAndKeepsDefaults) {
  double a = 1.0, b = 2.0;
  readNumberMap(parseYaml("a: 0.5\n", "p.yaml"), "p.yaml", "params", {{"a", &a}, {"b", &b}},
                nullptr);
  EXPECT_DOUBLE_EQ(a, 0.5);
  EXPECT_DOUBLE_EQ(b, 2.0);
  readNumberMap(parseYaml("", "p.yaml"), "p.yaml", "params", {{"a", &a}}, nullptr);
  EXPECT_DOUBLE_EQ(a, 0.5);
}

TEST(Yaml, NumberMapErrorsNameFileAndLine) {
  EXPECT_EQ(errorOf("a: 1\nc: 2\n"), "p.yaml:2: unknown key 'c' (a, b)");
  EXPECT_EQ(errorOf("a: 1\na: 2\n"), "p.yaml:2: duplicate key 'a'");
  EXPECT_EQ(errorOf("a: 1\nb: x\n"), "p.yaml:2: b: expected a number");
  EXPECT_EQ(errorOf("a: 1\nb: [1]\n"), "p.yaml:2: b: expected a number");
  EXPECT_EQ(errorOf("\n\nb: -1\n"), "p.yaml:3: b must be >= 0");
  EXPECT_EQ(errorOf("[1, 2]\n"), "p.yaml:1: params: expected a map");
  EXPECT_EQ(errorOf("a: [1\n").rfind("p.yaml:", 0), 0u);  // syntax error, with its line
}

TEST(Yaml, Positions) {
  const YAML::Node n = parseYaml("x:\n  y: 3\n", "f");
  EXPECT_EQ(yamlLine(n["x"]["y"]), 2);
  EXPECT_EQ(yamlPosition(n["x"]["y"]), "2:6");
  EXPECT_EQ(yamlPosition(YAML::Node()), "");
}

}  // namespace
}  // namespace wmrnav
