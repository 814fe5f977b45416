// core/Yaml: the shared YAML primitives name the source and the line of every problem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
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

// YamlFile: the typed reads of every config reader, each error "file:line:column: problem".
std::string fileError(const std::string& text, void (*read)(const YamlFile&)) {
  try {
    read(YamlFile("dir/c.yaml", parseYaml(text, "dir/c.yaml")));
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlFile, TypedReadsNameFileLineColumnAndProblem) {
  const YamlFile f("dir/c.yaml", parseYaml("n: 3\nx: 2.5\nb: 1\ns: hi\np: [1, 2]\n", "dir/c.yaml"));
  const YAML::Node& r = f.root();
  EXPECT_EQ(f.integer(r["n"], "n", 1, 10), 3);
  EXPECT_DOUBLE_EQ(f.number(r["x"], "x"), 2.5);
  EXPECT_TRUE(f.boolean(r["b"], "b"));
  EXPECT_EQ(f.string(r["s"], "s"), "hi");
  ASSERT_EQ(f.points(YAML::Load("[[1, 2], [3, 4]]"), "pts").size(), 2u);
  EXPECT_EQ(f.resolve("m.yaml"), "dir/m.yaml");
  EXPECT_EQ(f.resolve("/abs/m.yaml"), "/abs/m.yaml");

  const auto integer = [](const YamlFile& g) { (void)g.integer(g.root()["n"], "n", 1, 10); };
  EXPECT_EQ(fileError("n: 2.5\n", integer),
            "dir/c.yaml:1:4: n: expected a positive integer, got '2.5'");
  EXPECT_EQ(fileError("n: 11\n", integer), "dir/c.yaml:1:4: n: 11 is out of range [1, 10]");
  EXPECT_EQ(fileError("n: ten\n", integer),
            "dir/c.yaml:1:4: n: expected a positive integer, got 'ten'");
  const auto number = [](const YamlFile& g) { (void)g.number(g.root()["x"], "x"); };
  EXPECT_EQ(fileError("x: 1.5m\n", number), "dir/c.yaml:1:4: x: expected a number, got '1.5m'");
  EXPECT_EQ(fileError("x: .nan\n", number), "dir/c.yaml:1:4: x: number must be finite, got '.nan'");
  const auto map = [](const YamlFile& g) { g.requireMap(g.root(), "cfg", {"a", "b"}); };
  EXPECT_EQ(fileError("a: 1\nc: 2\n", map), "dir/c.yaml:2:1: cfg: unknown key 'c' (allowed: a, b)");
  EXPECT_EQ(fileError("a: 1\na: 2\n", map), "dir/c.yaml:2:1: cfg: duplicate key 'a'");
  EXPECT_EQ(fileError("[1]\n", map), "dir/c.yaml:1:1: cfg: expected a mapping of keys");
}

TEST(YamlFile, FilePathExpandsEnvironmentAndResolves) {
  ::setenv("WMRNAV_TEST_YAML_DIR", "/data", 1);
  const YamlFile f("dir/c.yaml",
                   parseYaml("a: ${WMRNAV_TEST_YAML_DIR}/m.yaml\nb: sub/m.yaml\n", "dir/c.yaml"));
  EXPECT_EQ(f.filePath(f.root()["a"], "a"), "/data/m.yaml");
  EXPECT_EQ(f.filePath(f.root()["b"], "b"), "dir/sub/m.yaml");
  const auto unset = [](const YamlFile& g) { (void)g.filePath(g.root()["a"], "a"); };
  EXPECT_EQ(fileError("a: ${WMRNAV_SURELY_UNSET_VAR}/x\n", unset),
            "dir/c.yaml:1:4: a: environment variable WMRNAV_SURELY_UNSET_VAR is not set");
}

}  // namespace
}  // namespace wmrnav
