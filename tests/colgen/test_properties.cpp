// Property: on random small missions the column-generation bound, and the
// Lagrangian bound of every round, never exceed enumerate's optimum, for
// every travel model (euclid; visibility with keep-out zones; dubins with
// headings), task kind, objective, meaning of `.`, windows and `~`, and
// under replan-like start states (against the tree search's optimum); also
// on terms with a top-level `.` or `S`, where heads and tails bite.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/colgen/route_bound.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"

using namespace spaplan;

namespace {

// A random mission under `travel`; null when the draw is no valid scenario
// (a point inside a zone, say).
// With `ordered`, the term is two random subterms joined by `.`, `S` or
// `S[d]`, so that the order structure (heads and tails) always matters.
std::unique_ptr<testing::Instance> draw(const std::string& travel, int max_atoms, bool may_time = true,
                                        bool ordered = false) {
  const testing::RandomWorld w = testing::gen_world(travel, 3, 4, false);
  const auto& eligible = w.eligible;
  const bool timed = may_time && *rc::gen::inRange(0, 3) == 0;
  std::string spec;
  if (ordered) {
    const int n1 = *rc::gen::inRange(1, max_atoms), n2 = *rc::gen::inRange(1, max_atoms - n1 + 1);
    const std::string left = testing::gen_term_text(testing::gen_atoms(n1, eligible), timed, 200, 40);
    const std::string right = testing::gen_term_text(testing::gen_atoms(n2, eligible), timed, 200, 40);
    spec = fmt::format("({}) {} ({})", left, *rc::gen::element<std::string>(".", "S", "S[30]"), right);
  } else {
    spec = testing::gen_term_text(testing::gen_atoms(*rc::gen::inRange(1, max_atoms + 1), eligible), timed, 200, 40);
  }
  const std::string objective = *rc::gen::element<std::string>("cumulative", "minmax");
  const std::string dot = *rc::gen::element<std::string>("completion", "assignment");
  const std::string text = testing::world_scenario("cg", travel, w, spec, objective, dot);
  RC_LOG() << text << "\n";
  return testing::instance_as_written(text);
}

// A random mission (draw) small enough for enumerate, and its optimum.
struct Drawn {
  std::unique_ptr<testing::Instance> instance;
  schedule::SolveResult optimum;
};
Drawn drawn_with_optimum(const char* travel, bool ordered) {
  Drawn d;
  d.instance = draw(travel, 6, true, ordered);
  RC_PRE(static_cast<bool>(d.instance));
  RC_PRE(schedule::enumerate_candidates(d.instance->problem) <= 20000.0);
  schedule::EnumeratePlanner en;
  d.optimum = en.solve(d.instance->problem, {}, {});
  RC_PRE(d.optimum.status == schedule::Status::Optimal);
  return d;
}

bool below(double bound, double opt) { return bound <= opt + 1e-6 * std::max(1.0, std::abs(opt)); }

void check_bound(const char* travel, bool ordered = false) {
  const Drawn d = drawn_with_optimum(travel, ordered);
  const auto& p = d.instance->problem;
  const auto& e = d.optimum;
  const double opt = e.plan->cost;
  // With the optimum as the upper bound, minmax also runs the bisection
  // over caps (whose proofs must stay below it).
  colgen::RouteBoundOptions co;
  if (*rc::gen::arbitrary<bool>()) co.upper_bound = opt;
  // Sometimes few rounds: phase 2 (heads) then stops unconverged and the
  // graphs go back to the plain costs.
  if (*rc::gen::inRange(0, 4) == 0) co.max_iterations = *rc::gen::inRange(1, 4);
  // Subset-row cuts in the bisection: off, the default, or one per separation.
  co.max_cuts = *rc::gen::element(0, 64, 3);
  co.cuts_per_round = *rc::gen::inRange(1, 9);
  // Dual smoothing: off, the default, or strong (long mispricing runs);
  // in the bisection's masters too.
  co.smoothing = *rc::gen::element(0.0, co.smoothing, 0.9);
  co.cap_smoothing = *rc::gen::element(0.0, 0.5, 0.9);
  const auto r = colgen::route_bound(p, co);
  RC_LOG() << "optimum " << opt << " bound " << r.bound << " " << r.status << " after " << r.iterations << "\n";
  RC_ASSERT(r.valid);
  RC_ASSERT(below(r.bound, opt));
  for (double b : r.iteration_bounds) RC_ASSERT(below(b, opt));
  if (r.heads) RC_ASSERT(r.bound >= r.plain_bound);
  RC_TAG(r.converged ? "converged" : r.status);
  if (r.cap_bound) RC_TAG("cap bound");
  if (r.cuts > 0) RC_TAG("cuts");
  if (r.cap_final == "proven") RC_TAG("proven under the known cost");
  // An integral cover of a cap's master read as a plan: when the timing
  // accepts it, it costs no less than the optimum.
  if (r.plan) {
    const schedule::Timing t = schedule::earliest_timing(p, *r.plan);
    if (t.feasible) RC_ASSERT(t.cost >= opt - 1e-6 * std::max(1.0, std::abs(opt)));
    RC_TAG(t.feasible ? "integral cover, a plan" : "integral cover, no plan");
  }
  // Whether heads and tails raised the bound over the plain relaxation
  // (so that the draws exercise them).
  colgen::RouteBoundOptions plain = co;
  plain.heads = false;
  const auto q = colgen::route_bound(p, plain);
  RC_ASSERT(q.valid);
  RC_ASSERT(below(q.bound, opt));
  if (r.bound > q.bound + 1e-6 * std::max(1.0, q.bound)) RC_TAG("heads raised it");
}

void check_starts() {
  auto o = draw("euclid", 5, false);
  RC_PRE(static_cast<bool>(o));
  const auto& p = o->problem;
  colgen::RouteBoundOptions co;
  bnb::SearchOptions so;
  for (int v = 0; v < p.m().vehicle_count(); ++v) {
    const mission::Point at{static_cast<double>(*rc::gen::inRange(0, 1000)),
                            static_cast<double>(*rc::gen::inRange(0, 1000))};
    const double ready = *rc::gen::inRange(-20, 200);
    const bool flown = *rc::gen::arbitrary<bool>();
    co.starts.push_back({at, ready, flown});
    so.starts.push_back({at, ready, flown});
  }
  const auto sr = bnb::tree_search(p, so, {});
  RC_PRE(sr.status == schedule::Status::Optimal && sr.timing.has_value());
  co.upper_bound = sr.timing->cost;
  const auto r = colgen::route_bound(p, co);
  RC_LOG() << "optimum " << sr.timing->cost << " bound " << r.bound << "\n";
  RC_ASSERT(r.valid);
  RC_ASSERT(below(r.bound, sr.timing->cost));
  for (double b : r.iteration_bounds) RC_ASSERT(below(b, sr.timing->cost));
}

// Generated missions of 6 to 10 tasks, minmax (where the bisection's
// subset-row cuts and the cap under the known cost run), against the tree
// search's optimum, under both meanings of `.`.
void check_generated() {
  const std::string family = *rc::gen::element<std::string>("parallel", "parallel", "mixed", "chain");
  const int V = *rc::gen::inRange(2, 5), n = *rc::gen::inRange(6, 11);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const auto dot = *rc::gen::element(mission::DotSemantics::Completion, mission::DotSemantics::Assignment);
  RC_LOG() << family << " " << V << " x " << n << " seed " << seed << "\n";
  mission::Mission m(bench::generate({family, V, n, seed}));
  const schedule::Problem p = schedule::bind(m, mission::CostKind::Minmax, dot);
  const auto sr = bnb::tree_search(p, {}, schedule::Termination::node_limit(200000));
  RC_PRE(sr.status == schedule::Status::Optimal && sr.timing.has_value());
  const double opt = sr.timing->cost;
  colgen::RouteBoundOptions co;
  co.upper_bound = *rc::gen::element(1.0, 1.05, 1.3) * opt;
  co.cuts_per_round = *rc::gen::inRange(1, 9);
  co.smoothing = *rc::gen::element(0.0, co.smoothing, 0.9);
  co.cap_smoothing = *rc::gen::element(0.0, 0.5, 0.9);
  const auto r = colgen::route_bound(p, co);
  RC_LOG() << "optimum " << opt << " bound " << r.bound << " cuts " << r.cuts << " final " << r.cap_final << "\n";
  RC_ASSERT(r.valid);
  RC_ASSERT(below(r.bound, opt));
  for (double b : r.iteration_bounds) RC_ASSERT(below(b, opt));
  if (r.plan) {
    const schedule::Timing t = schedule::earliest_timing(p, *r.plan);
    if (t.feasible) RC_ASSERT(t.cost >= opt - 1e-6 * std::max(1.0, std::abs(opt)));
  }
  RC_TAG(family);
  if (r.cuts > 0) RC_TAG("cuts");
  if (r.cap_final == "proven") RC_TAG("proven under the known cost");
}

// Reduced-cost fixing against a cost U above the optimum: the optimal
// plan costs less than U, so none of its (vehicle, atom) pairs may be
// fixed. Tried at every gap here (the planner's 2% rule only saves time).
void check_fixing(const char* travel, bool ordered) {
  const Drawn d = drawn_with_optimum(travel, ordered);
  const auto& p = d.instance->problem;
  const auto& e = d.optimum;
  const double opt = e.plan->cost;
  const double U = *rc::gen::element(1e-7, 0.01, 0.1) * std::max(1.0, std::abs(opt)) + opt;
  colgen::RouteBoundOptions co;
  co.upper_bound = *rc::gen::element(1.0, 1.3) * U;  // what the stage was seeded with (>= U)
  const auto r = colgen::route_bound(p, co);
  RC_ASSERT(r.valid);
  const colgen::Fixing f = colgen::fix_assignments(r, U, {}, 1e9);
  RC_LOG() << "optimum " << opt << " bound " << r.bound << " U " << U << " fixed " << f.pairs.size() << " "
           << f.status << "\n";
  for (std::size_t v = 0; v < e.plan->vehicles.size(); ++v) {
    int fa = -1, fo = 0;  // the step into each objective, from the start first
    for (const auto& so : e.plan->vehicles[v].schedule) {
      const int vi = static_cast<int>(v);
      RC_ASSERT(!std::binary_search(f.pairs.begin(), f.pairs.end(), std::make_pair(vi, so.atom)));
      RC_ASSERT(!f.arc_fixed(vi, fa, fo, so.atom, so.option));
      fa = so.atom;
      fo = so.option;
    }
  }
  RC_TAG(f.pairs.empty() ? "nothing fixed" : "fixed some");
  if (f.arcs > 0) RC_TAG("steps fixed");
  RC_TAG(f.status);
}

// Generated missions where the bound is tight: with the pairs fixed
// against a cost just above the optimum left out (an atom keeps its
// vehicles when it would lose them all), the tree search finds the same
// optimum.
void check_fixing_generated() {
  const std::string family = *rc::gen::element<std::string>("parallel", "parallel", "mixed", "chain");
  const int V = *rc::gen::inRange(2, 5), n = *rc::gen::inRange(6, 11);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const auto cost = *rc::gen::element(mission::CostKind::Cumulative, mission::CostKind::Minmax);
  RC_LOG() << family << " " << V << " x " << n << " seed " << seed << "\n";
  mission::Mission m(bench::generate({family, V, n, seed}));
  const schedule::Problem p = schedule::bind(m, cost, mission::DotSemantics::Completion);
  const auto sr = bnb::tree_search(p, {}, schedule::Termination::node_limit(200000));
  RC_PRE(sr.status == schedule::Status::Optimal && sr.timing.has_value());
  const double opt = sr.timing->cost;
  colgen::RouteBoundOptions co;
  co.upper_bound = opt * 1.05;
  const auto r = colgen::route_bound(p, co);
  const colgen::Fixing f = colgen::fix_assignments(r, opt * (1 + 1e-7), {}, 1e9);
  schedule::Problem q = p;
  int removed = 0;
  for (int a = 0; a < p.atom_count(); ++a) {
    std::vector<int> keep;
    for (int v : p.atoms[a].vehicles)
      if (!std::binary_search(f.pairs.begin(), f.pairs.end(), std::make_pair(v, a))) keep.push_back(v);
    if (keep.empty()) continue;
    removed += static_cast<int>(p.atoms[a].vehicles.size() - keep.size());
    q.atoms[a].vehicles = keep;
  }
  RC_LOG() << "optimum " << opt << " bound " << r.bound << " removed " << removed << " steps " << f.arcs << "\n";
  bnb::SearchOptions so;
  if (*rc::gen::arbitrary<bool>())
    so.fixed_arc = [&f](int v, int fa, int fo, int ta, int to) { return f.arc_fixed(v, fa, fo, ta, to); };
  const auto sq = bnb::tree_search(q, so, schedule::Termination::node_limit(200000));
  RC_ASSERT(sq.status == schedule::Status::Optimal);
  RC_ASSERT(sq.timing.has_value());
  RC_ASSERT(std::abs(sq.timing->cost - opt) <= 1e-6 * std::max(1.0, opt));
  RC_TAG(removed > 0 ? "pairs removed" : "none removed");
  if (so.fixed_arc && f.arcs > 0) RC_TAG("steps fixed out of the search");
}

}  // namespace

TEST_CASE("colgen: reduced-cost fixing never fixes a pair of the optimal plan") {
  rc::prop("generated, the tree search without the fixed pairs", [] { check_fixing_generated(); });
  rc::prop("euclid", [] { check_fixing("euclid", false); });
  rc::prop("dubins", [] { check_fixing("dubins", false); });
  rc::prop("visibility, ordered terms", [] { check_fixing("visibility", true); });
  rc::prop("euclid, ordered terms", [] { check_fixing("euclid", true); });
}

TEST_CASE("colgen: minmax cuts and caps stay below the optimum on generated missions") {
  rc::prop("generated", [] { check_generated(); });
}

TEST_CASE("colgen: the bound never exceeds the optimum on random missions") {
  rc::prop("euclid", [] { check_bound("euclid"); });
  rc::prop("visibility with zones", [] { check_bound("visibility"); });
  rc::prop("dubins", [] { check_bound("dubins"); });
  rc::prop("start states", [] { check_starts(); });
}

TEST_CASE("colgen: with heads and tails the bound never exceeds the optimum on ordered terms") {
  rc::prop("euclid", [] { check_bound("euclid", true); });
  rc::prop("visibility with zones", [] { check_bound("visibility", true); });
  rc::prop("dubins", [] { check_bound("dubins", true); });
}
