# The module map (docs/ARCHITECTURE.md) against the tree: declared DEPS = includes, OMPL headers
# only in the OMPL-facing modules, no oversized files under src/ (tools/check-architecture.py).
add_test(NAME architecture_module_deps
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check-architecture.py ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_module_deps PROPERTIES LABELS unit TIMEOUT 60)
