// The greedy insertion with regret (docs/algorithms.md, "Large neighbourhood
// search", the insertion estimate).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "parts.hpp"

namespace spaplan::lns::detail {

namespace {

// The cheapest and second-cheapest estimated cost of an atom on one
// vehicle, over the positions its order constraints allow and the task's
// options.
struct Slot {
  double best = kInf, second = kInf;
  int pos = -1, option = 0;
  double rank = 0;   // the rank it takes there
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
    veh_.assign(s.selected.size(), -1);
    after_.assign(s.selected.size(), 0);
    for (int v = 0; v < static_cast<int>(s.seq.size()); ++v) tl_.push_back(build(v));
  }
  const Timeline& of(int v) const { return tl_[static_cast<std::size_t>(v)]; }
  double start_of(int atom) const { return t_[static_cast<std::size_t>(atom)]; }
  // The vehicle of a placed atom, and the waits after it on that vehicle
  // (what absorbs a delay of its start).
  int vehicle_of(int atom) const { return veh_[static_cast<std::size_t>(atom)]; }
  double slack_after(int atom) const { return after_[static_cast<std::size_t>(atom)]; }
  // After an insertion on v: the atom starts at `at`, the ones after it on
  // v as late as their new arrival asks.
  void placed(int v, int atom, double at) {
    t_[static_cast<std::size_t>(atom)] = at;
    tl_[static_cast<std::size_t>(v)] = build(v);
  }
  // A placed atom on v starts no earlier than `at` (it starts with, or
  // waits for, one just placed); whether it moved.
  bool delay(int v, int atom, double at) {
    if (!(t_[static_cast<std::size_t>(atom)] < at)) return false;
    t_[static_cast<std::size_t>(atom)] = at;
    tl_[static_cast<std::size_t>(v)] = build(v);
    return true;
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
    for (std::size_t j = r.size(); j-- > 0;) {
      tl.waits_from[j] = tl.waits_from[j + 1] + wait[j];
      veh_[static_cast<std::size_t>(r[j].atom)] = v;
      after_[static_cast<std::size_t>(r[j].atom)] = tl.waits_from[j + 1];
    }
    tl.completion = r.empty() ? 0 : ready;
    return tl;
  }
  const schedule::Problem& p_;
  const Solution& s_;
  Legs& legs_;
  std::vector<double> t_;  // by atom
  std::vector<int> veh_;   // by atom, -1: not placed
  std::vector<double> after_;
  std::vector<Timeline> tl_;
};

// How a freed atom is tied to the placed ones by the term, by their
// estimated times: its release (the earliest it can start: after every
// placed atom that must end before it, with the objectives of its
// synchronized start), and the placed atoms that wait for it: those that
// start with it, and per vehicle the first that must start after it ends.
// (A later one on that vehicle is never delayed more than the delay of the
// first one, carried along the vehicle, leaves it: it starts later by at
// least the travel and task time between them, and the waits between them
// absorb the rest.)
struct Ties {
  double release = 0;
  std::vector<int> after, with;
};

Ties ties_of(int x, const Solution& s, const TermIndex& ti, const Times& times, Legs& legs, bool completion) {
  Ties out;
  for (std::size_t v = 0; v < s.seq.size(); ++v) {
    bool first = true;  // no atom on v that waits for x's end found yet
    for (const auto& st : s.seq[v]) {
      const double t = times.start_of(st.atom);
      if (!std::isfinite(t)) continue;
      if (ti.must_end_before(st.atom, x, completion)) {
        out.release = std::max(out.release, t + legs.choice(st.atom, static_cast<int>(v), st.option).duration);
      } else if (ti.joint(x) >= 0 && ti.joint(st.atom) == ti.joint(x)) {
        out.release = std::max(out.release, t);
        out.with.push_back(st.atom);
      } else if (first && ti.must_end_before(x, st.atom, completion)) {
        out.after.push_back(st.atom);
        first = false;
      }
    }
  }
  return out;
}

// What a place of a freed atom does to the other vehicles: an atom that
// waits for it (Ties) starts no earlier than the freed atom's end (or
// start, for one synchronized start), and its vehicle ends later by what
// the waits after it do not absorb; the atoms waiting on those in turn are
// not followed (an estimate, a lower one). Per vehicle u, the latest end e
// (start) of the freed atom that delays nothing there: u ends max(0, e -
// by_end, start - by_start) later. A place on v counts the entries of the
// other vehicles (on v the vehicle's own push counts it).
class Knock {
 public:
  // Again from the ties and the estimated ends (storage kept: this runs
  // for every freed atom after every placement); whether a place's growth
  // can differ from the one before.
  bool fill(const Ties& t, const Times& times, const std::vector<double>& est, std::vector<int>& entry_of,
            bool minmax) {
    std::swap(e_, before_);
    const Lead end_before = end_, start_before = start_;
    e_.clear();
    auto add = [&](int y, bool by_start) {
      const std::size_t u = static_cast<std::size_t>(times.vehicle_of(y));
      if (entry_of[u] < 0) {
        entry_of[u] = static_cast<int>(e_.size());
        e_.push_back({static_cast<int>(u), kInf, kInf});
      }
      Entry& en = e_[static_cast<std::size_t>(entry_of[u])];
      double& slot = by_start ? en.by_start : en.by_end;
      slot = std::min(slot, times.start_of(y) + times.slack_after(y));
    };
    for (int y : t.after) add(y, false);
    for (int y : t.with) add(y, true);
    end_ = start_ = Lead{};
    for (const Entry& en : e_) {
      entry_of[static_cast<std::size_t>(en.u)] = -1;
      const double eu = est[static_cast<std::size_t>(en.u)];
      end_.add(eu - en.by_end, en.u);
      start_.add(eu - en.by_start, en.u);
    }
    if (minmax) return !(end_ == end_before) || !(start_ == start_before);
    return e_ != before_;
  }
  // The estimated growth of the objective at a place of v ending v at `ev`
  // + grow: minmax, how much later than ev the latest of v and the
  // vehicles it delays ends (the other ends are the caller's); otherwise
  // the sum of the growths.
  double growth(int v, bool minmax, double grow, double ev, double start, double end) const {
    if (e_.empty()) return grow;
    if (minmax) return std::max({grow, end + end_.without(v) - ev, start + start_.without(v) - ev});
    double g = grow;
    for (const Entry& en : e_)
      if (en.u != v) g += std::max({0.0, end - en.by_end, start - en.by_start});
    return g;
  }

 private:
  struct Entry {
    int u;
    double by_end, by_start;
    bool operator==(const Entry&) const = default;
  };
  // The largest two values of est[u] - by_*, on different vehicles.
  struct Lead {
    double first = -kInf, second = -kInf;
    int u = -1;
    void add(double x, int by) {
      if (x > first) {
        second = first;
        first = x;
        u = by;
      } else if (x > second) {
        second = x;
      }
    }
    double without(int v) const { return v == u ? second : first; }
    bool operator==(const Lead&) const = default;
  };
  std::vector<Entry> e_, before_;
  Lead end_, start_;
};

Slot best_slot(int atom, int v, const Window& w, const Solution& s, const std::vector<double>& rank,
               const TermIndex& ti, Legs& legs, const Noise& noise, const Timeline& tl, double release,
               double start_time, const Knock& knock, bool minmax) {
  Slot out;
  const auto& r = s.seq[static_cast<std::size_t>(v)];
  const int len = static_cast<int>(r.size());
  int lo = 0, hi = len;
  const int joint = ti.joint(atom);
  for (int j = 0; j < len; ++j) {
    const int y = r[static_cast<std::size_t>(j)].atom;
    if (joint >= 0 && ti.joint(y) == joint) return out;  // one start, two places
    const int o = ti.order(y, atom);
    if (o > 0) lo = j + 1;
    if (hi == len && o < 0) hi = j;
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
      const double value = knock.growth(v, minmax, grow, tl.completion, sx, sx + c.duration) + 1e-3 * d;
      const double k = value + noise();
      if (k < out.best) {
        out.second = out.best;
        out = {k, out.second, pos, c.option, at, sx};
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
  const int o = ti.order(y, atom);
  if (o > 0 && ry > w.lo) {
    w.lo = ry;
    return true;
  }
  if (o < 0 && ry < w.hi) {
    w.hi = ry;
    return true;
  }
  return false;
}

// One greedy repair: the freed atoms, each one's best places per vehicle,
// and the estimated times of the plan as the atoms go in.
class Insertion {
 public:
  Insertion(const schedule::Problem& p, std::vector<int> atoms, Solution& s, const TermIndex& ti, Legs& legs,
            std::vector<double> rank, Rng* noisy, bool waits)
      : p_(p), s_(s), ti_(ti), legs_(legs), rank_(std::move(rank)), atoms_(std::move(atoms)), waits_(waits),
        minmax_(p.cost == mission::CostKind::Minmax), completion_(p.dot == mission::DotSemantics::Completion),
        V_(static_cast<int>(s.seq.size())), times_(p, s, legs, waits) {
    est_.resize(static_cast<std::size_t>(V_));
    for (int v = 0; v < V_; ++v) est_[static_cast<std::size_t>(v)] = times_.of(v).completion;
    // Noise of up to a tenth of the mean time per objective.
    if (noisy) {
      int placed = 0;
      for (const auto& q : s.seq) placed += static_cast<int>(q.size());
      double total = 0;
      for (double e : est_) total += e;
      noise_ = {noisy, 0.1 * total / std::max(1, placed)};
    }
    win_.resize(atoms_.size());
    if (!rank_.empty())
      for (std::size_t i = 0; i < atoms_.size(); ++i)
        for (const auto& q : s.seq)
          for (const auto& st : q) narrow(win_[i], atoms_[i], st.atom, rank_[static_cast<std::size_t>(st.atom)], ti);
    ties_.resize(atoms_.size());
    knock_.resize(atoms_.size());
    entry_of_.assign(static_cast<std::size_t>(V_), -1);
    if (waits)
      for (std::size_t i = 0; i < atoms_.size(); ++i) {
        ties_[i] = ties_of(atoms_[i], s, ti, times_, legs, completion_);
        knock_[i].fill(ties_[i], times_, est_, entry_of_, minmax_);
      }
    slots_.assign(atoms_.size(), std::vector<Slot>(static_cast<std::size_t>(V_)));
    for (std::size_t i = 0; i < atoms_.size(); ++i)
      for (int v : p.atoms[static_cast<std::size_t>(atoms_[i])].vehicles) refresh(i, v);
  }

  bool done() const { return atoms_.empty(); }

  // The atom to place next, by regret, and its vehicle; vehicle -1: an atom
  // fits nowhere.
  std::pair<std::size_t, int> choose() const {
    const double top = *std::max_element(est_.begin(), est_.end());
    // The estimated objective after v ends d later: the sum grows by d;
    // the latest completion is what minmax sees, d breaking ties.
    auto key = [&](int v, double d) {
      return minmax_ ? std::max(top, est_[static_cast<std::size_t>(v)] + d) + 1e-3 * d : d;
    };
    std::size_t pick = 0;
    int pick_v = -1;
    double pick_regret = -kInf, pick_key = kInf;
    for (std::size_t i = 0; i < atoms_.size(); ++i) {
      double k1 = kInf, k2 = kInf;
      int bv = -1;
      for (int v = 0; v < V_; ++v) {
        const Slot& sl = slots_[i][static_cast<std::size_t>(v)];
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
      if (bv < 0) return {i, -1};
      const double regret = k2 - k1;  // inf: one place only, so first
      if (regret > pick_regret || (regret == pick_regret && k1 < pick_key)) {
        pick = i;
        pick_v = bv;
        pick_regret = regret;
        pick_key = k1;
      }
    }
    return {pick, pick_v};
  }

  void place(std::size_t pick, int pick_v) {
    const Slot sl = slots_[pick][static_cast<std::size_t>(pick_v)];
    const int atom = atoms_[pick];
    auto& r = s_.seq[static_cast<std::size_t>(pick_v)];
    r.insert(r.begin() + sl.pos, schedule::Step{atom, sl.option});
    if (!rank_.empty()) rank_[static_cast<std::size_t>(atom)] = sl.rank;
    times_.placed(pick_v, atom, sl.start);
    const double end = sl.start + legs_.choice(atom, pick_v, sl.option).duration;
    std::vector<char> moved(static_cast<std::size_t>(V_), 0);
    moved[static_cast<std::size_t>(pick_v)] = 1;
    if (waits_) {
      // The objectives of its synchronized start start with it; those that
      // wait for its end start no earlier.
      const Ties& t = ties_[pick];
      for (int y : t.with) delay(y, sl.start, moved);
      for (int y : t.after) delay(y, end, moved);
    }
    for (int v = 0; v < V_; ++v) est_[static_cast<std::size_t>(v)] = times_.of(v).completion;
    atoms_.erase(atoms_.begin() + static_cast<std::ptrdiff_t>(pick));
    slots_.erase(slots_.begin() + static_cast<std::ptrdiff_t>(pick));
    win_.erase(win_.begin() + static_cast<std::ptrdiff_t>(pick));
    ties_.erase(ties_.begin() + static_cast<std::ptrdiff_t>(pick));
    knock_.erase(knock_.begin() + static_cast<std::ptrdiff_t>(pick));
    for (std::size_t i = 0; i < atoms_.size(); ++i) {
      bool all = !rank_.empty() && narrow(win_[i], atoms_[i], atom, sl.rank, ti_);
      if (waits_) {
        all = tie(i, atom, sl.start, end) || all;
        // What delaying the other vehicles costs, by their new ends.
        all = knock_[i].fill(ties_[i], times_, est_, entry_of_, minmax_) || all;
      }
      for (int v : p_.atoms[static_cast<std::size_t>(atoms_[i])].vehicles)
        if (all || moved[static_cast<std::size_t>(v)]) refresh(i, v);
    }
  }

 private:
  void refresh(std::size_t i, int v) {
    slots_[i][static_cast<std::size_t>(v)] = best_slot(atoms_[i], v, win_[i], s_, rank_, ti_, legs_, noise_, times_.of(v),
                                                       ties_[i].release, p_.m().vehicle(v).start_time, knock_[i], minmax_);
  }
  void delay(int y, double at, std::vector<char>& moved) {
    const int u = times_.vehicle_of(y);
    if (times_.delay(u, y, at)) moved[static_cast<std::size_t>(u)] = 1;
  }
  // Freed atom i after `atom` was placed (starting at `start`, ending at
  // `end`): its release and the placed atoms waiting for it; whether its
  // places on every vehicle are to be estimated again.
  bool tie(std::size_t i, int atom, double start, double end) {
    Ties& t = ties_[i];
    const int x = atoms_[i];
    if (ti_.must_end_before(atom, x, completion_)) {
      if (!(end > t.release)) return false;
      t.release = end;
      return true;
    }
    if (ti_.joint(atom) >= 0 && ti_.joint(x) == ti_.joint(atom)) {
      t.release = std::max(t.release, start);
      t.with.push_back(atom);
      return true;
    }
    if (!ti_.must_end_before(x, atom, completion_)) return false;
    // The first on its vehicle that waits for x: it replaces a later one.
    const int u = times_.vehicle_of(atom);
    for (int& y : t.after)
      if (times_.vehicle_of(y) == u) {
        if (!(times_.start_of(atom) < times_.start_of(y))) return false;
        y = atom;
        return true;
      }
    t.after.push_back(atom);
    return true;
  }

  const schedule::Problem& p_;
  Solution& s_;
  const TermIndex& ti_;
  Legs& legs_;
  std::vector<double> rank_;
  std::vector<int> atoms_;
  const bool waits_, minmax_, completion_;
  const int V_;
  Times times_;
  std::vector<double> est_;  // the estimated completion of each vehicle
  Noise noise_;
  std::vector<Window> win_;
  std::vector<Ties> ties_;
  std::vector<Knock> knock_;   // by freed atom
  std::vector<int> entry_of_;  // Knock::fill's scratch, by vehicle (-1)
  // slots_[i][v]: atom i's best places on vehicle v (recomputed for v when
  // v changes, for every vehicle when the atom's window or ties change).
  std::vector<std::vector<Slot>> slots_;
};

}  // namespace

bool insert_atoms(const schedule::Problem& p, std::vector<int> atoms, Solution& s, const TermIndex& ti, Legs& legs,
                  std::vector<double> rank, Rng* noisy, bool waits) {
  Insertion ins(p, std::move(atoms), s, ti, legs, std::move(rank), noisy, waits);
  while (!ins.done()) {
    const auto [pick, v] = ins.choose();
    if (v < 0) return false;  // fits nowhere
    ins.place(pick, v);
  }
  return true;
}

}  // namespace spaplan::lns::detail
