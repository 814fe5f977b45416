# The per-cell-rectangle baseline draws with cairo directly, so this benchmark links it.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE wmrnav_render PkgConfig::CAIRO benchmark::benchmark)
target_compile_definitions(bench_render PRIVATE
  WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}" WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/common)
