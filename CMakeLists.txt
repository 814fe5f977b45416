cmake_minimum_required(VERSION 3.16)
project(wmrnav VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WMRNAV_BUILD_TESTS "Build the test suite" ON)
option(WMRNAV_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(WMRNAV_BUILD_CLI "Build the wmrnav command-line tool" ON)
option(WMRNAV_BUILD_PYTHON "Build the Python API (pybind11, for /usr/bin/python3)" ON)
option(WMRNAV_FUZZ "Link tests/fuzz targets with libFuzzer (clang; tools/sanitize.sh)" OFF)
option(WMRNAV_WERROR "Treat warnings in wmrnav's own code as errors" OFF)
set(WMRNAV_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/maps" CACHE PATH
    "Shared benchmark maps (tests skip when absent; env WMRNAV_DATA_DIR overrides at run time)")

# ccache (when installed) makes the second build of a fresh clone, and parallel checkouts, cheap.
find_program(WMRNAV_CCACHE ccache)
if(WMRNAV_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${WMRNAV_CCACHE}")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# ---- dependencies (all from Debian 12) -------------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS filesystem serialization system)
find_package(ompl 1.5 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(GIF 5 REQUIRED)  # navigation animations (libgif-dev)

# OMPL 1.5.2 only exports variables; wrap them in an imported target once.
if(NOT TARGET wmrnav_ompl_dep)
  add_library(wmrnav_ompl_dep INTERFACE IMPORTED)
  set_target_properties(wmrnav_ompl_dep PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()

include(WmrnavModules)

set(WMRNAV_WARNINGS -Wall -Wextra -Wpedantic)
if(WMRNAV_WERROR)
  list(APPEND WMRNAV_WARNINGS -Werror)
endif()

# ---- library modules --------------------------------------------------------------------------
# Each module is a static PIC library so that a module and its tests build alone; the installed
# shared library `wmrnav` is the union of all of them. Dependencies point one way, downward
# (docs/ARCHITECTURE.md); DEPS list exactly the modules a module includes (test
# architecture_module_deps).
# core: errors, limits, files, JSON/YAML access, the plugin loader (Boost.DLL; no OMPL).
wmrnav_module(core      PUBLIC_LIBS Eigen3::Eigen yaml-cpp
                        PRIVATE_LIBS Boost::filesystem Boost::system ${CMAKE_DL_LIBS})
wmrnav_module(scene     DEPS core PUBLIC_LIBS Eigen3::Eigen
                        PRIVATE_LIBS yaml-cpp pugixml::pugixml PkgConfig::STB)
wmrnav_module(geometry  DEPS core scene PUBLIC_LIBS Eigen3::Eigen)
wmrnav_module(collision DEPS core scene geometry PRIVATE_LIBS fcl)
wmrnav_module(grid      DEPS core scene collision)
wmrnav_module(planning  DEPS core grid)
wmrnav_module(metrics   DEPS core scene collision)
wmrnav_module(smoothing DEPS core scene geometry collision)
wmrnav_module(robot     DEPS core scene PRIVATE_LIBS yaml-cpp)
wmrnav_module(control   DEPS core scene geometry robot collision PRIVATE_LIBS PkgConfig::FUZZYLITE yaml-cpp)
wmrnav_module(tuning    DEPS core scene geometry collision robot control PRIVATE_LIBS yaml-cpp Threads::Threads)
wmrnav_module(render    DEPS core scene PRIVATE_LIBS PkgConfig::CAIRO)
# Moving obstacles, sensing, prediction and the closed plan-track loop (no OMPL inside).
wmrnav_module(navigation DEPS core scene collision robot control
                         PRIVATE_LIBS yaml-cpp PkgConfig::CAIRO GIF::GIF)
wmrnav_module(ompl      DEPS core scene collision grid planning smoothing robot control
                        PUBLIC_LIBS wmrnav_ompl_dep Boost::filesystem Boost::system Boost::serialization)
# The paper's chain as one call: scene -> plan -> smooth -> track (runPipeline).
wmrnav_module(pipeline  DEPS core collision smoothing metrics control ompl)
# Benchmark sweeps: YAML config, ompl::tools::Benchmark runner, the report's JSON inputs.
wmrnav_module(bench     DEPS core scene collision metrics control ompl PRIVATE_LIBS yaml-cpp)

wmrnav_shared_library()

if(WMRNAV_BUILD_CLI)
  add_subdirectory(src/cli)
endif()
if(WMRNAV_BUILD_PYTHON)
  # Debian's interpreter: the one that has python3-numpy / python3-pybind11 (src/python).
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the wmrnav module")
  find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  add_subdirectory(src/python)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/plugins/CMakeLists.txt")
  add_subdirectory(plugins)
endif()
if(WMRNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WMRNAV_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(WmrnavInstall)
