// The refinement's NLP (refine.cpp): legs, rows and the convex program in
// pace variables. Private to formulation/.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "spaplan/formulation/refine.hpp"
#include "spaplan/solvers/milp.hpp"
#include "spaplan/solvers/nlp.hpp"
#include "spaplan/schedule/structure.hpp"
#include "timing_rows.hpp"

namespace spaplan::formulation::refine_detail {

using schedule::Assignment, schedule::Plan, schedule::Problem, schedule::Timing;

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

inline double pace_energy(const mission::Vehicle& v, double distance, double w) {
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
    for (const auto& g : schedule::structure::gaps(p.term, selected)) {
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

}  // namespace spaplan::formulation::refine_detail
