# cmake -P script: installs the build into a scratch prefix, MOVES the prefix, then, from another
# directory with a clean environment (no LD_LIBRARY_PATH, no WMRNAV_* variables), runs the
# installed CLI (--version, plan, track, tune with its default config), imports the installed
# Python package, and builds + runs a downstream project against the moved prefix with
# find_package(wmrnav). Proves: RUNPATH on executables, data found relative to the library,
# relocatable wmrnavConfig.cmake (wmrnav_PLUGIN_DIR), plugins found next to the library.
set(staged "${WORK_DIR}/staged")
set(prefix "${WORK_DIR}/moved/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/moved" "${WORK_DIR}/elsewhere" "${WORK_DIR}/home")

function(run)
  cmake_parse_arguments(R "" "EXPECT" "" ${ARGN})
  execute_process(COMMAND ${R_UNPARSED_ARGUMENTS} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err WORKING_DIRECTORY "${WORK_DIR}/elsewhere")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${R_UNPARSED_ARGUMENTS}\n${out}\n${err}")
  endif()
  if(R_EXPECT AND NOT out MATCHES "${R_EXPECT}")
    message(FATAL_ERROR "output of ${R_UNPARSED_ARGUMENTS} lacks '${R_EXPECT}':\n${out}\n${err}")
  endif()
  message(STATUS "${R_UNPARSED_ARGUMENTS}\n${out}")
endfunction()

run(${CMAKE_COMMAND} --install "${WMRNAV_BUILD_DIR}" --prefix "${staged}")
file(RENAME "${staged}" "${prefix}")
if(EXISTS "${staged}")
  message(FATAL_ERROR "the staged prefix still exists after the move")
endif()

# No checkout path for data in the installed binaries (they must find share/wmrnav at run time).
foreach(f "${prefix}/bin/wmrnav" "${prefix}/lib/libwmrnav.so")
  file(STRINGS "${f}" hits REGEX "${SOURCE_DIR}/(config|python|maps)")
  if(hits)
    message(FATAL_ERROR "${f} has the source tree compiled in: ${hits}")
  endif()
endforeach()

set(clean /usr/bin/env -i PATH=/usr/bin:/bin HOME=${WORK_DIR}/home LANG=C.UTF-8)
set(wmrnav ${clean} "${prefix}/bin/wmrnav")
set(share "${prefix}/share/wmrnav")
run(${wmrnav} --version EXPECT "wmrnav [0-9]+\\.[0-9]+\\.[0-9]+")
run(${wmrnav} plan "${share}/maps/default.yaml" --json "${WORK_DIR}/elsewhere/plan.json")
run(${wmrnav} track "${share}/maps/default.yaml")
run(${wmrnav} tune --generations 2 --population 4 --threads 1 --out "${WORK_DIR}/elsewhere/g.yaml"
    --quiet)
if(NOT EXISTS "${WORK_DIR}/elsewhere/g.yaml")
  message(FATAL_ERROR "tune wrote no gains file")
endif()
# bench --report from the moved prefix: wmrnav::AStar by name and the report script found next to
# the library, the database's version column filled in.
file(WRITE "${WORK_DIR}/elsewhere/tiny.yaml" "name: tiny\ntime_limit: 1.0\nruns: 1\n"
     "planner_configs:\n  AStar: {type: wmrnav::AStar, resolution: 0.25}\n"
     "scenes:\n  - file: ${share}/maps/default.yaml\n")
run(${wmrnav} bench tiny.yaml --out bench --report report --quiet EXPECT "report ")
if(NOT EXISTS "${WORK_DIR}/elsewhere/report/index.html")
  message(FATAL_ERROR "bench --report wrote no index.html")
endif()
foreach(script bench_report.py bench_summary.py track_report.py plot_tracking.py plot_ga.py
               ga_experiment.py)
  if(NOT EXISTS "${share}/python/${script}")
    message(FATAL_ERROR "python tool ${script} not installed")
  endif()
endforeach()

if(WITH_PYTHON)
  file(WRITE "${WORK_DIR}/check.py" [=[
import os, sys
import wmrnav
share = wmrnav.share_dir()
assert share.startswith(sys.argv[1]), share
assert "wmrnav::AStar" in wmrnav.planners() and "fuzzy" in wmrnav.controllers()
r = wmrnav.plan(wmrnav.load_scene(os.path.join(share, "maps", "default.yaml")), time=5)
assert r.solved, r.status
print("python ok: %s, %.2f m" % (wmrnav.__file__, r.metrics["smoothed"]["length"]))
]=])
  run(${clean} PYTHONPATH=${prefix}/lib/python3/dist-packages /usr/bin/python3
      "${WORK_DIR}/check.py" "${prefix}" EXPECT "python ok: ${prefix}")
endif()

run(${clean} ${CMAKE_COMMAND} -S "${CONSUMER_SRC}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    -DEXPECTED_PLUGIN_DIR=${prefix}/lib/wmrnav/plugins)
run(${clean} ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run(${clean} "${WORK_DIR}/build/consumer" EXPECT "consumer: Exact solution")
