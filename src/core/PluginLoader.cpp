#include "wmrnav/core/PluginLoader.h"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "wmrnav/core/Error.h"

// Set by plugins/CMakeLists.txt; empty when the project is built without plugins.
#ifndef WMRNAV_INSTALL_PLUGIN_DIR
#define WMRNAV_INSTALL_PLUGIN_DIR ""
#endif
#ifndef WMRNAV_BUILD_PLUGIN_DIR
#define WMRNAV_BUILD_PLUGIN_DIR ""
#endif
#ifndef WMRNAV_BUILD_ROOT
#define WMRNAV_BUILD_ROOT ""
#endif

namespace fs = std::filesystem;

namespace wmrnav {

struct PluginLoader::Impl {
  struct Plugin {
    std::string path;
    boost::dll::shared_library lib;
  };
  // Libraries stay loaded for the life of the process: registered factories point into them.
  std::vector<Plugin> plugins;
  std::set<std::string> fileNames;                        // first directory wins for a file name
  std::set<std::pair<const void*, std::string>> offered;  // (consumer, path)
};

PluginLoader::PluginLoader() : impl_(std::make_unique<Impl>()) {}
PluginLoader::~PluginLoader() = default;

PluginLoader& PluginLoader::instance() {
  // Never destroyed, so plugins are never unloaded while registries (also never destroyed)
  // still hold factories that point into them.
  static PluginLoader* loader = new PluginLoader();
  return *loader;
}

namespace {
std::string locationOfThisCode() {
  boost::system::error_code ec;
  const auto p = boost::dll::this_line_location(ec);
  return ec ? std::string() : p.string();
}

bool isUnder(const std::string& path, const std::string& root) {
  if (root.empty() || path.empty()) return false;
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(path, ec), b = fs::weakly_canonical(root, ec);
  const auto r = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
  return r.first == b.end();
}
}  // namespace

std::vector<std::string> PluginLoader::searchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("WMRNAV_PLUGIN_PATH"); env && *env) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = std::min(s.find(':', start), s.size());
      if (end > start) dirs.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  const std::string self = locationOfThisCode();
  if (!self.empty()) dirs.push_back((fs::path(self).parent_path() / "wmrnav" / "plugins").string());
  if (std::string(WMRNAV_INSTALL_PLUGIN_DIR).size()) dirs.push_back(WMRNAV_INSTALL_PLUGIN_DIR);
  if (std::string(WMRNAV_BUILD_PLUGIN_DIR).size() && isUnder(self, WMRNAV_BUILD_ROOT))
    dirs.push_back(WMRNAV_BUILD_PLUGIN_DIR);
  return dirs;
}

void PluginLoader::load(const std::string& file) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::error_code fec;
  const std::string canon = fs::weakly_canonical(file, fec).string();
  for (const auto& p : impl_->plugins)
    if (p.path == canon) return;
  if (!fs::is_regular_file(canon)) throw InvalidArgument("plugin '" + file + "': no such file");
  boost::system::error_code ec;
  boost::dll::shared_library lib(canon, boost::dll::load_mode::rtld_now, ec);
  if (ec || !lib.is_loaded())
    throw InvalidArgument("plugin '" + file + "': cannot load: " + ec.message());
  impl_->fileNames.insert(fs::path(canon).filename().string());
  impl_->plugins.push_back({canon, std::move(lib)});
}

std::vector<std::string> PluginLoader::loadAll() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::vector<std::string> added;
  for (const auto& d : searchPath()) {
    std::error_code ec;
    std::vector<fs::path> files;
    if (fs::is_regular_file(d, ec)) {
      files.push_back(d);
    } else if (fs::is_directory(d, ec)) {
      for (const auto& e : fs::directory_iterator(d, ec))
        if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
      std::sort(files.begin(), files.end());  // deterministic registration order
    }
    for (const auto& f : files) {
      if (impl_->fileNames.count(f.filename().string())) continue;
      const std::size_t before = impl_->plugins.size();
      load(f.string());
      if (impl_->plugins.size() > before) added.push_back(impl_->plugins.back().path);
    }
  }
  return added;
}

std::vector<std::string> PluginLoader::loaded() const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& p : impl_->plugins) out.push_back(p.path);
  return out;
}

void PluginLoader::forEachEntry(const void* consumer, const std::string& symbol,
                                const std::function<void(void* fn)>& call) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  for (std::size_t i = 0; i < impl_->plugins.size(); ++i) {
    auto& p = impl_->plugins[i];
    if (!impl_->offered.insert({consumer, p.path}).second) continue;
    if (!p.lib.has(symbol)) continue;
    call(reinterpret_cast<void*>(&p.lib.get<void()>(symbol)));
  }
}

void PluginLoader::registerAll(const void* consumer, const std::string& symbol, bool& registering,
                               const std::function<void(void* fn)>& call) {
  loadAll();
  registering = true;
  try {
    forEachEntry(consumer, symbol, call);
  } catch (...) {
    registering = false;
    throw;
  }
  registering = false;
}

}  // namespace wmrnav
