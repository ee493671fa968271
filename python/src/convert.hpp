// What the binding files share: JSON <-> Python objects, orders from Python,
// the words of spaplan's enums, and the InputError translation.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "spaplan/spaplan.hpp"

namespace spaplan::python {

namespace py = pybind11;

// JSON to Python (dict, list, str, int, float, bool, None) and back, through
// Python's json module: the same numbers both ways.
py::object to_python(const nlohmann::json& j);
nlohmann::json from_python(const py::handle& o, const std::string& where);

// "TypeError: message", without the traceback error_already_set::what() adds.
std::string python_error_text(const py::error_already_set& e);

// {vehicle: [task | (task, option) | (task, option, atom), ...]}; throws
// InputError naming `where`[vehicle][i] for anything else.
Orders orders_from_python(const py::handle& o, const std::string& where);

// The words of the file format and the CLI; None / absent: nullopt. Throws
// InputError naming `where` for another word.
std::optional<CostKind> objective_arg(const py::handle& o, const std::string& where);
std::optional<DotSemantics> dot_arg(const py::handle& o, const std::string& where);

// -inf (no bound) as None.
py::object bound_or_none(double lower_bound);

// spaplan.InputError (a ValueError with the located message; .where holds
// the place), and the translation of every spaplan input error into it.
void register_errors(py::module_& m);

void bind_scenario(py::module_& m);
void bind_plan(py::module_& m);
void bind_solve(py::module_& m);

}  // namespace spaplan::python
