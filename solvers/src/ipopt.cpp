// The Ipopt backend: an adapter from NlpProblem to Ipopt's TNLP.
#include <IpIpoptApplication.hpp>
#include <IpJournalist.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <vector>

#include "nlp_util.hpp"
#include "spaplan/solvers/nlp.hpp"

namespace spaplan::solvers {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// Collects Ipopt's output into lines for the caller's sink.
class SinkJournal : public Ipopt::Journal {
 public:
  SinkJournal(LogSink sink, Ipopt::EJournalLevel level) : Journal("spaplan", level), sink_(std::move(sink)) {}
  ~SinkJournal() override { emit(true); }

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
    buffer_ += str;
    emit(false);
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* format, va_list ap) override {
    char buf[4096];
    std::vsnprintf(buf, sizeof buf, format, ap);
    buffer_ += buf;
    emit(false);
  }
  void FlushBufferImpl() override { emit(true); }

 private:
  void emit(bool all) {
    std::size_t nl;
    while ((nl = buffer_.find('\n')) != std::string::npos) {
      sink_(buffer_.substr(0, nl));
      buffer_.erase(0, nl + 1);
    }
    if (all && !buffer_.empty()) {
      sink_(buffer_);
      buffer_.clear();
    }
  }
  LogSink sink_;
  std::string buffer_;
};

class Adapter : public Ipopt::TNLP {
 public:
  explicit Adapter(const NlpProblem& p)
      : p_(p), bounds_(p.bounds()), jac_(p.jacobian_structure()), hes_(p.hessian_structure()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.variable_count();
    m = p_.constraint_count();
    nnz_jac = static_cast<Index>(jac_.size());
    nnz_h = static_cast<Index>(hes_.size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    // Ipopt reads +-1e19 as "no bound" (nlp_upper_bound_inf).
    auto clip = [](double v) { return std::clamp(v, -1e19, 1e19); };
    for (Index j = 0; j < n; ++j) {
      x_l[j] = clip(bounds_.x_lo[j]);
      x_u[j] = clip(bounds_.x_hi[j]);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = clip(bounds_.g_lo[i]);
      g_u[i] = clip(bounds_.g_hi[i]);
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) {
      const std::vector<double> x0 = p_.initial_point();
      for (Index j = 0; j < n; ++j) x[j] = std::clamp(x0[j], bounds_.x_lo[j], bounds_.x_hi[j]);
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = p_.objective({x, static_cast<std::size_t>(n)});
    return std::isfinite(f);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    p_.gradient({x, static_cast<std::size_t>(n)}, {g, static_cast<std::size_t>(n)});
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    p_.constraints({x, static_cast<std::size_t>(n)}, {g, static_cast<std::size_t>(m)});
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {
      for (std::size_t k = 0; k < jac_.size(); ++k) {
        rows[k] = jac_[k].row;
        cols[k] = jac_[k].col;
      }
    } else {
      p_.jacobian({x, static_cast<std::size_t>(n)}, {values, static_cast<std::size_t>(nele)});
    }
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number sigma, Index m, const Number* lambda, bool, Index nele,
              Index* rows, Index* cols, Number* values) override {
    if (!values) {
      for (std::size_t k = 0; k < hes_.size(); ++k) {
        rows[k] = hes_[k].row;
        cols[k] = hes_[k].col;
      }
    } else {
      p_.hessian({x, static_cast<std::size_t>(n)}, sigma, {lambda, static_cast<std::size_t>(m)},
                 {values, static_cast<std::size_t>(nele)});
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_.assign(x, x + n);
    objective_ = obj;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (stop_ && stop_()) {
      stopped_ = true;
      return false;
    }
    return true;
  }

  StopRequest stop_;
  bool stopped_ = false;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  std::vector<double> x_;
  double objective_ = kInf;

 private:
  const NlpProblem& p_;
  NlpBounds bounds_;
  std::vector<Entry> jac_;
  std::vector<Entry> hes_;
};

const char* return_name(Ipopt::SolverReturn r) {
  switch (r) {
    case Ipopt::SUCCESS: return "SUCCESS";
    case Ipopt::MAXITER_EXCEEDED: return "MAXITER_EXCEEDED";
    case Ipopt::CPUTIME_EXCEEDED: return "CPUTIME_EXCEEDED";
    case Ipopt::STOP_AT_TINY_STEP: return "STOP_AT_TINY_STEP";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "STOP_AT_ACCEPTABLE_POINT";
    case Ipopt::LOCAL_INFEASIBILITY: return "LOCAL_INFEASIBILITY";
    case Ipopt::USER_REQUESTED_STOP: return "USER_REQUESTED_STOP";
    case Ipopt::FEASIBLE_POINT_FOUND: return "FEASIBLE_POINT_FOUND";
    case Ipopt::DIVERGING_ITERATES: return "DIVERGING_ITERATES";
    case Ipopt::RESTORATION_FAILURE: return "RESTORATION_FAILURE";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "ERROR_IN_STEP_COMPUTATION";
    case Ipopt::INVALID_NUMBER_DETECTED: return "INVALID_NUMBER_DETECTED";
    default: return "OTHER";
  }
}

class IpoptSolverImpl : public NlpSolver {
 public:
  std::string name() const override { return "ipopt"; }

  NlpResult solve(const NlpProblem& p, const NlpOptions& o) override {
    const auto t0 = std::chrono::steady_clock::now();
    NlpResult res;
    if (detail::no_time_left(o, "Ipopt", res)) return res;
    // No console journal: Ipopt prints nothing unless the caller gave a sink.
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
    if (o.log) app->Jnlst()->AddJournal(new SinkJournal(o.log, Ipopt::J_ITERSUMMARY));
    auto& opt = *app->Options();
    opt.SetStringValue("sb", "yes");
    opt.SetIntegerValue("print_level", o.log ? 5 : 0);
    opt.SetStringValue("hessian_approximation", "exact");
    opt.SetStringValue("mu_strategy", "adaptive");
    opt.SetNumericValue("tol", o.tolerance);
    opt.SetNumericValue("constr_viol_tol", std::max(o.tolerance, 1e-12));
    opt.SetNumericValue("acceptable_tol", std::max(1e-6, o.tolerance));
    opt.SetIntegerValue("max_iter", o.max_iterations);
    // Ipopt 3.11 has no wall-clock limit; it runs single-threaded here, so
    // CPU time is wall time up to the BLAS threads.
    if (o.time_limit) opt.SetNumericValue("max_cpu_time", *o.time_limit);
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
      res.message = "Ipopt failed to initialize";
      return res;
    }
    Ipopt::SmartPtr<Adapter> nlp = new Adapter(p);
    nlp->stop_ = o.stop_requested;
    Ipopt::ApplicationReturnStatus rs = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> st = app->Statistics(); IsValid(st)) {
      res.iterations = st->IterationCount();
      KktResidual k;
      st->Infeasibilities(k.dual_infeasibility, k.constraint_violation, k.complementarity, k.overall_error);
      res.kkt = k;
    }
    if (nlp->x_.empty()) {
      res.message = "Ipopt failed (application status " + std::to_string(static_cast<int>(rs)) + ")";
      return res;
    }
    res.ok = true;
    res.x = nlp->x_;
    res.objective = p.objective(res.x);
    res.max_violation = max_violation(p, res.x);
    const bool feasible = res.max_violation <= 1e-6;
    switch (nlp->status_) {
      case Ipopt::SUCCESS: res.status = SolveStatus::Optimal; break;
      case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      case Ipopt::STOP_AT_TINY_STEP:
      case Ipopt::FEASIBLE_POINT_FOUND: res.status = feasible ? SolveStatus::Feasible : SolveStatus::Error; break;
      case Ipopt::CPUTIME_EXCEEDED: res.status = SolveStatus::TimeLimit; break;
      case Ipopt::MAXITER_EXCEEDED: res.status = feasible ? SolveStatus::Feasible : SolveStatus::Error; break;
      case Ipopt::LOCAL_INFEASIBILITY: res.status = SolveStatus::Infeasible; break;
      case Ipopt::USER_REQUESTED_STOP: res.status = SolveStatus::Interrupted; break;
      default: res.status = SolveStatus::Error; break;
    }
    res.termination = return_name(nlp->status_);
    if (res.status != SolveStatus::Optimal)
      res.message = "Ipopt stopped with solver return " + std::to_string(static_cast<int>(nlp->status_)) + " (" +
                    res.termination + ")";
    return res;
  }
};

}  // namespace

std::unique_ptr<NlpSolver> make_ipopt_solver() { return std::make_unique<IpoptSolverImpl>(); }

}  // namespace spaplan::solvers
