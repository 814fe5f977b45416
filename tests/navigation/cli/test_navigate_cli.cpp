// `wmrnav navigate` end to end (the real executable): exit codes, the JSON keys, the pictures,
// and one-line errors for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "TestData.h"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out;
};

Result run(const std::string& args) {
  Result r;
  FILE* p = ::popen((std::string("'") + WMRNAV_CLI_EXE + "' " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(NavigateCli, ReportsJsonAndWritesPictures) {
  const fs::path dir = fs::temp_directory_path() / ("wmrnav_navcli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string scenario =
      (wmrnav::test::sourceDir() / "maps/dynamic/unknown_box.yaml").string();
  const Result r = run("navigate '" + scenario + "' --seed 2 --json '" + (dir / "r.json").string() +
                       "' --png '" + (dir / "r.png").string() + "' --gif '" +
                       (dir / "r.gif").string() + "' --frame-interval 1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("success"), std::string::npos);
  const std::string j = slurp(dir / "r.json");
  for (const char* k :
       {"\"success\": true", "\"collided\": false", "\"time_to_goal_s\"",
        "\"min_obstacle_distance\"", "\"replans\"", "\"replan_time_s\"", "\"seed\": 2"})
    EXPECT_NE(j.find(k), std::string::npos) << k << "\n" << j;
  EXPECT_EQ(j.find("\"reason\""), std::string::npos);  // only when not successful
  EXPECT_EQ(slurp(dir / "r.gif").substr(0, 6), "GIF89a");
  EXPECT_EQ(slurp(dir / "r.png").substr(1, 3), "PNG");
  // A run that cannot finish in time says why (exit code 1, reason in the JSON).
  const Result t =
      run("navigate '" + scenario + "' --timeout 2 --json '" + (dir / "t.json").string() + "'");
  EXPECT_EQ(t.code, 1) << t.out;
  EXPECT_NE(slurp(dir / "t.json").find("\"reason\": \"time-out\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(NavigateCli, BadScenarioIsOneLineWithFileAndLine) {
  const fs::path p =
      fs::temp_directory_path() / ("wmrnav_navcli_bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << "scene: "
                   << (wmrnav::test::sourceDir() / "maps/dynamic/room.scene.yaml").string()
                   << "\nmoving:\n  - {disc: 0.3}\n";
  const Result r = run("navigate '" + p.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(p.string() + ":3:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exactly one motion"), std::string::npos) << r.out;
  fs::remove(p);
}

}  // namespace
