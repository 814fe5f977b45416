find_package(benchmark REQUIRED)

# benchmarks/<module>/bench_*.cpp -> one Google Benchmark executable each, linked to wmrnav_<module>.
# A module folder may carry its own CMakeLists.txt instead (OMPL harness runners and the like).
file(GLOB _dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _dirs)
foreach(d IN LISTS _dirs)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${d} OR d STREQUAL "configs")
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
    continue()
  endif()
  file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/bench_*.cpp)
  foreach(b IN LISTS _benches)
    get_filename_component(_name ${b} NAME_WE)
    add_executable(${_name} ${b})
    target_link_libraries(${_name} PRIVATE wmrnav_${d} benchmark::benchmark)
    target_compile_definitions(${_name} PRIVATE
      WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}" WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(${_name} PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/common)
  endforeach()
endforeach()

# The GA run-time benchmark (benchmarks/control/bench_ga_run.cpp) drives the tuner, which lives
# in wmrnav_tuning, not wmrnav_control. A plain timed binary: one GA run takes tens of seconds.
if(TARGET bench_ga_run)
  target_link_libraries(bench_ga_run PRIVATE wmrnav_tuning)
endif()
