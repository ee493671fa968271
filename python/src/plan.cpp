// Plans in Python: read-only objects over spaplan's Plan, the CLI's plan
// JSON both ways, verification, plans from orders made in Python, and gaps.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>

#include "convert.hpp"

namespace spaplan::python {

namespace {

using schedule::ScheduledObjective;
using schedule::VehiclePlan;
using schedule::Waypoint;

void bind_plan_parts(py::module_& m) {
  py::class_<ScheduledObjective>(m, "ScheduleEntry", "One objective a vehicle flies: when it arrives, starts and ends")
      .def_readonly("task", &ScheduledObjective::task)
      .def_readonly("vehicle", &ScheduledObjective::vehicle)
      .def_readonly("atom", &ScheduledObjective::atom, "the spec's atom (-1: not given)")
      .def_readonly("option", &ScheduledObjective::option, "the task's option for this vehicle (direction, corner)")
      .def_readonly("arrive", &ScheduledObjective::arrive)
      .def_readonly("start", &ScheduledObjective::start)
      .def_readonly("end", &ScheduledObjective::end)
      .def_readonly("loiter", &ScheduledObjective::loiter, "start - arrive")
      .def("__repr__", [](const ScheduledObjective& o) {
        return fmt::format("ScheduleEntry(task={:?}, start={}, end={})", o.task, o.start, o.end);
      });
  py::class_<Waypoint>(m, "Waypoint")
      .def_readonly("x", &Waypoint::x)
      .def_readonly("y", &Waypoint::y)
      .def_readonly("t", &Waypoint::t)
      .def_readonly("kind", &Waypoint::kind, "travel, task or loiter")
      .def_readonly("task", &Waypoint::task);
  py::class_<VehiclePlan>(m, "VehiclePlan", "One vehicle's flight: its objectives in order and its completion time")
      .def_readonly("id", &VehiclePlan::id)
      .def_readonly("completion", &VehiclePlan::completion)
      .def_readonly("schedule", &VehiclePlan::schedule)
      .def_readonly("waypoints", &VehiclePlan::waypoints)
      .def("__repr__", [](const VehiclePlan& v) {
        return fmt::format("VehiclePlan(id={:?}, objectives={}, completion={})", v.id, v.schedule.size(), v.completion);
      });
}

void bind_plan_class(py::module_& m) {
  py::class_<Plan>(m, "Plan", "A timed plan, as the CLI writes it (docs/formats.md)")
      .def_readonly("scenario", &Plan::scenario)
      .def_readonly("spec", &Plan::spec)
      .def_property_readonly("objective", [](const Plan& p) { return std::string(mission::to_string(p.objective)); })
      .def_property_readonly("dot", [](const Plan& p) { return std::string(mission::to_string(p.dot)); })
      .def_readonly("method", &Plan::method)
      .def_readonly("cost", &Plan::cost)
      .def_property_readonly("lower_bound", [](const Plan& p) { return bound_or_none(p.lower_bound); },
                             "the proven lower bound on the optimum, None when none is proven")
      .def_property_readonly("status", [](const Plan& p) { return std::string(schedule::to_string(p.status)); },
                             "optimal, feasible, time_limit, node_limit, interrupted or memory_limit")
      .def_property_readonly("optimal", &Plan::optimal)
      .def_readonly("vehicles", &Plan::vehicles)
      .def_property_readonly("stats", [](const Plan& p) { return to_python(p.stats); })
      .def("to_json", &plan_json, "The plan's JSON text, exactly as `spaplan solve` writes it")
      .def("to_dict", [](const Plan& p) { return to_python(schedule::to_json(p)); })
      .def_static("from_json", &plan_from_json, py::arg("text"), py::arg("source") = "plan",
                  "Reads the CLI's plan JSON; InputError names the JSON path")
      .def("__repr__", [](const Plan& p) {
        return fmt::format("Plan(method={:?}, status={:?}, cost={})", p.method, schedule::to_string(p.status), p.cost);
      });
}

py::object gap_of(double cost, const py::object& bound) {
  if (bound.is_none()) return py::none();
  const double b = bound.cast<double>();
  if (std::isinf(b) && b < 0) return py::none();
  if (!std::isfinite(cost) || !std::isfinite(b)) throw InputError("gap", "expected a finite cost and bound");
  return py::float_(gap(cost, b));
}

}  // namespace

void bind_plan(py::module_& m) {
  bind_plan_parts(m);
  bind_plan_class(m);
  m.def(
      "verify",
      [](const Scenario& s, const Plan& p, const py::object& dot) { return verify(s, p, dot_arg(dot, "dot")); },
      py::arg("scenario"), py::arg("plan"), py::arg("dot") = py::none(),
      "What is wrong with the plan under the SPA semantics (a list of messages; empty: it is valid), for the "
      "plan's objective and `.` as `dot` (None: the scenario's).");
  m.def(
      "plan_from_orders",
      [](const Scenario& s, const py::object& orders, const std::string& method, const py::object& objective,
         const py::object& dot) {
        return plan_from_orders(s, orders_from_python(orders, "orders"), method, objective_arg(objective, "objective"),
                                dot_arg(dot, "dot"));
      },
      py::arg("scenario"), py::arg("orders"), py::arg("method") = "python", py::arg("objective") = py::none(),
      py::arg("dot") = py::none(),
      "A plan from orders {vehicle: [task | (task, option) | (task, option, atom)]}: timed by the earliest timing "
      "every method uses, costed, status feasible, no bound. Raises InputError naming orders.VEHICLE[i] when the "
      "orders are no plan.");
  m.def("gap", &gap_of, py::arg("cost"), py::arg("bound"),
        "(cost - bound) / cost, 0 for a zero cost; None when there is no bound (None or -inf).");
}

}  // namespace spaplan::python
