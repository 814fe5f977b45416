find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (data-dir lookup, skip messages).
add_library(wmrnav_testutil STATIC common/TestData.cpp)
target_include_directories(wmrnav_testutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(wmrnav_testutil PUBLIC GTest::gtest)
target_compile_definitions(wmrnav_testutil PRIVATE
  WMRNAV_DEFAULT_DATA_DIR="${WMRNAV_DATA_DIR}"
  WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WMRNAV_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Runs the real `wmrnav` executable (exit code, stdout, stderr, wall-clock guard): the CLI,
# hardening and navigation tests share it.
add_library(wmrnav_testcli STATIC common/CliRun.cpp)
target_link_libraries(wmrnav_testcli PUBLIC wmrnav_testutil)
if(TARGET wmrnav_cli)
  target_compile_definitions(wmrnav_testcli PRIVATE WMRNAV_CLI_EXE="$<TARGET_FILE:wmrnav_cli>")
endif()

# wmrnav_module_tests(<dir> [LIBS extra...] [LABELS l...] [TIMEOUT s])
# One test executable per tests/<dir>, linked against wmrnav_<dir> unless LIBS say otherwise.
function(wmrnav_module_tests dir)
  cmake_parse_arguments(T "" "TIMEOUT" "LIBS;LABELS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/${dir}/*.cpp")
  if(NOT _srcs)
    return()
  endif()
  set(_libs ${T_LIBS})
  if(NOT _libs AND TARGET wmrnav_${dir})
    set(_libs wmrnav_${dir})
  endif()
  add_executable(test_${dir} ${_srcs})
  target_link_libraries(test_${dir} PRIVATE ${_libs} wmrnav_testutil GTest::gtest GTest::gtest_main)
  target_compile_options(test_${dir} PRIVATE ${WMRNAV_WARNINGS})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  gtest_discover_tests(test_${dir} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

# A directory may carry its own CMakeLists.txt (extra libraries, labels); otherwise the default.
file(GLOB _dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _dirs)
foreach(d IN LISTS _dirs)
  if(d STREQUAL "common" OR NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${d})
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  else()
    wmrnav_module_tests(${d})
  endif()
endforeach()
