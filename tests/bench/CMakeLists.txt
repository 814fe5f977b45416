# Planner config names of benchmarks/configs/smoke.yaml (checked in the database and report).
set(WMRNAV_SMOKE_PLANNERS "AStar,AStarBSpline,RRTConnect,RRTstar,InformedRRTstar")

# Benchmark runner: config parsing (unit) and `wmrnav bench` end to end (integration): the OMPL
# logs go through /usr/bin/ompl_benchmark_statistics, shards merge to the unsharded totals, the
# smoke sweep (benchmarks/configs/smoke.yaml) produces the report.
add_executable(test_bench_config test_bench_config.cpp)
target_link_libraries(test_bench_config PRIVATE wmrnav wmrnav_testutil GTest::gtest GTest::gtest_main)
target_compile_options(test_bench_config PRIVATE ${WMRNAV_WARNINGS})
gtest_discover_tests(test_bench_config DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)

if(TARGET wmrnav_cli AND EXISTS /usr/bin/ompl_benchmark_statistics)
  set(_check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bench.py $<TARGET_FILE:wmrnav_cli>)
  add_test(NAME bench_shards_merge
    COMMAND ${_check} ${CMAKE_CURRENT_SOURCE_DIR}/shard.yaml ${CMAKE_CURRENT_BINARY_DIR}/shards
            --shards 3 --expect RRTConnect,RRT,Simplified)
  set_tests_properties(bench_shards_merge PROPERTIES LABELS integration TIMEOUT 300)
  add_test(NAME bench_smoke
    COMMAND ${_check} ${PROJECT_SOURCE_DIR}/benchmarks/configs/smoke.yaml
            ${CMAKE_CURRENT_BINARY_DIR}/smoke --report
            --expect ${WMRNAV_SMOKE_PLANNERS})
  set_tests_properties(bench_smoke PROPERTIES LABELS integration TIMEOUT 300
    ENVIRONMENT "WMRNAV_PLUGIN_PATH=${WMRNAV_PLUGIN_BUILD_DIR}")
  set_tests_properties(bench_shards_merge PROPERTIES
    ENVIRONMENT "WMRNAV_PLUGIN_PATH=${WMRNAV_PLUGIN_BUILD_DIR}")
endif()

if(TARGET wmrnav_cli)
  add_test(NAME bench_track_smoke
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_track.py $<TARGET_FILE:wmrnav_cli>
            ${PROJECT_SOURCE_DIR}/benchmarks/configs/tracking.yaml ${CMAKE_CURRENT_BINARY_DIR}/track 3 5)
  set_tests_properties(bench_track_smoke PROPERTIES LABELS integration TIMEOUT 300
    ENVIRONMENT "WMRNAV_PLUGIN_PATH=${WMRNAV_PLUGIN_BUILD_DIR}")
endif()
