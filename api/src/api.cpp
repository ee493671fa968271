#include "spaplan/spaplan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "spaplan/bench/runner.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/pipeline/pipeline.hpp"
#include "spaplan/pipeline/scenario.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"
#include "spaplan/spec/ast.hpp"

#ifndef SPAPLAN_VERSION_STRING
#define SPAPLAN_VERSION_STRING "unknown"
#endif

namespace spaplan {

const char* version() { return SPAPLAN_VERSION_STRING; }

Scenario load_scenario(const std::string& path, std::vector<std::string>* warnings) {
  std::vector<std::string> w;
  Scenario s = pipeline::load_scenario(path, nullptr, {}, nullptr, &w);
  if (warnings) warnings->insert(warnings->end(), w.begin(), w.end());
  mission::validate(s);
  return s;
}

Scenario scenario_from_json(const nlohmann::json& j, const std::string& source) {
  return mission::parse_scenario_json(j.dump(), source);
}

nlohmann::json to_json(const Scenario& s) { return nlohmann::json::parse(mission::write_scenario_json(s)); }

namespace {

// Marks the atoms of `t` that run when every `+` takes its first branch.
void mark_first_choice(const spec::Term& t, std::vector<bool>& marked) {
  if (t.is_atom()) {
    if (t.atom >= 0 && t.atom < static_cast<int>(marked.size())) marked[t.atom] = true;
    return;
  }
  if (t.op == spec::Op::Alt) {
    if (!t.kids.empty()) mark_first_choice(t.kids.front(), marked);
    return;
  }
  for (const auto& k : t.kids) mark_first_choice(k, marked);
}

}  // namespace

std::vector<Objective> objectives(const Scenario& s) {
  mission::Mission m(s);
  const schedule::Problem p = schedule::bind(m, s.objective, s.dot);
  std::vector<bool> first(p.atom_count(), false);
  mark_first_choice(p.term, first);
  std::vector<Objective> out;
  for (int a = 0; a < p.atom_count(); ++a) {
    Objective o;
    o.atom = a;
    o.task = m.task(p.atoms[a].task).id;
    o.text = p.atoms[a].text;
    for (int v : p.atoms[a].vehicles) o.vehicles.push_back(m.vehicle(v).id);
    o.first_choice = first[a];
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<std::string> methods() { return pipeline::planner_names(); }
const PlannerSpecs* method_specs(const std::string& method) { return pipeline::find_planner(method); }

namespace {

schedule::OptionValues option_values(const SolveSettings& st, const PlannerSpecs& specs) {
  schedule::OptionValues values;
  const auto all = pipeline::planner_options();
  for (const auto& [name, text] : st.options) {
    const pipeline::RegisteredOption* r = pipeline::find_option(all, name);
    if (!r) throw InputError("options." + name, "no method declares an option \"" + name + "\" (see spaplan options)");
    const std::string err = schedule::set_from_text(values, {r->spec}, name, text);
    if (!err.empty()) throw InputError("options." + name, err);
  }
  (void)specs;  // a method ignores the options it does not declare, as on the CLI
  return values;
}

}  // namespace

Solution solve(const Scenario& s, const SolveSettings& st) {
  const PlannerSpecs* specs = pipeline::find_planner(st.method);
  if (!specs)
    throw InputError("method", fmt::format("unknown method \"{}\" (known: {})", st.method,
                                           fmt::join(pipeline::planner_names(), ", ")));
  std::unique_ptr<Planner> planner = pipeline::make_planner(st.method);
  mission::Mission m(s);
  schedule::Problem p = schedule::bind(m, st.objective.value_or(s.objective), st.dot.value_or(s.dot));
  schedule::SolveOptions o;
  o.loiter = st.circle_loiters ? schedule::LoiterPattern::Circle : schedule::LoiterPattern::Hexagon;
  o.values = option_values(st, *specs);
  pipeline::Limits limits;
  limits.time_limit = st.time_limit;
  limits.node_limit = st.node_limit;
  limits.memory_limit_mb = st.memory_limit_mb;
  const schedule::Termination stop = pipeline::termination(limits, st.stop);
  pipeline::Verified v = pipeline::solve_verified(*planner, p, o, stop);
  Solution out;
  out.seconds = v.seconds;
  out.result = std::move(v.result);
  if (out.result.plan) {
    pipeline::finish_stats(*out.result.plan, stop, st.deterministic);
    if (!v.violations.empty()) {
      // Never handed out: a plan that fails the semantics is a bug of its method.
      out.result = schedule::SolveResult::failure(fmt::format("the {} plan fails verification: {}", st.method,
                                                              fmt::join(v.violations, "; ")));
    }
  }
  return out;
}

std::vector<std::string> verify(const Scenario& s, const Plan& plan, std::optional<DotSemantics> dot) {
  mission::Mission m(s);
  schedule::Problem p = schedule::bind(m, plan.objective, dot.value_or(s.dot));
  return schedule::verify(p, plan);
}

namespace {

// The atom of one visit: the one given, else the only atom of the task that
// the vehicle may fly.
int atom_of(const schedule::Problem& p, int task, int v, const Visit& visit, const std::string& at) {
  const mission::Mission& m = p.m();
  auto may_fly = [&](int a) {
    return p.atoms[a].task == task && std::binary_search(p.atoms[a].vehicles.begin(), p.atoms[a].vehicles.end(), v);
  };
  if (visit.atom >= 0) {
    if (visit.atom >= p.atom_count())
      throw InputError(at, fmt::format("atom {} does not exist (the spec has {} atoms)", visit.atom, p.atom_count()));
    if (!may_fly(visit.atom))
      throw InputError(at, fmt::format("atom {} is {}, not {} flown by {}", visit.atom, p.atoms[visit.atom].text,
                                       visit.task, m.vehicle(v).id));
    return visit.atom;
  }
  std::vector<int> cands;
  for (int a = 0; a < p.atom_count(); ++a)
    if (may_fly(a)) cands.push_back(a);
  if (cands.empty()) throw InputError(at, fmt::format("the spec has no objective {} that {} may fly", visit.task, m.vehicle(v).id));
  if (cands.size() > 1)
    throw InputError(at, fmt::format("{}@{} is ambiguous (atoms {}); give the atom", visit.task, m.vehicle(v).id,
                                     fmt::join(cands, ", ")));
  return cands[0];
}

schedule::Assignment assignment_of(const schedule::Problem& p, const Orders& orders) {
  const mission::Mission& m = p.m();
  schedule::Assignment a;
  a.sequences.assign(m.vehicle_count(), {});
  std::vector<bool> selected(p.atom_count(), false);
  for (const auto& [vid, visits] : orders) {
    const int v = m.vehicle_index(vid);
    if (v < 0) throw InputError("orders." + vid, fmt::format("unknown vehicle \"{}\"", vid));
    for (std::size_t i = 0; i < visits.size(); ++i) {
      const Visit& visit = visits[i];
      const std::string at = fmt::format("orders.{}[{}] ({})", vid, i, visit.task);
      const int task = m.task_index(visit.task);
      if (task < 0) throw InputError(at, fmt::format("unknown task \"{}\"", visit.task));
      const int atom = atom_of(p, task, v, visit, at);
      const int n_options = static_cast<int>(m.options(task, v).size());
      if (visit.option < 0 || visit.option >= n_options)
        throw InputError(at, fmt::format("option {} does not exist (expected 0 to {})", visit.option, n_options - 1));
      if (selected[atom]) throw InputError(at, fmt::format("objective {} (atom {}) is flown twice", p.atoms[atom].text, atom));
      selected[atom] = true;
      a.sequences[v].push_back({atom, visit.option});
    }
  }
  const auto errs = schedule::selection_errors(p, selected);
  if (!errs.empty()) throw InputError("orders", fmt::format("{}", fmt::join(errs, "; ")));
  return a;
}

// Timed on `p` itself (its term may be a replan's residual).
Plan orders_plan(const schedule::Problem& p, const Orders& orders, const std::string& method) {
  const schedule::Assignment a = assignment_of(p, orders);
  const schedule::Timing t = schedule::earliest_timing(p, a);
  if (!t.feasible)
    throw InputError("orders", t.truncated ? "no timing found within the timing's branch budget: " + t.reason
                                           : "these orders admit no timing: " + t.reason);
  Plan plan = schedule::make_plan(p, a, t);
  plan.method = method;
  return plan;
}

constexpr double kNoBound = -std::numeric_limits<double>::infinity();

}  // namespace

Plan plan_from_orders(const Scenario& s, const Orders& orders, const std::string& method,
                      std::optional<CostKind> objective, std::optional<DotSemantics> dot) {
  mission::Mission m(s);
  schedule::Problem p = schedule::bind(m, objective.value_or(s.objective), dot.value_or(s.dot));
  return plan_from_orders(p, orders, method);
}

Plan plan_from_orders(const schedule::Problem& p, const Orders& orders, const std::string& method,
                      schedule::LoiterPattern loiter) {
  Plan plan = orders_plan(p, orders, method);
  // Orders made elsewhere prove nothing: feasible, no bound.
  schedule::finish_plan(p, plan, Status::Feasible, kNoBound, loiter);
  return plan;
}

namespace {

class HeuristicPlanner final : public Planner {
 public:
  HeuristicPlanner(std::string name, std::string summary, Heuristic h)
      : name_(std::move(name)), summary_(std::move(summary)), h_(std::move(h)) {}
  PlannerSpecs specs() const override {
    PlannerSpecs s;
    s.name = name_;
    s.summary = summary_;
    return s;
  }
  schedule::SolveResult solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                              const schedule::Termination& stop) override {
    const Scenario& s = p.m().scenario();
    Orders orders;
    try {
      orders = h_(HeuristicContext{s, p.cost, p.dot, stop});
    } catch (const InputError& e) {
      return schedule::SolveResult::failure(fmt::format("{}: {}", name_, e.what()));
    }
    Plan plan;
    try {
      plan = orders_plan(p, orders, name_);
    } catch (const InputError& e) {
      return schedule::SolveResult::failure(fmt::format("{} returned orders that are no plan: {}", name_, e.what()));
    }
    // A plan returned after the stop fired is kept, under the stop's status.
    const Status st = stop.should_stop() ? stop.reason() : Status::Feasible;
    schedule::finish_plan(p, plan, st, kNoBound, o.loiter);
    return schedule::result_of(std::move(plan));
  }

 private:
  std::string name_, summary_;
  Heuristic h_;
};

}  // namespace

void register_heuristic(const std::string& name, const std::string& summary, Heuristic heuristic) {
  if (!heuristic) throw std::invalid_argument("register_heuristic: no function");
  pipeline::register_planner([name, summary, heuristic] { return std::make_unique<HeuristicPlanner>(name, summary, heuristic); });
}

double cost_of(CostKind k, const std::vector<double>& completion) { return schedule::cost_of(k, completion); }

// The one definition bench, gap reports and the API share.
double gap(double cost, double lower_bound) { return bench::gap_to(cost, lower_bound); }

std::string plan_json(const Plan& p) { return schedule::write_plan_json(p); }

Plan plan_from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, std::string("not JSON: ") + e.what());
  }
  return schedule::plan_from_json(j, source);
}

}  // namespace spaplan
