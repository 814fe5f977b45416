// Plugins are found through the documented search path.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "wmrnav/core/PluginLoader.h"
#include "wmrnav/ompl/PlannerRegistry.h"

namespace fs = std::filesystem;

TEST(PluginPath, EnvironmentDirectoriesComeFirst) {
  ::setenv("WMRNAV_PLUGIN_PATH", "/nonexistent/a::/nonexistent/b", 1);
  const auto dirs = wmrnav::PluginLoader::searchPath();
  ::unsetenv("WMRNAV_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], "/nonexistent/a");
  EXPECT_EQ(dirs[1], "/nonexistent/b");
  // Then <dir of libwmrnav.so>/wmrnav/plugins: this test links the build tree's libwmrnav.so.
  EXPECT_EQ(fs::path(dirs[2]).filename(), "plugins");
  EXPECT_EQ(fs::path(dirs[2]).parent_path().filename(), "wmrnav");
  // The build tree's plugin directory is on the path when running from the build tree.
  EXPECT_NE(std::find(dirs.begin(), dirs.end(), WMRNAV_TEST_PLUGIN_DIR), dirs.end());
}

// Run in its own process state: the first load decides which copy of the plugin is used.
TEST(PluginPath, PluginInEnvDirectoryIsLoadedFirst) {
  const fs::path src = fs::path(WMRNAV_TEST_PLUGIN_DIR) / "wmrnav_example.so";
  ASSERT_TRUE(fs::exists(src)) << src;
  const fs::path dir =
      fs::temp_directory_path() / ("wmrnav_plugin_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(src, dir / "wmrnav_example.so", fs::copy_options::overwrite_existing);
  ::setenv("WMRNAV_PLUGIN_PATH", dir.c_str(), 1);
  auto& loader = wmrnav::PluginLoader::instance();
  ASSERT_TRUE(loader.loaded().empty()) << "another test loaded plugins first";
  wmrnav::PlannerRegistry::instance().loadPlugins();
  ::unsetenv("WMRNAV_PLUGIN_PATH");
  const auto loaded = loader.loaded();
  ASSERT_FALSE(loaded.empty());
  EXPECT_EQ(fs::path(loaded[0]), fs::weakly_canonical(dir / "wmrnav_example.so"));
  // The same file name in later directories (the build tree) is not loaded again.
  for (std::size_t i = 1; i < loaded.size(); ++i)
    EXPECT_NE(fs::path(loaded[i]).filename(), "wmrnav_example.so");
  EXPECT_TRUE(wmrnav::PlannerRegistry::instance().contains("example::StraightLine"));
  fs::remove_all(dir);
}
