# Navigation tests: the module plus planning's GridAStar as the independent full search.
wmrnav_module_tests(navigation LIBS wmrnav_navigation wmrnav_planning)

# `wmrnav navigate` end to end (the real executable).
if(TARGET wmrnav_cli)
  add_executable(test_navigate_cli cli/test_navigate_cli.cpp)
  target_link_libraries(test_navigate_cli PRIVATE wmrnav_testutil GTest::gtest GTest::gtest_main)
  target_compile_options(test_navigate_cli PRIVATE ${WMRNAV_WARNINGS})
  target_compile_definitions(test_navigate_cli PRIVATE WMRNAV_CLI_EXE="$<TARGET_FILE:wmrnav_cli>")
  add_dependencies(test_navigate_cli wmrnav_cli)
  gtest_discover_tests(test_navigate_cli DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;cli" TIMEOUT 300)
endif()
