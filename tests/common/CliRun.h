// Runs the real wmrnav executable for the CLI, hardening and navigation tests: exit code,
// stdout, stderr, with a wall-clock limit so a hang fails the test instead of blocking the suite
// (library wmrnav_testcli).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wmrnav::test {

struct CliResult {
  int code = -1;  ///< exit code; -1 when killed (timeout) or not started
  bool timedOut = false;
  std::string out, err;
  int errLines() const;
};

/// Whether this build has the CLI (tests that need it skip otherwise).
bool haveCli();
/// `wmrnav args...` with `timeout` seconds of wall clock (coreutils timeout, SIGKILL after).
CliResult runCli(const std::vector<std::string>& args, double timeout = 60.0);
/// A scratch folder per test process, removed at exit.
std::filesystem::path scratch();
std::filesystem::path writeText(const std::string& name, const std::string& text);
std::string readText(const std::filesystem::path& p);
/// The project's own maps/ folder.
std::string projectFile(const std::string& rel);

}  // namespace wmrnav::test

#define WMRNAV_REQUIRE_CLI()                                                 \
  do {                                                                       \
    if (!::wmrnav::test::haveCli()) GTEST_SKIP() << "built without the CLI"; \
  } while (0)
