# Programs on the OMPL adapters and the pipeline (plain main(), not Google Benchmark: each solve
# is seconds long).
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(b IN LISTS _benches)
  get_filename_component(_name ${b} NAME_WE)
  add_executable(${_name} ${b})
  target_link_libraries(${_name} PRIVATE wmrnav_pipeline)
  target_compile_definitions(${_name} PRIVATE
    WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}" WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${_name} PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/common)
endforeach()
