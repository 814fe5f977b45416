// core/DataDir.h: the data directory is found from the running code's location (no path compiled
// in), environment variables override it, and a missing one is a clear error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "wmrnav/core/DataDir.h"
#include "wmrnav/core/Error.h"

namespace fs = std::filesystem;

namespace {
struct EnvGuard {  // restores a variable at scope exit
  std::string name, old;
  bool had;
  explicit EnvGuard(const char* n) : name(n), had(std::getenv(n) != nullptr) {
    if (had) old = std::getenv(n);
  }
  ~EnvGuard() {
    if (had)
      ::setenv(name.c_str(), old.c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};
}  // namespace

TEST(DataDir, FoundAboveTheRunningCode) {
  EnvGuard a("WMRNAV_SHARE_DIR"), b("WMRNAV_CONFIG_DIR");
  ::unsetenv("WMRNAV_SHARE_DIR");
  ::unsetenv("WMRNAV_CONFIG_DIR");
  const fs::path self = wmrnav::codeLocation();
  ASSERT_TRUE(fs::is_regular_file(self)) << self;
  const fs::path share = wmrnav::shareDir();
  EXPECT_EQ(share.filename(), "wmrnav");
  EXPECT_EQ(share.parent_path().filename(), "share");
  // The share dir sits at an ancestor of this test executable (build tree: build/share/wmrnav).
  const fs::path root = share.parent_path().parent_path();
  EXPECT_EQ(self.string().rfind(root.string(), 0), 0u) << self << " vs " << root;
  EXPECT_TRUE(fs::exists(share / "config" / "fuzzy" / "path_tracker.fll"));
  EXPECT_TRUE(fs::exists(share / "config" / "tuning" / "default.yaml"));
  EXPECT_TRUE(fs::exists(share / "maps" / "default.yaml"));
  EXPECT_TRUE(fs::exists(share / "python" / "bench_report.py"));
  EXPECT_EQ(fs::path(wmrnav::configDir()), share / "config");
}

TEST(DataDir, EnvironmentOverrides) {
  EnvGuard a("WMRNAV_SHARE_DIR"), b("WMRNAV_CONFIG_DIR");
  ::setenv("WMRNAV_SHARE_DIR", "/opt/x/share/wmrnav", 1);
  ::unsetenv("WMRNAV_CONFIG_DIR");
  EXPECT_EQ(wmrnav::shareDir(), "/opt/x/share/wmrnav");
  EXPECT_EQ(wmrnav::configDir(), "/opt/x/share/wmrnav/config");
  ::setenv("WMRNAV_CONFIG_DIR", "/etc/wmrnav", 1);
  EXPECT_EQ(wmrnav::configDir(), "/etc/wmrnav");
}
