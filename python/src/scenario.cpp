// Scenarios in Python: read-only objects over spaplan's Scenario (edit one
// through its dict: to_dict, change, scenario_from_dict, which validates).
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "spaplan/bench/generator.hpp"

namespace spaplan::python {

namespace {

py::tuple point(mission::Point p) { return py::make_tuple(p.x, p.y); }

py::list points(const std::vector<mission::Point>& ps) {
  py::list out;
  for (const auto& p : ps) out.append(point(p));
  return out;
}

std::string path_text(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

Scenario load(const py::handle& path) {
  std::vector<std::string> warnings;
  Scenario s = load_scenario(path_text(path), &warnings);
  // Import warnings (a UxAS folder's skipped messages) as Python warnings.
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const auto& w : warnings) warn(w);
  return s;
}

Scenario from_dict(const py::handle& d, const std::string& source) {
  if (!py::isinstance<py::dict>(d))
    throw InputError(source, fmt::format("expected a dict, got {}", py::repr(d).cast<std::string>()));
  return scenario_from_json(from_python(d, source), source);
}

void bind_scenario_parts(py::module_& m) {
  py::class_<mission::Vehicle>(m, "Vehicle", "A vehicle of a scenario (docs/formats.md)")
      .def_property_readonly("id", [](const mission::Vehicle& v) { return v.id; })
      .def_property_readonly("position", [](const mission::Vehicle& v) { return point(v.position); }, "(x, y) in m")
      .def_property_readonly("speed", [](const mission::Vehicle& v) { return v.speed; }, "nominal speed, m/s")
      .def_property_readonly("min_speed", [](const mission::Vehicle& v) { return v.min_speed; })
      .def_property_readonly("max_speed", [](const mission::Vehicle& v) { return v.max_speed; })
      .def_property_readonly("start_time", [](const mission::Vehicle& v) { return v.start_time; })
      .def("__repr__", [](const mission::Vehicle& v) {
        return fmt::format("Vehicle(id={:?}, position=({}, {}), speed={})", v.id, v.position.x, v.position.y, v.speed);
      });
  py::class_<mission::Task>(m, "Task", "A task of a scenario (docs/formats.md)")
      .def_property_readonly("id", [](const mission::Task& t) { return t.id; })
      .def_property_readonly("kind", [](const mission::Task& t) { return std::string(mission::to_string(t.kind)); },
                             "point, line, area or loiter")
      .def_property_readonly("position", [](const mission::Task& t) { return point(t.position); },
                             "(x, y) of a point or loiter task")
      .def_property_readonly("path", [](const mission::Task& t) { return points(t.path); }, "a line task's polyline")
      .def_property_readonly("polygon", [](const mission::Task& t) { return points(t.polygon); }, "an area task's polygon")
      .def_property_readonly("duration", [](const mission::Task& t) { return t.duration; },
                             "seconds, or None when derived from the geometry")
      .def_property_readonly("vehicles", [](const mission::Task& t) { return t.vehicles; },
                             "eligible vehicle ids (empty: all)")
      .def("__repr__", [](const mission::Task& t) {
        return fmt::format("Task(id={:?}, kind={:?}, position=({}, {}))", t.id, mission::to_string(t.kind), t.position.x,
                           t.position.y);
      });
}

}  // namespace

void bind_scenario(py::module_& m) {
  bind_scenario_parts(m);
  py::class_<Scenario>(m, "Scenario", "A validated scenario: vehicles, tasks, the SPA spec, the objective")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("vehicles", [](const Scenario& s) { return s.vehicles; }, "list of Vehicle (copies)")
      .def_property_readonly("tasks", [](const Scenario& s) { return s.tasks; }, "list of Task (copies)")
      .def_property_readonly("spec", [](const Scenario& s) { return s.spec; }, "the SPA term")
      .def_property_readonly("objective", [](const Scenario& s) { return std::string(mission::to_string(s.objective)); },
                             "cumulative or minmax")
      .def_property_readonly("dot", [](const Scenario& s) { return std::string(mission::to_string(s.dot)); },
                             "completion or assignment: the meaning of `.`")
      .def_property_readonly("travel", [](const Scenario& s) { return std::string(mission::to_string(s.travel)); })
      .def(
          "to_dict", [](const Scenario& s) { return to_python(to_json(s)); },
          "The scenario file's JSON (docs/formats.md) as a dict; scenario_from_dict reads it back")
      .def(
          "to_json", [](const Scenario& s) { return mission::write_scenario_json(s); },
          "The scenario file's JSON text, as `spaplan generate` writes it")
      .def("__repr__", [](const Scenario& s) {
        return fmt::format("Scenario(name={:?}, vehicles={}, tasks={}, spec={:?}, objective={:?})", s.name,
                           s.vehicles.size(), s.tasks.size(), s.spec, mission::to_string(s.objective));
      });

  m.def("load_scenario", &load, py::arg("path"),
        "Reads and validates a scenario file (JSON) or a folder of UxAS messages (with the cfg beside it). "
        "Import warnings become Python warnings; bad input raises InputError naming the place.");
  m.def("scenario_from_dict", &from_dict, py::arg("d"), py::arg("source") = "scenario",
        "A scenario from a dict of the scenario file's format (docs/formats.md), validated; errors name the JSON "
        "path under `source`.");
  m.def(
      "generate",
      [](const std::string& family, int vehicles, int tasks, std::uint64_t seed) {
        try {
          return bench::generate({family, vehicles, tasks, seed});
        } catch (const std::invalid_argument& e) {
          throw InputError("generate", e.what());  // as `spaplan generate` says it
        }
      },
      py::arg("family"), py::arg("vehicles"), py::arg("tasks"), py::arg("seed") = 1,
      "The seeded instance `spaplan generate` writes (name FAMILY-vV-tT-sSEED): the same scenario on every machine. "
      "Raises InputError for an unknown family or sizes out of range.");
  py::class_<Objective>(m, "Objective", "An atomic objective of the spec, for a heuristic to assign")
      .def_readonly("atom", &Objective::atom, "its index in written order (the third item of an order entry)")
      .def_readonly("task", &Objective::task)
      .def_readonly("text", &Objective::text, "as written: A@v1 or A")
      .def_readonly("vehicles", &Objective::vehicles, "the vehicles that may fly it")
      .def_readonly("first_choice", &Objective::first_choice,
                    "in the selection where every `+` takes its first alternative")
      .def("__repr__", [](const Objective& o) { return fmt::format("Objective({:?}, atom={})", o.text, o.atom); });
  m.def("objectives", &objectives, py::arg("scenario"),
        "The spec's atomic objectives in written order, with the vehicles that may fly each; first_choice marks "
        "one valid selection (each `+` takes its first alternative).");
  m.def("families", [] { return bench::family_names(); }, "The generator's families, in the order --help lists them");
}

}  // namespace spaplan::python
