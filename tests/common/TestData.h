// Test helpers: where the shared benchmark maps and the project's own scenes live.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace wmrnav::test {

/// Shared maps directory: $WMRNAV_DATA_DIR, else the configure-time default (../shared/maps).
inline std::filesystem::path dataDir() {
  if (const char* env = std::getenv("WMRNAV_DATA_DIR"); env && *env) return env;
  return WMRNAV_DEFAULT_DATA_DIR;
}

/// A file under the project's own maps/ directory.
inline std::filesystem::path projectMap(const std::string& name) {
  return std::filesystem::path(WMRNAV_SOURCE_DIR) / "maps" / name;
}

inline std::filesystem::path sourceDir() { return WMRNAV_SOURCE_DIR; }

}  // namespace wmrnav::test

/// Skips the current test with a clear message when a shared-data file or folder is missing.
#define WMRNAV_REQUIRE_DATA(relpath)                                                      \
  do {                                                                                    \
    if (!std::filesystem::exists(::wmrnav::test::dataDir() / (relpath)))                  \
      GTEST_SKIP() << "shared data not found: " << (::wmrnav::test::dataDir() / (relpath)) \
                   << " (set WMRNAV_DATA_DIR to the shared maps folder)";                 \
  } while (0)
