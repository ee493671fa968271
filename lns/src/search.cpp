// The adaptive search loop: pick a removal by its weight, remove, insert,
// time exactly, accept by record-to-record travel (docs/algorithms.md,
// "Large neighbourhood search (lns)").
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>

#include "parts.hpp"
#include "spaplan/lns/lns.hpp"

namespace spaplan::lns {

namespace {

using detail::Removal;

// The operators: the seven removals repaired greedily, then two repaired
// exactly (a small removal; a running `+` with every branch tried).
constexpr int kExactOp = detail::kRemovals, kExactAltOp = detail::kRemovals + 1;
constexpr int kOps = detail::kRemovals + 2;

// Ropke and Pisinger's scores: a new best, better than the current, accepted.
constexpr double kScoreBest = 33, kScoreBetter = 9, kScoreAccepted = 13;
constexpr int kSegment = 100;         // rounds between weight updates
constexpr double kReaction = 0.2;     // how far a weight moves to its segment's score
constexpr double kMinWeight = 0.05;
constexpr double kDeviation = 0.03;   // record-to-record: accepted up to 3% above the best, shrinking to 0
constexpr std::size_t kMaxBranchSelections = 8;  // the exact `+` repair: selections tried at most
constexpr long long kExactNodes = 20000;         // placements an exact repair looks at at most
constexpr double kPlacementsPerTiming = 2000;
constexpr double kExactWeight = 0.25;            // the exact operators' starting weight (the others: 1)

double same(double a) { return 1e-9 * std::max(1.0, std::abs(a)); }

template <int N>
struct Weights {
  std::array<double, N> w{}, score{};
  std::array<int, N> uses{};
  // The work the rounds of each operator did, in timings: a greedy round
  // times one plan, an exact one every candidate it looks at, plus its
  // placements looked at (kPlacementsPerTiming of them cost about one
  // timing); counted rather than clocked so that a run stays deterministic.
  std::array<double, N> work{};

  int pick(detail::Rng& rng) const {
    double total = 0;
    for (double x : w) total += x;
    double r = rng.unit() * total;
    for (int i = 0; i < N; ++i) {
      if (w[static_cast<std::size_t>(i)] <= 0) continue;
      if (r < w[static_cast<std::size_t>(i)]) return i;
      r -= w[static_cast<std::size_t>(i)];
    }
    for (int i = N - 1; i >= 0; --i)
      if (w[static_cast<std::size_t>(i)] > 0) return i;
    return 0;
  }
  void update() {
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (w[i] <= 0 || uses[i] == 0) continue;
      // The score per round, divided by the work per round: an operator
      // that costs many timings must earn that much more per round.
      const double per_round = score[i] / uses[i];
      // The floor as well: an expensive operator may fall further.
      const double cost = std::max(1.0, work[i] / uses[i]);
      w[i] = std::max(kMinWeight / cost, (1 - kReaction) * w[i] + kReaction * per_round / cost);
      score[i] = 0;
      uses[i] = 0;
      work[i] = 0;
    }
  }
};

// How many objectives a round removes: between 2 and a quarter of the plan,
// but up to 8 on a small plan (all of it below 8; at most 60), uniformly;
// for an exact repair, between 2 and its size. (Up to 4 of 8 objectives
// could not reach plans that move most of them: docs/results.md, session 15.)
int removal_size(int placed, detail::Rng& rng) {
  const int hi = std::max(1, std::min(60, std::max(std::min(placed, 8), placed / 4)));
  const int lo = std::min(2, hi);
  return lo + rng.below(hi - lo + 1);
}
int exact_removal_size(int exact, detail::Rng& rng) {
  const int lo = std::min(2, exact);
  return lo + rng.below(exact - lo + 1);
}

// What a round works with.
struct Ctx {
  const schedule::Problem& p;
  const detail::TermIndex& ti;
  detail::Legs& legs;
  detail::Rng& rng;
  const LnsOptions& o;
  LnsStats& st;
  const schedule::Termination& stop;
  bool waits;  // the greedy repair's estimate this round (LnsOptions::waits)
};

// How a repair ended: nothing to repair, a plan without a timing, or a
// timed plan (its cost and starts set).
enum class Repaired { None, Untimed, Timed };

Repaired timed(const schedule::Problem& p, detail::Solution& s) {
  const schedule::Timing t = schedule::earliest_timing(p, schedule::Assignment{s.seq});
  if (!t.feasible) return Repaired::Untimed;
  s.cost = t.cost;
  s.start = t.start;
  return Repaired::Timed;
}

// A removal, then the greedy insertion with regret (noised half the time).
Repaired greedy_round(Ctx& c, int op, int placed, const std::vector<double>& rank, detail::Solution& cand) {
  auto moved = detail::remove_atoms(static_cast<Removal>(op), removal_size(placed, c.rng), cand, c.ti, c.legs, c.rng);
  detail::Rng* noise = c.rng.below(2) == 0 ? &c.rng : nullptr;
  if (moved.empty() || !detail::insert_atoms(c.p, std::move(moved), cand, c.ti, c.legs, rank, noise, c.waits)) return Repaired::None;
  return timed(c.p, cand);
}


// A small removal (random, related, a route run, the worst or the
// critical chain), repaired greedily and then exactly with the greedy
// plan's cost to beat.
Repaired exact_round(Ctx& c, const std::vector<double>& rank, detail::Solution& cand) {
  constexpr Removal kinds[] = {Removal::Random, Removal::Related, Removal::Route, Removal::Worst, Removal::Critical};
  const Removal kind = kinds[c.rng.below(5)];
  auto moved = detail::remove_atoms(kind, exact_removal_size(c.o.exact_size, c.rng), cand, c.ti, c.legs, c.rng);
  if (moved.empty()) return Repaired::None;
  ++c.st.exact;
  detail::Solution greedy = cand;
  Repaired g = Repaired::Untimed;
  if (detail::insert_atoms(c.p, moved, greedy, c.ti, c.legs, rank, nullptr, c.waits)) g = timed(c.p, greedy);
  const double incumbent = g == Repaired::Timed ? greedy.cost : std::numeric_limits<double>::infinity();
  const auto e = detail::exact_insert(c.p, moved, cand, c.ti, c.legs, {c.o.exact_leaves, kExactNodes, &c.stop}, incumbent);
  c.st.exact_complete += e.complete;
  c.st.exact_timed += e.timed;
  c.st.exact_nodes += e.nodes;
  if (e.found) {
    c.st.exact_better += g == Repaired::Timed;
    return Repaired::Timed;
  }
  if (g == Repaired::Timed) cand = std::move(greedy);
  return g;
}

// A running `+` taken out, and the best of every selection under it
// (nested `+` every way), each re-inserted exactly; when one has more
// objectives than the exact size (or there are too many), a random branch
// repaired greedily.
Repaired exact_alternative_round(Ctx& c, const std::vector<double>& rank, detail::Solution& cand) {
  const detail::NodeSpan* n = detail::free_alternative(cand, c.ti, c.rng);
  if (!n) return Repaired::None;
  std::vector<std::vector<int>> sels;
  if (!detail::TermIndex::selections(*n->term, kMaxBranchSelections, static_cast<std::size_t>(c.o.exact_size), sels)) {
    c.ti.select_under(*n->term, cand.selected, c.rng);
    std::vector<int> in;
    for (int a = n->lo; a < n->hi; ++a)
      if (cand.selected[static_cast<std::size_t>(a)]) in.push_back(a);
    if (!detail::insert_atoms(c.p, std::move(in), cand, c.ti, c.legs, rank, nullptr, c.waits)) return Repaired::None;
    return timed(c.p, cand);
  }
  ++c.st.exact;
  std::optional<detail::Solution> best;
  double best_cost = std::numeric_limits<double>::infinity();
  // One budget of timings for all the selections together; complete when
  // every selection's search ended within it.
  long long left = c.o.exact_leaves;
  bool complete = true;
  for (const auto& sel : sels) {
    if (left <= 0) {
      complete = false;
      break;
    }
    detail::Solution trial = cand;
    for (int a : sel) trial.selected[static_cast<std::size_t>(a)] = 1;
    const auto e = detail::exact_insert(c.p, sel, trial, c.ti, c.legs, {left, kExactNodes, &c.stop}, best_cost);
    left -= e.timed;
    c.st.exact_timed += e.timed;
    c.st.exact_nodes += e.nodes;
    complete = complete && e.complete;
    if (e.found) {
      best_cost = trial.cost;
      best = std::move(trial);
    }
  }
  c.st.exact_complete += complete;
  if (!best) return Repaired::Untimed;
  cand = std::move(*best);
  return Repaired::Timed;
}

// A restart's start: the best plan with a large random part (a fifth to a
// third of its atoms, at most 150) removed and re-inserted greedily with
// noise; the best plan itself when a few tries give no timed plan.
detail::Solution kicked(Ctx& c, const detail::Solution& best, int placed) {
  const std::vector<double> rank = detail::global_order(best, c.ti);
  const int lo = std::max(2, placed / 5), hi = std::max(lo, std::min(150, placed / 3));
  for (int t = 0; t < 5; ++t) {
    detail::Solution cand = best;
    auto moved = detail::remove_atoms(Removal::Random, lo + c.rng.below(hi - lo + 1), cand, c.ti, c.legs, c.rng);
    if (moved.empty() || !detail::insert_atoms(c.p, std::move(moved), cand, c.ti, c.legs, rank, &c.rng, c.waits))
      continue;
    if (timed(c.p, cand) == Repaired::Timed) return cand;
  }
  return best;
}

// Whether the term makes an objective wait for others: an `S`, a `~`, a
// `.` under completion order (the waits estimate pays there; without such
// waits it only differs by keeping the old starts of a shortened route).
bool waits_for_others(const schedule::Problem& p, const detail::TermIndex& ti) {
  const bool completion = p.dot == mission::DotSemantics::Completion;
  return std::any_of(ti.sequences().begin(), ti.sequences().end(), [&](const detail::NodeSpan& n) {
    return n.op == spec::Op::Sync || n.op == spec::Op::StartAfter || (n.op == spec::Op::Seq && completion);
  });
}

// The greedy repairs' two estimates, weighted as the operators are: by
// travel and task time (0) and with the waits (1). Both where the term
// makes objectives wait and the option is unset; the exact repair's greedy
// start and the kicks use the waits there.
class Estimates {
 public:
  Estimates(const schedule::Problem& p, const detail::TermIndex& ti, const LnsOptions& o)
      : fallback_(o.waits.value_or(waits_for_others(p, ti))) {
    if (o.waits)
      w_.w = {*o.waits ? 0.0 : 1.0, *o.waits ? 1.0 : 0.0};
    else
      w_.w = {1.0, fallback_ ? 1.0 : 0.0};
    both_ = w_.w[0] > 0 && w_.w[1] > 0;
  }
  // The estimate outside the greedy rounds.
  bool fallback() const { return fallback_; }
  // A greedy round's estimate (a random draw only when both are in play).
  bool pick(detail::Rng& rng) {
    e_ = both_ ? w_.pick(rng) : w_.w[1] > 0 ? 1 : 0;
    ++w_.uses[static_cast<std::size_t>(e_)];
    w_.work[static_cast<std::size_t>(e_)] += 1;
    return e_ == 1;
  }
  // The score of the round's plan, for the estimate its greedy round used.
  void credit(bool greedy, double score) {
    if (greedy) w_.score[static_cast<std::size_t>(e_)] += score;
  }
  void update() { w_.update(); }

 private:
  bool fallback_, both_ = false;
  Weights<2> w_;
  int e_ = 0;
};

}  // namespace

LnsResult detail::improve_one(const schedule::Problem& p, const schedule::Assignment& start, const LnsOptions& o,
                              const schedule::Termination& stop, std::atomic<bool>* met) {
  LnsResult res;
  res.best = start;
  const schedule::Timing t0 = schedule::earliest_timing(p, start);
  res.cost = t0.cost;
  res.stats.start_cost = t0.cost;
  if (!t0.feasible) return res;  // nothing to improve from (the caller's plan is checked elsewhere)
  res.stats.trajectory.push_back({stop.elapsed(), 0, t0.cost});

  detail::TermIndex ti(p.term, p.atom_count());
  detail::Legs legs(p);
  detail::Rng rng(o.seed);
  Estimates est(p, ti, o);
  Ctx ctx{p, ti, legs, rng, o, res.stats, stop, est.fallback()};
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

  Weights<kOps> wt;
  wt.w.fill(1);
  wt.w[kExactOp] = wt.w[kExactAltOp] = kExactWeight;
  if (ti.alts().empty()) wt.w[static_cast<std::size_t>(Removal::Alternative)] = 0;
  if (ti.sequences().empty()) wt.w[static_cast<std::size_t>(Removal::Operand)] = 0;
  if (o.exact_size <= 0) wt.w[kExactOp] = 0;
  if (o.exact_size <= 0 || ti.alts().empty()) wt.w[kExactAltOp] = 0;
  const bool timed_run = stop.time_left().has_value();
  // A node limit (rounds) as a budget: the acceptance margin shrinks with
  // the rounds of it used, as under a time limit with the time used.
  const std::optional<long long> node_budget = stop.nodes_allowed();
  // The order insertions keep, from the current plan (recomputed when it changes).
  std::vector<double> rank;
  bool rank_fresh = false;
  long long last_best = 0;  // the round of the last new best plan
  long long best_round = 0; // the round of the last new best cost
  int futile = 0;           // restarts in a row that have found no new best plan
  auto meets_bound = [&](double cost) { return o.lower_bound && *o.lower_bound >= cost - same(cost); };
  // Restarts have stopped paying: enough in a row found nothing and the
  // last new best cost is older than nine tenths of the rounds run (counted
  // in rounds, not seconds, so that a node budget settles as a time limit
  // would, deterministically).
  auto settled = [&](long long it) { return futile >= o.max_futile_restarts && it >= 10 * best_round; };
  for (long long it = 0; it < o.iterations && !res.met_bound; ++it) {
    if (meets_bound(best.cost)) {
      res.met_bound = true;
      if (met) *met = true;
      break;
    }
    if (met && met->load(std::memory_order_relaxed)) break;  // another search met the bound
    if (o.stagnation > 0 && it - last_best >= o.stagnation) {
      if (!o.restart || settled(it)) break;
      // Stagnated with time left: again from the best plan, kicked, with
      // the threshold as wide as after a new best.
      ++futile;
      ctx.waits = est.fallback();
      cur = kicked(ctx, best, placed_in(best));
      placed = placed_in(cur);
      rank_fresh = false;
      last_best = it;
      ++res.stats.restarts;
      if (cur.cost < best.cost - same(best.cost)) {
        best = cur;
        futile = 0;
        best_round = it;
        ++res.stats.improved;
        res.stats.seconds_to_best = stop.elapsed();
        res.stats.trajectory.push_back({res.stats.seconds_to_best, it, cur.cost});
      }
    }
    if (stop.should_stop(it)) {
      res.stopped = true;
      break;
    }
    ++res.stats.iterations;
    const int op = wt.pick(rng);
    ++wt.uses[static_cast<std::size_t>(op)];
    const bool greedy = op != kExactOp && op != kExactAltOp;
    ctx.waits = greedy ? est.pick(rng) : est.fallback();
    if (!rank_fresh) {
      rank = detail::global_order(cur, ti);
      rank_fresh = true;
    }
    detail::Solution cand = cur;
    const long long timed_before = res.stats.exact_timed, nodes_before = res.stats.exact_nodes;
    const Repaired r = op == kExactOp      ? exact_round(ctx, rank, cand)
                       : op == kExactAltOp ? exact_alternative_round(ctx, rank, cand)
                                           : greedy_round(ctx, op, placed, rank, cand);
    wt.work[static_cast<std::size_t>(op)] += 1 + static_cast<double>(res.stats.exact_timed - timed_before) +
                                             static_cast<double>(res.stats.exact_nodes - nodes_before) / kPlacementsPerTiming;
    if (r == Repaired::Untimed) ++res.stats.untimed;
    if (r == Repaired::Timed) {
      // How far along the run is: rounds, rounds since the last new best
      // (the threshold widens again after one), or time.
      double progress = static_cast<double>(it) / static_cast<double>(o.iterations);
      if (o.stagnation > 0)
        progress = std::max(progress, static_cast<double>(it - last_best) / static_cast<double>(o.stagnation));
      if (node_budget && *node_budget > 0)
        progress = std::max(progress, static_cast<double>(it) / static_cast<double>(*node_budget));
      if (timed_run) {
        const double used = stop.elapsed();
        progress = std::max(progress, used / (used + stop.time_left().value_or(0) + 1e-9));
      }
      double score = 0;
      if (cand.cost < best.cost - same(best.cost)) {
        score = kScoreBest;
        best = cand;
        ++res.stats.improved;
        res.stats.seconds_to_best = stop.elapsed();
        res.stats.trajectory.push_back({res.stats.seconds_to_best, it + 1, cand.cost});
        last_best = it;
        futile = 0;
        best_round = it + 1;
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
        est.credit(greedy, score);
      }
    }
    if ((it + 1) % kSegment == 0) {
      wt.update();
      est.update();
    }
  }
  res.best.sequences = best.seq;
  res.cost = best.cost;
  return res;
}

}  // namespace spaplan::lns
