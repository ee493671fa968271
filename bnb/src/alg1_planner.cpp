// alg1: Algorithm 1 of Nguyen, Hoxha, Johnson and Fainekos, "Mission
// Planning for Multiple Vehicles with Temporal Specifications using UxAS"
// (IFAC ADHS 2018). The spec is cut at its top-level `S` operators into
// segments Phi_1 S Phi_2 S ... S Phi_n; each segment is planned on its own by
// the tree search, every vehicle starting where (and when) the previous
// segment left it; the vehicles loiter so that the initial objectives of
// segment k start together, at least the S delay after segment k-1 ended.
// Myopic: a segment never trades its own cost for a later one's.
//
// Psi (stats "psi"), the paper's completion-time figure, adds up the
// segments' completion times: Psi(Phi) = sum_k Psi(Phi_k), where Psi(Phi_k)
// is the time from the end of segment k-1 (the mission start, 0, for k = 1)
// to the end of the last objective of segment k, travel to and loiter before
// the synchronized start included (docs/algorithms.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "planner_util.hpp"
#include "spaplan/bnb/planners.hpp"

namespace spaplan::bnb {

schedule::SolveResult Alg1Planner::solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                                         const schedule::Termination& stop) {
  const auto& m = p.m();
  const int V = m.vehicle_count();
  std::vector<const spec::Term*> segments;
  std::vector<double> delays;
  if (p.term.op == spec::Op::Sync && !p.term.window) {
    for (const auto& k : p.term.kids) segments.push_back(&k);
    delays = p.term.delays;
    delays.resize(segments.size() > 0 ? segments.size() - 1 : 0, 0.0);
  } else {
    segments.push_back(&p.term);
  }

  std::vector<VehicleStart> state(V);
  for (int v = 0; v < V; ++v) state[v] = {m.vehicle(v).position, m.vehicle(v).start_time, false};
  schedule::Assignment total;
  total.sequences.resize(V);
  SearchStats sum;
  double psi = 0, prev_end = 0;
  schedule::Status status = schedule::Status::Feasible;
  std::vector<double> segment_psi;

  for (std::size_t k = 0; k < segments.size(); ++k) {
    schedule::Problem sub;
    sub.mission = p.mission;
    sub.term = *segments[k];
    sub.atoms = p.atoms;
    sub.cost = p.cost;
    sub.dot = p.dot;
    sub.timed = p.timed;
    sub.timing_branch_budget = p.timing_branch_budget;
    SearchOptions so;
    so.starts = state;
    if (k > 0) {
      // The block after an `S`: it starts once the previous segment has
      // ended plus the delay, its initial objectives at one instant.
      so.release = prev_end + delays[k - 1];
      so.synchronized_start = true;
      so.window_origin = prev_end;
    }
    SearchResult r = tree_search(sub, so, stop);
    sum.nodes += r.stats.nodes;
    sum.pruned += r.stats.pruned;
    sum.incumbents += r.stats.incumbents;
    sum.dominated += r.stats.dominated;
    sum.infeasible_leaves += r.stats.infeasible_leaves;
    sum.max_depth = std::max(sum.max_depth, r.stats.max_depth);
    if (k == 0) sum.seconds_to_first = r.stats.seconds_to_first;
    sum.seconds_to_best = stop.elapsed();
    if (!r.best || !r.timing) {
      std::string why =
          fmt::format("alg1: segment {} of {}: {}", k + 1, segments.size(), r.message.empty() ? "no plan" : r.message);
      // "Optimal" without a plan is a failure of the search, not a claim.
      if (r.call == schedule::CallStatus::Error || r.status == schedule::Status::Optimal)
        return schedule::SolveResult::failure(std::move(why));
      schedule::SolveResult res;
      // A later segment planned after the earlier segments' myopic choices:
      // its infeasibility says nothing about the mission's (issue 10).
      res.status = r.status == schedule::Status::Infeasible && k > 0 ? schedule::Status::Unknown : r.status;
      res.message = std::move(why);
      return res;
    }
    if (r.status != schedule::Status::Optimal && r.status != schedule::Status::Feasible) status = r.status;
    double end = prev_end;
    for (int v = 0; v < V; ++v) {
      const auto& seq = r.best->sequences[v];
      if (seq.empty()) continue;
      const auto& last = seq.back();
      const auto& opt = m.options(p.atoms[last.atom].task, v)[last.option];
      state[v].position = opt.exit;
      state[v].ready = r.timing->start[last.atom] + opt.duration;
      state[v].has_flown = true;
      for (const auto& s : seq) {
        total.sequences[v].push_back(s);
        end = std::max(end, r.timing->start[s.atom] + m.options(p.atoms[s.atom].task, v)[s.option].duration);
      }
    }
    segment_psi.push_back(end - prev_end);
    psi += end - prev_end;
    prev_end = end;
  }
  sum.seconds = stop.elapsed();
  // Its tables take a second on 16 x 400: under the same stop (0 if it fires).
  const double lb = root_lower_bound(p, {}, stop);
  sum.root_bound = lb;
  nlohmann::json stats = detail::stats_json(sum);
  stats["psi"] = psi;
  stats["segments"] = segments.size();
  stats["segment_psi"] = segment_psi;
  return detail::make_result(p, o, total, name(), schedule::CallStatus::Ok, status, lb, stats, "");
}

schedule::PlannerSpecs Alg1Planner::specs() const {
  schedule::PlannerSpecs s;
  s.name = "alg1";
  s.summary = "Algorithm 1 of Nguyen et al. (ADHS 2018): the segments between top-level S one after another";
  s.proves_bounds = true;  // the root bound of the whole problem
  s.stats = detail::search_stat_specs();
  s.stats.push_back({"psi", schedule::StatKind::Number, "the paper's completion-time figure"});
  s.stats.push_back({"segments", schedule::StatKind::Count, "segments between top-level S"});
  s.stats.push_back({"segment_psi", schedule::StatKind::List, "psi of each segment"});
  return s;
}

}  // namespace spaplan::bnb
