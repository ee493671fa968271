// The adaptive search loop: pick a removal by its weight, remove, insert,
// time exactly, accept by record-to-record travel (docs/algorithms.md,
// "Large neighbourhood search (lns)").
#include <algorithm>
#include <array>
#include <cmath>

#include "parts.hpp"
#include "spaplan/lns/lns.hpp"

namespace spaplan::lns {

namespace {

using detail::Removal;

// Ropke and Pisinger's scores: a new best, better than the current, accepted.
constexpr double kScoreBest = 33, kScoreBetter = 9, kScoreAccepted = 13;
constexpr int kSegment = 100;         // rounds between weight updates
constexpr double kReaction = 0.2;     // how far a weight moves to its segment's score
constexpr double kMinWeight = 0.05;
constexpr double kDeviation = 0.03;   // record-to-record: accepted up to 3% above the best, shrinking to 0

double same(double a) { return 1e-9 * std::max(1.0, std::abs(a)); }

struct Weights {
  std::array<double, detail::kRemovals> w{}, score{};
  std::array<int, detail::kRemovals> uses{};

  int pick(detail::Rng& rng) const {
    double total = 0;
    for (double x : w) total += x;
    double r = rng.unit() * total;
    for (int i = 0; i < detail::kRemovals; ++i) {
      if (w[static_cast<std::size_t>(i)] <= 0) continue;
      if (r < w[static_cast<std::size_t>(i)]) return i;
      r -= w[static_cast<std::size_t>(i)];
    }
    for (int i = detail::kRemovals - 1; i >= 0; --i)
      if (w[static_cast<std::size_t>(i)] > 0) return i;
    return 0;
  }
  void update() {
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (w[i] <= 0 || uses[i] == 0) continue;
      w[i] = std::max(kMinWeight, (1 - kReaction) * w[i] + kReaction * score[i] / uses[i]);
      score[i] = 0;
      uses[i] = 0;
    }
  }
};

// How many objectives a round removes: between 2 and a quarter of the plan
// (at most 60), uniformly.
int removal_size(int placed, detail::Rng& rng) {
  const int hi = std::max(1, std::min(60, std::max(4, placed / 4)));
  const int lo = std::min(2, hi);
  return lo + rng.below(hi - lo + 1);
}

}  // namespace

LnsResult improve(const schedule::Problem& p, const schedule::Assignment& start, const LnsOptions& o,
                  const schedule::Termination& stop) {
  LnsResult res;
  res.best = start;
  const schedule::Timing t0 = schedule::earliest_timing(p, start);
  res.cost = t0.cost;
  res.stats.start_cost = t0.cost;
  if (!t0.feasible) return res;  // nothing to improve from (the caller's plan is checked elsewhere)

  detail::TermIndex ti(p.term, p.atom_count());
  detail::Legs legs(p);
  detail::Rng rng(o.seed);
  detail::Solution cur;
  cur.seq = start.sequences;
  cur.selected.assign(static_cast<std::size_t>(p.atom_count()), 0);
  for (const auto& q : cur.seq)
    for (const auto& st : q) cur.selected[static_cast<std::size_t>(st.atom)] = 1;
  // How many atoms the current plan flies: a `+` switched changes it.
  auto placed_in = [](const detail::Solution& s) {
    int n = 0;
    for (const auto& q : s.seq) n += static_cast<int>(q.size());
    return n;
  };
  int placed = placed_in(cur);
  cur.cost = t0.cost;
  cur.start = t0.start;
  detail::Solution best = cur;

  Weights wt;
  wt.w.fill(1);
  if (ti.alts().empty()) wt.w[static_cast<std::size_t>(Removal::Alternative)] = 0;
  if (ti.sequences().empty()) wt.w[static_cast<std::size_t>(Removal::Operand)] = 0;
  const bool timed = stop.time_left().has_value();
  // The order insertions keep, from the current plan (recomputed when it changes).
  std::vector<double> rank;
  bool rank_fresh = false;
  long long last_best = 0;  // the round of the last new best plan
  auto meets_bound = [&](double cost) { return o.lower_bound && *o.lower_bound >= cost - same(cost); };
  for (long long it = 0; it < o.iterations && !res.met_bound; ++it) {
    if (meets_bound(best.cost)) {
      res.met_bound = true;
      break;
    }
    if (o.stagnation > 0 && it - last_best >= o.stagnation) break;
    if (stop.should_stop(it)) {
      res.stopped = true;
      break;
    }
    ++res.stats.iterations;
    const int op = wt.pick(rng);
    ++wt.uses[static_cast<std::size_t>(op)];
    if (!rank_fresh) {
      rank = detail::global_order(cur, ti);
      rank_fresh = true;
    }
    detail::Solution cand = cur;
    auto moved = detail::remove_atoms(static_cast<Removal>(op), removal_size(placed, rng), cand, ti, legs, rng);
    // Half the repairs noised.
    detail::Rng* noise = rng.below(2) == 0 ? &rng : nullptr;
    if (!moved.empty() && detail::insert_atoms(p, std::move(moved), cand, ti, legs, rank, noise)) {
      const schedule::Timing t = schedule::earliest_timing(p, schedule::Assignment{cand.seq});
      if (!t.feasible) {
        ++res.stats.untimed;
      } else {
        cand.cost = t.cost;
        cand.start = t.start;
        // How far along the run is: rounds, rounds since the last new best
        // (the threshold widens again after one), or time.
        double progress = static_cast<double>(it) / static_cast<double>(o.iterations);
        if (o.stagnation > 0)
          progress = std::max(progress, static_cast<double>(it - last_best) / static_cast<double>(o.stagnation));
        if (timed) {
          const double used = stop.elapsed();
          progress = std::max(progress, used / (used + stop.time_left().value_or(0) + 1e-9));
        }
        double score = 0;
        if (cand.cost < best.cost - same(best.cost)) {
          score = kScoreBest;
          best = cand;
          ++res.stats.improved;
          res.stats.seconds_to_best = stop.elapsed();
          last_best = it;
        } else if (cand.cost < cur.cost - same(cur.cost)) {
          score = kScoreBetter;
        } else if (cand.cost <= best.cost * (1 + kDeviation * (1 - std::min(1.0, progress))) + same(best.cost)) {
          score = kScoreAccepted;
        }
        if (score > 0) {
          cur = std::move(cand);
          placed = placed_in(cur);
          rank_fresh = false;
          ++res.stats.accepted;
          wt.score[static_cast<std::size_t>(op)] += score;
        }
      }
    }
    if ((it + 1) % kSegment == 0) wt.update();
  }
  res.best.sequences = best.seq;
  res.cost = best.cost;
  return res;
}

}  // namespace spaplan::lns
