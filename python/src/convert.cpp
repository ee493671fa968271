#include "convert.hpp"

#include <fmt/format.h>

#include <cmath>

#include "spaplan/schedule/problem.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::python {

py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

std::string python_error_text(const py::error_already_set& e) {
  return fmt::format("{}: {}", py::str(e.type().attr("__name__")).cast<std::string>(),
                     py::str(e.value()).cast<std::string>());
}

nlohmann::json from_python(const py::handle& o, const std::string& where) {
  std::string text;
  try {
    // allow_nan=False: JSON has no NaN or infinity, and spaplan reads JSON.
    text = py::module_::import("json").attr("dumps")(o, py::arg("allow_nan") = false).cast<std::string>();
  } catch (py::error_already_set& e) {
    throw InputError(where, "not representable as JSON: " + python_error_text(e));
  }
  return nlohmann::json::parse(text);
}

namespace {

Visit visit_from_python(const py::handle& item, const std::string& at) {
  Visit v;
  if (py::isinstance<py::str>(item)) {
    v.task = item.cast<std::string>();
    return v;
  }
  if (py::isinstance<py::tuple>(item) || py::isinstance<py::list>(item)) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(item);
    const std::size_t n = seq.size();
    if (n >= 1 && n <= 3 && py::isinstance<py::str>(seq[0])) {
      bool ints = true;
      for (std::size_t i = 1; i < n; ++i)
        ints = ints && py::isinstance<py::int_>(seq[i]) && !py::isinstance<py::bool_>(seq[i]);
      if (ints) {
        v.task = seq[0].cast<std::string>();
        if (n >= 2) v.option = seq[1].cast<int>();
        if (n == 3) v.atom = seq[2].cast<int>();
        return v;
      }
    }
  }
  throw InputError(at, fmt::format("expected a task id or (task, option[, atom]), got {}",
                                   py::repr(item).cast<std::string>()));
}

}  // namespace

Orders orders_from_python(const py::handle& o, const std::string& where) {
  if (!py::isinstance<py::dict>(o))
    throw InputError(where, fmt::format("expected a dict {{vehicle id: [task ids]}}, got {}",
                                        py::repr(o).cast<std::string>()));
  Orders orders;
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(o)) {
    if (!py::isinstance<py::str>(key))
      throw InputError(where, fmt::format("expected vehicle ids (str) as keys, got {}", py::repr(key).cast<std::string>()));
    const std::string vid = key.cast<std::string>();
    const std::string at = fmt::format("{}.{}", where, vid);
    if (py::isinstance<py::str>(value) || !py::isinstance<py::sequence>(value))
      throw InputError(at, fmt::format("expected a list of task ids, got {}", py::repr(value).cast<std::string>()));
    std::vector<Visit>& visits = orders[vid];
    std::size_t i = 0;
    for (const auto& item : py::reinterpret_borrow<py::sequence>(value))
      visits.push_back(visit_from_python(item, fmt::format("{}[{}]", at, i++)));
  }
  return orders;
}

std::optional<CostKind> objective_arg(const py::handle& o, const std::string& where) {
  if (o.is_none()) return std::nullopt;
  const auto k = py::isinstance<py::str>(o) ? mission::cost_kind_from_string(o.cast<std::string>()) : std::nullopt;
  if (!k) throw InputError(where, fmt::format("expected \"cumulative\" or \"minmax\", got {}", py::repr(o).cast<std::string>()));
  return k;
}

std::optional<DotSemantics> dot_arg(const py::handle& o, const std::string& where) {
  if (o.is_none()) return std::nullopt;
  const auto d = py::isinstance<py::str>(o) ? mission::dot_from_string(o.cast<std::string>()) : std::nullopt;
  if (!d) throw InputError(where, fmt::format("expected \"completion\" or \"assignment\", got {}", py::repr(o).cast<std::string>()));
  return d;
}

py::object bound_or_none(double lower_bound) {
  if (std::isinf(lower_bound) && lower_bound < 0) return py::none();
  return py::float_(lower_bound);
}

namespace {

// Leaked on purpose: the class must outlive every translation, and a
// py::object destroyed after the interpreter's finalization would crash.
py::object* g_input_error = nullptr;

void raise_input_error(const std::string& message, const std::string& where) {
  py::object e = (*g_input_error)(message);
  e.attr("where") = where;
  PyErr_SetObject(g_input_error->ptr(), e.ptr());
}

std::string loc_text(const spec::SourceLoc& loc) { return fmt::format("spec:{}:{}", loc.line, loc.column); }

}  // namespace

void register_errors(py::module_& m) {
  g_input_error = new py::object(py::exception<InputError>(m, "InputError", PyExc_ValueError));
  (*g_input_error).attr("__doc__") =
      "Bad input (a scenario, spec, plan, orders, method or option): the message names the place "
      "(file, JSON path, spec line:column or orders.VEHICLE[i]) and what was expected; .where holds the place.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e.what(), e.where());
    } catch (const spec::ParseError& e) {
      raise_input_error(e.what(), loc_text(e.loc()));
    } catch (const schedule::BindError& e) {
      raise_input_error(e.what(), loc_text(e.loc()));
    }
  });
}

}  // namespace spaplan::python
