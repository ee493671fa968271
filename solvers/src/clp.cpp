// The Clp backend for linear programs: the model goes in through OsiClp and
// the dual simplex solves it, with no branch and cut around it.
#include <ClpEventHandler.hpp>
#include <ClpSimplex.hpp>
#include <CoinMessageHandler.hpp>
#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "sigint_hold.hpp"
#include "spaplan/solvers/milp.hpp"

namespace spaplan::solvers {

namespace {

using Clock = std::chrono::steady_clock;

// Ends the simplex between iterations when the caller asks or a SIGINT is
// held back (Clp then reports status 5, "stopped by event").
class LpStop : public ClpEventHandler {
 public:
  // (Clp copies the handler, into its presolved model too: the flag is shared.)
  LpStop(const StopRequest* asked, const detail::SigintHold* sigint, bool* stopped)
      : asked_(asked), sigint_(sigint), stopped_(stopped) {}
  ClpEventHandler* clone() const override { return new LpStop(*this); }
  int event(Event which) override {
    if (which != endOfIteration) return -1;
    if (!(*asked_ && (*asked_)()) && !sigint_->pending()) return -1;
    *stopped_ = true;
    return 0;
  }

 private:
  const StopRequest* asked_;
  const detail::SigintHold* sigint_;
  bool* stopped_;
};

class ClpSolverImpl : public MilpSolver {
 public:
  std::string name() const override { return "clp"; }

  MilpResult solve(const MilpModel& model, const MilpOptions& o) override {
    const auto t0 = Clock::now();
    MilpResult res;
    const int n = model.variable_count();
    const auto& vars = model.variables();
    auto done = [&](MilpResult r) {
      r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return r;
    };
    if (std::any_of(vars.begin(), vars.end(), [](const Variable& v) { return v.integer; })) {
      res.message = "clp: the model has integer variables; Clp solves linear programs only";
      return done(res);
    }
    if (o.time_limit && *o.time_limit <= 0) {
      res.ok = true;
      res.status = SolveStatus::TimeLimit;
      res.message = "no time left for the LP";
      return done(res);
    }
    try {
      // Clp's initialSolve would take the caller's SIGINT (sigint_hold.hpp);
      // one held back is delivered when this block ends.
      const detail::SigintHold hold;
      OsiClpSolverInterface osi;
      const double inf = osi.getInfinity();
      auto to_osi = [inf](double v) { return v == kInf ? inf : v == -kInf ? -inf : v; };
      CoinPackedMatrix matrix(false, 0, 0);  // row-ordered
      matrix.setDimensions(0, n);
      std::vector<double> row_lo, row_hi;
      for (const Row& r : model.rows()) {
        CoinPackedVector v;
        for (const Term& t : r.terms) v.insert(t.var, t.coef);
        matrix.appendRow(v);
        row_lo.push_back(to_osi(r.lower));
        row_hi.push_back(to_osi(r.upper));
      }
      std::vector<double> col_lo(n), col_hi(n), cost(n);
      for (int j = 0; j < n; ++j) {
        col_lo[j] = to_osi(vars[j].lower);
        col_hi[j] = to_osi(vars[j].upper);
        cost[j] = vars[j].cost;
      }
      osi.loadProblem(matrix, col_lo.data(), col_hi.data(), cost.data(), row_lo.data(), row_hi.data());
      // Quiet unless asked: Clp's lines go nowhere without a sink.
      osi.setHintParam(OsiDoReducePrint, true, OsiHintTry);
      osi.messageHandler()->setLogLevel(0);
      osi.getModelPtr()->messageHandler()->setLogLevel(0);
      if (o.time_limit) osi.getModelPtr()->setMaximumSeconds(*o.time_limit);
      bool stopped = false;
      const LpStop events(&o.stop_requested, &hold, &stopped);
      osi.getModelPtr()->passInEventHandler(&events);
      osi.initialSolve();
      res.ok = true;
      if (stopped && !osi.isProvenOptimal()) {
        res.status = SolveStatus::Interrupted;
        res.message = "the LP was stopped on request";
      } else if (osi.isProvenOptimal()) {
        const double* x = osi.getColSolution();
        res.solution.assign(x, x + n);
        res.objective = model.objective_value(res.solution);
        res.bound = res.objective;
        res.status = SolveStatus::Optimal;
        const double* y = osi.getRowPrice();
        res.row_duals.assign(y, y + model.row_count());
      } else if (osi.isProvenPrimalInfeasible()) {
        res.status = SolveStatus::Infeasible;
        res.bound = kInf;
        res.message = "the LP is infeasible";
      } else if (osi.isIterationLimitReached() || osi.getModelPtr()->hitMaximumIterations()) {
        res.status = SolveStatus::TimeLimit;
        res.message = "the LP stopped at its time or iteration limit";
      } else {
        res.status = SolveStatus::Error;
        res.message = osi.isProvenDualInfeasible() ? "the LP is unbounded" : "Clp did not solve the LP";
      }
    } catch (const CoinError& e) {
      res.ok = false;
      res.status = SolveStatus::Error;
      res.message = "Clp failed: " + e.message() + " (in " + e.className() + "::" + e.methodName() + ")";
    }
    return done(res);
  }
};

}  // namespace

std::unique_ptr<MilpSolver> make_clp_solver() { return std::make_unique<ClpSolverImpl>(); }

}  // namespace spaplan::solvers
