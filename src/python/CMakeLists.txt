# Python API (docs/python.md): wmrnav._wmrnav (pybind11) + the package wmrnav/__init__.py, for
# Debian's /usr/bin/python3 (the `python3` on PATH may be another build without Debian's numpy).
# Build tree: ${PROJECT_BINARY_DIR}/python/wmrnav (PYTHONPATH=build/python).
# Install:    <prefix>/lib/python3/dist-packages/wmrnav (Debian's layout; relocatable RUNPATH).
set(WMRNAV_PYTHON_BUILD_DIR "${PROJECT_BINARY_DIR}/python" CACHE INTERNAL "")
pybind11_add_module(wmrnav_python MODULE module.cpp)
set_target_properties(wmrnav_python PROPERTIES
  OUTPUT_NAME _wmrnav
  LIBRARY_OUTPUT_DIRECTORY "${WMRNAV_PYTHON_BUILD_DIR}/wmrnav")
target_link_libraries(wmrnav_python PRIVATE wmrnav)
target_compile_options(wmrnav_python PRIVATE ${WMRNAV_WARNINGS})
configure_file(wmrnav/__init__.py "${WMRNAV_PYTHON_BUILD_DIR}/wmrnav/__init__.py" @ONLY)

set(WMRNAV_PYTHON_INSTALL_DIR "lib/python3/dist-packages/wmrnav")
file(RELATIVE_PATH _py_to_lib "/p/${WMRNAV_PYTHON_INSTALL_DIR}" "/p/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(wmrnav_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_py_to_lib}")
install(TARGETS wmrnav_python LIBRARY DESTINATION ${WMRNAV_PYTHON_INSTALL_DIR})
install(FILES "${WMRNAV_PYTHON_BUILD_DIR}/wmrnav/__init__.py"
        DESTINATION ${WMRNAV_PYTHON_INSTALL_DIR})
