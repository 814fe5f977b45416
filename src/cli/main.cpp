// wmrnav command-line tool: thin front end over the library (one file per subcommand).
#include <ompl/util/Console.h>

#include <algorithm>
#include <iostream>
#include <ompl/config.h>
#include <ompl/util/Console.h>

#include "Command.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/render/SceneRenderer.h"

namespace wmrnav::cli {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace wmrnav::cli

namespace {

// OMPL's default handler prints "Error: msg\n         at line N in FILE" (two lines, a source
// path): the CLI's contract is one line per message, so messages are flattened and the
// position dropped.
class OneLineOmplOutput : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    const char* tag = level >= ompl::msg::LOG_ERROR  ? "error"
                      : level >= ompl::msg::LOG_WARN ? "warning"
                                                     : "info";
    std::string t = text;
    for (char& c : t)
      if (c == '\n') c = ' ';
    std::cerr << "wmrnav: OMPL " << tag << ": " << t << "\n";
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace wmrnav::cli;
  static OneLineOmplOutput omplOutput;
  ompl::msg::useOutputHandler(&omplOutput);
  CLI::App app{
      "wmrnav: A* planning, B-spline smoothing and GA-tuned fuzzy tracking for wheeled "
      "mobile robots, on OMPL and FCL"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "show OMPL's info and debug messages");
  app.set_version_flag("--version", std::string("wmrnav ") + WMRNAV_VERSION + " (OMPL " +
                                        std::to_string(OMPL_MAJOR_VERSION) + "." +
                                        std::to_string(OMPL_MINOR_VERSION) + "." +
                                        std::to_string(OMPL_PATCH_VERSION) + ")")
      ->trigger_on_parse();  // before CLI11 checks that a subcommand was given
  app.footer(
      "Exit codes: 0 success; 1 no solution / goal not reached / check failed; 2 bad input "
      "(options, files, start/goal) or an error. Errors are one line on stderr.");
  // Parse errors are one line on stderr like library errors (CLI11's default adds a second).
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("wmrnav: error: ") + e.what() + "\n";
  });
  auto& cmds = registry();
  std::sort(cmds.begin(), cmds.end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
  for (auto& c : cmds) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    // Global flags (-v) are accepted after the subcommand too.
    sub->fallthrough();
    runners.emplace_back(sub, c.setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // OMPL logs planner internals at info/debug level; the CLI's own output says what matters.
  ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);
  // Renderers are gone when a subcommand returns: free cairo's caches (leak checkers).
  struct ReleaseCaches {
    ~ReleaseCaches() { wmrnav::releaseRenderCaches(); }
  } releaseCaches;
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const wmrnav::Error& e) {
    std::cerr << "wmrnav: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wmrnav: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
