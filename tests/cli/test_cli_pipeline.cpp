// plan --smooth bspline and track through the real binary: exit codes, JSON keys and sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "TestData.h"

namespace fs = std::filesystem;

namespace {
int runCli(const std::string& args) {
  const std::string cmd = std::string("'") + WMRNAV_CLI_EXE + "' " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The [[x, y, yaw], ...] array following "key": in the JSON text.
std::vector<std::vector<double>> poseArray(const std::string& json, const std::string& key) {
  std::vector<std::vector<double>> out;
  std::size_t i = json.find("\"" + key + "\"");
  if (i == std::string::npos) return out;
  i = json.find('[', i);
  int depth = 0;
  std::vector<double> cur;
  for (; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '[') {
      ++depth;
      cur.clear();
    } else if (c == ']') {
      if (depth == 2) out.push_back(cur);
      if (--depth == 0) break;
    } else if (depth == 2 && (std::isdigit(static_cast<unsigned char>(c)) || c == '-')) {
      char* end = nullptr;
      cur.push_back(std::strtod(json.c_str() + i, &end));
      i = static_cast<std::size_t>(end - json.c_str()) - 1;
    }
  }
  return out;
}

fs::path tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "wmrnav_cli_pipeline";
  fs::create_directories(d);
  return d / name;
}
}  // namespace

TEST(CliPlan, SmoothBsplineWritesBothPathsAndMetrics) {
  const fs::path json = tmp("plan.json"), png = tmp("plan.png");
  ASSERT_EQ(runCli("plan '" + wmrnav::test::projectMap("default.yaml").string() +
                   "' --smooth bspline --order 4 --json '" + json.string() + "' --png '" +
                   png.string() + "'"),
            0);
  const std::string j = slurp(json);
  for (const char* key : {"\"status\"", "\"planner\"", "\"time_s\"", "\"length\"",
                          "\"expansions\"", "\"path\"", "\"raw_path\"", "\"smoothed_path\"",
                          "\"metrics\"", "\"footprint\"", "\"max_curvature\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  const auto smoothed = poseArray(j, "smoothed_path");
  const auto raw = poseArray(j, "raw_path");
  ASSERT_GT(smoothed.size(), 100u);
  ASSERT_GT(raw.size(), 100u);
  for (const auto* path : {&smoothed, &raw}) {
    for (std::size_t i = 1; i < path->size(); ++i) {
      ASSERT_EQ((*path)[i].size(), 3u);
      EXPECT_LE(std::hypot((*path)[i][0] - (*path)[i - 1][0], (*path)[i][1] - (*path)[i - 1][1]),
                0.05 + 1e-9);
    }
  }
  // Exact start and goal (maps/default.yaml: (1.5, 1.5, 0) -> (18.5, 1.5, 0)).
  EXPECT_NEAR(smoothed.front()[0], 1.5, 1e-9);
  EXPECT_NEAR(smoothed.back()[0], 18.5, 1e-9);
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST(CliTrack, FuzzyReachesGoalOnDefaultScene) {
  const fs::path json = tmp("track.json");
  ASSERT_EQ(runCli("track '" + wmrnav::test::projectMap("default.yaml").string() +
                   "' --controller fuzzy --json '" + json.string() + "'"),
            0);
  const std::string j = slurp(json);
  for (const char* key : {"\"tracking\"", "\"success\": true", "\"time_to_goal_s\"",
                          "\"rms_cross_track_error\"", "\"rms_wheel_speed_error\"", "\"columns\"",
                          "\"ideal_u_R\"", "\"smoothed_path\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
}

TEST(CliTrack, BadControllerIsOneLineExit2) {
  EXPECT_EQ(runCli("track '" + wmrnav::test::projectMap("default.yaml").string() +
                   "' --controller nonsense"),
            2);
}
