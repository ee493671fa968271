// The Python module `spaplan` (docs/api.md, "Python").
#include "convert.hpp"

PYBIND11_MODULE(spaplan, m) {
  namespace sp = spaplan::python;
  m.doc() = "spaplan: mission planning for teams of vehicles (SPA). Load a scenario, solve it with a named method, "
            "verify plans, time orders made in Python, score gaps, and add planners written in Python.";
  m.attr("__version__") = spaplan::version();
  sp::register_errors(m);
  sp::bind_scenario(m);
  sp::bind_plan(m);
  sp::bind_solve(m);
}
