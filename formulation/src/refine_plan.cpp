// Refining a solved plan and certifying it: the request read from the
// options, a plan's assignment and energy, the max-speed lower bound, and
// the plan's certificate after the refinement (docs/algorithms.md, "The
// loiter and speed NLP").
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/formulation/refine.hpp"

namespace spaplan::formulation {

using schedule::Assignment;
using schedule::Plan;
using schedule::Problem;
using schedule::Status;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

RefineRequest refine_request(const schedule::SolveOptions& o) {
  RefineRequest req;
  const auto backend = o.values.get_choice("refine");
  const auto w = o.values.get_double("energy_weight");
  if (backend && *backend != "none" && *backend != "ipopt" && *backend != "nlopt") {
    req.error = fmt::format("--refine: unknown NLP backend \"{}\" (expected ipopt, nlopt or none)", *backend);
    return req;
  }
  if (w && !(std::isfinite(*w) && *w >= 0)) {
    req.error = fmt::format("--energy-weight: expected a non-negative number, got \"{}\"", *w);
    return req;
  }
  if (backend && *backend == "none") {
    if (w) req.error = "--energy-weight needs a refinement: give --refine ipopt or nlopt";
    return req;
  }
  if (!backend && !w) return req;
  RefineOptions ro;
  ro.backend = backend ? *backend : "ipopt";  // a weight alone means refining with the default backend
  ro.energy_weight = w;
  if (o.log) ro.log = o.log;
  req.options = ro;
  return req;
}

double plan_energy(const Problem& p, const Plan& plan) {
  const auto& m = p.m();
  double e = 0;
  for (const auto& vp : plan.vehicles) {
    const int v = m.vehicle_index(vp.id);
    if (v < 0) continue;
    const auto& veh = m.vehicle(v);
    mission::Point pos = veh.position;
    double ready = veh.start_time;
    for (const auto& so : vp.schedule) {
      const int task = m.task_index(so.task);
      if (task < 0 || so.option < 0 || so.option >= static_cast<int>(m.options(task, v).size())) continue;
      const auto& opt = m.options(task, v)[so.option];
      const double d = m.travel_distance(v, pos, opt.entry);
      if (d > 0) {
        const double dt = so.arrive - ready;
        const double s = dt > 0 ? std::clamp(d / dt, veh.min_speed, veh.max_speed) : veh.max_speed;
        e += leg_energy(veh, d, s);
      }
      e += power(veh, loiter_speed(veh)) * std::max(0.0, so.start - so.arrive);
      pos = opt.exit;
      ready = so.end;
    }
  }
  return e;
}

Assignment assignment_of(const Problem& p, const Plan& plan) {
  const auto& m = p.m();
  Assignment a;
  a.sequences.resize(m.vehicle_count());
  for (const auto& vp : plan.vehicles) {
    const int v = m.vehicle_index(vp.id);
    if (v < 0) continue;
    for (const auto& so : vp.schedule) {
      int atom = so.atom;
      if (atom < 0) {
        const int task = m.task_index(so.task);
        for (int i = 0; i < p.atom_count() && atom < 0; ++i)
          if (p.atoms[i].task == task &&
              std::binary_search(p.atoms[i].vehicles.begin(), p.atoms[i].vehicles.end(), v))
            atom = i;
      }
      if (atom >= 0) a.sequences[v].push_back({atom, so.option});
    }
  }
  return a;
}

SpeedBound max_speed_bound(const Problem& p, double nominal_bound, const schedule::Termination& stop,
                           long long node_budget) {
  SpeedBound b;
  const auto& m = p.m();
  bool faster = false;
  for (int v = 0; v < m.vehicle_count(); ++v)
    if (m.vehicle(v).max_speed > m.vehicle(v).speed) faster = true;
  if (!faster) {
    // No vehicle can fly faster than the nominal problem assumes: its
    // bound is one for every speed the verifier accepts.
    b.value = nominal_bound;
    b.by = std::isfinite(nominal_bound) ? "nominal" : "none";
    b.stats = {{"status", "not_needed"}, {"lower_bound", b.value}};
    return b;
  }
  if (stop.should_stop(-1)) {
    b.stats = {{"status", "not_run"}};
    return b;
  }
  // Travel at max speed is the fastest the verifier accepts and loitering
  // absorbs any slack, so every plan of the variable-speed problem is one
  // of this problem, with the same cost: its optimum (or any proven bound
  // on it) bounds the variable-speed optimum.
  const mission::Mission fast = m.at_max_speed();
  Problem q = p;
  q.mission = &fast;
  const schedule::Termination budget = stop | schedule::Termination::node_limit(node_budget);
  const bnb::SearchResult sr = bnb::tree_search(q, {}, budget);
  b.stats = {{"status", schedule::status_word(sr.call, sr.status)}, {"nodes", sr.stats.nodes}, {"seconds", sr.stats.seconds}};
  switch (sr.status) {
    case Status::Optimal: b.value = sr.timing ? sr.timing->cost : sr.lower_bound; break;
    case Status::Feasible:
    case Status::NodeLimit:
    case Status::TimeLimit:
    case Status::Interrupted:
    case Status::MemoryLimit: b.value = sr.lower_bound; break;
    case Status::Infeasible:  // a plan exists: nothing to trust here
    case Status::Unknown: b.value = -kInf; break;
  }
  if (sr.call == schedule::CallStatus::Error) b.value = -kInf;  // a failed search proves nothing
  if (!(std::isfinite(b.value) && b.value > 0)) b.value = -kInf;
  b.by = std::isfinite(b.value) ? "max_speed_search" : "none";
  b.stats["lower_bound"] = b.value;  // null when none
  return b;
}

std::string refine_plan(const Problem& p, Plan& plan, const schedule::SolveOptions& o,
                        const schedule::Termination& stop) {
  RefineRequest req = refine_request(o);
  if (!req.error.empty()) return req.error;
  if (!req.options) return "";
  RefineOptions ro = *req.options;
  ro.time_limit = stop.time_left();
  // should_stop(-1): the interrupt flag and the clock, not the node budget.
  ro.stop_requested = [&stop] { return stop.should_stop(-1); };
  // The assignment stage's certificate holds for nominal speeds only: it is
  // kept apart, and the plan's own is made for variable speeds below.
  const Status assignment_status = plan.status;
  const double nominal_bound = plan.lower_bound;
  const std::string assignment_proof = plan.stats.value("proved_by", "none");
  plan.stats["assignment"] = {{"status", schedule::to_string(plan.status)},
                              {"cost", plan.cost},
                              {"lower_bound", plan.lower_bound},
                              {"optimal", plan.optimal()},
                              {"proved_by", assignment_proof}};
  plan.stats["lower_bound_nominal"] = nominal_bound;
  std::string note;
  RefineResult r = refine(p, assignment_of(p, plan), ro, o.loiter);
  if (r.ok) {
    plan.vehicles = std::move(r.plan.vehicles);
    plan.cost = r.cost;
    for (auto it = r.plan.stats.begin(); it != r.plan.stats.end(); ++it) plan.stats[it.key()] = it.value();
  } else {
    plan.stats["refine"] = r.plan.stats.contains("refine")
                               ? r.plan.stats["refine"]
                               : nlohmann::json{{"backend", ro.backend}, {"status", "not_applied"}, {"global", false}};
    plan.stats["refine_status"] = "not_applied";
    note = r.message;
  }

  SpeedBound b = max_speed_bound(p, nominal_bound, stop);
  const double tol = 1e-9 * std::max(1.0, std::abs(plan.cost));
  if (b.value > plan.cost + tol) {
    // A bound above a verified plan's cost proves a defect, not a bound.
    note += fmt::format("{}refine: the max-speed bound {:.9g} exceeds the plan's cost {:.9g}; no bound is reported",
                        note.empty() ? "" : "; ", b.value, plan.cost);
    b.value = -kInf;
    b.by = "none";
  }
  const bool proved = b.by != "none" && b.value >= plan.cost - tol;
  plan.lower_bound = std::min(b.value, plan.cost);
  plan.status = proved ? Status::Optimal : assignment_status == Status::Optimal ? Status::Feasible : assignment_status;
  plan.stats["proved_by"] = !proved ? "none" : b.by == "nominal" ? assignment_proof : b.by;
  plan.stats["lower_bound_by"] = b.by;
  // Flat, like the stages' figures (bnb_nodes, ...), so that --deterministic
  // drops the wall-clock one.
  for (auto it = b.stats.begin(); it != b.stats.end(); ++it) plan.stats["max_speed_" + it.key()] = it.value();
  return note;
}

std::vector<schedule::OptionSpec> refine_option_specs() {
  using schedule::OptionType;
  schedule::OptionSpec backend;
  backend.name = "refine";
  backend.flag = "--refine";
  backend.type = OptionType::Choice;
  backend.choices = {"ipopt", "nlopt", "none"};
  backend.default_text = "none";
  backend.help = "Refine loiters and leg speeds with an NLP (methods milp, exact; default none)";
  schedule::OptionSpec weight;
  weight.name = "energy_weight";
  weight.flag = "--energy-weight";
  weight.type = OptionType::Double;
  weight.min = 0;
  weight.default_text = "none";
  weight.help = "Refine to minimize time objective + W * energy (J) instead of energy under the time cap";
  return {backend, weight};
}

std::vector<schedule::StatSpec> refine_stat_specs() {
  using schedule::StatKind;
  return {{"refine", StatKind::Object, "the refinement's certificate (backend, status, what was minimized)"},
          {"refine_status", StatKind::Text, "the NLP's status, or not_applied"},
          {"refine_seconds", StatKind::Seconds, "time in the NLP"},
          {"assignment", StatKind::Object, "the assignment stage's certificate before the refinement"},
          {"lower_bound_nominal", StatKind::Number, "the assignment stage's bound (nominal speeds)"},
          {"lower_bound_by", StatKind::Text, "what proved the bound under variable speeds"},
          {"max_speed_status", StatKind::Text, "status of the max-speed bound search"},
          {"max_speed_nodes", StatKind::Count, "nodes of the max-speed bound search"},
          {"max_speed_seconds", StatKind::Seconds, "time in the max-speed bound search"},
          {"max_speed_lower_bound", StatKind::Number, "the max-speed bound (null: none)"},
          {"energy", StatKind::Number, "the refined plan's energy (J)"},
          {"energy_nominal", StatKind::Number, "the nominal plan's energy (J)"},
          {"loiter", StatKind::Number, "the refined plan's total loiter (s)"},
          {"loiter_nominal", StatKind::Number, "the nominal plan's total loiter (s)"},
          {"cost_nominal", StatKind::Number, "the nominal plan's cost"},
          {"leg_speeds", StatKind::Object, "each leg's speed by vehicle in flight order (null: a leg of length 0)"},
          {"leg_lengths", StatKind::Object, "each leg's length by vehicle in flight order"},
          {"energy_weight", StatKind::Number, "the weight of energy in the minimized objective"}};
}

}  // namespace spaplan::formulation
