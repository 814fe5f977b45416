# Install layout (relocatable: nothing below refers to the install prefix by absolute path).
#   <prefix>/bin/wmrnav                       RUNPATH $ORIGIN/../<libdir>
#   <prefix>/<libdir>/libwmrnav.so.0           the library; finds its data via core/DataDir.h
#   <prefix>/<libdir>/wmrnav/plugins/*.so      RUNPATH $ORIGIN/../..
#   <prefix>/<libdir>/cmake/wmrnav/            find_package(wmrnav)
#   <prefix>/lib/python3/dist-packages/wmrnav  the Python API (src/python)
#   <prefix>/share/wmrnav/{config,maps,python} rule base, gains, tuning presets, scenes, scripts
include(CMakePackageConfigHelpers)

# The build tree mirrors share/wmrnav with symlinks into the source tree, so the library and the
# tools find config/ the same way whether built or installed (core/DataDir.h walks up from the
# library to the first share/wmrnav).
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/share/wmrnav")
foreach(_d config maps python)
  if(NOT EXISTS "${PROJECT_BINARY_DIR}/share/wmrnav/${_d}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${_d}" "${PROJECT_BINARY_DIR}/share/wmrnav/${_d}"
         SYMBOLIC)
  endif()
endforeach()

install(TARGETS wmrnav EXPORT wmrnavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/wmrnav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wmrnav/maps)
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wmrnav/config)
# Every python tool (report scripts that `wmrnav bench --report` runs, plots, GA experiment).
file(GLOB _wmrnav_py CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/python/*.py")
install(PROGRAMS ${_wmrnav_py} DESTINATION ${CMAKE_INSTALL_DATADIR}/wmrnav/python)

# Installed executables find the installed libwmrnav.so relative to themselves.
file(RELATIVE_PATH _wmrnav_bin_to_lib "/p/${CMAKE_INSTALL_BINDIR}" "/p/${CMAKE_INSTALL_LIBDIR}")
if(TARGET wmrnav_cli)
  set_target_properties(wmrnav_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${_wmrnav_bin_to_lib}")
endif()

# The OMPL dependency is an imported target of our own making; recreate it in the config.
install(EXPORT wmrnavTargets NAMESPACE wmrnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmrnav)
set(WMRNAV_CONFIG_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/wmrnav/plugins")
set(WMRNAV_CONFIG_SHARE_DIR "${CMAKE_INSTALL_DATADIR}/wmrnav")
configure_package_config_file(cmake/wmrnavConfig.cmake.in
  "${PROJECT_BINARY_DIR}/wmrnavConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmrnav
  PATH_VARS WMRNAV_CONFIG_PLUGIN_DIR WMRNAV_CONFIG_SHARE_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/wmrnavConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/wmrnavConfig.cmake"
              "${PROJECT_BINARY_DIR}/wmrnavConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmrnav)
