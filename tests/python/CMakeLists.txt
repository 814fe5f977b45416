# python/ scripts, tested with pytest (Debian's python3-pytest, matplotlib, numpy).
add_test(NAME python_plot_tracking
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_tracking.py)
set_tests_properties(python_plot_tracking PROPERTIES LABELS python TIMEOUT 300)

# The Python API (src/python) from the build tree; test_api.py skips only if `import wmrnav`
# fails, which cannot happen when the module target exists.
if(TARGET wmrnav_python AND TARGET wmrnav_cli)
  add_test(NAME python_api
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
            ${CMAKE_CURRENT_SOURCE_DIR}/test_api.py)
  set_tests_properties(python_api PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${WMRNAV_PYTHON_BUILD_DIR};WMRNAV_CLI=$<TARGET_FILE:wmrnav_cli>")
  # Argument validation: TypeError / ValueError naming the argument (issue 15).
  add_test(NAME python_args
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
            ${CMAKE_CURRENT_SOURCE_DIR}/test_args.py)
  set_tests_properties(python_args PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${WMRNAV_PYTHON_BUILD_DIR}")
endif()
