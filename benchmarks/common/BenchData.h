// Benchmark helpers: locating the shared maps (same rule as the tests).
#pragma once
#include <cstdlib>
#include <filesystem>

namespace wmrnav::bench {
inline std::filesystem::path dataDir() {
  if (const char* env = std::getenv("WMRNAV_DATA_DIR"); env && *env) return env;
  return WMRNAV_DEFAULT_DATA_DIR;
}
inline std::filesystem::path projectMap(const char* name) {
  return std::filesystem::path(WMRNAV_SOURCE_DIR) / "maps" / name;
}
}  // namespace wmrnav::bench
