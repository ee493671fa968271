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
#include "structure.hpp"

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

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One leg: how vehicle v reaches the entry of its k-th objective. Its
// speed, when variable, enters as the pace w = speed_nominal / s in
// [speed / max_speed, speed / min_speed]: the leg then takes
// nominal_time * w seconds (linear) and costs
// d (a speed^2 / w^2 + b w^2 / speed^2) joules (convex in w > 0).
struct Leg {
  int vehicle = 0;
  double distance = 0;
  double speed = 0;         // nominal
  double nominal_time = 0;  // distance / speed
  int pace_var = -1;        // index in x, or -1 (speed fixed at the nominal)
};

// lo <= sum lin <= hi: every row is linear in (t, L, w, E, S, Z).
struct Row {
  std::vector<std::pair<int, double>> lin;
  double lo = 0, hi = 0;
};

double pace_energy(const mission::Vehicle& v, double distance, double w) {
  const double s2 = v.speed * v.speed;
  return distance * (v.power.a * s2 / (w * w) + v.power.b * w * w / s2);
}

class RefineNlp : public solvers::NlpProblem {
 public:
  RefineNlp(const Problem& p, const Assignment& a, const Timing& nominal, const RefineOptions& o,
            const std::vector<std::vector<double>>& dist)
      : p_(p) {
    const auto& m = p.m();
    const int A = p.atom_count();
    std::vector<bool> selected(A, false);
    std::vector<int> vehicle_of(A, -1);
    dur_.assign(A, 0.0);
    for (std::size_t v = 0; v < a.sequences.size(); ++v)
      for (const auto& s : a.sequences[v]) {
        selected[s.atom] = true;
        vehicle_of[s.atom] = static_cast<int>(v);
        dur_[s.atom] = m.options(p.atoms[s.atom].task, static_cast<int>(v))[s.option].duration;
      }
    t_.assign(A, -1);
    l_.assign(A, -1);
    for (int i = 0; i < A; ++i)
      if (selected[i]) {
        t_[i] = add_var(0, solvers::kInf, nominal.start[i]);
        l_[i] = add_var(0, solvers::kInf, nominal.start[i] - nominal.arrive[i]);
      }
    // Arrival: t_i - L_i - (end of the previous objective) - T_nom w = 0.
    for (std::size_t v = 0; v < a.sequences.size(); ++v) {
      const auto& veh = m.vehicle(static_cast<int>(v));
      const auto& seq = a.sequences[v];
      for (std::size_t k = 0; k < seq.size(); ++k) {
        const int atom = seq[k].atom;
        Leg leg;
        leg.vehicle = static_cast<int>(v);
        leg.distance = dist[v][k];
        leg.speed = veh.speed;
        leg.nominal_time = leg.distance > 0 ? leg.distance / veh.speed : 0.0;
        Row r;
        r.lin = {{t_[atom], 1}, {l_[atom], -1}};
        double rhs = k == 0 ? veh.start_time : dur_[seq[k - 1].atom];
        if (k > 0) r.lin.push_back({t_[seq[k - 1].atom], -1});
        if (leg.distance > 0 && veh.min_speed < veh.max_speed) {
          const double lo = veh.speed / veh.max_speed, hi = veh.speed / veh.min_speed;
          const double w0 = o.start_fraction ? lo + *o.start_fraction * (hi - lo) : 1.0;
          leg.pace_var = add_var(lo, hi, w0);
          r.lin.push_back({leg.pace_var, -leg.nominal_time});
        } else {
          rhs += leg.nominal_time;
        }
        r.lo = r.hi = rhs;
        rows_.push_back(r);
        legs_.push_back(leg);
        // Loitering costs the power at the loiter speed per second.
        energy_lin_.resize(x0_.size(), 0.0);
        energy_lin_[l_[atom]] = power(veh, loiter_speed(veh));
      }
    }
    // `.` and `S` exactly as earliest_timing reads them.
    for (const auto& g : detail::selected_gaps(p.term, selected)) {
      if (!g.sync && p.dot == mission::DotSemantics::Assignment) {
        for (int b : g.before)
          for (int c : g.after)
            if (vehicle_of[b] == vehicle_of[c]) rows_.push_back({{{t_[c], 1}, {t_[b], -1}}, dur_[b], solvers::kInf});
        continue;
      }
      double end0 = 0;
      for (int b : g.before) end0 = std::max(end0, nominal.start[b] + dur_[b]);
      const int E = add_var(0, solvers::kInf, end0);
      for (int b : g.before) rows_.push_back({{{E, 1}, {t_[b], -1}}, dur_[b], solvers::kInf});
      for (int c : g.after) rows_.push_back({{{t_[c], 1}, {E, -1}}, g.delay, solvers::kInf});
      if (g.sync && !g.after_init.empty()) {
        const int S = add_var(0, solvers::kInf, nominal.start[g.after_init.front()]);
        for (int c : g.after_init) rows_.push_back({{{t_[c], 1}, {S, -1}}, 0, 0});
      }
    }
    // Windows and `~`, their first starts and latest ends fixed to the
    // atoms attaining them in the nominal timing (timing_differences).
    for (const auto& d : detail::timing_differences(p, a, nominal.start)) {
      if (d.from < 0)
        rows_.push_back({{{t_[d.to], 1}}, d.w, solvers::kInf});
      else if (d.to < 0)
        rows_.push_back({{{t_[d.from], 1}}, -solvers::kInf, -d.w});
      else
        rows_.push_back({{{t_[d.to], 1}, {t_[d.from], -1}}, d.w, solvers::kInf});
    }
    add_objective_rows(p, a, nominal, o);
    lin_cost_.resize(x0_.size(), 0.0);
    energy_lin_.resize(x0_.size(), 0.0);
    for (const Leg& leg : legs_)
      if (leg.pace_var < 0 && leg.distance > 0)
        energy_const_ += leg_energy(m.vehicle(leg.vehicle), leg.distance, leg.speed);
    // Scale the objective to about 1 at the start: SLSQP's stopping tests
    // and Ipopt's are relative, but their first steps are not.
    scale_ = 1;
    scale_ = 1 / std::max(1.0, std::abs(objective(x0_)));
    for (std::size_t i = 0; i < rows_.size(); ++i)
      for (const auto& term : rows_[i].lin) jac_.push_back({static_cast<int>(i), term.first});
    for (const Leg& leg : legs_)
      if (leg.pace_var >= 0) hes_.push_back({leg.pace_var, leg.pace_var});
  }

  int variable_count() const override { return static_cast<int>(x0_.size()); }
  int constraint_count() const override { return static_cast<int>(rows_.size()); }
  solvers::NlpBounds bounds() const override {
    solvers::NlpBounds b{lo_, hi_, {}, {}};
    for (const Row& r : rows_) {
      b.g_lo.push_back(r.lo);
      b.g_hi.push_back(r.hi);
    }
    return b;
  }
  std::vector<double> initial_point() const override { return x0_; }

  double energy(std::span<const double> x) const {
    double e = energy_const_;
    for (std::size_t j = 0; j < x.size(); ++j) e += energy_lin_[j] * x[j];
    for (const Leg& leg : legs_)
      if (leg.pace_var >= 0) e += pace_energy(p_.m().vehicle(leg.vehicle), leg.distance, x[leg.pace_var]);
    return e;
  }
  // What is minimized, in seconds and joules (the solvers see it scaled).
  double unscaled_objective(std::span<const double> x) const {
    double f = time_weight_ * time_const_;
    for (std::size_t j = 0; j < x.size(); ++j) f += time_weight_ * lin_cost_[j] * x[j];
    return f + weight_ * energy(x);
  }
  double objective(std::span<const double> x) const override { return scale_ * unscaled_objective(x); }
  void gradient(std::span<const double> x, std::span<double> g) const override {
    for (std::size_t j = 0; j < x.size(); ++j) g[j] = scale_ * (time_weight_ * lin_cost_[j] + weight_ * energy_lin_[j]);
    for (const Leg& leg : legs_) {
      if (leg.pace_var < 0) continue;
      const auto& veh = p_.m().vehicle(leg.vehicle);
      const double w = x[leg.pace_var], s2 = leg.speed * leg.speed;
      g[leg.pace_var] += scale_ * weight_ * leg.distance * (-2 * veh.power.a * s2 / (w * w * w) + 2 * veh.power.b * w / s2);
    }
  }
  void constraints(std::span<const double> x, std::span<double> g) const override {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      double v = 0;
      for (auto [j, c] : rows_[i].lin) v += c * x[j];
      g[i] = v;
    }
  }
  std::vector<solvers::Entry> jacobian_structure() const override { return jac_; }
  void jacobian(std::span<const double>, std::span<double> values) const override {
    std::size_t k = 0;
    for (const Row& r : rows_)
      for (const auto& term : r.lin) values[k++] = term.second;
  }
  // The rows are linear and each pace enters only its own leg's energy: the
  // Hessian of the Lagrangian is the objective's, diagonal and positive
  // semidefinite (the program is convex).
  std::vector<solvers::Entry> hessian_structure() const override { return hes_; }
  void hessian(std::span<const double> x, double sigma, std::span<const double>,
               std::span<double> values) const override {
    std::size_t k = 0;
    for (const Leg& leg : legs_) {
      if (leg.pace_var < 0) continue;
      const auto& veh = p_.m().vehicle(leg.vehicle);
      const double w = x[leg.pace_var], s2 = leg.speed * leg.speed;
      values[k++] =
          sigma * scale_ * weight_ * leg.distance * (6 * veh.power.a * s2 / (w * w * w * w) + 2 * veh.power.b / s2);
    }
  }

  // A lower bound on the NLP's optimum from any point x (pace > 0), in the
  // objective's own units. f is convex, so f(y) >= f(x) + grad f(x) (y - x)
  // for every y, and minimizing the right side over the NLP's polyhedron is
  // an LP; its row duals then give the Lagrangian dual function's value,
  // which is tighter (second order in x's error). `box` bounds every time
  // variable at some optimum (the cap, or the nominal objective). nullopt
  // when the LP is not solved to optimality.
  std::optional<double> dual_bound(std::span<const double> x, double box, std::optional<double> time_limit) const {
    std::vector<double> g(x.size());
    gradient(x, g);
    solvers::MilpModel lp;
    double gx = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      g[j] /= scale_;
      gx += g[j] * x[j];
      lp.add_continuous(lo_[j], hi_[j], g[j]);
    }
    for (const Row& r : rows_) {
      std::vector<solvers::Term> terms;
      for (auto [j, c] : r.lin) terms.push_back({j, c});
      lp.add_row(std::move(terms), r.lo, r.hi);
    }
    solvers::MilpOptions mo;
    mo.time_limit = time_limit;
    const solvers::MilpResult res = solvers::make_clp_solver()->solve(lp, mo);
    if (!res.ok || res.status != solvers::SolveStatus::Optimal || !std::isfinite(res.objective)) return std::nullopt;
    const double linearized = unscaled_objective(x) + res.objective - gx;
    if (res.row_duals.size() != rows_.size()) return linearized;
    return std::max(linearized, lagrangian_dual(res.row_duals, box));
  }

  // min over the box of f(x) - y^T (A x - b), b the active side of each row
  // (weak duality: at most f at every feasible point in the box). A dual of
  // the wrong sign for a one-sided row is dropped, so any y is valid.
  double lagrangian_dual(const std::vector<double>& y, double box) const {
    const std::size_t n = x0_.size();
    std::vector<double> k(n);
    for (std::size_t j = 0; j < n; ++j) k[j] = time_weight_ * lin_cost_[j] + weight_ * energy_lin_[j];
    double q = time_weight_ * time_const_ + weight_ * energy_const_;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      double yi = y[i];
      if ((yi > 0 && !std::isfinite(rows_[i].lo)) || (yi < 0 && !std::isfinite(rows_[i].hi))) yi = 0;
      if (yi == 0) continue;
      q += yi * (yi > 0 ? rows_[i].lo : rows_[i].hi);
      for (auto [j, c] : rows_[i].lin) k[j] -= yi * c;
    }
    std::vector<int> leg_of(n, -1);
    for (std::size_t l = 0; l < legs_.size(); ++l)
      if (legs_[l].pace_var >= 0) leg_of[legs_[l].pace_var] = static_cast<int>(l);
    for (std::size_t j = 0; j < n; ++j) {
      const double lo = lo_[j], hi = std::isfinite(hi_[j]) ? hi_[j] : box;
      if (leg_of[j] < 0) {
        q += k[j] * (k[j] >= 0 ? lo : hi);
        continue;
      }
      // phi(w) = weight * leg energy + k w, convex: bisect phi' for its
      // minimizer, and bound phi from below by the tangent at the bracket's
      // left end (phi' <= 0 there), which holds up to its right end.
      const Leg& leg = legs_[leg_of[j]];
      const auto& veh = p_.m().vehicle(leg.vehicle);
      const double s2 = leg.speed * leg.speed, d = leg.distance, kj = k[j];
      auto phi = [&](double w) { return weight_ * pace_energy(veh, d, w) + kj * w; };
      auto dphi = [&](double w) { return weight_ * d * (-2 * veh.power.a * s2 / (w * w * w) + 2 * veh.power.b * w / s2) + kj; };
      if (dphi(lo) >= 0) {
        q += phi(lo);
      } else if (dphi(hi) <= 0) {
        q += phi(hi);
      } else {
        double a = lo, b = hi;
        for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
          const double mid = 0.5 * (a + b);
          (dphi(mid) < 0 ? a : b) = mid;
        }
        q += phi(a) + dphi(a) * (b - a);
      }
    }
    return q;
  }

  const std::vector<Leg>& legs() const { return legs_; }

 private:
  // The time cap (energy mode) or the time term of the weighted objective.
  void add_objective_rows(const Problem& p, const Assignment& a, const Timing& nominal, const RefineOptions& o) {
    const bool minmax = p.cost == mission::CostKind::Minmax;
    std::vector<std::pair<int, double>> lasts;  // (t var of the last objective, its duration)
    for (const auto& seq : a.sequences)
      if (!seq.empty()) lasts.push_back({t_[seq.back().atom], dur_[seq.back().atom]});
    lin_cost_.resize(x0_.size(), 0.0);
    if (!o.energy_weight) {
      // The cap: the plan's own time objective may not get worse.
      const double cap = nominal.cost;
      if (minmax) {
        for (auto [t, d] : lasts) rows_.push_back({{{t, 1}}, -solvers::kInf, cap - d});
      } else {
        Row r;
        double rhs = cap;
        for (auto [t, d] : lasts) {
          r.lin.push_back({t, 1});
          rhs -= d;
        }
        r.lo = -solvers::kInf;
        r.hi = rhs;
        if (!r.lin.empty()) rows_.push_back(r);
      }
      weight_ = 1;  // energy only
      time_weight_ = 0;
      return;
    }
    weight_ = *o.energy_weight;
    time_weight_ = 1;
    if (minmax) {
      const int Z = add_var(0, solvers::kInf, nominal.cost);
      for (auto [t, d] : lasts) rows_.push_back({{{Z, 1}, {t, -1}}, d, solvers::kInf});
      lin_cost_.resize(x0_.size(), 0.0);
      lin_cost_[Z] = 1;
    } else {
      for (auto [t, d] : lasts) {
        lin_cost_[t] += 1;
        time_const_ += d;
      }
    }
  }
  int add_var(double lo, double hi, double x0) {
    lo_.push_back(lo);
    hi_.push_back(hi);
    x0_.push_back(std::clamp(x0, lo, hi));
    return static_cast<int>(x0_.size()) - 1;
  }

  const Problem& p_;
  std::vector<double> dur_;
  std::vector<int> t_, l_;
  std::vector<double> lo_, hi_, x0_;
  std::vector<Leg> legs_;
  std::vector<Row> rows_;
  std::vector<double> lin_cost_, energy_lin_;
  double time_const_ = 0, energy_const_ = 0;
  double weight_ = 1, time_weight_ = 0, scale_ = 1;
  std::vector<solvers::Entry> jac_, hes_;
};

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
  const Timing t = detail::timing_with_legs(p, a, leg_time, detail::timing_differences(p, a, nominal.start));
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
