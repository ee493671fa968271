// Ipopt and NLopt on textbook NLPs: Rosenbrock and Hock-Schittkowski 71.
#include <catch2/catch.hpp>

#include <cmath>

#include "spaplan/solvers/nlp.hpp"

using namespace spaplan::solvers;

namespace {

// min (1 - x)^2 + 100 (y - x^2)^2 within a box; optimum 0 at (1, 1).
class Rosenbrock : public NlpProblem {
 public:
  int variable_count() const override { return 2; }
  int constraint_count() const override { return 0; }
  NlpBounds bounds() const override { return {{-5, -5}, {5, 5}, {}, {}}; }
  std::vector<double> initial_point() const override { return {-1.2, 1}; }
  double objective(std::span<const double> x) const override {
    return (1 - x[0]) * (1 - x[0]) + 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]);
  }
  void gradient(std::span<const double> x, std::span<double> g) const override {
    g[0] = -2 * (1 - x[0]) - 400 * x[0] * (x[1] - x[0] * x[0]);
    g[1] = 200 * (x[1] - x[0] * x[0]);
  }
  void constraints(std::span<const double>, std::span<double>) const override {}
  std::vector<Entry> jacobian_structure() const override { return {}; }
  void jacobian(std::span<const double>, std::span<double>) const override {}
  std::vector<Entry> hessian_structure() const override { return {{0, 0}, {1, 0}, {1, 1}}; }
  void hessian(std::span<const double> x, double s, std::span<const double>, std::span<double> h) const override {
    h[0] = s * (2 - 400 * (x[1] - x[0] * x[0]) + 800 * x[0] * x[0]);
    h[1] = s * (-400 * x[0]);
    h[2] = s * 200;
  }
};

// HS071: min x1 x4 (x1 + x2 + x3) + x3  s.t.  x1 x2 x3 x4 >= 25,
// x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5. Optimum 17.0140173.
class Hs071 : public NlpProblem {
 public:
  int variable_count() const override { return 4; }
  int constraint_count() const override { return 2; }
  NlpBounds bounds() const override { return {{1, 1, 1, 1}, {5, 5, 5, 5}, {25, 40}, {kInf, 40}}; }
  std::vector<double> initial_point() const override { return {1, 5, 5, 1}; }
  double objective(std::span<const double> x) const override { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; }
  void gradient(std::span<const double> x, std::span<double> g) const override {
    g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
  }
  void constraints(std::span<const double> x, std::span<double> g) const override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
  std::vector<Entry> jacobian_structure() const override {
    std::vector<Entry> e;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 4; ++j) e.push_back({i, j});
    return e;
  }
  void jacobian(std::span<const double> x, std::span<double> v) const override {
    v[0] = x[1] * x[2] * x[3];
    v[1] = x[0] * x[2] * x[3];
    v[2] = x[0] * x[1] * x[3];
    v[3] = x[0] * x[1] * x[2];
    for (int j = 0; j < 4; ++j) v[4 + j] = 2 * x[j];
  }
  std::vector<Entry> hessian_structure() const override {
    std::vector<Entry> e;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j <= i; ++j) e.push_back({i, j});
    return e;
  }
  void hessian(std::span<const double> x, double s, std::span<const double> l, std::span<double> h) const override {
    // Order: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3).
    h[0] = s * 2 * x[3] + l[1] * 2;
    h[1] = s * x[3] + l[0] * x[2] * x[3];
    h[2] = l[1] * 2;
    h[3] = s * x[3] + l[0] * x[1] * x[3];
    h[4] = l[0] * x[0] * x[3];
    h[5] = l[1] * 2;
    h[6] = s * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2];
    h[7] = s * x[0] + l[0] * x[0] * x[2];
    h[8] = s * x[0] + l[0] * x[0] * x[1];
    h[9] = l[1] * 2;
  }
};

// x^2 + y^2 <= 1 and x + y >= 3: no feasible point.
class Infeasible : public NlpProblem {
 public:
  int variable_count() const override { return 2; }
  int constraint_count() const override { return 2; }
  NlpBounds bounds() const override { return {{-10, -10}, {10, 10}, {-kInf, 3}, {1, kInf}}; }
  std::vector<double> initial_point() const override { return {0, 0}; }
  double objective(std::span<const double> x) const override { return x[0] + x[1]; }
  void gradient(std::span<const double>, std::span<double> g) const override { g[0] = g[1] = 1; }
  void constraints(std::span<const double> x, std::span<double> g) const override {
    g[0] = x[0] * x[0] + x[1] * x[1];
    g[1] = x[0] + x[1];
  }
  std::vector<Entry> jacobian_structure() const override { return {{0, 0}, {0, 1}, {1, 0}, {1, 1}}; }
  void jacobian(std::span<const double> x, std::span<double> v) const override {
    v[0] = 2 * x[0];
    v[1] = 2 * x[1];
    v[2] = v[3] = 1;
  }
  std::vector<Entry> hessian_structure() const override { return {{0, 0}, {1, 1}}; }
  void hessian(std::span<const double>, double, std::span<const double> l, std::span<double> h) const override {
    h[0] = h[1] = 2 * l[0];
  }
};

}  // namespace

TEST_CASE("the textbook problems' derivatives match finite differences") {
  Hs071 hs;
  std::vector<double> x{1.3, 4.1, 3.7, 1.9}, lambda{0.7, -0.4};
  auto c = check_derivatives(hs, x, 1.5, lambda);
  CHECK(c.gradient < 1e-6);
  CHECK(c.jacobian < 1e-6);
  CHECK(c.hessian < 1e-5);
  Rosenbrock rb;
  c = check_derivatives(rb, std::vector<double>{-0.3, 0.8}, 1.0, std::vector<double>{});
  CHECK(c.gradient < 1e-6);
  CHECK(c.hessian < 1e-5);
}

TEST_CASE("ipopt and nlopt solve Rosenbrock") {
  Rosenbrock p;
  for (const char* name : {"ipopt", "nlopt"}) {
    INFO(name);
    auto r = make_nlp_solver(name)->solve(p, {});
    REQUIRE(r.ok);
    CHECK(r.status == SolveStatus::Optimal);
    CHECK(r.objective == Approx(0).margin(1e-10));
    CHECK(r.x[0] == Approx(1).epsilon(1e-4));
    CHECK(r.x[1] == Approx(1).epsilon(1e-4));
  }
}

TEST_CASE("ipopt and nlopt solve HS071 and agree") {
  Hs071 p;
  auto a = make_ipopt_solver()->solve(p, {});
  auto b = make_nlopt_solver()->solve(p, {});
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  CHECK(a.status == SolveStatus::Optimal);
  CHECK(b.status == SolveStatus::Optimal);
  CHECK(a.objective == Approx(17.0140173).epsilon(1e-6));
  CHECK(b.objective == Approx(a.objective).epsilon(1e-4));
  CHECK(a.max_violation < 1e-7);
  CHECK(b.max_violation < 1e-6);
  for (int j = 0; j < 4; ++j) CHECK(b.x[j] == Approx(a.x[j]).epsilon(1e-3));
}

TEST_CASE("the solvers report their termination, and Ipopt its final KKT residual") {
  Hs071 p;
  NlpOptions o;
  o.tolerance = 1e-9;
  auto a = make_ipopt_solver()->solve(p, o);
  auto b = make_nlopt_solver()->solve(p, o);
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  CHECK(a.termination == "SUCCESS");
  REQUIRE(a.kkt);
  // Ipopt stops when its (scaled) overall error is within tol; the unscaled
  // figures it reports are of that order on this well-scaled problem.
  CHECK(a.kkt->overall_error < 1e-7);
  CHECK(a.kkt->dual_infeasibility <= a.kkt->overall_error);
  CHECK(a.kkt->constraint_violation <= a.kkt->overall_error);
  // (max_violation is larger: Ipopt relaxes the bounds by 1e-8 relative.)
  CHECK(a.max_violation < 1e-7);
  CHECK_FALSE(b.termination.empty());
  CHECK_FALSE(b.kkt);
  // Cut short, Ipopt says so.
  o.max_iterations = 2;
  auto c = make_ipopt_solver()->solve(p, o);
  REQUIRE(c.ok);
  CHECK(c.termination == "MAXITER_EXCEEDED");
  CHECK(c.status != SolveStatus::Optimal);
}

TEST_CASE("ipopt reports local infeasibility") {
  Infeasible p;
  auto r = make_ipopt_solver()->solve(p, {});
  REQUIRE(r.ok);
  CHECK(r.status == SolveStatus::Infeasible);
  auto s = make_nlopt_solver()->solve(p, {});
  CHECK(s.status != SolveStatus::Optimal);
  CHECK(s.status != SolveStatus::Feasible);
}

TEST_CASE("nlp solvers log to the sink only") {
  Hs071 p;
  for (const char* name : {"ipopt", "nlopt"}) {
    std::vector<std::string> lines;
    NlpOptions o;
    o.log = [&](const std::string& l) { lines.push_back(l); };
    auto r = make_nlp_solver(name)->solve(p, o);
    CHECK(r.status == SolveStatus::Optimal);
    CHECK_FALSE(lines.empty());
  }
  CHECK_FALSE(make_nlp_solver("snopt"));
}

TEST_CASE("a zero time limit returns at once") {
  Hs071 p;
  NlpOptions o;
  o.time_limit = 0;
  CHECK(make_ipopt_solver()->solve(p, o).status == SolveStatus::TimeLimit);
  CHECK(make_nlopt_solver()->solve(p, o).status == SolveStatus::TimeLimit);
}

TEST_CASE("nlp solvers stop when the caller asks them to") {
  Hs071 p;
  NlpOptions o;
  o.stop_requested = [] { return true; };
  CHECK(make_ipopt_solver()->solve(p, o).status == SolveStatus::Interrupted);
  CHECK(make_nlopt_solver()->solve(p, o).status == SolveStatus::Interrupted);
}
