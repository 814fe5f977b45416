# Regression tests for issue 15's findings (each test is named after its finding) and the CLI
# library directly and through the real `wmrnav` executable (CLI consistency: tests/cli).
add_executable(test_hardening test_findings.cpp test_faults.cpp)
target_link_libraries(test_hardening PRIVATE wmrnav wmrnav_testcli GTest::gtest GTest::gtest_main)
target_compile_options(test_hardening PRIVATE ${WMRNAV_WARNINGS})
if(TARGET wmrnav_cli)
  target_compile_definitions(test_hardening PRIVATE WMRNAV_CLI_EXE="$<TARGET_FILE:wmrnav_cli>")
  add_dependencies(test_hardening wmrnav_cli)
endif()
gtest_discover_tests(test_hardening DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit;hardening" TIMEOUT 120)

# The 8-thread identical-results test on its own, linked with the pipeline module only: the
# ThreadSanitizer build (tools/sanitize.sh --tsan) then needs no CLI, navigation, render or bench.
add_executable(test_concurrency test_concurrency.cpp)
target_link_libraries(test_concurrency PRIVATE wmrnav_pipeline wmrnav_testutil GTest::gtest
                      GTest::gtest_main)
target_compile_options(test_concurrency PRIVATE ${WMRNAV_WARNINGS})
gtest_discover_tests(test_concurrency DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit;hardening" TIMEOUT 300)
