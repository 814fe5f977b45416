# examples/plain_ompl against the installed package: install into a scratch prefix, build the
# example with find_package(wmrnav) only, run it with WMRNAV_PLUGIN_PATH unset, so wmrnav::AStar
# must come from the installed <libdir>/wmrnav/plugins.
add_test(NAME plain_ompl_example_installed
  COMMAND ${CMAKE_COMMAND}
    -DWMRNAV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DEXAMPLE_SRC=${PROJECT_SOURCE_DIR}/examples/plain_ompl
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallAndRunExample.cmake)
set_tests_properties(plain_ompl_example_installed PROPERTIES LABELS "integration" TIMEOUT 900
  # The install step and the lead's install test write the same build tree: run them apart.
  RESOURCE_LOCK wmrnav_install)
