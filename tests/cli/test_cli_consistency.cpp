// Issue 14 item 3: one-line errors with documented exit codes, --version, global flags after the
// subcommand, plan --seed / --param, warnings for options that do not apply, honest labels.
#include <gtest/gtest.h>

#include "CliRun.h"

namespace {

using namespace wmrnav::test;

std::string defaultScene() { return projectFile("maps/default.yaml"); }

TEST(CliConsistency, VersionPrintsAndExits0) {
  WMRNAV_REQUIRE_CLI();
  const auto r = runCli({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("wmrnav ", 0), 0U) << r.out;
}

TEST(CliConsistency, GlobalVerboseAfterTheSubcommand) {
  WMRNAV_REQUIRE_CLI();
  const auto r = runCli({"info", defaultScene(), "-v"});
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(CliConsistency, ExitCodes012) {
  WMRNAV_REQUIRE_CLI();
  EXPECT_EQ(runCli({"check", defaultScene(), "1.5", "1.5", "0"}).code, 0);
  EXPECT_EQ(runCli({"check", defaultScene(), "6", "4.75", "0"}).code, 1);
  const auto bad = runCli({"plan", defaultScene(), "--time", "-1"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.errLines(), 1) << bad.err;
  const auto missing = runCli({"plan", "/nonexistent/scene.yaml"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.errLines(), 1) << missing.err;
}

TEST(CliConsistency, PlanSeedMakesSamplingPlannersRepeatable) {
  WMRNAV_REQUIRE_CLI();
  const auto a = scratch() / "seed_a.json", b = scratch() / "seed_b.json";
  for (const auto& f : {a, b})
    ASSERT_EQ(runCli({"plan", defaultScene(), "--planner", "geometric::RRTConnect", "--seed", "42",
                      "--time", "5", "--json", f.string()})
                  .code,
              0);
  const std::string ja = readText(a), jb = readText(b);
  const auto path = [](const std::string& j) {
    const auto s = j.find("\"path\":"), e = j.find("\"raw_path\":");
    return j.substr(s, e - s);
  };
  EXPECT_EQ(path(ja), path(jb));
}

TEST(CliConsistency, PlanParamSetsAnyParamSetEntryAndListsUnknownNames) {
  WMRNAV_REQUIRE_CLI();
  const auto json = scratch() / "param.json";
  const auto ok = runCli({"plan", defaultScene(), "--planner", "geometric::RRTConnect", "--param",
                          "range=0.75", "--seed", "3", "--time", "5", "--json", json.string()});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(readText(json).find("\"range\": \"0.75"), std::string::npos);
  const auto bad =
      runCli({"plan", defaultScene(), "--planner", "geometric::RRTConnect", "--param", "bogus=1"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.errLines(), 1) << bad.err;
  EXPECT_NE(bad.err.find("unknown parameter 'bogus'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("range"), std::string::npos) << bad.err;
  EXPECT_EQ(runCli({"plan", defaultScene(), "--param", "noequals"}).code, 2);
}

TEST(CliConsistency, AStarOptionWithAnotherPlannerWarns) {
  WMRNAV_REQUIRE_CLI();
  const auto r = runCli({"plan", defaultScene(), "--planner", "geometric::RRTConnect", "--weight",
                         "3", "--seed", "1", "--time", "5"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --weight applies to wmrnav::AStar only"), std::string::npos)
      << r.err;
}

TEST(CliConsistency, CurvatureFiguresSayWhichDefinition) {
  WMRNAV_REQUIRE_CLI();
  const auto r = runCli({"plan", defaultScene(), "--smooth", "bspline"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("(sampled)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(analytic;"), std::string::npos) << r.out;
}

}  // namespace
