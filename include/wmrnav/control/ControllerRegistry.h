// Path-tracking controllers by name: the one lookup used by the CLI, the pipeline, tune-eval,
// the benchmark runner and Python. Built in (registered by instance(), config/gains defaults):
//   "wmrnav::FuzzyController" (alias "fuzzy", the paper's FLC),
//   "wmrnav::FuzzyFeedForwardController" ("fuzzy_ff", FLC + curvature feed-forward),
//   "wmrnav::PurePursuit" ("pure_pursuit"), "wmrnav::KanayamaController" ("kanayama").
// Run-time plugins (core/PluginLoader.h, docs/plugins.md) add more through
// `extern "C" void wmrnav_register_controllers(wmrnav::ControllerRegistry&)`.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "wmrnav/control/Controller.h"
#include "wmrnav/scene/RobotDescription.h"

namespace wmrnav {

/// Builds a controller for `robot` from a parameter file (empty: the controller's default).
using ControllerFactoryFn = std::function<std::unique_ptr<Controller>(
    const RobotDescription& robot, const std::string& paramsFile)>;

class ControllerRegistry {
 public:
  /// The process-wide registry, built-in controllers registered; plugins register here.
  static ControllerRegistry& instance();
  /// An empty registry (nothing registered), for tests and embedding.
  ControllerRegistry() = default;

  /// Throws InvalidArgument for an empty or taken name (while loading plugins a taken name is
  /// skipped: built-ins and the first plugin on the search path win).
  void add(const std::string& name, ControllerFactoryFn factory,
           const std::string& description = "");
  /// Another name for a registered controller.
  void addAlias(const std::string& alias, const std::string& target);

  bool contains(const std::string& name) const;
  /// Registered names and aliases, sorted.
  std::vector<std::string> names() const;
  std::string description(const std::string& name) const;

  /// Unknown names load the plugins once (instance() only) and retry; still unknown throws
  /// InvalidArgument listing the known names. A bad parameter file throws ParseError (file, line).
  std::unique_ptr<Controller> create(const std::string& name, const RobotDescription& robot,
                                     const std::string& paramsFile = "");

  /// Runs wmrnav_register_controllers of every plugin on the search path (once per plugin).
  std::size_t loadPlugins();

 private:
  struct Entry {
    ControllerFactoryFn factory;
    std::string description;
  };
  std::string resolve(const std::string& name) const;
  std::map<std::string, Entry> entries_;
  std::map<std::string, std::string> aliases_;
  bool pluginsTried_ = false;
  bool loadingPlugins_ = false;
  mutable std::recursive_mutex mutex_;
};

/// The built-in controllers' short names in their usual order: fuzzy, fuzzy_ff, pure_pursuit,
/// kanayama (what the GA experiment and the tracking benchmark iterate over).
std::vector<std::string> controllerNames();
/// Shorthand for ControllerRegistry::instance().create(name, robot, paramsFile).
std::unique_ptr<Controller> makeController(const std::string& name, const RobotDescription& robot,
                                           const std::string& paramsFile = "");

}  // namespace wmrnav
