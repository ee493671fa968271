// Solving from Python, and planners written in Python. A solve runs on a
// worker thread with the GIL released; the calling thread waits, polling
// Python's signal handlers, so Ctrl-C stops the solve (its stop flag) and
// then raises KeyboardInterrupt. A Python planner takes the GIL back while
// it runs.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "convert.hpp"

namespace spaplan::python {

namespace {

std::string option_text(const std::string& name, const py::handle& v) {
  // bool before int: Python's True is an int.
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) return py::repr(v).cast<std::string>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  throw InputError("options." + name, fmt::format("expected a bool, number or str, got {}", py::repr(v).cast<std::string>()));
}

double limit_arg(const py::handle& o, const std::string& where) {
  if (o.is_none()) return -1;
  const double x = o.cast<double>();
  if (!std::isfinite(x) || x < 0) throw InputError(where, fmt::format("expected a non-negative finite number, got {}", x));
  return x;
}

SolveSettings settings_of(const std::string& method, const py::object& time_limit, const py::object& node_limit,
                          const py::object& objective, const py::object& dot, const py::dict& options,
                          const py::object& memory_limit_mb, bool deterministic, bool circle_loiters) {
  SolveSettings st;
  st.method = method;
  st.time_limit = limit_arg(time_limit, "time_limit");
  if (!node_limit.is_none()) {
    const long long n = node_limit.cast<long long>();
    if (n < 0) throw InputError("node_limit", fmt::format("expected a non-negative integer, got {}", n));
    st.node_limit = n;
  }
  st.memory_limit_mb = limit_arg(memory_limit_mb, "memory_limit_mb");
  if (st.memory_limit_mb == 0) throw InputError("memory_limit_mb", "expected a positive number");
  st.objective = objective_arg(objective, "objective");
  st.dot = dot_arg(dot, "dot");
  for (const auto& [k, v] : options) {
    const std::string name = py::str(k).cast<std::string>();
    st.options[name] = option_text(name, v);
  }
  st.deterministic = deterministic;
  st.circle_loiters = circle_loiters;
  return st;
}

// Solves on a worker thread; the caller (holding the GIL) waits with it
// released. Only the main thread sees signals: there PyErr_CheckSignals
// runs Python's handler; when it raises (KeyboardInterrupt), the solve is
// told to stop and the exception is raised once it has.
Solution solve_interruptible(const Scenario& s, SolveSettings st) {
  std::atomic<bool> stop{false};
  st.stop = &stop;
  std::optional<Solution> out;
  std::exception_ptr error;
  std::mutex mu;
  std::condition_variable cv;
  bool done = false, interrupted = false;
  {
    py::gil_scoped_release nogil;
    std::thread worker([&] {
      try {
        out = solve(s, st);
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard lock(mu);
      done = true;
      cv.notify_all();
    });
    std::unique_lock lock(mu);
    while (!done) {
      cv.wait_for(lock, std::chrono::milliseconds(50));
      if (done || interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) interrupted = true;  // the error stays set for below
      }
      if (interrupted) stop = true;
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
  return std::move(*out);
}

// What solve returns.
struct Result {
  Solution sol;
  std::string method;
};

void bind_result(py::module_& m) {
  py::class_<Result>(m, "Result", "The outcome of solve (docs/formats.md, \"Certificates\")")
      .def_property_readonly("ok", [](const Result& r) { return r.sol.ok(); },
                             "whether the call worked (False: it failed, `message` says why; no plan, no claim)")
      .def_property_readonly("status", [](const Result& r) { return std::string(r.sol.result.word()); },
                             "error, or what the solve established: optimal, feasible, infeasible, time_limit, "
                             "node_limit, interrupted, memory_limit, unknown")
      .def_property_readonly("plan", [](const Result& r) -> py::object {
        return r.sol.plan() ? py::cast(*r.sol.plan()) : py::none();
      }, "the best plan found, verified (None: none)")
      .def_property_readonly("lower_bound", [](const Result& r) -> py::object {
        return r.sol.ok() ? bound_or_none(r.sol.result.lower_bound) : py::none();
      }, "the proven lower bound on the optimum (None: none proven)")
      .def_property_readonly("message", [](const Result& r) { return r.sol.result.message; })
      .def_property_readonly("seconds", [](const Result& r) { return r.sol.seconds; })
      .def_property_readonly("method", [](const Result& r) { return r.method; })
      .def_property_readonly("stats", [](const Result& r) -> py::object {
        return r.sol.plan() ? to_python(r.sol.plan()->stats) : py::dict();
      }, "the plan's stats (spaplan options lists them per method); {} without a plan")
      .def("__repr__", [](const Result& r) {
        const Plan* p = r.sol.plan();
        return p ? fmt::format("Result(status={:?}, cost={})", r.sol.result.word(), p->cost)
                 : fmt::format("Result(status={:?}, message={:?})", r.sol.result.word(), r.sol.result.message);
      });
}

// A Python planner's view of its call: valid while the call runs (after it,
// should_stop() says True).
struct Context {
  CostKind objective;
  DotSemantics dot;
  const schedule::Termination* stop;
  std::shared_ptr<bool> alive;
  bool should_stop() const { return !*alive || stop->should_stop(); }
};

void bind_context(py::module_& m) {
  py::class_<Context>(m, "PlannerContext", "What a Python planner is told besides the scenario")
      .def_property_readonly("objective", [](const Context& c) { return std::string(mission::to_string(c.objective)); })
      .def_property_readonly("dot", [](const Context& c) { return std::string(mission::to_string(c.dot)); })
      .def("should_stop", &Context::should_stop, "True once the time limit, node limit or Ctrl-C says to return")
      .def("elapsed", [](const Context& c) { return c.stop->elapsed(); }, "seconds since the solve started")
      .def("time_left", [](const Context& c) { return c.stop->time_left(); }, "seconds left, None without a limit");
}

void register_python_planner(const std::string& name, const py::function& fn, const std::string& summary) {
  // Leaked on purpose: the registry keeps its planners for the process's
  // life, and decrementing a Python object after finalization would crash.
  auto* held = new py::object(fn);
  register_heuristic(name, summary, [held](const HeuristicContext& c) -> Orders {
    py::gil_scoped_acquire gil;
    Context ctx{c.objective, c.dot, &c.stop, std::make_shared<bool>(true)};
    struct Expire {
      std::shared_ptr<bool> alive;
      ~Expire() { *alive = false; }
    } expire{ctx.alive};
    py::object returned;
    try {
      returned = (*held)(c.scenario, ctx);
    } catch (py::error_already_set& e) {
      throw InputError("", "the Python function raised " + python_error_text(e));
    } catch (const std::exception& e) {
      throw InputError("", std::string("the Python function could not be called: ") + e.what());
    }
    try {
      return orders_from_python(returned, "orders");
    } catch (py::error_already_set& e) {
      throw InputError("orders", "unreadable: " + python_error_text(e));
    } catch (const py::cast_error& e) {
      throw InputError("orders", std::string("unreadable: ") + e.what());
    }
  });
}

}  // namespace

void bind_solve(py::module_& m) {
  bind_result(m);
  bind_context(m);
  m.def(
      "solve",
      [](const Scenario& s, const std::string& method, const py::object& time_limit, const py::object& node_limit,
         const py::object& objective, const py::object& dot, const py::dict& options, const py::object& memory_limit_mb,
         bool deterministic, bool circle_loiters) {
        SolveSettings st = settings_of(method, time_limit, node_limit, objective, dot, options, memory_limit_mb,
                                       deterministic, circle_loiters);
        return Result{solve_interruptible(s, std::move(st)), method};
      },
      py::arg("scenario"), py::arg("method") = "exact", py::arg("time_limit") = py::none(),
      py::arg("node_limit") = py::none(), py::arg("objective") = py::none(), py::arg("dot") = py::none(),
      py::arg("options") = py::dict(), py::arg("memory_limit_mb") = py::none(), py::arg("deterministic") = false,
      py::arg("circle_loiters") = false,
      "Solves with a named method (methods()) and verifies the plan. Bad input (an unknown method or option, a "
      "spec that does not bind) raises InputError; a method that fails gives ok False with the reason. Ctrl-C "
      "stops the solve and raises KeyboardInterrupt.");
  m.def("methods", &methods, "The methods solve takes: built-in first, then those registered");
  m.def("register_planner", &register_python_planner, py::arg("name"), py::arg("function"), py::arg("summary") = "",
        "Registers function(scenario, context) -> {vehicle: [task | (task, option) ...]} as a method: spaplan times "
        "the orders, verifies and scores them (status feasible, no bound). Raises ValueError for a name not "
        "[a-z0-9_-]+ or already taken.");
}

}  // namespace spaplan::python
