// The CLI is one file per subcommand. Each file registers itself with WMRNAV_COMMAND; main.cpp
// builds the CLI11 app from the registry and turns library exceptions into one line on stderr
// and exit code 2.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace wmrnav::cli {

/// A subcommand: `setup` adds options to `sub` and returns the function that runs it (exit code).
struct Command {
  std::string name;
  std::string help;
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

std::vector<Command>& registry();

struct Registrar {
  explicit Registrar(Command c) { registry().push_back(std::move(c)); }
};

}  // namespace wmrnav::cli

#define WMRNAV_CLI_CONCAT2(a, b) a##b
#define WMRNAV_CLI_CONCAT(a, b) WMRNAV_CLI_CONCAT2(a, b)
#define WMRNAV_COMMAND(name, help, setupFn)                                              \
  static ::wmrnav::cli::Registrar WMRNAV_CLI_CONCAT(wmrnavCommand_, __LINE__)(           \
      ::wmrnav::cli::Command{name, help, setupFn})
