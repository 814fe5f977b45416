# Installs the built project into a scratch prefix and builds + runs a downstream project that
# uses only find_package(wmrnav) and wmrnav::wmrnav.
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DWMRNAV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consume
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallAndConsume.cmake)
set_tests_properties(install_and_consume PROPERTIES LABELS "integration" TIMEOUT 900
  RESOURCE_LOCK wmrnav_install)
