#include "wmrnav/control/ControllerRegistry.h"

#include <algorithm>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/PluginLoader.h"

namespace wmrnav {

void registerBuiltinControllers(ControllerRegistry& registry);  // ControllerFactory.cpp

ControllerRegistry& ControllerRegistry::instance() {
  // Never destroyed: plugin factories live in libraries that are never unloaded either.
  static ControllerRegistry* r = [] {
    auto* reg = new ControllerRegistry();
    registerBuiltinControllers(*reg);
    return reg;
  }();
  return *r;
}

std::unique_ptr<Controller> makeController(const std::string& name, const RobotDescription& robot,
                                           const std::string& paramsFile) {
  return ControllerRegistry::instance().create(name, robot, paramsFile);
}

void ControllerRegistry::add(const std::string& name, ControllerFactoryFn factory,
                             const std::string& description) {
  if (name.empty()) throw InvalidArgument("controller registry: empty name");
  if (!factory) throw InvalidArgument("controller registry: null factory for '" + name + "'");
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (entries_.count(name) || aliases_.count(name)) {
    if (loadingPlugins_) return;
    throw InvalidArgument("controller registry: '" + name + "' is already registered");
  }
  entries_[name] = {std::move(factory), description};
}

void ControllerRegistry::addAlias(const std::string& alias, const std::string& target) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (alias.empty()) throw InvalidArgument("controller registry: empty alias");
  if (!entries_.count(target))
    throw InvalidArgument("controller registry: alias '" + alias + "' for unknown '" + target +
                          "'");
  if (entries_.count(alias) || aliases_.count(alias)) {
    if (loadingPlugins_) return;
    throw InvalidArgument("controller registry: '" + alias + "' is already registered");
  }
  aliases_[alias] = target;
}

std::string ControllerRegistry::resolve(const std::string& name) const {
  if (auto it = aliases_.find(name); it != aliases_.end()) return it->second;
  return name;
}

bool ControllerRegistry::contains(const std::string& name) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  return entries_.count(resolve(name)) > 0;
}

std::vector<std::string> ControllerRegistry::names() const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::vector<std::string> v;
  for (const auto& [k, e] : entries_) v.push_back(k);
  for (const auto& [k, t] : aliases_) v.push_back(k);
  std::sort(v.begin(), v.end());
  return v;
}

std::string ControllerRegistry::description(const std::string& name) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  auto it = entries_.find(resolve(name));
  if (it == entries_.end()) throw InvalidArgument("unknown controller '" + name + "'");
  return it->second.description;
}

std::unique_ptr<Controller> ControllerRegistry::create(const std::string& name,
                                                       const RobotDescription& robot,
                                                       const std::string& paramsFile) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (!entries_.count(resolve(name)) && this == &instance() && !pluginsTried_) loadPlugins();
  auto it = entries_.find(resolve(name));
  if (it == entries_.end()) {
    std::string list;
    for (const auto& n : names()) list += (list.empty() ? "" : ", ") + n;
    throw InvalidArgument("unknown controller '" + name +
                          "'; known controllers: " + (list.empty() ? "(none)" : list));
  }
  auto c = it->second.factory(robot, paramsFile);
  if (!c) throw InvalidArgument("controller registry: factory for '" + name + "' returned null");
  return c;
}

std::size_t ControllerRegistry::loadPlugins() {
  using Entry = void (*)(ControllerRegistry&);
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  pluginsTried_ = true;
  const std::size_t before = entries_.size() + aliases_.size();
  PluginLoader::instance().registerAll(this, "wmrnav_register_controllers", loadingPlugins_,
                                       [this](void* fn) { reinterpret_cast<Entry>(fn)(*this); });
  return entries_.size() + aliases_.size() - before;
}

}  // namespace wmrnav
