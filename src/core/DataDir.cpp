#include "wmrnav/core/DataDir.h"

#include <dlfcn.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>

#include "wmrnav/core/Error.h"

namespace fs = std::filesystem;

namespace wmrnav {

namespace {
std::string envOr(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : std::string();
}
}  // namespace

std::string codeLocation() {
  Dl_info info{};
  std::string file;
  // For code in the main program glibc reports argv[0], which need not be a path (PATH lookup):
  // the kernel's /proc/self/exe is then the reliable answer.
  if (dladdr(reinterpret_cast<void*>(&codeLocation), &info) && info.dli_fname && *info.dli_fname &&
      std::string(info.dli_fname) != program_invocation_name)
    file = info.dli_fname;
  std::error_code ec;
  if (file.empty()) file = fs::read_symlink("/proc/self/exe", ec).string();
  if (file.empty()) return {};
  const fs::path canon = fs::weakly_canonical(fs::absolute(file, ec), ec);
  return ec ? file : canon.string();
}

std::string shareDir() {
  if (std::string env = envOr("WMRNAV_SHARE_DIR"); !env.empty()) return env;
  const std::string self = codeLocation();
  std::error_code ec;
  for (fs::path d = fs::path(self).parent_path(); !d.empty(); d = d.parent_path()) {
    const fs::path cand = d / "share" / "wmrnav";
    if (fs::is_directory(cand / "config", ec)) return cand.string();
    if (d == d.root_path()) break;
  }
  throw Error("wmrnav: no share/wmrnav data directory found above " +
              (self.empty() ? std::string("the running program") : self) +
              " (set WMRNAV_SHARE_DIR to <prefix>/share/wmrnav)");
}

std::string configDir() {
  if (std::string env = envOr("WMRNAV_CONFIG_DIR"); !env.empty()) return env;
  return shareDir() + "/config";
}

}  // namespace wmrnav
