// Shared by the fuzz targets (libFuzzer entry point LLVMFuzzerTestOneInput). The loaders take
// paths, so each input is written to a scratch file first. Only wmrnav::Error is an accepted
// outcome for bad input: any other exception (yaml-cpp, std::out_of_range, bad_alloc...) escapes
// and libFuzzer reports it as a crash, as do sanitizer findings.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "wmrnav/core/Error.h"

namespace wmrnav::fuzz {

/// Scratch folder of this process: <tmp>/wmrnav_fuzz_<pid>/a/b, with maps/ config/ benchmarks/
/// linked two levels up so the project's relative paths ("../../maps/x.yaml") resolve.
inline const std::filesystem::path& workDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path root = fs::temp_directory_path() / ("wmrnav_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(root / "a" / "b");
    std::error_code ec;
    for (const char* d : {"maps", "config", "benchmarks"})
      fs::create_directory_symlink(fs::path(WMRNAV_SOURCE_DIR) / d, root / d, ec);
    return root / "a" / "b";
  }();
  return dir;
}

/// Writes the input to workDir()/name and returns the path.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string p = (workDir() / name).string();
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

inline std::string asText(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace wmrnav::fuzz

/// Runs `body` and swallows wmrnav::Error (a clean refusal of bad input).
#define WMRNAV_FUZZ_TARGET(body)                                                      \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    try {                                                                             \
      body;                                                                           \
    } catch (const ::wmrnav::Error&) {                                                \
    }                                                                                 \
    return 0;                                                                         \
  }
