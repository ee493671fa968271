# python/: the Python module `spaplan` (docs/api.md, "Python"), pybind11 bindings
# of the public C++ API (spaplan::spaplan) and of the bench generator.
# Built into build/python/spaplan.cpython-*.so; use it with
# PYTHONPATH=build/python.
pybind11_add_module(spaplan_python
  src/module.cpp
  src/convert.cpp
  src/scenario.cpp
  src/plan.cpp
  src/solve.cpp
)
set_target_properties(spaplan_python PROPERTIES OUTPUT_NAME spaplan LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(spaplan_python PRIVATE spaplan::spaplan spaplan::bench fmt::fmt spaplan_warnings)
