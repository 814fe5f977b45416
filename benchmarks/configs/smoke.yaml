# Smoke sweep run by the test suite (tests/bench): two shipped scenes, A*, A* + B-spline and
# three stock planners, a few short runs. Must finish well under two minutes on 2 cores.
name: smoke
time_limit: 0.5
memory_limit: 2048
runs: 2
seed: 7
planner_configs:
  RRTConnect:
    type: geometric::RRTConnect
  RRTConnectSimplified:
    type: wmrnav::Simplified(geometric::RRTConnect)
  RRTstar:
    type: geometric::RRTstar
    range: 1.0
  PRMstar:
    type: geometric::PRMstar
scenes:
  - file: ../../maps/default.yaml
  - file: ../../maps/office.yaml
