// The CLI is one file per subcommand. Each file registers itself with WMRNAV_COMMAND; main.cpp
// builds the CLI11 app from the registry and turns library exceptions into one line on stderr
// and exit code 2.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "wmrnav/control/ControllerRegistry.h"

namespace wmrnav::cli {

/// CLI11 check for --controller: a name the one ControllerRegistry knows (built-ins, aliases and
/// plugins, which load on a miss), so a typo fails before any planning.
inline CLI::Validator controllerName() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        auto& r = ControllerRegistry::instance();
        if (r.contains(name) || (r.loadPlugins(), r.contains(name))) return "";
        std::string known;
        for (const auto& n : r.names()) known += (known.empty() ? "" : ", ") + n;
        return "unknown controller '" + name + "'; known controllers: " + known;
      },
      "CONTROLLER");
}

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
#define WMRNAV_COMMAND(name, help, setupFn)          \
  static ::wmrnav::cli::Registrar WMRNAV_CLI_CONCAT( \
      wmrnavCommand_, __LINE__)(::wmrnav::cli::Command{name, help, setupFn})
