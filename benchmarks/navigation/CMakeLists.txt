# bench_navigation: D* Lite repair vs full re-searches (its own from-scratch search and
# wmrnav::AStar through OMPL) on the two warehouses, and the closed-loop simulation cost.
# Own main (prints the tables with ratios measured in the same process).
add_executable(bench_navigation ${CMAKE_CURRENT_SOURCE_DIR}/bench_navigation.cpp)
target_link_libraries(bench_navigation PRIVATE wmrnav_navigation wmrnav_ompl wmrnav_scene)
target_compile_definitions(bench_navigation PRIVATE
  WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}" WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_navigation PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/common)
target_compile_options(bench_navigation PRIVATE ${WMRNAV_WARNINGS})
