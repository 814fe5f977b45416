# Helpers that keep module wiring in one place.
#
# wmrnav_module(<name> [DEPS m...] [PUBLIC_LIBS t...] [PRIVATE_LIBS t...])
#   Builds src/<name>/*.cpp into the static PIC library wmrnav_<name> (objects: wmrnav_<name>_obj).
#   DEPS are other modules; they must equal the modules its includes name (tools/check-architecture.py).
# wmrnav_shared_library()
#   Links every declared module into the shared library `wmrnav` (alias wmrnav::wmrnav).

set_property(GLOBAL PROPERTY WMRNAV_MODULES "")

function(wmrnav_module name)
  cmake_parse_arguments(M "" "" "DEPS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${name}/*.cpp")
  set(_deps "")
  foreach(d IN LISTS M_DEPS)
    list(APPEND _deps wmrnav_${d})
  endforeach()
  if(NOT _srcs)
    message(FATAL_ERROR "wmrnav_module(${name}): no sources in src/${name}/")
  endif()
  # Objects are compiled once and shared by the static module library and by `wmrnav`.
  add_library(wmrnav_${name}_obj OBJECT ${_srcs})
  target_include_directories(wmrnav_${name}_obj PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(wmrnav_${name}_obj PUBLIC ${_deps} ${M_PUBLIC_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  target_compile_options(wmrnav_${name}_obj PRIVATE ${WMRNAV_WARNINGS})
  add_library(wmrnav_${name} STATIC $<TARGET_OBJECTS:wmrnav_${name}_obj>)
  target_include_directories(wmrnav_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(wmrnav_${name} PUBLIC ${_deps} ${M_PUBLIC_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  set_property(GLOBAL APPEND PROPERTY WMRNAV_MODULES ${name})
  set_property(GLOBAL APPEND PROPERTY WMRNAV_MODULE_${name}_PUBLIC_LIBS ${M_PUBLIC_LIBS})
  set_property(GLOBAL APPEND PROPERTY WMRNAV_MODULE_${name}_PRIVATE_LIBS ${M_PRIVATE_LIBS})
endfunction()

function(wmrnav_shared_library)
  get_property(_mods GLOBAL PROPERTY WMRNAV_MODULES)
  set(_objs "")
  set(_pub "")
  set(_priv "")
  foreach(m IN LISTS _mods)
    list(APPEND _objs "$<TARGET_OBJECTS:wmrnav_${m}_obj>")
    get_property(_p GLOBAL PROPERTY WMRNAV_MODULE_${m}_PUBLIC_LIBS)
    get_property(_q GLOBAL PROPERTY WMRNAV_MODULE_${m}_PRIVATE_LIBS)
    list(APPEND _pub ${_p})
    list(APPEND _priv ${_q})
  endforeach()
  list(REMOVE_DUPLICATES _pub)
  list(REMOVE_DUPLICATES _priv)
  # An empty translation unit gives the shared library a source; the modules come in whole.
  file(WRITE "${PROJECT_BINARY_DIR}/wmrnav_shared.cpp" "// union of the wmrnav modules\n")
  add_library(wmrnav SHARED "${PROJECT_BINARY_DIR}/wmrnav_shared.cpp" ${_objs})
  add_library(wmrnav::wmrnav ALIAS wmrnav)
  set_target_properties(wmrnav PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
                                          EXPORT_NAME wmrnav)
  target_include_directories(wmrnav PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(wmrnav PUBLIC ${_pub} PRIVATE ${_priv})
  set(WMRNAV_PUBLIC_LIBS ${_pub} PARENT_SCOPE)
endfunction()
