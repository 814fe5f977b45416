#include "TestData.h"

namespace wmrnav::test {

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("WMRNAV_DATA_DIR"); env && *env) return env;
  return WMRNAV_DEFAULT_DATA_DIR;
}

std::filesystem::path projectMap(const std::string& name) { return sourceDir() / "maps" / name; }

std::filesystem::path sourceDir() { return WMRNAV_SOURCE_DIR; }

std::filesystem::path binaryDir() { return WMRNAV_BINARY_DIR; }

}  // namespace wmrnav::test
