# HeadingCSpace: build time and lookup / exact-check rates on the shared maps, against
# ConfigurationGrid and raw CollisionWorld checks in the same process.
add_executable(bench_cspace ${CMAKE_CURRENT_SOURCE_DIR}/bench_cspace.cpp)
target_link_libraries(bench_cspace PRIVATE wmrnav_grid wmrnav_scene wmrnav_collision
                                           benchmark::benchmark)
target_compile_definitions(bench_cspace PRIVATE
  WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}" WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_cspace PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/common)
target_compile_options(bench_cspace PRIVATE ${WMRNAV_WARNINGS})
