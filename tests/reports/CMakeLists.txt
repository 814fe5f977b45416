# Benchmark and tracking reports (python/bench_report.py, bench_summary.py, track_report.py) on
# a real small sweep, and the HTML page rendered in headless Chromium.
if(TARGET wmrnav_cli AND EXISTS /usr/bin/ompl_benchmark_statistics)
  add_test(NAME reports
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/run_pytest.py
            ${CMAKE_CURRENT_SOURCE_DIR}/test_reports.py)
  set_tests_properties(reports PROPERTIES LABELS "integration;python" TIMEOUT 600
    ENVIRONMENT "WMRNAV_CLI=$<TARGET_FILE:wmrnav_cli>;WMRNAV_PLUGIN_PATH=${WMRNAV_PLUGIN_BUILD_DIR};WMRNAV_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work")
endif()
