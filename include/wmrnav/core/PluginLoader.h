// Run-time loading of wmrnav plugins (shared libraries that register planners and controllers by
// name), with Boost.DLL.
//
// Search path, first match of a file name wins (docs/plugins.md):
//   1. $WMRNAV_PLUGIN_PATH, colon-separated directories (or .so files);
//   2. <directory of libwmrnav.so>/wmrnav/plugins — the install layout, found relative to the
//      loaded library so a relocated install still works;
//   3. <CMAKE_INSTALL_PREFIX>/<libdir>/wmrnav/plugins, compiled in;
//   4. the build tree's plugins/ directory, only when this code runs from that build tree.
// A plugin exports any of the C entry points
//   void wmrnav_register_planners(wmrnav::PlannerRegistry&);
//   void wmrnav_register_controllers(wmrnav::ControllerRegistry&);
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace wmrnav {

class PluginLoader {
 public:
  static PluginLoader& instance();

  /// The directories searched, in order (non-existing ones included; they are skipped).
  static std::vector<std::string> searchPath();

  /// Loads every *.so found on searchPath() not loaded yet (by file name). Returns the files
  /// loaded by this call. A file that is not a loadable library throws InvalidArgument.
  std::vector<std::string> loadAll();
  /// Loads one plugin file (idempotent by canonical path). Throws InvalidArgument.
  void load(const std::string& file);
  /// Canonical paths of the loaded plugins, in load order.
  std::vector<std::string> loaded() const;

  /// Calls `call(fn)` with the address of `symbol` in every loaded plugin that exports it and
  /// has not been offered to `consumer` before (consumer = a registry's address), so each
  /// registry runs each plugin's entry point once.
  void forEachEntry(const void* consumer, const std::string& symbol,
                    const std::function<void(void* fn)>& call);
  /// What a registry's loadPlugins() does: loadAll(), then forEachEntry() with `registering`
  /// true while the entry points run (so the registry can skip names that a later copy of a
  /// plugin registers again) and false again afterwards, also when an entry point throws.
  void registerAll(const void* consumer, const std::string& symbol, bool& registering,
                   const std::function<void(void* fn)>& call);

 private:
  PluginLoader();
  ~PluginLoader();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  mutable std::recursive_mutex mutex_;
};

}  // namespace wmrnav
