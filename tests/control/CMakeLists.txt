# Unit tests of the control module (the default per-directory executable) ...
wmrnav_module_tests(control)

# ... and the acceptance sweep of issue 13: `wmrnav track` with default settings, every controller,
# every shipped scene and benchmark-config query must reach the goal without collision (68 runs,
# ~35 s wall on the 2-core machine; label `sweep`).
if(TARGET wmrnav_cli)
  add_test(NAME track_defaults
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_track_defaults.py
            $<TARGET_FILE:wmrnav_cli> ${WMRNAV_DATA_DIR})
  set_tests_properties(track_defaults PROPERTIES LABELS "integration;sweep" TIMEOUT 600)
endif()
