# python/ scripts, tested with pytest (Debian's python3-pytest, matplotlib, numpy).
add_test(NAME python_plot_tracking
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_tracking.py)
set_tests_properties(python_plot_tracking PROPERTIES LABELS python TIMEOUT 300)
