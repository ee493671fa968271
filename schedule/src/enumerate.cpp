#include "spaplan/schedule/enumerate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "spaplan/schedule/timing.hpp"

namespace spaplan::schedule {

namespace {

using spec::Op;
using spec::Term;

// A resolution of the choices: (atom, vehicle) pairs.
using Resolution = std::vector<std::pair<int, int>>;

double count_resolutions(const Problem& p, const Term& t) {
  switch (t.op) {
    case Op::Atom:
      return static_cast<double>(p.atoms[t.atom].vehicles.size());
    case Op::Alt: {
      double s = 0;
      for (const auto& k : t.kids) s += count_resolutions(p, k);
      return s;
    }
    default: {
      double s = 1;
      for (const auto& k : t.kids) s *= count_resolutions(p, k);
      return s;
    }
  }
}

std::vector<Resolution> resolutions(const Problem& p, const Term& t) {
  std::vector<Resolution> out;
  switch (t.op) {
    case Op::Atom:
      for (int v : p.atoms[t.atom].vehicles) out.push_back({{t.atom, v}});
      return out;
    case Op::Alt:
      for (const auto& k : t.kids) {
        auto r = resolutions(p, k);
        out.insert(out.end(), r.begin(), r.end());
      }
      return out;
    default: {
      out.push_back({});
      for (const auto& k : t.kids) {
        auto rk = resolutions(p, k);
        if (rk.size() == 1) {
          // No choice in k: extend in place, so that a long `a . b . c ...`
          // costs linear time, not quadratic (reliability: 10 MB specs).
          for (auto& a : out) a.insert(a.end(), rk[0].begin(), rk[0].end());
          continue;
        }
        std::vector<Resolution> next;
        next.reserve(out.size() * rk.size());
        for (const auto& a : out)
          for (const auto& b : rk) {
            Resolution c = a;
            c.insert(c.end(), b.begin(), b.end());
            next.push_back(std::move(c));
          }
        out = std::move(next);
      }
      return out;
    }
  }
}

// The summed length of all resolutions (what resolutions() allocates),
// computed without building them: {count, atoms}.
std::pair<double, double> resolution_size(const Problem& p, const Term& t) {
  if (t.op == Op::Atom) {
    const auto n = static_cast<double>(p.atoms[t.atom].vehicles.size());
    return {n, n};
  }
  double r = t.op == Op::Alt ? 0 : 1, s = 0;
  for (const auto& k : t.kids) {
    auto [rk, sk] = resolution_size(p, k);
    if (t.op == Op::Alt) {
      r += rk;
      s += sk;
    } else {
      s = s * rk + sk * r;
      r *= rk;
    }
  }
  return {r, s};
}

double factorial(std::size_t n) {
  double f = 1;
  for (std::size_t i = 2; i <= n; ++i) f *= static_cast<double>(i);
  return f;
}

double candidates_of(const Problem& p, const Resolution& r) {
  const auto& m = p.m();
  std::vector<std::size_t> per_vehicle(m.vehicle_count(), 0);
  double c = 1;
  for (auto [atom, v] : r) {
    ++per_vehicle[v];
    c *= static_cast<double>(m.options(p.atoms[atom].task, v).size());
  }
  for (auto n : per_vehicle) c *= factorial(n);
  return c;
}

}  // namespace

double enumerate_candidates(const Problem& p) {
  if (count_resolutions(p, p.term) > EnumeratePlanner::kMaxCandidates) return std::numeric_limits<double>::infinity();
  // Few resolutions can still hold millions of atoms (a 10 MB spec): far
  // beyond what enumerate can order, so refuse before materializing them.
  if (resolution_size(p, p.term).second > 2e7) return std::numeric_limits<double>::infinity();
  double total = 0;
  for (const auto& r : resolutions(p, p.term)) total += candidates_of(p, r);
  return total;
}

SolveResult EnumeratePlanner::solve(const Problem& p, const SolveOptions& o, const Termination& stop) {
  SolveResult res;
  const double total = enumerate_candidates(p);
  if (!(total <= kMaxCandidates)) {
    res.call = CallStatus::Error;
    res.message = std::isinf(total)
                      ? fmt::format("enumerate: instance too large (more than {:.0f} candidate schedules); use "
                                    "--method bnb or milp",
                                    kMaxCandidates)
                      : fmt::format("enumerate: instance too large ({:.3g} candidate schedules, the limit is {:.0f}); "
                                    "use --method bnb or milp",
                                    total, kMaxCandidates);
    return res;
  }
  const auto& m = p.m();
  const int V = m.vehicle_count();
  double best = std::numeric_limits<double>::infinity();
  Assignment best_a;
  Timing best_t;
  std::string first_reason;
  long long evaluated = 0, infeasible = 0, truncated = 0;
  bool stopped = false;

  for (const auto& r : resolutions(p, p.term)) {
    // Per-vehicle atom lists (sorted: next_permutation walks every order).
    std::vector<std::vector<int>> atoms(V);
    for (auto [atom, v] : r) atoms[v].push_back(atom);
    for (auto& l : atoms) std::sort(l.begin(), l.end());
    // Option odometer over the atoms of r.
    std::vector<int> opt_count, opt(r.size(), 0);
    for (auto [atom, v] : r) opt_count.push_back(static_cast<int>(m.options(p.atoms[atom].task, v).size()));
    std::vector<int> option_of(p.atom_count(), 0);
    bool more_options = true;
    while (more_options && !stopped) {
      for (std::size_t i = 0; i < r.size(); ++i) option_of[r[i].first] = opt[i];
      std::vector<std::vector<int>> perm = atoms;
      bool more_orders = true;
      while (more_orders) {
        Assignment a;
        a.sequences.resize(V);
        for (int v = 0; v < V; ++v)
          for (int atom : perm[v]) a.sequences[v].push_back({atom, option_of[atom]});
        Timing t = earliest_timing(p, a);
        ++evaluated;
        if (t.truncated) ++truncated;
        if (!t.feasible) {
          ++infeasible;
          if (first_reason.empty()) first_reason = t.reason;
        } else if (t.cost < best) {
          best = t.cost;
          best_a = a;
          best_t = t;
        }
        if ((evaluated & 255) == 0 && stop.should_stop(evaluated)) {
          stopped = true;
          break;
        }
        // Odometer over the vehicles' permutations.
        more_orders = false;
        for (int v = 0; v < V; ++v) {
          if (std::next_permutation(perm[v].begin(), perm[v].end())) {
            more_orders = true;
            break;
          }
        }
      }
      more_options = false;
      for (std::size_t i = 0; i < r.size(); ++i) {
        if (++opt[i] < opt_count[i]) {
          more_options = true;
          break;
        }
        opt[i] = 0;
      }
    }
    if (stopped) break;
  }

  // A candidate whose timing hit its budget may have a (better) timing:
  // then nothing is proven, neither the optimum nor infeasibility.
  const std::string budget_note =
      truncated > 0 ? fmt::format("{} candidates were timed only up to the timing's budget, so no optimum or "
                                  "infeasibility is proven",
                                  truncated)
                    : std::string();
  if (std::isinf(best)) {
    res.status = stopped ? stop.reason() : truncated > 0 ? Status::Unknown : Status::Infeasible;
    res.message = stopped          ? "enumerate: stopped before any feasible schedule was found"
                  : truncated > 0 ? "enumerate: no schedule found; " + budget_note
                  : (evaluated == 1 ? first_reason
                                    : fmt::format("no selection and order admits a timing ({} candidates); "
                                                  "the first: {}",
                                                  evaluated, first_reason));
    return res;
  }
  const bool proven = !stopped && truncated == 0;
  Plan plan = make_plan(p, best_a, best_t);
  plan.method = name();
  plan.stats = {{"candidates", evaluated}, {"infeasible_candidates", infeasible}, {"seconds", stop.elapsed()}};
  if (truncated > 0) plan.stats["truncated_timings"] = truncated;
  // A stopped enumeration proves no bound.
  finish_plan(p, plan, stopped ? stop.reason() : proven ? Status::Optimal : Status::Feasible,
              proven ? plan.cost : -std::numeric_limits<double>::infinity(), o.loiter);
  return result_of(std::move(plan), truncated > 0 ? budget_note : std::string());
}

PlannerSpecs EnumeratePlanner::specs() const {
  PlannerSpecs s;
  s.name = "enumerate";
  s.summary = "every selection, option and order, timed exactly: the reference (small instances only)";
  s.exact_completion = s.exact_assignment = true;
  s.proves_infeasible = true;
  s.stats = {{"candidates", StatKind::Count, "schedules evaluated"},
             {"infeasible_candidates", StatKind::Count, "of those, the ones without a timing"},
             {"truncated_timings", StatKind::Count, "candidates timed only up to the timing's budget"}};
  return s;
}

}  // namespace spaplan::schedule
