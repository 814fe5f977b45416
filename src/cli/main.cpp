// wmrnav command-line tool: thin front end over the library (one file per subcommand).
#include <algorithm>
#include <iostream>
#include <ompl/config.h>
#include <ompl/util/Console.h>

#include "Command.h"
#include "wmrnav/core/Error.h"

namespace wmrnav::cli {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace wmrnav::cli

int main(int argc, char** argv) {
  using namespace wmrnav::cli;
  CLI::App app{"wmrnav: A* planning, B-spline smoothing and GA-tuned fuzzy tracking for wheeled "
               "mobile robots, on OMPL and FCL"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "show OMPL's info and debug messages");
  app.set_version_flag("--version", std::string("wmrnav ") + WMRNAV_VERSION + " (OMPL " +
                                        std::to_string(OMPL_MAJOR_VERSION) + "." +
                                        std::to_string(OMPL_MINOR_VERSION) + "." +
                                        std::to_string(OMPL_PATCH_VERSION) + ")")
      ->trigger_on_parse();  // before CLI11 checks that a subcommand was given
  // Parse errors are one line on stderr like library errors (CLI11's default adds a second).
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("wmrnav: error: ") + e.what() + "\n";
  });
  auto& cmds = registry();
  std::sort(cmds.begin(), cmds.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
  for (auto& c : cmds) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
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
