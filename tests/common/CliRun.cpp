#include "CliRun.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "TestData.h"

namespace fs = std::filesystem;

namespace wmrnav::test {
namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Cleanup {
  ~Cleanup() {
    std::error_code ec;
    fs::remove_all(scratch(), ec);
  }
} cleanup;

}  // namespace

int CliResult::errLines() const {
  int n = 0;
  for (char c : err) n += c == '\n';
  return n;
}

bool haveCli() {
#ifdef WMRNAV_CLI_EXE
  return true;
#else
  return false;
#endif
}

fs::path scratch() {
  const auto d = fs::temp_directory_path() / ("wmrnav_cli_run_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

fs::path writeText(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string projectFile(const std::string& rel) { return (sourceDir() / rel).string(); }

CliResult runCli(const std::vector<std::string>& args, double timeout) {
  CliResult r;
#ifdef WMRNAV_CLI_EXE
  static int counter = 0;
  const fs::path errFile = scratch() / ("stderr_" + std::to_string(counter++) + ".txt");
  std::string cmd = "timeout -s KILL " + std::to_string(timeout) + " " + quote(WMRNAV_CLI_EXE);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " 2>" + quote(errFile.string()) + " </dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.timedOut = r.code == 137 || (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  if (r.timedOut) r.code = -1;
  r.err = readText(errFile);
  fs::remove(errFile);
#else
  (void)args;
  (void)timeout;
#endif
  return r;
}

}  // namespace wmrnav::test
