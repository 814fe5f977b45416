# bench_astar reads the MovingAI maps, so it links the scene loader and grid bitmaps as well.
# baseline/: the replaced flat GridAStar, compiled into the benchmark only (ratio per map).
add_executable(bench_astar ${CMAKE_CURRENT_SOURCE_DIR}/bench_astar.cpp
                           ${CMAKE_CURRENT_SOURCE_DIR}/baseline/GridAStar.cpp)
target_link_libraries(bench_astar PRIVATE wmrnav_planning wmrnav_grid wmrnav_scene
                                          benchmark::benchmark)
target_compile_definitions(bench_astar PRIVATE
  WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}" WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_astar PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/common
                                               ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bench_astar PRIVATE ${WMRNAV_WARNINGS})

# wmrnav::AStar through OMPL on the shipped scenes: fast (footprint checker) vs generic path.
add_executable(bench_astar_ompl ${CMAKE_CURRENT_SOURCE_DIR}/bench_astar_ompl.cpp)
target_link_libraries(bench_astar_ompl PRIVATE wmrnav_ompl benchmark::benchmark)
target_compile_definitions(bench_astar_ompl PRIVATE
  WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}" WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_astar_ompl PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/common)
target_compile_options(bench_astar_ompl PRIVATE ${WMRNAV_WARNINGS})

# OMPL's planner-test environments (env1 grid, 2-D circles): wmrnav::AStar vs RRTConnect.
add_executable(bench_astar_ompl_harness ${CMAKE_CURRENT_SOURCE_DIR}/bench_astar_ompl_harness.cpp)
target_link_libraries(bench_astar_ompl_harness PRIVATE wmrnav_ompl benchmark::benchmark)
target_include_directories(bench_astar_ompl_harness PRIVATE ${PROJECT_SOURCE_DIR}/tests/ompl)
target_compile_options(bench_astar_ompl_harness PRIVATE ${WMRNAV_WARNINGS})
