include(CMakePackageConfigHelpers)

install(TARGETS wmrnav EXPORT wmrnavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/wmrnav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wmrnav/maps)
if(EXISTS "${PROJECT_SOURCE_DIR}/config")
  install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/wmrnav/config)
endif()

# The OMPL dependency is an imported target of our own making; recreate it in the config.
install(EXPORT wmrnavTargets NAMESPACE wmrnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmrnav)
configure_package_config_file(cmake/wmrnavConfig.cmake.in
  "${PROJECT_BINARY_DIR}/wmrnavConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmrnav)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/wmrnavConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/wmrnavConfig.cmake"
              "${PROJECT_BINARY_DIR}/wmrnavConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wmrnav)
