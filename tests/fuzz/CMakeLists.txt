# Fuzz targets, one per loader (docs/hardening.md). With -DWMRNAV_FUZZ=ON (clang, the sanitizer
# build of tools/sanitize.sh) they link libFuzzer and ctest runs each for a few seconds
# (fuzz_smoke_*); otherwise they replay the seed corpora once (fuzz_replay_*), so the harnesses
# build and the seeds load in every build. tools/fuzz.sh runs them for longer.
set(WMRNAV_FUZZ_SMOKE_SECONDS 4 CACHE STRING "seconds per fuzz target in the ctest smoke runs")
set(_d ${WMRNAV_DATA_DIR})
set(_s ${PROJECT_SOURCE_DIR})
# target -> corpus folders: checked-in seeds first, then the real files (read in place).
set(_corpus_movingai_map ${_d}/movingai ${_d}/movingai_street)
set(_corpus_movingai_scen ${_d}/movingai ${_d}/movingai_street)
set(_corpus_ros_yaml ${_d}/ros)
set(_corpus_pgm ${_d}/ros ${_d}/image)
set(_corpus_png ${_d}/image ${_d}/ros)
set(_corpus_svg_map ${_d}/polygon)
set(_corpus_svg_footprint ${_d}/polygon)
set(_corpus_scene_yaml ${_s}/maps ${_s}/config/tuning/scenes)
set(_corpus_fll ${_s}/config/fuzzy)
set(_corpus_gains ${_s}/config/gains)
set(_corpus_tuning ${_s}/config/tuning)
set(_corpus_bench ${_s}/benchmarks/configs)
# Each target links only the module it fuzzes (a sanitizer build of the scene loaders does not
# wait for the planners).
foreach(t movingai_map movingai_scen ros_yaml pgm png svg_map svg_footprint scene_yaml)
  set(_lib_${t} wmrnav_scene)
endforeach()
set(_lib_fll wmrnav_control)
set(_lib_gains wmrnav_control)
set(_lib_tuning wmrnav_tuning)
set(_lib_bench wmrnav_bench)
set(WMRNAV_FUZZ_TARGETS movingai_map movingai_scen ros_yaml pgm png svg_map svg_footprint
    scene_yaml fll gains tuning bench)
set(WMRNAV_FUZZ_TARGETS ${WMRNAV_FUZZ_TARGETS} PARENT_SCOPE)
foreach(t IN LISTS WMRNAV_FUZZ_TARGETS)
  if(WMRNAV_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${t} fuzz_${t}.cpp ReplayMain.cpp)
  endif()
  target_link_libraries(fuzz_${t} PRIVATE ${_lib_${t}})
  target_compile_definitions(fuzz_${t} PRIVATE WMRNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(fuzz_${t} PRIVATE ${WMRNAV_WARNINGS})
  set(_dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${_corpus_${t}})
  if(WMRNAV_FUZZ)
    add_test(NAME fuzz_smoke_${t}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh $<TARGET_FILE:fuzz_${t}>
              ${WMRNAV_FUZZ_SMOKE_SECONDS} ${CMAKE_CURRENT_SOURCE_DIR}/dict/${t}.dict ${_dirs})
    set_tests_properties(fuzz_smoke_${t} PROPERTIES LABELS "fuzz" TIMEOUT 120
      ENVIRONMENT "WMRNAV_DATA_DIR=${WMRNAV_DATA_DIR}")
  else()
    set(_existing "")
    foreach(d IN LISTS _dirs)
      if(EXISTS ${d})
        list(APPEND _existing ${d})
      endif()
    endforeach()
    add_test(NAME fuzz_replay_${t} COMMAND fuzz_${t} ${_existing})
    set_tests_properties(fuzz_replay_${t} PROPERTIES LABELS "unit;fuzz" TIMEOUT 300
      ENVIRONMENT "WMRNAV_DATA_DIR=${WMRNAV_DATA_DIR}")
  endif()
endforeach()
