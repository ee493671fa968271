// Removal moves (docs/algorithms.md, "Large neighbourhood search").
#include <algorithm>
#include <cmath>
#include <limits>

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

}  // namespace spaplan::lns::detail
