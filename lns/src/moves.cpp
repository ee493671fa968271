// Removal and insertion (docs/algorithms.md, "Large neighbourhood search").
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "parts.hpp"

namespace spaplan::lns::detail {

namespace {

// The placed atoms, in vehicle then sequence order.
std::vector<int> placed(const Solution& s) {
  std::vector<int> out;
  for (const auto& q : s.seq)
    for (const auto& st : q) out.push_back(st.atom);
  return out;
}

void take_out(Solution& s, const std::vector<int>& atoms) {
  std::vector<char> gone(s.selected.size(), 0);
  for (int a : atoms) gone[static_cast<std::size_t>(a)] = 1;
  for (auto& q : s.seq)
    q.erase(std::remove_if(q.begin(), q.end(), [&](const schedule::Step& st) { return gone[static_cast<std::size_t>(st.atom)] != 0; }),
            q.end());
}

// The first q atoms of `order` after a partial Fisher-Yates shuffle.
std::vector<int> sample(std::vector<int> order, int q, Rng& rng) {
  const int n = static_cast<int>(order.size());
  q = std::min(q, n);
  for (int i = 0; i < q; ++i) std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(i + rng.below(n - i))]);
  order.resize(static_cast<std::size_t>(q));
  return order;
}

// Atoms nearest (by task entry) to a random placed one.
std::vector<int> related(const Solution& s, int q, Legs& legs, Rng& rng) {
  std::vector<std::pair<int, mission::Point>> at;
  for (std::size_t v = 0; v < s.seq.size(); ++v)
    for (const auto& st : s.seq[v]) at.push_back({st.atom, legs.choice(st.atom, static_cast<int>(v), st.option).entry});
  if (at.empty()) return {};
  const mission::Point c = at[static_cast<std::size_t>(rng.below(static_cast<int>(at.size())))].second;
  std::vector<std::pair<double, int>> d;
  for (const auto& [a, pt] : at) d.push_back({std::hypot(pt.x - c.x, pt.y - c.y), a});
  std::sort(d.begin(), d.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < d.size() && static_cast<int>(out.size()) < q; ++i) out.push_back(d[i].second);
  return out;
}

// A run of consecutive objectives of one vehicle.
std::vector<int> route_run(const Solution& s, int q, Rng& rng) {
  std::vector<int> flying;
  for (std::size_t v = 0; v < s.seq.size(); ++v)
    if (!s.seq[v].empty()) flying.push_back(static_cast<int>(v));
  if (flying.empty()) return {};
  const auto& r = s.seq[static_cast<std::size_t>(flying[static_cast<std::size_t>(rng.below(static_cast<int>(flying.size())))])];
  const int len = static_cast<int>(r.size());
  const int from = rng.below(len);
  std::vector<int> out;
  for (int i = from; i < len && static_cast<int>(out.size()) < q; ++i) out.push_back(r[static_cast<std::size_t>(i)].atom);
  return out;
}

// The objectives whose removal saves the most travel, with noise.
std::vector<int> worst(const Solution& s, int q, Legs& legs, Rng& rng) {
  std::vector<std::pair<double, int>> saving;
  for (std::size_t vi = 0; vi < s.seq.size(); ++vi) {
    const int v = static_cast<int>(vi);
    const auto& r = s.seq[vi];
    for (std::size_t i = 0; i < r.size(); ++i) {
      const int pa = i > 0 ? r[i - 1].atom : -1, po = i > 0 ? r[i - 1].option : 0;
      double save = legs.time(v, pa, po, r[i].atom, r[i].option);
      if (i + 1 < r.size())
        save += legs.time(v, r[i].atom, r[i].option, r[i + 1].atom, r[i + 1].option) -
                legs.time(v, pa, po, r[i + 1].atom, r[i + 1].option);
      saving.push_back({-save * (0.75 + 0.5 * rng.unit()), r[i].atom});
    }
  }
  std::sort(saving.begin(), saving.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < saving.size() && static_cast<int>(out.size()) < q; ++i) out.push_back(saving[i].second);
  return out;
}

// The chain of objectives that ends a vehicle's route late, walked back
// from its last objective by the last timing (s.start): an objective that
// started when its vehicle arrived was held up by the one before it on the
// vehicle; one that waited, by an objective that ended (or, a synchronized
// or `.` start, started) at that instant. A removal heuristic only, so the
// instants are matched loosely and a window's wait ends the chain.
std::vector<int> critical_chain(const Solution& s, Legs& legs, int v0) {
  const std::size_t n = s.selected.size();
  std::vector<int> veh(n, -1), prev(n, -1);
  std::vector<double> end(n, 0), arrive(n, 0);
  for (std::size_t v = 0; v < s.seq.size(); ++v) {
    const auto& r = s.seq[v];
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto a = static_cast<std::size_t>(r[i].atom);
      const int pa = i > 0 ? r[i - 1].atom : -1, po = i > 0 ? r[i - 1].option : 0;
      veh[a] = static_cast<int>(v);
      prev[a] = pa;
      end[a] = s.start[a] + legs.choice(r[i].atom, static_cast<int>(v), r[i].option).duration;
      arrive[a] = (pa >= 0 ? end[static_cast<std::size_t>(pa)] : 0) + legs.time(static_cast<int>(v), pa, po, r[i].atom, r[i].option);
    }
  }
  const auto tol = [&](std::size_t a) { return 1e-6 * std::max(1.0, std::abs(s.start[a])); };
  const auto on_arrival = [&](std::size_t a) { return s.start[a] <= arrive[a] + tol(a); };
  std::vector<int> chain;
  std::vector<char> seen(n, 0);
  int a = s.seq[static_cast<std::size_t>(v0)].back().atom;
  while (a >= 0 && !seen[static_cast<std::size_t>(a)]) {
    const auto ua = static_cast<std::size_t>(a);
    seen[ua] = 1;
    chain.push_back(a);
    if (on_arrival(ua)) {
      a = prev[ua];
      continue;
    }
    // Waited: for an objective that ended then, else for one that started
    // then (preferably on its own arrival: the one a synchronized start waited for).
    int by_end = -1, by_start = -1;
    for (std::size_t x = 0; x < n; ++x) {
      if (veh[x] < 0 || x == ua || seen[x]) continue;
      if (std::abs(end[x] - s.start[ua]) <= tol(ua)) by_end = static_cast<int>(x);
      else if (std::abs(s.start[x] - s.start[ua]) <= tol(ua) && (by_start < 0 || on_arrival(x)))
        by_start = static_cast<int>(x);
    }
    a = by_end >= 0 ? by_end : by_start;
  }
  return chain;
}

// Up to half of the critical chain of the vehicle that ends last (or, a
// third of the time, of a random vehicle), and the objectives nearest (by
// task entry) to those, q in all: under minmax only a change on that chain
// lowers the cost, and the neighbours give its objectives somewhere to go.
std::vector<int> critical(const Solution& s, int q, Legs& legs, Rng& rng) {
  int v0 = -1;
  double latest = -kInf;
  std::vector<int> flying;
  for (std::size_t v = 0; v < s.seq.size(); ++v) {
    if (s.seq[v].empty()) continue;
    flying.push_back(static_cast<int>(v));
    const auto& last = s.seq[v].back();
    const double e = s.start[static_cast<std::size_t>(last.atom)] +
                     legs.choice(last.atom, static_cast<int>(v), last.option).duration;
    if (e > latest) latest = e, v0 = static_cast<int>(v);
  }
  if (flying.empty()) return {};
  if (rng.below(3) == 0) v0 = flying[static_cast<std::size_t>(rng.below(static_cast<int>(flying.size())))];
  std::vector<int> out = sample(critical_chain(s, legs, v0), std::max(1, q / 2), rng);
  std::vector<char> in(s.selected.size(), 0);
  for (int a : out) in[static_cast<std::size_t>(a)] = 1;
  std::vector<std::pair<int, mission::Point>> at;
  for (std::size_t v = 0; v < s.seq.size(); ++v)
    for (const auto& st : s.seq[v]) at.push_back({st.atom, legs.choice(st.atom, static_cast<int>(v), st.option).entry});
  std::vector<mission::Point> seeds;
  for (const auto& [a, pt] : at)
    if (in[static_cast<std::size_t>(a)]) seeds.push_back(pt);
  std::vector<std::pair<double, int>> d;
  for (const auto& [a, pt] : at) {
    if (in[static_cast<std::size_t>(a)]) continue;
    double best = kInf;
    for (const mission::Point& c : seeds) best = std::min(best, std::hypot(pt.x - c.x, pt.y - c.y));
    d.push_back({best * (0.75 + 0.5 * rng.unit()), a});
  }
  std::sort(d.begin(), d.end());
  for (std::size_t i = 0; i < d.size() && static_cast<int>(out.size()) < q; ++i) out.push_back(d[i].second);
  return out;
}

// The placed atoms of one operand of a `.`, `S` or `~`.
std::vector<int> operand(const Solution& s, const TermIndex& ti, Rng& rng) {
  const auto& seqs = ti.sequences();
  if (seqs.empty()) return {};
  const NodeSpan& n = seqs[static_cast<std::size_t>(rng.below(static_cast<int>(seqs.size())))];
  const int k = rng.below(static_cast<int>(n.kid_lo.size()) - 1);
  std::vector<int> out;
  for (int a : placed(s))
    if (a >= n.kid_lo[static_cast<std::size_t>(k)] && a < n.kid_lo[static_cast<std::size_t>(k) + 1]) out.push_back(a);
  return out;
}

// A running `+` chosen with rng, and the kid that runs.
std::pair<const NodeSpan*, int> running_alternative(const Solution& s, const TermIndex& ti, Rng& rng) {
  std::vector<const NodeSpan*> running;
  for (const NodeSpan& n : ti.alts())
    for (int a = n.lo; a < n.hi; ++a)
      if (s.selected[static_cast<std::size_t>(a)]) {
        running.push_back(&n);
        break;
      }
  if (running.empty()) return {nullptr, 0};
  const NodeSpan& n = *running[static_cast<std::size_t>(rng.below(static_cast<int>(running.size())))];
  const int kids = static_cast<int>(n.kid_lo.size()) - 1;
  int current = 0;
  while (current < kids && !std::any_of(s.selected.begin() + n.kid_lo[static_cast<std::size_t>(current)],
                                        s.selected.begin() + n.kid_lo[static_cast<std::size_t>(current) + 1],
                                        [](char c) { return c != 0; }))
    ++current;
  return {&n, current};
}

void unselect(Solution& s, const NodeSpan& n) {
  std::vector<int> out_atoms;
  for (int a = n.lo; a < n.hi; ++a)
    if (s.selected[static_cast<std::size_t>(a)]) out_atoms.push_back(a);
  take_out(s, out_atoms);
  for (int a : out_atoms) s.selected[static_cast<std::size_t>(a)] = 0;
}

// Another branch of a `+` that runs: its atoms out (and unselected), the new
// branch's atoms selected, to be inserted.
std::vector<int> alternative(Solution& s, const TermIndex& ti, Rng& rng) {
  const auto [np, current] = running_alternative(s, ti, rng);
  if (!np) return {};
  const NodeSpan& n = *np;
  const int kids = static_cast<int>(n.kid_lo.size()) - 1;
  int k = rng.below(kids - 1);
  if (k >= current) ++k;
  unselect(s, n);
  ti.select_under(n.term->kids[static_cast<std::size_t>(k)], s.selected, rng);
  std::vector<int> in;
  for (int a = n.kid_lo[static_cast<std::size_t>(k)]; a < n.kid_lo[static_cast<std::size_t>(k) + 1]; ++a)
    if (s.selected[static_cast<std::size_t>(a)]) in.push_back(a);
  return in;
}

}  // namespace

const NodeSpan* free_alternative(Solution& s, const TermIndex& ti, Rng& rng) {
  const auto [np, current] = running_alternative(s, ti, rng);
  (void)current;
  if (np) unselect(s, *np);
  return np;
}

std::vector<int> remove_atoms(Removal r, int q, Solution& s, const TermIndex& ti, Legs& legs, Rng& rng) {
  std::vector<int> out;
  switch (r) {
    case Removal::Random: out = sample(placed(s), q, rng); break;
    case Removal::Related: out = related(s, q, legs, rng); break;
    case Removal::Route: out = route_run(s, q, rng); break;
    case Removal::Worst: out = worst(s, q, legs, rng); break;
    case Removal::Critical: out = critical(s, q, legs, rng); break;
    case Removal::Operand:
      // A whole operand, but not the whole plan: at most twice the size.
      out = operand(s, ti, rng);
      if (static_cast<int>(out.size()) > 2 * q) out = sample(std::move(out), 2 * q, rng);
      break;
    case Removal::Alternative: return alternative(s, ti, rng);
  }
  take_out(s, out);
  return out;
}

// ------------------------------------------------------------ insertion

namespace {

// The cheapest and second-cheapest estimated cost of an atom on one
// vehicle, over the positions its order constraints allow and the task's
// options.
struct Slot {
  double best = kInf, second = kInf;
  int pos = -1, option = 0;
  double rank = 0;   // the rank it takes there
  double delta = 0;  // the estimated growth of the vehicle's completion there, without noise
  double start = 0;  // the estimated start there
};

// Noise on the estimates (Ropke and Pisinger's noised insertion): without
// it the same removal is always repaired the same way.
struct Noise {
  Rng* rng = nullptr;  // null: none
  double amplitude = 0;
  double operator()() const { return rng ? amplitude * (2 * rng->unit() - 1) : 0; }
};

// Where an atom may go in the global order: above every placed atom the
// term puts before it, below every one it puts after it.
struct Window {
  double lo = -kInf, hi = kInf;
};

// A rank strictly inside (lo, hi), or NaN when the interval is empty.
double inside(double lo, double hi) {
  if (!(lo < hi)) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(lo) && std::isinf(hi)) return 0;
  if (std::isinf(lo)) return hi - 1;
  if (std::isinf(hi)) return lo + 1;
  return lo + (hi - lo) / 2;
}

// The estimated times of one vehicle while the repair goes on: each placed
// atom starts when the plan's last timing started it, or later if its
// vehicle now arrives later; the waits in front of the atoms absorb a delay
// (docs/algorithms.md, "insertion estimate"). An estimate only: the plan is
// timed exactly after the repair.
struct Timeline {
  std::vector<double> start, end;
  std::vector<double> waits_from;  // [j]: the waits at positions j and after; size len + 1
  double completion = 0;           // 0 for a vehicle that flies nothing
};

class Times {
 public:
  // waits false: no starts known, so no waits (the estimate by travel and
  // task time alone).
  Times(const schedule::Problem& p, const Solution& s, Legs& legs, bool waits) : p_(p), s_(s), legs_(legs) {
    if (waits) t_ = s.start;
    t_.resize(s.selected.size(), std::numeric_limits<double>::quiet_NaN());
    for (int v = 0; v < static_cast<int>(s.seq.size()); ++v) tl_.push_back(build(v));
  }
  const Timeline& of(int v) const { return tl_[static_cast<std::size_t>(v)]; }
  double start_of(int atom) const { return t_[static_cast<std::size_t>(atom)]; }
  // After an insertion on v: the atom starts at `at`, the ones after it on
  // v as late as their new arrival asks.
  void placed(int v, int atom, double at) {
    t_[static_cast<std::size_t>(atom)] = at;
    tl_[static_cast<std::size_t>(v)] = build(v);
  }
  // An objective of one synchronized start moved: the others start with it.
  void delay(int v, int atom, double at) {
    if (!(t_[static_cast<std::size_t>(atom)] < at)) return;
    t_[static_cast<std::size_t>(atom)] = at;
    tl_[static_cast<std::size_t>(v)] = build(v);
  }

 private:
  Timeline build(int v) {
    Timeline tl;
    const auto& r = s_.seq[static_cast<std::size_t>(v)];
    double ready = p_.m().vehicle(v).start_time;
    int pa = -1, po = 0;
    std::vector<double> wait;
    for (const auto& st : r) {
      const double arrive = ready + legs_.time(v, pa, po, st.atom, st.option);
      double& t = t_[static_cast<std::size_t>(st.atom)];
      t = std::isfinite(t) ? std::max(t, arrive) : arrive;
      wait.push_back(t - arrive);
      tl.start.push_back(t);
      ready = t + legs_.choice(st.atom, v, st.option).duration;
      tl.end.push_back(ready);
      pa = st.atom;
      po = st.option;
    }
    tl.waits_from.assign(r.size() + 1, 0);
    for (std::size_t j = r.size(); j-- > 0;) tl.waits_from[j] = tl.waits_from[j + 1] + wait[j];
    tl.completion = r.empty() ? 0 : ready;
    return tl;
  }
  const schedule::Problem& p_;
  const Solution& s_;
  Legs& legs_;
  std::vector<double> t_;  // by atom
  std::vector<Timeline> tl_;
};

// The earliest an atom can start by the term, estimated from the placed
// atoms' times: after every one that must end before it, with the
// objectives of its synchronized start.
double release_of(int x, const Solution& s, const TermIndex& ti, const Times& times, Legs& legs, bool completion) {
  double r = 0;
  for (std::size_t v = 0; v < s.seq.size(); ++v)
    for (const auto& st : s.seq[v]) {
      const double t = times.start_of(st.atom);
      if (!std::isfinite(t)) continue;
      if (ti.must_end_before(st.atom, x, completion))
        r = std::max(r, t + legs.choice(st.atom, static_cast<int>(v), st.option).duration);
      else if (ti.joint(x) >= 0 && ti.joint(st.atom) == ti.joint(x))
        r = std::max(r, t);
    }
  return r;
}

Slot best_slot(int atom, int v, const Window& w, const Solution& s, const std::vector<double>& rank,
               const TermIndex& ti, Legs& legs, const Noise& noise, const Timeline& tl, double release,
               double start_time) {
  Slot out;
  const auto& r = s.seq[static_cast<std::size_t>(v)];
  const int len = static_cast<int>(r.size());
  int lo = 0, hi = len;
  const int joint = ti.joint(atom);
  for (int j = 0; j < len; ++j) {
    if (joint >= 0 && ti.joint(r[static_cast<std::size_t>(j)].atom) == joint) return out;  // one start, two places
    if (ti.before(r[static_cast<std::size_t>(j)].atom, atom)) lo = j + 1;
    if (hi == len && ti.before(atom, r[static_cast<std::size_t>(j)].atom)) hi = j;
  }
  if (lo > hi) return out;
  auto rank_of = [&](int j, double none) {
    return rank.empty() || j < 0 || j >= len ? none : rank[static_cast<std::size_t>(r[static_cast<std::size_t>(j)].atom)];
  };
  for (int pos = lo; pos <= hi; ++pos) {
    double at = 0;
    if (!rank.empty()) {
      at = inside(std::max(w.lo, rank_of(pos - 1, -kInf)), std::min(w.hi, rank_of(pos, kInf)));
      if (std::isnan(at)) continue;
    }
    const int pa = pos > 0 ? r[static_cast<std::size_t>(pos) - 1].atom : -1;
    const int po = pos > 0 ? r[static_cast<std::size_t>(pos) - 1].option : 0;
    const double ready = pos > 0 ? tl.end[static_cast<std::size_t>(pos) - 1] : start_time;
    for (const Choice& c : legs.choices(atom)) {
      if (c.vehicle != v) continue;
      // The added travel and task time (what breaks ties), and how much
      // later the vehicle ends: the atom waits for its release, the next
      // atom is pushed back by what its wait and the later waits do not
      // absorb.
      const double in = legs.time(v, pa, po, atom, c.option);
      double d = in + c.duration;
      const double sx = std::max(ready + in, release);
      double grow = 0;
      if (pos < len) {
        const auto& nx = r[static_cast<std::size_t>(pos)];
        const double out_leg = legs.time(v, atom, c.option, nx.atom, nx.option);
        d += out_leg - legs.time(v, pa, po, nx.atom, nx.option);
        const double push = sx + c.duration + out_leg - tl.start[static_cast<std::size_t>(pos)];
        grow = std::max(0.0, push - tl.waits_from[static_cast<std::size_t>(pos) + 1]);
      } else {
        grow = std::max(0.0, sx + c.duration - tl.completion);
      }
      const double value = grow + 1e-3 * d;
      const double k = value + noise();
      if (k < out.best) {
        out.second = out.best;
        out = {k, out.second, pos, c.option, at, grow, sx};
      } else if (k < out.second) {
        out.second = k;
      }
    }
  }
  return out;
}

// Narrows w by the ranked atom y (the term before or after `atom`);
// whether it changed.
bool narrow(Window& w, int atom, int y, double ry, const TermIndex& ti) {
  if (ti.before(y, atom) && ry > w.lo) {
    w.lo = ry;
    return true;
  }
  if (ti.before(atom, y) && ry < w.hi) {
    w.hi = ry;
    return true;
  }
  return false;
}

}  // namespace

bool insert_atoms(const schedule::Problem& p, std::vector<int> atoms, Solution& s, const TermIndex& ti, Legs& legs,
                  std::vector<double> rank, Rng* noisy, bool waits) {
  const int V = static_cast<int>(s.seq.size());
  const bool minmax = p.cost == mission::CostKind::Minmax;
  const bool completion = p.dot == mission::DotSemantics::Completion;
  Times times(p, s, legs, waits);
  // The estimated completion of each vehicle.
  std::vector<double> est(static_cast<std::size_t>(V));
  for (int v = 0; v < V; ++v) est[static_cast<std::size_t>(v)] = times.of(v).completion;
  // Noise of up to a tenth of the mean time per objective.
  Noise noise;
  if (noisy) {
    int placed = 0;
    for (const auto& q : s.seq) placed += static_cast<int>(q.size());
    double total = 0;
    for (double e : est) total += e;
    noise = {noisy, 0.1 * total / std::max(1, placed)};
  }
  std::vector<Window> win(atoms.size());
  if (!rank.empty()) {
    for (std::size_t i = 0; i < atoms.size(); ++i)
      for (const auto& q : s.seq)
        for (const auto& st : q) narrow(win[i], atoms[i], st.atom, rank[static_cast<std::size_t>(st.atom)], ti);
  }
  std::vector<double> release(atoms.size());
  if (waits)
    for (std::size_t i = 0; i < atoms.size(); ++i) release[i] = release_of(atoms[i], s, ti, times, legs, completion);
  // slots[i][v]: atom i's best places on vehicle v (recomputed for v when v
  // changes, for every vehicle when the atom's window or release changes).
  std::vector<std::vector<Slot>> slots(atoms.size(), std::vector<Slot>(static_cast<std::size_t>(V)));
  auto refresh = [&](std::size_t i, int v) {
    slots[i][static_cast<std::size_t>(v)] = best_slot(atoms[i], v, win[i], s, rank, ti, legs, noise, times.of(v),
                                                      release[i], p.m().vehicle(v).start_time);
  };
  for (std::size_t i = 0; i < atoms.size(); ++i)
    for (int v : p.atoms[static_cast<std::size_t>(atoms[i])].vehicles) refresh(i, v);
  while (!atoms.empty()) {
    const double top = *std::max_element(est.begin(), est.end());
    // The estimated objective after v ends d later: the sum grows by d;
    // the latest completion is what minmax sees, d breaking ties.
    auto key = [&](int v, double d) { return minmax ? std::max(top, est[static_cast<std::size_t>(v)] + d) + 1e-3 * d : d; };
    std::size_t pick = 0;
    int pick_v = -1;
    double pick_regret = -kInf, pick_key = kInf;
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      double k1 = kInf, k2 = kInf;
      int bv = -1;
      for (int v = 0; v < V; ++v) {
        const Slot& sl = slots[i][static_cast<std::size_t>(v)];
        if (sl.pos < 0) continue;
        const double a = key(v, sl.best), b = key(v, sl.second);
        if (a < k1) {
          k2 = std::min(k1, b);
          k1 = a;
          bv = v;
        } else {
          k2 = std::min(k2, a);
        }
      }
      if (bv < 0) return false;  // fits nowhere
      const double regret = k2 - k1;  // inf: one place only, so first
      if (regret > pick_regret || (regret == pick_regret && k1 < pick_key)) {
        pick = i;
        pick_v = bv;
        pick_regret = regret;
        pick_key = k1;
      }
    }
    const Slot sl = slots[pick][static_cast<std::size_t>(pick_v)];
    const int atom = atoms[pick];
    auto& r = s.seq[static_cast<std::size_t>(pick_v)];
    r.insert(r.begin() + sl.pos, schedule::Step{atom, sl.option});
    if (!rank.empty()) rank[static_cast<std::size_t>(atom)] = sl.rank;
    times.placed(pick_v, atom, sl.start);
    std::vector<char> moved(static_cast<std::size_t>(V), 0);
    moved[static_cast<std::size_t>(pick_v)] = 1;
    // The objectives of its synchronized start start with it.
    if (waits && ti.joint(atom) >= 0)
      for (int u = 0; u < V; ++u)
        for (const auto& st : s.seq[static_cast<std::size_t>(u)])
          if (u != pick_v && ti.joint(st.atom) == ti.joint(atom) && times.start_of(st.atom) < sl.start) {
            times.delay(u, st.atom, sl.start);
            moved[static_cast<std::size_t>(u)] = 1;
          }
    for (int v = 0; v < V; ++v) est[static_cast<std::size_t>(v)] = times.of(v).completion;
    atoms.erase(atoms.begin() + static_cast<std::ptrdiff_t>(pick));
    slots.erase(slots.begin() + static_cast<std::ptrdiff_t>(pick));
    win.erase(win.begin() + static_cast<std::ptrdiff_t>(pick));
    release.erase(release.begin() + static_cast<std::ptrdiff_t>(pick));
    const double end = sl.start + legs.choice(atom, pick_v, sl.option).duration;
    for (std::size_t i = 0; i < atoms.size(); ++i) {
      const auto& vs = p.atoms[static_cast<std::size_t>(atoms[i])].vehicles;
      bool all = !rank.empty() && narrow(win[i], atoms[i], atom, sl.rank, ti);
      double rel = release[i];
      if (waits && ti.must_end_before(atom, atoms[i], completion)) rel = std::max(rel, end);
      if (waits && ti.joint(atom) >= 0 && ti.joint(atoms[i]) == ti.joint(atom)) rel = std::max(rel, sl.start);
      if (rel > release[i]) {
        release[i] = rel;
        all = true;
      }
      for (int v : vs)
        if (all || moved[static_cast<std::size_t>(v)]) refresh(i, v);
    }
  }
  return true;
}

}  // namespace spaplan::lns::detail
