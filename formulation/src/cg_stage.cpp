#include "cg_stage.hpp"

#include <algorithm>
#include <chrono>

#include "spaplan/colgen/route_bound.hpp"
#include "spaplan/schedule/verify.hpp"

namespace spaplan::formulation {

namespace {

// The timing's precondition, checked rather than assumed of the cover: each
// atom once, on a vehicle that may fly it, and the atoms one resolution of
// the term's `+`.
bool covers_a_selection(const schedule::Problem& p, const schedule::Assignment& a) {
  std::vector<bool> selected(static_cast<std::size_t>(p.atom_count()), false);
  for (std::size_t v = 0; v < a.sequences.size(); ++v)
    for (const schedule::Step& st : a.sequences[v]) {
      if (st.atom < 0 || st.atom >= p.atom_count() || selected[static_cast<std::size_t>(st.atom)]) return false;
      const auto& may = p.atoms[static_cast<std::size_t>(st.atom)].vehicles;  // sorted
      if (!std::binary_search(may.begin(), may.end(), static_cast<int>(v))) return false;
      selected[static_cast<std::size_t>(st.atom)] = true;
    }
  return schedule::selection_errors(p, selected).empty();
}

}  // namespace

std::optional<double> cg_stage(const schedule::Problem& p, std::optional<schedule::Assignment>& best,
                               std::optional<schedule::Timing>& timing, const schedule::Termination& work,
                               nlohmann::json& stats) {
  const auto t0 = std::chrono::steady_clock::now();
  schedule::Termination stop = work;
  if (auto left = work.time_left()) stop = work | schedule::Termination::time_limit(work.elapsed() + *left * kCgShare);
  colgen::RouteBoundOptions o;
  o.initial = best;
  if (best && timing) o.upper_bound = timing->cost;
  const colgen::RouteBoundResult r = colgen::route_bound(p, o, stop);
  stats["stages"].push_back("cg");
  colgen::write_stats(r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), stats);
  // An integral cover of a cap's master is a candidate plan: the timing
  // judges it, and it replaces the incumbent when it is a cheaper plan.
  stats["cg_plan_cost"] = nullptr;
  if (r.plan && covers_a_selection(p, *r.plan)) {
    schedule::Timing t = schedule::earliest_timing(p, *r.plan);
    if (t.feasible && !t.truncated) {
      stats["cg_plan_cost"] = t.cost;
      if (!timing || t.cost < timing->cost) {
        best = *r.plan;
        timing = std::move(t);
      }
    }
  }
  if (!r.valid) return std::nullopt;
  return r.bound;
}

std::vector<schedule::StatSpec> cg_stat_specs() {
  std::vector<schedule::StatSpec> s = colgen::stat_specs();
  s.push_back({"cg_plan_cost", schedule::StatKind::Number,
               "minmax: the cost of the plan read off an integral cover in the bisection over caps (null: none)"});
  return s;
}

}  // namespace spaplan::formulation
