# Runs the real `wmrnav` executable (no in-process shortcuts): exit codes, stdout, stderr.
if(NOT TARGET wmrnav_cli)
  return()
endif()
add_executable(test_cli test_cli.cpp test_cli_pipeline.cpp)
target_link_libraries(test_cli PRIVATE wmrnav_testcli GTest::gtest GTest::gtest_main)
target_compile_options(test_cli PRIVATE ${WMRNAV_WARNINGS})
target_compile_definitions(test_cli PRIVATE WMRNAV_CLI_EXE="$<TARGET_FILE:wmrnav_cli>")
add_dependencies(test_cli wmrnav_cli)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;cli" TIMEOUT 300)

# Issue 14 item 3 (exit codes, --version, global flags, --seed/--param, warnings, labels), with
# the shared runner (tests/common/CliRun.h: wall-clock limit per command).
add_executable(test_cli_consistency test_cli_consistency.cpp)
target_link_libraries(test_cli_consistency PRIVATE wmrnav_testcli GTest::gtest GTest::gtest_main)
target_compile_options(test_cli_consistency PRIVATE ${WMRNAV_WARNINGS})
target_compile_definitions(test_cli_consistency PRIVATE WMRNAV_CLI_EXE="$<TARGET_FILE:wmrnav_cli>")
add_dependencies(test_cli_consistency wmrnav_cli)
gtest_discover_tests(test_cli_consistency DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit;cli" TIMEOUT 120)
