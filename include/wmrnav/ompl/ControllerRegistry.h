// Path-tracking controllers by name. The plugin wmrnav_controllers registers
// "wmrnav::FuzzyController" (alias "fuzzy"), "wmrnav::PurePursuit" ("pure_pursuit") and
// "wmrnav::KanayamaController" ("kanayama"), each with its default parameters.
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

using ControllerFactoryFn =
    std::function<std::unique_ptr<Controller>(const RobotDescription& robot)>;

class ControllerRegistry {
 public:
  /// The process-wide registry; plugins register here.
  static ControllerRegistry& instance();
  ControllerRegistry() = default;

  /// Throws InvalidArgument for an empty or taken name (while loading plugins a taken name is
  /// skipped: the first plugin on the search path wins).
  void add(const std::string& name, ControllerFactoryFn factory,
           const std::string& description = "");
  /// Another name for a registered controller.
  void addAlias(const std::string& alias, const std::string& target);

  bool contains(const std::string& name) const;
  /// Registered names and aliases, sorted.
  std::vector<std::string> names() const;
  std::string description(const std::string& name) const;

  /// Unknown names load the plugins once (instance() only) and retry; still unknown throws
  /// InvalidArgument listing the known names.
  std::unique_ptr<Controller> create(const std::string& name, const RobotDescription& robot);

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

}  // namespace wmrnav
