// The loiter-and-speed NLP of a fixed assignment (docs/algorithms.md,
// "The loiter and speed NLP"). Variables: each objective's start t and
// loiter L, and the pace w = speed / s of each travel leg of positive length
// whose vehicle has a speed range; block ends E and sync instants for
// `.`/`S`; a makespan Z for the weighted minmax objective. Every row is
// linear and the objective convex, so a KKT point is a global optimum for
// the assignment; a dual bound (an LP) confirms it.
#include "spaplan/formulation/refine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "spaplan/solvers/milp.hpp"
#include "spaplan/solvers/nlp.hpp"
#include "refine_nlp.hpp"
#include "timing_rows.hpp"

namespace spaplan::formulation {

using schedule::Assignment;
using schedule::Plan;
using schedule::Problem;
using schedule::Timing;

double power(const mission::Vehicle& v, double speed) { return v.power.a * speed * speed * speed + v.power.b / speed; }

double leg_energy(const mission::Vehicle& v, double distance, double speed) {
  return distance * (v.power.a * speed * speed + v.power.b / (speed * speed));
}

double loiter_speed(const mission::Vehicle& v) {
  // dP/dv = 3 a v^2 - b / v^2 = 0. Without a drag term (a = 0) the power
  // falls with speed: fly as fast as allowed; without b, as slow.
  double s = v.power.a > 0 ? std::pow(std::max(0.0, v.power.b) / (3 * v.power.a), 0.25) : v.max_speed;
  return std::clamp(s, v.min_speed, v.max_speed);
}

namespace {

using namespace refine_detail;

// Energy and total loiter of an assignment flown with the given leg speeds
// and timing.
struct Figures {
  double energy = 0;
  double loiter = 0;
};

Figures figures(const Problem& p, const Assignment& a, const std::vector<std::vector<double>>& dist,
                const std::vector<std::vector<double>>& speed, const Timing& t) {
  Figures f;
  for (std::size_t v = 0; v < a.sequences.size(); ++v) {
    const auto& veh = p.m().vehicle(static_cast<int>(v));
    const double lp = power(veh, loiter_speed(veh));
    for (std::size_t k = 0; k < a.sequences[v].size(); ++k) {
      const int atom = a.sequences[v][k].atom;
      if (dist[v][k] > 0) f.energy += leg_energy(veh, dist[v][k], speed[v][k]);
      const double wait = std::max(0.0, t.start[atom] - t.arrive[atom]);
      f.loiter += wait;
      f.energy += lp * wait;
    }
  }
  return f;
}

nlohmann::json speeds_json(const Problem& p, const std::vector<std::vector<double>>& dist,
                           const std::vector<std::vector<double>>& speed) {
  nlohmann::json j = nlohmann::json::object();
  for (int v = 0; v < p.m().vehicle_count(); ++v) {
    nlohmann::json list = nlohmann::json::array();
    if (v < static_cast<int>(speed.size()))
      for (std::size_t k = 0; k < speed[v].size(); ++k) list.push_back(dist[v][k] > 0 ? nlohmann::json(speed[v][k]) : nlohmann::json());
    j[p.m().vehicle(v).id] = list;
  }
  return j;
}

nlohmann::json lengths_json(const Problem& p, const std::vector<std::vector<double>>& dist) {
  nlohmann::json j = nlohmann::json::object();
  for (int v = 0; v < p.m().vehicle_count(); ++v)
    j[p.m().vehicle(v).id] = v < static_cast<int>(dist.size()) ? nlohmann::json(dist[v]) : nlohmann::json::array();
  return j;
}

// The relative gap between the refined plan's objective and the dual bound
// up to which the plan counts as the global optimum for its assignment.
constexpr double kGlobalGap = 1e-6;

// What the refinement minimizes, evaluated at a plan.
double minimized(const RefineOptions& o, double cost, double energy) {
  return o.energy_weight ? cost + *o.energy_weight * energy : energy;
}

// The certificate of a solve: the solver's own figures, the dual bound and
// whether they make the plan's objective the global optimum.
void certify(RefineResult& res, nlohmann::json& cert, const RefineNlp& nlp, const solvers::NlpResult& r,
             const Problem& p, const RefineOptions& o) {
  cert["status"] = solvers::to_string(r.status);
  if (!r.termination.empty()) cert["termination"] = r.termination;
  cert["iterations"] = r.iterations;
  cert["max_violation"] = r.max_violation;
  if (r.kkt)
    cert["kkt"] = {{"dual_infeasibility", r.kkt->dual_infeasibility},
                   {"constraint_violation", r.kkt->constraint_violation},
                   {"complementarity", r.kkt->complementarity},
                   {"overall_error", r.kkt->overall_error}};
  res.converged = r.status == solvers::SolveStatus::Optimal;
  std::optional<double> left;
  if (o.time_limit) left = std::max(0.0, *o.time_limit - r.seconds);
  // Every time variable of an optimum is at most the cap, or (weighted) the
  // nominal plan's objective, which bounds the optimum's time objective.
  const double box = (o.energy_weight ? res.objective_nominal : res.cost_nominal) * (1 + 1e-6) + 1;
  if (!left || *left > 0) res.dual_bound = nlp.dual_bound(r.x, box, left);
  std::string why;
  if (res.dual_bound) {
    cert["dual_bound"] = *res.dual_bound;
    const double gap = (res.objective - *res.dual_bound) / std::max(1.0, std::abs(res.objective));
    cert["dual_gap"] = gap;
    if (gap > kGlobalGap) why = fmt::format("the dual bound is {:.3g} (relative) below the objective", gap);
  } else {
    why = "no dual bound (its LP was not solved)";
  }
  if (!res.converged) why = fmt::format("{} did not converge ({})", o.backend, solvers::to_string(r.status));
  res.global = why.empty();
  cert["global"] = res.global;
  if (res.global)
    cert["global_for"] = p.timed ? "the assignment, windows and ~ measured from the objectives that attain them in "
                                   "the nominal timing"
                                 : "the assignment";
  else
    cert["not_certified"] = why;
}

}  // namespace

RefineResult refine(const Problem& p, const Assignment& a, const RefineOptions& o, schedule::LoiterPattern pattern) {
  const auto& m = p.m();
  RefineResult res;
  const Timing nominal = schedule::earliest_timing(p, a);
  if (!nominal.feasible) {
    res.message = "refine: the assignment has no timing: " + nominal.reason;
    return res;
  }
  // The verifier's lengths (per-vehicle Dubins legs included).
  const auto dist = detail::leg_distances(p, a);
  res.leg_lengths = dist;
  std::vector<std::vector<double>> nominal_speed(a.sequences.size());
  for (std::size_t v = 0; v < a.sequences.size(); ++v)
    nominal_speed[v].assign(a.sequences[v].size(), m.vehicle(static_cast<int>(v)).speed);
  const Figures nom = figures(p, a, dist, nominal_speed, nominal);
  res.cost_nominal = nominal.cost;
  res.energy_nominal = nom.energy;
  res.loiter_nominal = nom.loiter;
  res.objective_nominal = minimized(o, nominal.cost, nom.energy);
  nlohmann::json cert = {{"backend", o.backend},
                         {"minimized", o.energy_weight ? "time + energy_weight * energy" : "energy"}};
  if (o.energy_weight)
    cert["energy_weight"] = *o.energy_weight;
  else
    cert["time_cap"] = nominal.cost;
  cert["objective_nominal"] = res.objective_nominal;

  auto finish = [&](const Timing& t, const std::vector<std::vector<double>>& speed, const Figures& fig) {
    res.plan = schedule::make_plan(p, a, t);
    res.cost = t.cost;
    res.energy = fig.energy;
    res.loiter = fig.loiter;
    res.objective = minimized(o, t.cost, fig.energy);
    res.leg_speeds = speed;
    for (std::size_t v = 0; v < speed.size(); ++v)
      for (std::size_t k = 0; k < speed[v].size(); ++k)
        if (!(dist[v][k] > 0)) res.leg_speeds[v][k] = kNaN;
    auto& st = res.plan.stats;
    st["energy"] = res.energy;
    st["energy_nominal"] = res.energy_nominal;
    st["loiter"] = res.loiter;
    st["loiter_nominal"] = res.loiter_nominal;
    st["cost_nominal"] = res.cost_nominal;
    st["leg_speeds"] = speeds_json(p, dist, speed);
    st["leg_lengths"] = lengths_json(p, dist);
    if (o.energy_weight) st["energy_weight"] = *o.energy_weight;
    cert["objective"] = res.objective;
    schedule::add_waypoints(p, res.plan, pattern);
    return res;
  };
  auto nominal_fallback = [&](std::string why) {
    finish(nominal, nominal_speed, nom);
    res.ok = false;
    res.converged = res.global = false;
    res.dual_bound.reset();
    res.message = std::move(why);
    cert["status"] = "not_applied";
    cert["message"] = res.message;
    cert["global"] = false;
    for (const char* k : {"dual_bound", "dual_gap", "global_for", "not_certified"}) cert.erase(k);
    res.plan.stats["refine"] = cert;
    res.plan.stats["refine_status"] = "not_applied";
    return res;
  };

  auto solver = solvers::make_nlp_solver(o.backend);
  if (!solver) return nominal_fallback(fmt::format("refine: unknown NLP backend \"{}\"", o.backend));
  RefineNlp nlp(p, a, nominal, o, dist);
  solvers::NlpOptions no;
  no.time_limit = o.time_limit;
  no.log = o.log;
  no.stop_requested = o.stop_requested;
  no.tolerance = 1e-10;
  solvers::NlpResult r = solver->solve(nlp, no);
  const bool usable = r.ok && !r.x.empty() &&
                      (r.status == solvers::SolveStatus::Optimal || r.status == solvers::SolveStatus::Feasible ||
                       ((r.status == solvers::SolveStatus::TimeLimit || r.status == solvers::SolveStatus::Interrupted) &&
                        r.max_violation <= 1e-6));
  if (!usable)
    return nominal_fallback(fmt::format("refine: {} found no usable solution ({}{})", o.backend,
                                        solvers::to_string(r.status), r.message.empty() ? "" : ": " + r.message));

  // Re-time with the chosen speeds: the earliest timing for those legs is
  // exactly consistent, and it can only shorten loiters (each vehicle's
  // total loiter is its completion minus fixed terms), so it never costs
  // energy or time against the NLP's own times.
  std::vector<std::vector<double>> speed = nominal_speed, leg_time(a.sequences.size());
  std::size_t li = 0;
  for (std::size_t v = 0; v < a.sequences.size(); ++v) {
    const auto& veh = m.vehicle(static_cast<int>(v));
    for (std::size_t k = 0; k < a.sequences[v].size(); ++k, ++li) {
      const auto& leg = nlp.legs()[li];
      if (leg.pace_var >= 0) speed[v][k] = std::clamp(veh.speed / r.x[leg.pace_var], veh.min_speed, veh.max_speed);
      leg_time[v].push_back(dist[v][k] > 0 ? dist[v][k] / speed[v][k] : 0.0);
    }
  }
  const Timing t = schedule::earliest_timing(p, a, nullptr, &leg_time);
  if (!t.feasible) return nominal_fallback("refine: the refined speeds admit no timing: " + t.reason);
  const Figures fig = figures(p, a, dist, speed, t);
  // Keep the refinement only when it is at least as good as the nominal plan
  // in the objective it minimized (solver tolerances aside).
  const double tol = 1e-7;
  if (!o.energy_weight) {
    if (t.cost > nominal.cost + tol * std::max(1.0, nominal.cost))
      return nominal_fallback(fmt::format("refine: the refined plan's time objective {:.9g} exceeds the cap {:.9g}",
                                          t.cost, nominal.cost));
    if (fig.energy > nom.energy * (1 + tol))
      return nominal_fallback("refine: the NLP did not lower the energy of the nominal plan");
  } else {
    const double w = *o.energy_weight;
    if (t.cost + w * fig.energy > (nominal.cost + w * nom.energy) * (1 + tol))
      return nominal_fallback("refine: the NLP did not improve on the nominal plan");
  }
  finish(t, speed, fig);
  res.ok = true;
  certify(res, cert, nlp, r, p, o);
  res.plan.stats["refine"] = cert;
  res.plan.stats["refine_status"] = solvers::to_string(r.status);
  res.plan.stats["refine_seconds"] = r.seconds;
  return res;
}

}  // namespace spaplan::formulation

namespace spaplan::formulation::testing {

DerivativeErrors refine_derivative_errors(const Problem& p, const Assignment& a, const RefineOptions& o) {
  DerivativeErrors out;
  const Timing nominal = schedule::earliest_timing(p, a);
  if (!nominal.feasible) return out;
  RefineNlp nlp(p, a, nominal, o, detail::leg_distances(p, a));
  std::vector<double> x = nlp.initial_point();
  const solvers::NlpBounds b = nlp.bounds();
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (std::isfinite(b.x_hi[j])) {
      x[j] = b.x_lo[j] + 0.37 * (b.x_hi[j] - b.x_lo[j]);
      ++out.speed_variables;
    } else {
      x[j] += 3.0 + static_cast<double>(j % 7);
    }
  }
  std::vector<double> lambda(static_cast<std::size_t>(nlp.constraint_count()));
  for (std::size_t i = 0; i < lambda.size(); ++i) lambda[i] = 0.5 - 0.13 * static_cast<double>(i % 9);
  const auto c = solvers::check_derivatives(nlp, x, 0.8, lambda);
  out.gradient = c.gradient;
  out.jacobian = c.jacobian;
  out.hessian = c.hessian;
  return out;
}

}  // namespace spaplan::formulation::testing
