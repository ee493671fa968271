// Smooth nonlinear programs given by callbacks, and the solver interface:
//
//   minimize f(x)  subject to  g_lo <= g(x) <= g_hi,  x_lo <= x <= x_hi.
//
// Derivatives are exact and sparse: the Jacobian of g and the Hessian of the
// Lagrangian  sigma * f(x) + sum_i lambda_i g_i(x)  (lower triangle). Ipopt
// uses both; NLopt's gradient-based algorithms use the first derivatives.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "spaplan/solvers/common.hpp"

namespace spaplan::solvers {

// Equal lower and upper bounds make an equality constraint.
struct NlpBounds {
  std::vector<double> x_lo, x_hi;
  std::vector<double> g_lo, g_hi;
};

// A coordinate (row, col) of a sparse matrix, 0-based.
struct Entry {
  int row = 0;
  int col = 0;
};

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;
  virtual int variable_count() const = 0;
  virtual int constraint_count() const = 0;
  virtual NlpBounds bounds() const = 0;
  virtual std::vector<double> initial_point() const = 0;

  virtual double objective(std::span<const double> x) const = 0;
  virtual void gradient(std::span<const double> x, std::span<double> grad) const = 0;
  virtual void constraints(std::span<const double> x, std::span<double> g) const = 0;
  // The structure is fixed: values are written in the order of the entries.
  virtual std::vector<Entry> jacobian_structure() const = 0;
  virtual void jacobian(std::span<const double> x, std::span<double> values) const = 0;
  // Lower triangle only (row >= col); each entry at most once.
  virtual std::vector<Entry> hessian_structure() const = 0;
  virtual void hessian(std::span<const double> x, double sigma, std::span<const double> lambda,
                       std::span<double> values) const = 0;
};

struct NlpOptions {
  std::optional<double> time_limit;  // seconds
  double tolerance = 1e-9;           // optimality / constraint tolerance (relative where the solver allows)
  int max_iterations = 3000;
  LogSink log;  // null: quiet
  StopRequest stop_requested;
};

// The solver's own measure of how far its final point is from a KKT point
// of the problem as posed (Ipopt: unscaled, max norms; "overall_error" is
// the largest of the three, the quantity `tol` applies to).
struct KktResidual {
  double dual_infeasibility = 0;    // of the gradient of the Lagrangian
  double constraint_violation = 0;
  double complementarity = 0;
  double overall_error = 0;
};

struct NlpResult {
  bool ok = false;  // the solver ran; false: `message` says what failed
  std::string message;
  SolveStatus status = SolveStatus::Error;
  std::string termination;  // the solver's own stopping reason, e.g. "SUCCESS", "FTOL_REACHED"
  std::optional<KktResidual> kkt;  // Ipopt only
  double objective = kInf;
  std::vector<double> x;  // the final point (empty when the solver failed outright)
  double max_violation = kInf;  // of the bounds and constraints at x (absolute)
  int iterations = 0;
  double seconds = 0;
};

using NlpSolver = Solver<NlpProblem, NlpOptions, NlpResult>;

// Ipopt (interior point, exact Hessian, MUMPS).
std::unique_ptr<NlpSolver> make_ipopt_solver();
// NLopt's SLSQP (sequential quadratic programming with dense quasi-Newton
// updates): first derivatives only; meant for small problems.
std::unique_ptr<NlpSolver> make_nlopt_solver();
// "ipopt" or "nlopt"; null for any other name.
std::unique_ptr<NlpSolver> make_nlp_solver(const std::string& name);

// The largest absolute violation of the bounds and constraints at x.
double max_violation(const NlpProblem& p, std::span<const double> x);

// Central finite differences against the callbacks at x: the largest error
// of the gradient, the Jacobian and the Hessian of the Lagrangian (with the
// given sigma and lambda), each relative to max(1, |value|). Also checks
// that every nonzero of the derivatives lies in the declared structure.
struct DerivativeCheck {
  double gradient = 0;
  double jacobian = 0;
  double hessian = 0;
};
DerivativeCheck check_derivatives(const NlpProblem& p, std::span<const double> x, double sigma,
                                  std::span<const double> lambda, double step = 1e-6);

}  // namespace spaplan::solvers
