// Planners by name, the one lookup used by the CLI, the pipeline, the benchmark runner and
// Python: OMPL's stock geometric planners under OMPL's own names ("geometric::RRTConnect", ...),
// wmrnav's own ("wmrnav::AStar"; PipelineOptions also takes "astar") and wrappers by name
// ("wmrnav::Smoothed(geometric::RRTConnect)"), all registered by instance(); run-time plugins
// (core/PluginLoader.h, docs/plugins.md) add more.
#pragma once

#include <ompl/base/Planner.h>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace wmrnav {

/// Parameter name -> value, applied through the planner's ompl::base::ParamSet.
using PlannerParams = std::map<std::string, std::string>;
using PlannerFactory =
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr& si)>;
/// Builds a planner around an already-created inner planner.
using PlannerWrapperFactory = std::function<ompl::base::PlannerPtr(
    const ompl::base::SpaceInformationPtr& si, ompl::base::PlannerPtr inner)>;

class PlannerRegistry {
 public:
  /// The process-wide registry (stock OMPL and wmrnav planners registered). Plugins register here.
  static PlannerRegistry& instance();
  /// An empty registry (no stock planners), for tests and embedding.
  PlannerRegistry() = default;

  /// Throws InvalidArgument when the name is empty, contains '(' or ')', or is taken (while
  /// loading plugins a taken name is skipped instead: the first plugin on the path wins).
  void add(const std::string& name, PlannerFactory factory, const std::string& description = "");
  /// A wrapper usable as "name(inner)"; same naming rules as add().
  void addWrapper(const std::string& name, PlannerWrapperFactory factory,
                  const std::string& description = "");
  /// Registers OMPL's stock geometric planners under "geometric::<Name>".
  void addStockPlanners();
  /// Registers "wmrnav::AStar" and the wrappers "wmrnav::Simplified", "wmrnav::Smoothed".
  void addWmrnavPlanners();

  /// Whether `name` (a plain name or "Wrapper(inner)") can be created now (loads no plugins).
  bool contains(const std::string& name) const;
  /// Plain planner names, sorted; wrappers listed separately.
  std::vector<std::string> names() const;
  std::vector<std::string> wrapperNames() const;
  std::string description(const std::string& name) const;

  /// Creates and parameterises a planner. Unknown names load the plugins on the search path once
  /// (instance() only) and retry. The planner's name (getName()) is left as the class sets it.
  /// Throws InvalidArgument for an unknown name (message lists the known names) or parameter
  /// (message lists the planner's parameters) or a value the parameter rejects.
  ompl::base::PlannerPtr create(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                const PlannerParams& params = {});

  /// Sets each parameter via planner.params().setParam; throws InvalidArgument as create().
  static void setParams(ompl::base::Planner& planner, const PlannerParams& params);

  /// Loads the plugins on PluginLoader::searchPath() and runs their wmrnav_register_planners on
  /// this registry (each plugin once). Returns the number of planner names added.
  std::size_t loadPlugins();

 private:
  struct Entry {
    PlannerFactory factory;
    std::string description;
  };
  struct WrapperEntry {
    PlannerWrapperFactory factory;
    std::string description;
  };
  /// Validates a new name; false when loading plugins repeats a taken one (skipped).
  bool admitLocked(const std::string& name, bool hasFactory) const;
  bool containsLocked(const std::string& name) const;
  ompl::base::PlannerPtr createLocked(const std::string& name,
                                      const ompl::base::SpaceInformationPtr& si) const;
  std::string unknownMessage(const std::string& name) const;

  std::map<std::string, Entry> planners_;
  std::map<std::string, WrapperEntry> wrappers_;
  bool pluginsTried_ = false;
  bool loadingPlugins_ = false;  // duplicates from later plugin copies are skipped, not errors
  mutable std::recursive_mutex mutex_;
};

}  // namespace wmrnav

/// The entry point a planner plugin exports (extern "C", default visibility).
#define WMRNAV_PLANNER_PLUGIN_ENTRY wmrnav_register_planners
