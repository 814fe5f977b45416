# Slurm array sweep + merge job (benchmarks/slurm) against a single-node Slurm the test starts on
# localhost; skipped (exit 77) when not root.
if(TARGET wmrnav_cli AND EXISTS /usr/bin/ompl_benchmark_statistics)
  add_test(NAME slurm_sweep
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep.sh $<TARGET_FILE:wmrnav_cli>
            ${CMAKE_CURRENT_SOURCE_DIR}/sweep.yaml ${CMAKE_CURRENT_BINARY_DIR}/work 3)
  set_tests_properties(slurm_sweep PROPERTIES LABELS integration TIMEOUT 600
    SKIP_RETURN_CODE 77)
endif()
