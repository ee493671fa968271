// The NLopt backend: SLSQP on the same callbacks. NLopt wants constraints
// as h(x) = 0 and c(x) <= 0 with dense gradients, so each two-sided row
// g_lo <= g(x) <= g_hi becomes an equality (g_lo == g_hi) or one or two
// inequalities, and the sparse Jacobian is scattered into dense rows.
#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "nlp_util.hpp"
#include "spaplan/solvers/nlp.hpp"

namespace spaplan::solvers {

namespace {

// One NLopt constraint: sign * (g[row] - rhs) (<= 0 or == 0).
struct Piece {
  int row = 0;
  double rhs = 0;
  double sign = 1;
};

struct Context {
  const NlpProblem* p = nullptr;
  std::vector<Entry> jac;
  std::vector<Piece> eq, ineq;
  std::size_t n = 0, m = 0;
  // Scratch, reused by every callback.
  std::vector<double> g, jv, grad;
  long long evaluations = 0;
  StopRequest stop;
  std::vector<double> last_x;  // the latest point SLSQP evaluated
};

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  ++c->evaluations;
  // Thrown through NLopt's C++ wrapper, which turns it into a forced stop.
  if (c->stop && c->stop()) throw nlopt::forced_stop();
  std::span<const double> xs(x, n);
  c->last_x.assign(x, x + n);
  if (grad) c->p->gradient(xs, {grad, n});
  return c->p->objective(xs);
}

void pieces_cb(const std::vector<Piece>& pieces, unsigned m, double* result, unsigned n, const double* x,
               double* grad, Context* c) {
  std::span<const double> xs(x, n);
  c->p->constraints(xs, c->g);
  for (unsigned k = 0; k < m; ++k) result[k] = pieces[k].sign * (c->g[pieces[k].row] - pieces[k].rhs);
  if (!grad) return;
  c->p->jacobian(xs, c->jv);
  std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  // Rows of g map to one or two pieces; index them once per call.
  std::vector<std::vector<unsigned>> of_row(c->m);
  for (unsigned k = 0; k < m; ++k) of_row[pieces[k].row].push_back(k);
  for (std::size_t e = 0; e < c->jac.size(); ++e)
    for (unsigned k : of_row[c->jac[e].row]) grad[static_cast<std::size_t>(k) * n + c->jac[e].col] += pieces[k].sign * c->jv[e];
}

void eq_cb(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  pieces_cb(c->eq, m, result, n, x, grad, c);
}

void ineq_cb(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  pieces_cb(c->ineq, m, result, n, x, grad, c);
}

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    case nlopt::ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP: return "FORCED_STOP";
    case nlopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case nlopt::INVALID_ARGS: return "INVALID_ARGS";
    default: return "FAILURE";
  }
}

class NloptSolverImpl : public NlpSolver {
 public:
  std::string name() const override { return "nlopt"; }

  NlpResult solve(const NlpProblem& p, const NlpOptions& o) override {
    const auto t0 = std::chrono::steady_clock::now();
    NlpResult res;
    if (detail::no_time_left(o, "NLopt", res)) return res;
    Context c;
    c.p = &p;
    c.stop = o.stop_requested;
    c.n = static_cast<std::size_t>(p.variable_count());
    c.m = static_cast<std::size_t>(p.constraint_count());
    c.jac = p.jacobian_structure();
    c.g.resize(c.m);
    c.jv.resize(c.jac.size());
    const NlpBounds b = p.bounds();
    for (std::size_t i = 0; i < c.m; ++i) {
      const int row = static_cast<int>(i);
      if (b.g_lo[i] == b.g_hi[i]) {
        c.eq.push_back({row, b.g_lo[i], 1});
        continue;
      }
      if (std::isfinite(b.g_lo[i])) c.ineq.push_back({row, b.g_lo[i], -1});
      if (std::isfinite(b.g_hi[i])) c.ineq.push_back({row, b.g_hi[i], 1});
    }
    std::vector<double> x = p.initial_point();
    for (std::size_t j = 0; j < c.n; ++j) x[j] = std::clamp(x[j], b.x_lo[j], b.x_hi[j]);
    // SLSQP returns the best point it deems feasible, by these tolerances:
    // too tight and it hands back the start. Each row's tolerance is relative
    // to the size of its terms at the start (a row t_c - S = 0 between times
    // of 1000 s has rhs 0 but terms of 1000).
    std::vector<double> row_scale(c.m, 1.0);
    {
      p.jacobian(x, c.jv);
      for (std::size_t e = 0; e < c.jac.size(); ++e) row_scale[c.jac[e].row] += std::abs(c.jv[e] * x[c.jac[e].col]);
    }
    auto tol_of = [&](const std::vector<Piece>& pieces) {
      std::vector<double> t;
      for (const Piece& pc : pieces)
        t.push_back(std::max(o.tolerance, 1e-9) * std::max(std::abs(pc.rhs), row_scale[pc.row]));
      return t;
    };
    nlopt::result rc = nlopt::FAILURE;
    std::string what;
    double f = kInf;
    try {
      nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(c.n));
      opt.set_lower_bounds(b.x_lo);
      opt.set_upper_bounds(b.x_hi);
      opt.set_min_objective(objective_cb, &c);
      if (!c.eq.empty()) opt.add_equality_mconstraint(eq_cb, &c, tol_of(c.eq));
      if (!c.ineq.empty()) opt.add_inequality_mconstraint(ineq_cb, &c, tol_of(c.ineq));
      opt.set_ftol_rel(std::min(o.tolerance, 1e-10));
      opt.set_xtol_rel(std::min(o.tolerance, 1e-10));
      opt.set_maxeval(std::max(1, o.max_iterations) * 10);
      if (o.time_limit) opt.set_maxtime(*o.time_limit);
      rc = opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      // SLSQP often ends so at the optimum: judge the point, not the code.
      rc = nlopt::ROUNDOFF_LIMITED;
    } catch (const nlopt::forced_stop&) {
      rc = nlopt::FORCED_STOP;
    } catch (const std::bad_alloc&) {
      rc = nlopt::OUT_OF_MEMORY;
    } catch (const std::exception& e) {
      rc = nlopt::FAILURE;
      what = e.what();
    }
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    res.iterations = static_cast<int>(c.evaluations);
    if (x.size() != c.n || std::any_of(x.begin(), x.end(), [](double v) { return !std::isfinite(v); })) {
      res.message = "NLopt failed" + (what.empty() ? std::string() : ": " + what);
      return res;
    }
    res.ok = true;
    res.x = x;
    res.objective = p.objective(x);
    res.max_violation = max_violation(p, x);
    // Feasible as far as the tolerances given to SLSQP go.
    double scale = 1;
    for (double r : row_scale) scale = std::max(scale, r);
    const double feasibility = std::max(1e-6, 10 * std::max(o.tolerance, 1e-9) * scale);
    // SLSQP hands back the best point that met its per-row tolerances; its
    // last iterate, converged but a hair outside them, is often better.
    if (c.last_x.size() == c.n && c.last_x != x) {
      const double viol = max_violation(p, c.last_x);
      const double f_last = p.objective(c.last_x);
      if (viol <= feasibility && f_last < res.objective) {
        res.x = c.last_x;
        res.objective = f_last;
        res.max_violation = viol;
      }
    }
    const bool feasible = res.max_violation <= feasibility;
    switch (rc) {
      case nlopt::SUCCESS:
      case nlopt::FTOL_REACHED:
      case nlopt::XTOL_REACHED:
      case nlopt::ROUNDOFF_LIMITED: res.status = feasible ? SolveStatus::Optimal : SolveStatus::Error; break;
      case nlopt::STOPVAL_REACHED:
      case nlopt::MAXEVAL_REACHED: res.status = feasible ? SolveStatus::Feasible : SolveStatus::Error; break;
      case nlopt::MAXTIME_REACHED: res.status = SolveStatus::TimeLimit; break;
      case nlopt::FORCED_STOP: res.status = SolveStatus::Interrupted; break;
      default: res.status = SolveStatus::Error; break;
    }
    res.termination = result_name(rc);
    if (res.status != SolveStatus::Optimal)
      res.message = "NLopt SLSQP stopped with code " + std::to_string(static_cast<int>(rc)) +
                    (feasible ? "" : " at an infeasible point") + (what.empty() ? "" : ": " + what);
    if (o.log)
      o.log("nlopt: SLSQP code " + std::to_string(static_cast<int>(rc)) + ", " + std::to_string(c.evaluations) +
            " evaluations, objective " + std::to_string(res.objective));
    return res;
  }
};

}  // namespace

std::unique_ptr<NlpSolver> make_nlopt_solver() { return std::make_unique<NloptSolverImpl>(); }

}  // namespace spaplan::solvers
