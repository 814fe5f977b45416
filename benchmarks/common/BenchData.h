// Benchmark helpers: locating the shared maps (same rule as the tests), thread CPU time, median.
#pragma once
#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <vector>

namespace wmrnav::bench {
inline std::filesystem::path dataDir() {
  if (const char* env = std::getenv("WMRNAV_DATA_DIR"); env && *env) return env;
  return WMRNAV_DEFAULT_DATA_DIR;
}
inline std::filesystem::path projectMap(const char* name) {
  return std::filesystem::path(WMRNAV_SOURCE_DIR) / "maps" / name;
}
/// This thread's CPU time [s].
inline double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
/// The upper median (v[n / 2] sorted), 0 when empty.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
}  // namespace wmrnav::bench
