// The exact repair (docs/algorithms.md, "The exact repair"): branch and
// bound over where each freed atom goes, every candidate timed exactly.
#include <algorithm>
#include <cmath>
#include <limits>

#include "parts.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::lns::detail {

namespace {

struct Placement {
  double lb = 0;
  double delta = 0;  // the change of the vehicle's travel and task time
  int v = 0, pos = 0, option = 0;
};

class ExactSearch {
 public:
  ExactSearch(const schedule::Problem& p, const std::vector<int>& atoms, Solution& s, const TermIndex& ti, Legs& legs,
              const ExactBudget& b, double incumbent)
      : p_(p), atoms_(atoms), s_(s), ti_(ti), legs_(legs), budget_(b), best_cost_(incumbent) {}

  ExactOutcome run() {
    const int V = static_cast<int>(s_.seq.size());
    route_.assign(static_cast<std::size_t>(V), 0);
    for (int v = 0; v < V; ++v) route_[static_cast<std::size_t>(v)] = legs_.route(v, s_.seq[static_cast<std::size_t>(v)]);
    least_changes();
    dfs(0);
    out_.complete = !cut_;
    if (out_.found) {
      s_.seq = best_seq_;
      s_.cost = best_cost_;
      s_.start = best_start_;
    }
    return out_;
  }

 private:
  const schedule::Problem& p_;
  const std::vector<int>& atoms_;
  Solution& s_;
  const TermIndex& ti_;
  Legs& legs_;
  const ExactBudget budget_;
  double best_cost_;
  std::vector<std::vector<schedule::Step>> best_seq_;
  std::vector<double> best_start_;
  std::vector<double> route_;  // per vehicle: travel and task time of its sequence now
  // rest_[i]: a lower bound on what inserting atoms_[i..] adds to the
  // bound's figure (the sum of their least changes for cumulative, of the
  // negative ones for minmax, where they may go to any vehicle).
  std::vector<double> rest_;
  ExactOutcome out_;
  bool cut_ = false;

  double duration(int atom, int v, int option) const { return legs_.choice(atom, v, option).duration; }

  // A lower bound on the cost of every plan completing the current one:
  // a vehicle's completion is at least its start time plus its travel and
  // task time (the timing only adds waits), and a later insertion changes
  // that by at least its least change (start times are non-negative, the
  // scenario check, so a vehicle that starts flying adds at least that).
  double bound(int next, int v_new, double d_new) const {
    const auto& m = p_.m();
    const bool minmax = p_.cost == mission::CostKind::Minmax;
    double total = 0, top = 0;
    for (std::size_t v = 0; v < route_.size(); ++v) {
      const bool here = static_cast<int>(v) == v_new;
      if (s_.seq[v].empty() && !here) continue;  // completion 0: nothing flown
      const double c = m.vehicle(static_cast<int>(v)).start_time + route_[v] + (here ? d_new : 0);
      total += c;
      top = std::max(top, c);
    }
    return (minmax ? top : total) + rest_[static_cast<std::size_t>(next)];
  }

  // The least change of a vehicle's travel and task time that inserting
  // each freed atom can make, over every place it could take among the
  // kept atoms and the other freed ones: the added legs and task time less
  // the leg it replaces. Negative only where the travel breaks the triangle
  // inequality (Dubins turns, keep-out detours measured between different
  // entry and exit points), and then the bound allows for it.
  void least_changes() {
    const std::size_t k = atoms_.size();
    std::vector<double> least(k, kInf);
    for (std::size_t i = 0; i < k; ++i) {
      const int x = atoms_[i];
      for (const Choice& c : legs_.choices(x)) {
        const int v = c.vehicle;
        const auto& r = s_.seq[static_cast<std::size_t>(v)];
        // (atom, option) neighbours: -1 is the start (as a predecessor) or
        // nothing after (as a successor).
        std::vector<std::pair<int, int>> others;
        for (std::size_t j = 0; j < k; ++j)
          if (j != i)
            for (const Choice& o : legs_.choices(atoms_[j]))
              if (o.vehicle == v) others.push_back({atoms_[j], o.option});
        auto change = [&](int a, int oa, int b, int ob) {
          double d = legs_.time(v, a, oa, x, c.option) + c.duration;
          if (b >= 0) d += legs_.time(v, x, c.option, b, ob) - legs_.time(v, a, oa, b, ob);
          least[i] = std::min(least[i], d);
        };
        // Kept neighbours stay in their order: only consecutive ones (or the
        // start and the first) can have x between them with no freed atom.
        std::vector<std::pair<int, int>> kept{{-1, 0}};
        for (const auto& st : r) kept.push_back({st.atom, st.option});
        for (std::size_t t = 0; t < kept.size(); ++t) {
          const bool last = t + 1 == kept.size();
          change(kept[t].first, kept[t].second, last ? -1 : kept[t + 1].first, last ? 0 : kept[t + 1].second);
          for (const auto& [b, ob] : others) change(kept[t].first, kept[t].second, b, ob);
        }
        for (const auto& [a, oa] : others) {
          change(a, oa, -1, 0);
          for (std::size_t t = 1; t < kept.size(); ++t) change(a, oa, kept[t].first, kept[t].second);
          for (const auto& [b, ob] : others)
            if (b != a) change(a, oa, b, ob);
        }
      }
    }
    const bool minmax = p_.cost == mission::CostKind::Minmax;
    rest_.assign(k + 1, 0);
    for (std::size_t i = k; i-- > 0;) {
      const double l = std::isfinite(least[i]) ? least[i] : 0;
      rest_[i] = rest_[i + 1] + (minmax ? std::min(0.0, l) : l);
    }
  }

  // Positions [lo, hi] of x on v where a timing may exist, for an option
  // of positive duration (dur_pos) and of zero duration (dur_zero): a
  // vehicle cannot fly y before x when x must end before y starts and one
  // of them takes time, nor fly two initial objectives of one synchronized
  // start when the first takes time (they start at one instant).
  struct Range {
    int lo_pos = 0, hi_pos = 0, lo_zero = 0, hi_zero = 0;
  };
  Range range(int x, int v) const {
    const auto& r = s_.seq[static_cast<std::size_t>(v)];
    const int len = static_cast<int>(r.size());
    const bool completion = p_.dot == mission::DotSemantics::Completion;
    Range g{0, len, 0, len};
    const int joint = ti_.joint(x);
    for (int j = 0; j < len; ++j) {
      const int y = r[static_cast<std::size_t>(j)].atom;
      const bool y_takes = duration(y, v, r[static_cast<std::size_t>(j)].option) > 0;
      // x must end before y starts: flying y first has no timing when
      // either takes time, whatever the travel.
      if (ti_.must_end_before(y, x, completion)) {
        g.lo_pos = std::max(g.lo_pos, j + 1);
        if (y_takes) g.lo_zero = std::max(g.lo_zero, j + 1);
      }
      if (ti_.must_end_before(x, y, completion)) {
        g.hi_pos = std::min(g.hi_pos, j);
        if (y_takes) g.hi_zero = std::min(g.hi_zero, j);
      }
      // One instant for both: the first flown must take no time.
      if (joint >= 0 && ti_.joint(y) == joint) {
        g.lo_pos = std::max(g.lo_pos, j + 1);
        if (y_takes) {
          g.hi_pos = std::min(g.hi_pos, j);
          g.hi_zero = std::min(g.hi_zero, j);
        }
      }
    }
    return g;
  }

  void leaf() {
    if (out_.timed >= budget_.leaves || (budget_.stop && budget_.stop->should_stop())) {
      cut_ = true;
      return;
    }
    ++out_.timed;
    const schedule::Timing t = schedule::earliest_timing(p_, schedule::Assignment{s_.seq});
    // Strictly cheaper than the best so far (by more than rounding).
    const bool better = std::isinf(best_cost_) ? true : t.cost < best_cost_ - 1e-9 * std::max(1.0, std::abs(best_cost_));
    if (!t.feasible || !better) return;
    best_cost_ = t.cost;
    best_seq_ = s_.seq;
    best_start_ = t.start;
    out_.found = true;
  }

  // Whether a bound cuts against the best cost (a margin for the rounding
  // of the sums, far below what counts as an improvement).
  bool cuts(double lb) const { return lb - 1e-9 * std::max(1.0, std::abs(lb)) >= best_cost_; }

  void dfs(std::size_t i) {
    if (cut_) return;
    if (i == atoms_.size()) {
      leaf();
      return;
    }
    const int x = atoms_[i];
    std::vector<Placement> places;
    for (int v : p_.atoms[static_cast<std::size_t>(x)].vehicles) {
      auto& r = s_.seq[static_cast<std::size_t>(v)];
      const int len = static_cast<int>(r.size());
      const Range g = range(x, v);
      for (int pos = 0; pos <= len; ++pos) {
        const int pa = pos > 0 ? r[static_cast<std::size_t>(pos) - 1].atom : -1;
        const int po = pos > 0 ? r[static_cast<std::size_t>(pos) - 1].option : 0;
        for (const Choice& c : legs_.choices(x)) {
          if (c.vehicle != v) continue;
          const bool takes = c.duration > 0;
          if (pos < (takes ? g.lo_pos : g.lo_zero) || pos > (takes ? g.hi_pos : g.hi_zero)) continue;
          if (++out_.nodes > budget_.nodes) {
            cut_ = true;
            return;
          }
          double d = legs_.time(v, pa, po, x, c.option) + c.duration;
          if (pos < len) {
            const auto& nx = r[static_cast<std::size_t>(pos)];
            d += legs_.time(v, x, c.option, nx.atom, nx.option) - legs_.time(v, pa, po, nx.atom, nx.option);
          }
          // The bound with this placement made (an empty vehicle starts flying).
          const double lb = bound(static_cast<int>(i) + 1, v, d);
          if (!cuts(lb)) places.push_back({lb, d, v, pos, c.option});
        }
      }
    }
    // The most promising first; ties in the order generated.
    std::stable_sort(places.begin(), places.end(), [](const Placement& a, const Placement& b) { return a.lb < b.lb; });
    for (const Placement& pl : places) {
      if (cut_ || cuts(pl.lb)) return;  // sorted: the rest cannot do better
      auto& r = s_.seq[static_cast<std::size_t>(pl.v)];
      r.insert(r.begin() + pl.pos, schedule::Step{x, pl.option});
      route_[static_cast<std::size_t>(pl.v)] += pl.delta;
      dfs(i + 1);
      route_[static_cast<std::size_t>(pl.v)] -= pl.delta;
      r.erase(r.begin() + pl.pos);
    }
  }
};

}  // namespace

ExactOutcome exact_insert(const schedule::Problem& p, const std::vector<int>& atoms, Solution& s, const TermIndex& ti,
                          Legs& legs, const ExactBudget& budget, double incumbent) {
  ExactSearch search(p, atoms, s, ti, legs, budget, incumbent);
  return search.run();
}

}  // namespace spaplan::lns::detail
