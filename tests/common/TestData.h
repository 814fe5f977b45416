// Test helpers: where the shared benchmark maps and the project's own scenes live.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace wmrnav::test {

// Defined in TestData.cpp, the one test source compiled with the checkout's paths (the other
// test objects stay path-independent, so ccache shares them between checkouts).

/// Shared maps directory: $WMRNAV_DATA_DIR, else the configure-time default (../shared/maps).
std::filesystem::path dataDir();
/// A file under the project's own maps/ directory.
std::filesystem::path projectMap(const std::string& name);
/// The source tree and the build tree.
std::filesystem::path sourceDir();
std::filesystem::path binaryDir();

}  // namespace wmrnav::test

/// Skips the current test with a clear message when a shared-data file or folder is missing.
#define WMRNAV_REQUIRE_DATA(relpath)                                                      \
  do {                                                                                    \
    if (!std::filesystem::exists(::wmrnav::test::dataDir() / (relpath)))                  \
      GTEST_SKIP() << "shared data not found: " << (::wmrnav::test::dataDir() / (relpath)) \
                   << " (set WMRNAV_DATA_DIR to the shared maps folder)";                 \
  } while (0)
