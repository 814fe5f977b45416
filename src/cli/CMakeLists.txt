find_package(CLI11 REQUIRED)
file(GLOB _cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wmrnav_cli ${_cli_srcs})
set_target_properties(wmrnav_cli PROPERTIES OUTPUT_NAME wmrnav RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(wmrnav_cli PRIVATE wmrnav CLI11::CLI11 yaml-cpp)
target_include_directories(wmrnav_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(wmrnav_cli PRIVATE ${WMRNAV_WARNINGS})
# Default for ${WMRNAV_DATA_DIR} in bench configs (the shared benchmark maps; env overrides).
target_compile_definitions(wmrnav_cli PRIVATE WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}"
  WMRNAV_VERSION="${PROJECT_VERSION}")
install(TARGETS wmrnav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
