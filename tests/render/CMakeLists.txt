# The tests read the written PNG back with cairo, so they link it directly. (Written out rather
# than via wmrnav_module_tests, whose glob is relative to the calling directory.)
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_render ${_srcs})
target_link_libraries(test_render PRIVATE wmrnav_render PkgConfig::CAIRO wmrnav_testutil
                                          GTest::gtest GTest::gtest_main)
target_compile_options(test_render PRIVATE ${WMRNAV_WARNINGS})
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)
