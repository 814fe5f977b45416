# Registry and plugin tests link the shared library, like plugins and applications do, so the
# plugins register into the same registry instance.
# (Own add_executable: wmrnav_module_tests globs relative to the calling directory.)
add_executable(test_registry test_planner_registry.cpp test_controller_registry.cpp)
target_link_libraries(test_registry PRIVATE wmrnav wmrnav_testutil GTest::gtest GTest::gtest_main)
target_compile_options(test_registry PRIVATE ${WMRNAV_WARNINGS})
gtest_discover_tests(test_registry DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 300)

# The plugin-path test needs a process in which nothing has loaded plugins yet: own executable.
add_executable(test_plugin_path plugin_path/test_plugin_path.cpp)
target_link_libraries(test_plugin_path PRIVATE wmrnav wmrnav_testutil GTest::gtest GTest::gtest_main)
target_compile_options(test_plugin_path PRIVATE ${WMRNAV_WARNINGS})
gtest_discover_tests(test_plugin_path DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)

foreach(t test_registry test_plugin_path)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE WMRNAV_TEST_PLUGIN_DIR="${WMRNAV_PLUGIN_BUILD_DIR}")
    add_dependencies(${t} wmrnav_example)
  endif()
endforeach()
