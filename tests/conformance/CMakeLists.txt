# The designated long test: every scenario line of every shared MovingAI map (label
# conformance; one ctest entry per map so they run in parallel). Written out rather than via
# wmrnav_module_tests, whose glob is relative to the calling directory.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_conformance ${_srcs})
target_link_libraries(test_conformance PRIVATE wmrnav_planning wmrnav_grid wmrnav_scene
                                               wmrnav_testutil GTest::gtest GTest::gtest_main)
target_compile_options(test_conformance PRIVATE ${WMRNAV_WARNINGS})
gtest_discover_tests(test_conformance DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS conformance TIMEOUT 1200)
