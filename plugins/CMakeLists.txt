# Run-time plugins (Boost.DLL): shared libraries that add planners / controllers by name to
# libwmrnav's registries. They link the shared `wmrnav`, so there is one registry per process.
# Search path: docs/plugins.md (WMRNAV_PLUGIN_PATH, <libdir>/wmrnav/plugins, this build tree).

set(WMRNAV_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/wmrnav/plugins")
set(WMRNAV_PLUGIN_BUILD_DIR "${PROJECT_BINARY_DIR}/lib/wmrnav/plugins" CACHE INTERNAL "")

# Where the loader (src/core/PluginLoader.cpp) looks besides WMRNAV_PLUGIN_PATH.
target_compile_definitions(wmrnav_core_obj PRIVATE
  WMRNAV_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/wmrnav/plugins"
  WMRNAV_BUILD_PLUGIN_DIR="${WMRNAV_PLUGIN_BUILD_DIR}"
  WMRNAV_BUILD_ROOT="${PROJECT_BINARY_DIR}")
target_link_libraries(wmrnav PRIVATE ${CMAKE_DL_LIBS})

function(wmrnav_plugin name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(${name} MODULE ${_srcs})
  # No "lib" prefix games: the loader takes any *.so in a plugin directory.
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${WMRNAV_PLUGIN_BUILD_DIR}
    # Installed plugins find the installed libwmrnav.so next to them ($ORIGIN/../..).
    INSTALL_RPATH "$ORIGIN/../.."
    CXX_VISIBILITY_PRESET hidden)
  target_link_libraries(${name} PRIVATE wmrnav)
  target_compile_options(${name} PRIVATE ${WMRNAV_WARNINGS})
  install(TARGETS ${name} LIBRARY DESTINATION ${WMRNAV_PLUGIN_INSTALL_DIR})
endfunction()

wmrnav_plugin(wmrnav_example)
