# A plain OMPL application that gets wmrnav's A* by name from the planner registry. Only
# find_package(wmrnav) (which brings OMPL along); the registry in libwmrnav has the planner
# built in. Plugins in <libdir>/wmrnav/plugins or $WMRNAV_PLUGIN_PATH are loaded and listed.
cmake_minimum_required(VERSION 3.16)
project(wmrnav_plain_ompl LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(wmrnav REQUIRED)
add_executable(plain_ompl main.cpp)
target_link_libraries(plain_ompl PRIVATE wmrnav::wmrnav)
