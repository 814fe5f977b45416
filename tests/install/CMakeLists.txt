# Installs the built project into a scratch prefix, moves the prefix, and uses it from elsewhere
# with a clean environment: the CLI, the Python package and a downstream CMake project
# (find_package(wmrnav), wmrnav::wmrnav). See InstallAndConsume.cmake.
if(TARGET wmrnav_python)
  set(_with_python ON)
else()
  set(_with_python OFF)
endif()
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DWMRNAV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consume
    -DGENERATOR=${CMAKE_GENERATOR}
    -DWITH_PYTHON=${_with_python}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallAndConsume.cmake)
set_tests_properties(install_and_consume PROPERTIES LABELS "integration" TIMEOUT 900
  RESOURCE_LOCK wmrnav_install)
