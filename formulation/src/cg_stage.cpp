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
                               nlohmann::json& stats, CgFixing& fixing) {
  const auto t0 = std::chrono::steady_clock::now();
  schedule::Termination stop = work;
  colgen::RouteBoundOptions o;
  if (auto left = work.time_left()) {
    const auto at = [&](double share) {
      return work | schedule::Termination::time_limit(work.elapsed() + *left * share);
    };
    stop = at(kCgShare);
    if (*left >= kCgNearSeconds && best && timing) {
      o.soft = stop;
      o.soft_gap = kCgNearGap;
      stop = at(kCgNearShare);
    }
  }
  o.initial = best;
  if (best && timing) o.upper_bound = timing->cost;
  fixing.bound = colgen::route_bound(p, o, stop);
  const colgen::RouteBoundResult& r = fixing.bound;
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

void fix_pairs(CgFixing& fixing, double U, const schedule::Termination& work, nlohmann::json& stats) {
  const auto t0 = std::chrono::steady_clock::now();
  fixing.fix = colgen::fix_assignments(fixing.bound, U, work);
  stats["cg_fix_status"] = fixing.fix.status;
  stats["cg_fixed"] = static_cast<long long>(fixing.fix.pairs.size());
  stats["cg_fixed_steps"] = fixing.fix.arcs;
  stats["cg_fix_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

namespace {

// Marks the atoms of t that every resolution of the term's `+` selects.
void mark_mandatory(const spec::Term& t, std::vector<char>& out) {
  if (t.is_atom()) {
    out[static_cast<std::size_t>(t.atom)] = 1;
    return;
  }
  if (t.op == spec::Op::Alt) return;
  for (const auto& k : t.kids) mark_mandatory(k, out);
}

}  // namespace

schedule::Problem restricted_problem(const schedule::Problem& p, const CgFixing& fixing, bool& none_cheaper,
                                     long long& removed) {
  schedule::Problem q = p;
  none_cheaper = false;
  removed = 0;
  std::vector<std::vector<int>> out(static_cast<std::size_t>(p.atom_count()));
  for (const auto& [v, a] : fixing.fix.pairs)
    if (a >= 0 && a < p.atom_count()) out[static_cast<std::size_t>(a)].push_back(v);
  std::vector<char> mandatory(static_cast<std::size_t>(p.atom_count()), 0);
  mark_mandatory(p.term, mandatory);
  for (int a = 0; a < p.atom_count(); ++a) {
    auto& drop = out[static_cast<std::size_t>(a)];
    if (drop.empty()) continue;
    std::sort(drop.begin(), drop.end());
    std::vector<int> keep;
    for (int v : p.atoms[static_cast<std::size_t>(a)].vehicles)
      if (!std::binary_search(drop.begin(), drop.end(), v)) keep.push_back(v);
    if (keep.empty()) {
      if (mandatory[static_cast<std::size_t>(a)]) none_cheaper = true;
      continue;
    }
    removed += static_cast<long long>(p.atoms[static_cast<std::size_t>(a)].vehicles.size() - keep.size());
    q.atoms[static_cast<std::size_t>(a)].vehicles = std::move(keep);
  }
  return q;
}

std::vector<schedule::StatSpec> cg_stat_specs() {
  std::vector<schedule::StatSpec> s = colgen::stat_specs();
  s.push_back({"cg_fix_status", schedule::StatKind::Text,
               "reduced-cost fixing before the last tree search: done, gap (not tried: the CG bound is more than 2% "
               "below the best cost), stopped, no_basis"});
  s.push_back({"cg_fixed", schedule::StatKind::Count,
               "reduced-cost fixing: (vehicle, atom) pairs that no plan cheaper than the best cost flies"});
  s.push_back({"cg_fixed_steps", schedule::StatKind::Count,
               "reduced-cost fixing: steps (one objective right after another on a vehicle, or first) that no plan "
               "cheaper than the best cost flies"});
  s.push_back({"cg_fix_seconds", schedule::StatKind::Seconds, "time in reduced-cost fixing"});
  s.push_back({"cg_plan_cost", schedule::StatKind::Number,
               "minmax: the cost of the plan read off an integral cover in the bisection over caps (null: none)"});
  return s;
}

}  // namespace spaplan::formulation
