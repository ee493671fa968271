// Pricing: the least reduced cost over one vehicle's ng-routes with at most
// as many visits as atoms it may fly, by labelling with dominance, and a
// walk relaxation that bounds completions (for pruning) and stands in for
// the labelling when it passes its label budget (docs/algorithms.md,
// "Column-generation bound").
#include <algorithm>
#include <cmath>

#include "colgen.hpp"

namespace spaplan::colgen::detail {

namespace {

struct Label {
  int node = -1;
  int visits = 0;
  std::uint32_t mem = 0;  // bits over ng[atom of node]
  std::uint64_t sr = 0;   // per subset-row cut: an odd number of visits to its atoms so far
  double cost = 0;        // the reduced cost of the route ending here: weight * clock.cost + dual
  double dual = 0;        // minus the atoms' prices so far
  Clock clock;            // its end and its cost (for a cap)
  int parent = -1;
};

// What dominance compares, kept in the node's bucket (contiguous: the scans
// over a bucket are most of the pricing's time).
struct Key {
  double cost = 0, dual = 0, t = 0, m = 0;
  std::uint32_t mem = 0;
  int visits = 0;
  int idx = -1;  // the label
  std::uint64_t sr = 0;
};
Key key_of(const Label& L, int idx) { return {L.cost, L.dual, L.clock.t, L.clock.cost, L.mem, L.visits, idx, L.sr}; }

// The penalties of the cuts in `bits`.
double penalty(const std::vector<double>& mu, std::uint64_t bits) {
  double s = 0;
  for (int c = 0; bits != 0; ++c, bits >>= 1)
    if (bits & 1U) s += mu[c];
  return s;
}

// Whether E dominates L (same node): every completion of L costs E's
// completion at least as much and, at a cap, fits wherever L's does. A
// completion's reduced cost is dual + w * max(M, F(t)) with M the cost so
// far and F non-decreasing in the end t; with no heads F(t) - t is a
// constant, with heads F has slope at most 1 (a wait absorbs lateness).
// With subset-row cuts a completion costs E at most the penalties of the
// cuts odd for E and even for L more than it costs L (Jepsen et al. 2008).
bool dominates(const Key& E, const Key& L, double w, bool waits, bool cap, const std::vector<double>& mu) {
  if (!(E.visits <= L.visits && (E.mem & ~L.mem) == 0)) return false;
  const std::uint64_t odd = E.sr & ~L.sr;
  const double pen = odd == 0 ? 0.0 : penalty(mu, odd);
  if (!(E.cost + pen <= L.cost)) return false;
  if (waits ? !(E.dual + pen + w * std::max(0.0, E.t - L.t) <= L.dual)
            : !(E.dual + pen + w * E.t <= L.dual + w * L.t))
    return false;
  return !cap || (E.t <= L.t && E.m <= L.m);
}

// One node's kept labels in runs by cost. A label is dominated only by
// one no costlier (dominance needs E.cost <= L.cost: penalties are >= 0),
// and the offers of a layer are settled cheapest first, so a kept label is
// never dominated by a later one of its layer (up to ties, which stay) nor
// by one of a later layer (more visits): nothing kept is ever removed.
// Visits and memory, packed, screen most pairs before the full key is read
// (the scans are most of the pricing's time).
struct Bucket {
  std::vector<double> cost;        // ascending over [0, old) and over [old, size)
  std::vector<std::int32_t> visits;
  std::vector<std::uint32_t> mem;
  std::vector<Key> key;
  std::size_t old = 0;  // the earlier layers' run
  // Whether a label in [from, to) dominates k: eight at a time, the screen
  // (visits and memory no more than k's) without branches.
  template <class Dom>
  bool any(std::size_t from, std::size_t to, const Key& k, Dom dom) const {
    const std::int32_t kv = k.visits;
    const std::uint32_t km = ~k.mem;
    std::size_t q = from;
    for (; q + 8 <= to; q += 8) {
      unsigned hit = 0;
      for (unsigned r = 0; r < 8; ++r)
        hit |= static_cast<unsigned>((visits[q + r] <= kv) & ((mem[q + r] & km) == 0)) << r;
      for (; hit != 0; hit &= hit - 1)
        if (dom(key[q + static_cast<std::size_t>(__builtin_ctz(hit))], k)) return true;
    }
    for (; q < to; ++q)
      if (visits[q] <= kv && (mem[q] & km) == 0 && dom(key[q], k)) return true;
    return false;
  }
  // Whether a kept label dominates k, k no cheaper than this layer's run.
  template <class Dom>
  bool dominated(const Key& k, Dom dom) const {
    const auto hi = std::upper_bound(cost.begin(), cost.begin() + static_cast<std::ptrdiff_t>(old), k.cost);
    return any(0, static_cast<std::size_t>(hi - cost.begin()), k, dom) || any(old, key.size(), k, dom);
  }
  void append(const Key& k) {
    cost.push_back(k.cost);
    visits.push_back(k.visits);
    mem.push_back(k.mem);
    key.push_back(k);
  }
  // The layer's run merged into the earlier ones (ties: earlier first).
  void merge() {
    const std::size_t m = key.size();
    if (old == 0 || old == m) {
      old = m;
      return;
    }
    Bucket out;
    out.cost.reserve(m);
    out.visits.reserve(m);
    out.mem.reserve(m);
    out.key.reserve(m);
    for (std::size_t i = 0, j = old; i < old || j < m;) {
      const std::size_t q = j == m || (i < old && !(cost[j] < cost[i])) ? i++ : j++;
      out.append(key[q]);
    }
    out.old = m;
    *this = std::move(out);
  }
};

int ng_pos(const std::vector<int>& set, int atom) {
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set[i] == atom) return static_cast<int>(i);
  return -1;
}

// h[l * n + j]: the least reduced cost of at most l more visits after node
// j (0: stop there), over walks that never repeat an atom twice in a row;
// rows past `cap` are bounded by the cheapest arc per extra visit.
struct Completion {
  std::vector<double> h;
  int rows = 0;
  double cheapest = 0;  // min(0, least arc value)
  double last_min = 0;  // min over j of the last row
  int n = 0;
  // Past the table: h_l(j) >= min_k h_{l-1}(k) + cheapest, by induction.
  double at(int l, int j) const {
    if (l < rows) return h[static_cast<std::size_t>(l) * n + j];
    return last_min + (l - rows + 1) * cheapest;
  }
};

Completion completions(const VehicleGraph& g, const std::vector<double>& nv, double w, int K, int cap) {
  Completion c;
  c.n = g.n();
  const int n = c.n;
  c.rows = std::max(1, std::min(K, cap + 1));
  c.h.assign(static_cast<std::size_t>(c.rows) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      if (g.nodes[i].atom != g.nodes[k].atom) c.cheapest = std::min(c.cheapest, w * g.arc(i, k) + nv[k]);
  for (int l = 1; l < c.rows; ++l)
    for (int j = 0; j < n; ++j) {
      double best = 0;
      for (int k = 0; k < n; ++k)
        if (g.nodes[j].atom != g.nodes[k].atom)
          best = std::min(best, w * g.arc(j, k) + nv[k] + c.h[static_cast<std::size_t>(l - 1) * n + k]);
      c.h[static_cast<std::size_t>(l) * n + j] = best;
    }
  for (int j = 0; j < n; ++j) c.last_min = std::min(c.last_min, c.h[static_cast<std::size_t>(c.rows - 1) * n + j]);
  return c;
}

// At a cap: the least dual part of a walk (consecutive atoms differ) after
// node j whose steps (leg plus duration: waits only add) take at most k
// buckets of `dt` in all, each step counted as floor(step / dt) >= 1
// buckets (so a walk of at most R seconds fits floor(R / dt) buckets).
// Empty (`dt` 0) when some step is shorter than a bucket's floor or the
// table would be large.
struct Budgeted {
  std::vector<double> g;  // g[k * n + j]
  double dt = 0;
  int buckets = 0, n = 0;
  // Past the table (a start state ready before 0 leaves more than the
  // limit): no bound.
  double at(double remaining, int j) const {
    const double k = std::floor(remaining / dt);
    if (!(k < buckets)) return -kInf;
    return k < 0 ? 0.0 : g[static_cast<std::size_t>(k) * n + j];
  }
};

Budgeted budgeted(const VehicleGraph& g, const std::vector<double>& nv, double limit) {
  Budgeted b;
  const int n = g.n();
  double shortest = kInf;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      if (g.nodes[i].atom != g.nodes[k].atom) shortest = std::min(shortest, g.arc(i, k) + g.nodes[k].dur);
  if (!(shortest > 0) || !std::isfinite(shortest) || !std::isfinite(limit) || limit <= 0) return b;
  const double dt = std::max(shortest, limit / 512);
  const int B = static_cast<int>(std::floor(limit / dt)) + 1;
  if (static_cast<double>(B) * n * n > 8e6) return b;
  // Steps in whole buckets, each at least 1 (dt <= shortest) when dt == shortest;
  // else a step shorter than dt counts 0 buckets and the table is not built.
  std::vector<int> steps(static_cast<std::size_t>(n) * n, 0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      const int q = static_cast<int>(std::floor((g.arc(i, k) + g.nodes[k].dur) / dt));
      if (g.nodes[i].atom != g.nodes[k].atom && q < 1) return b;
      steps[static_cast<std::size_t>(i) * n + k] = q;
    }
  b.dt = dt;
  b.buckets = B;
  b.n = n;
  b.g.assign(static_cast<std::size_t>(B) * n, 0.0);
  for (int k = 1; k < B; ++k)
    for (int j = 0; j < n; ++j) {
      double best = b.g[static_cast<std::size_t>(k - 1) * n + j];
      for (int m = 0; m < n; ++m) {
        const int q = steps[static_cast<std::size_t>(j) * n + m];
        if (g.nodes[j].atom == g.nodes[m].atom || q > k) continue;
        best = std::min(best, nv[m] + b.g[static_cast<std::size_t>(k - q) * n + m]);
      }
      b.g[static_cast<std::size_t>(k) * n + j] = best;
    }
  return b;
}

// The ng memory across each step i -> k of one graph (nodes), tabled once
// per pricing: where k's atom sits in the ng set of i's (-1: not there),
// and where each atom of i's set sits in k's (0 or less: forgotten).
struct NgSteps {
  std::size_t n = 0, width = 0;
  std::vector<std::int8_t> pos;  // n * n
  std::vector<std::int8_t> map;  // (i * n + k) * width + bit
  NgSteps(const VehicleGraph& g, const NgSets& ng) : n(static_cast<std::size_t>(g.n())) {
    for (const auto& set : ng) width = std::max(width, set.size());
    pos.assign(n * n, -1);
    map.assign(n * n * width, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k) {
        const auto& na = ng[g.nodes[i].atom];
        const auto& nb = ng[g.nodes[k].atom];
        pos[i * n + k] = static_cast<std::int8_t>(ng_pos(na, g.nodes[k].atom));
        for (std::size_t t = 0; t < na.size(); ++t)
          map[(i * n + k) * width + t] = static_cast<std::int8_t>(ng_pos(nb, na[t]));
      }
  }
  // Whether the step i -> k revisits an atom the memory holds.
  bool blocked(int i, int k, std::uint32_t mem) const {
    const int p = pos[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(k)];
    return p >= 0 && ((mem >> p) & 1U);
  }
  // The memory after the step: what the label remembers (its own atom, bit
  // 0, included: else a -> b -> a would pass) that k's set holds, plus k's
  // atom.
  std::uint32_t step(int i, int k, std::uint32_t mem) const {
    const std::int8_t* m = &map[(static_cast<std::size_t>(i) * n + static_cast<std::size_t>(k)) * width];
    std::uint32_t out = 1U;
    for (; mem != 0; mem &= mem - 1) {
      const int p = m[__builtin_ctz(mem)];
      if (p > 0) out |= 1U << p;
    }
    return out;
  }
};

// Columns below sigma (the LP's price of v's convexity row) improve the
// master; the best `keep` are kept, and once that many are in hand the
// pruning threshold is the worst of them. `best`: the least reduced cost
// seen (routes and pruned labels' own routes).
struct Found {
  double below = 0;  // sigma - eps
  std::size_t keep = 1;
  std::vector<std::pair<double, int>> list;  // (reduced cost, label), best first
  double best = 0;
  double threshold() const {
    double t = below;
    if (list.size() >= keep) t = std::min(t, list.back().first);
    return std::min(t, best);
  }
  void note(double c, int idx) {
    best = std::min(best, c);
    if (!(c < below)) return;
    if (list.size() >= keep && !(c < list.back().first)) return;
    list.insert(std::upper_bound(list.begin(), list.end(), std::make_pair(c, idx)), {c, idx});
    if (list.size() > keep) list.pop_back();
  }
};

std::vector<int> path_of(const std::vector<Label>& all, int i) {
  std::vector<int> nodes;
  for (; i >= 0; i = all[i].parent) nodes.push_back(all[i].node);
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

// The stop, polled by work done, not by labels kept: where nearly every
// offer is dominated, few are kept, and each dominance scan reads the
// node's whole bucket.
struct WorkPoll {
  const schedule::Termination& stop;
  std::uint64_t work = 0, next = 0;
  bool operator()(std::size_t units) {
    work += units;
    if (work < next) return false;
    next = work + (1U << 16);
    return stop.should_stop(-1);
  }
};

}  // namespace

PricingOutcome price(const VehicleGraph& g, int v, const NgSets& ng, const Duals& d, const RouteBoundOptions& o,
                     const schedule::Termination& stop, std::optional<double> cap, Reach* reach) {
  const double limit = cap ? cap_limit(*cap) : kInf;
  PricingOutcome out;
  const int n = g.n();
  if (reach) reach->reset(d.pi.size(), n);
  const double w = d.weight[v];
  const double sigma = d.sigma[v];
  // The empty route, unless it is over the cap (a vehicle that has flown
  // and is ready after T): then v has no route at all.
  const double empty = g.empty_cost <= limit ? w * g.empty_cost : kInf;
  out.min_reduced = empty;
  if (n == 0 || g.max_visits == 0) return out;
  const int K = g.max_visits;
  std::vector<double> nv(n), sv(n);
  for (int j = 0; j < n; ++j) {
    nv[j] = w * g.nodes[j].dur - d.pi[g.nodes[j].atom];
    sv[j] = w * (g.ready + g.start_leg[j]) + nv[j];
  }
  const Completion h = completions(g, nv, w, K, 64);
  // At a cap without a route-cost weight (the phase-1 master), the time
  // left under the cap also bounds what a completion can collect.
  const Budgeted tb = cap && w == 0 ? budgeted(g, nv, limit) : Budgeted{};
  double walk = empty;
  for (int j = 0; j < n; ++j) walk = std::min(walk, sv[j] + h.at(K - 1, j));

  // Clp's dual feasibility tolerance is 1e-7: columns in the master may
  // price that far below sigma.
  // (Relative to the objective, not to sigma: degenerate duals can move
  // large amounts between sigma and the atoms' prices.)
  const double eps = 1e-7 + 1e-10 * std::abs(d.objective);
  Found f{sigma - eps, static_cast<std::size_t>(std::max(1, o.columns_per_round)), {}, empty};
  // The fixing pass: one threshold throughout, so that a label is dropped
  // only when no completion of it gets below it.
  auto threshold = [&] { return reach ? reach->threshold : f.threshold(); };

  const NgSteps steps(g, ng);
  std::vector<Label> all;
  std::vector<Bucket> bucket(n);
  std::vector<int> layer, next;
  std::vector<Label> offers;  // one node's offers of a layer, past the pruning
  const bool capped = cap.has_value();
  // Pruned: no completion of it gets below the threshold (its cost is at
  // least its end, which grows by at least the walk's legs and durations).
  auto pruned = [&](const Label& L) {
    if (L.clock.cost > limit) return true;  // over the cap: no route through it is allowed
    double rest = h.at(K - L.visits, L.node);
    if (tb.dt > 0) rest = std::max(rest, tb.at(limit - L.clock.t, L.node));
    if (L.dual + w * L.clock.t + rest >= threshold()) {
      f.best = std::min(f.best, L.cost);
      return true;
    }
    return false;
  };
  auto offer = [&](const Label& L) {
    if (pruned(L)) return;
    // Offered past the pruning: the step into it may lie on a route below
    // the threshold (whether or not a label at its node dominates it).
    if (reach)
      reach->arcs[static_cast<std::size_t>(L.parent < 0 ? 0 : all[L.parent].node + 1) * n + L.node] = 1;
    offers.push_back(L);
  };
  // A node's offers, cheapest first (ties in the order offered): each kept
  // unless a kept label dominates it or the threshold has fallen past it.
  WorkPoll poll{stop};
  auto settle = [&](int node) -> bool {
    std::stable_sort(offers.begin(), offers.end(), [](const Label& x, const Label& y) { return x.cost < y.cost; });
    Bucket& b = bucket[node];
    auto dom = [&](const Key& e, const Key& l) { return dominates(e, l, w, g.waits, capped, d.mu); };
    bool go = true;
    for (const Label& L : offers) {
      if (poll(1 + b.key.size() / 8)) {
        out.stopped = true;
        go = false;
        break;
      }
      if (pruned(L)) continue;
      const int idx = static_cast<int>(all.size());
      const Key k = key_of(L, idx);
      if (b.dominated(k, dom)) continue;
      b.append(k);
      all.push_back(L);
      next.push_back(idx);
      // Kept, and never removed: a route through its atom is listed.
      if (reach) reach->atoms[static_cast<std::size_t>(g.nodes[L.node].atom)] = 1;
      f.note(L.cost, idx);
      if (static_cast<long long>(all.size()) > o.max_labels) {
        go = false;
        break;
      }
    }
    b.merge();
    offers.clear();
    return go;
  };
  bool ok = true;
  // Penalties only add to a route's reduced cost: the walk relaxation
  // (without them) still bounds every completion.
  const bool cuts = !d.cut_mask.empty();
  auto label = [&](int j, int visits, std::uint32_t mem, std::uint64_t sr, double dual, Clock c, int parent) {
    return Label{j, visits, mem, sr, w * c.cost + dual, dual, c, parent};
  };
  for (int j = 0; j < n && ok; ++j) {
    const int a = g.nodes[j].atom;
    offer(label(j, 1, 1U, cuts ? d.cut_mask[a] : 0, -d.pi[a], first_step(g, j), -1));
    ok = settle(j);
  }
  // Layer by layer (the labels of one more visit), node by node: a node's
  // offers are settled together.
  for (int l = 1; l < K && ok; ++l) {
    layer.swap(next);
    next.clear();
    for (int k = 0; k < n && ok; ++k) {
      const int b = g.nodes[k].atom;
      // A cut odd before the step and holding b: a second visit, paid.
      const std::uint64_t cm = cuts ? d.cut_mask[b] : 0;
      for (const int li : layer) {
        if (poll(1)) {
          out.stopped = true;
          break;
        }
        const Label& from = all[static_cast<std::size_t>(li)];
        if (steps.blocked(from.node, k, from.mem)) continue;
        const std::uint32_t mem = steps.step(from.node, k, from.mem);
        const double pay = (from.sr & cm) == 0 ? 0.0 : penalty(d.mu, from.sr & cm);
        offer(label(k, from.visits + 1, mem, from.sr ^ cm, from.dual - d.pi[b] + pay,
                    next_step(g, from.clock, from.node, k), li));
      }
      ok = !out.stopped && settle(k);  // (stopped: returned below, offers unread)
    }
  }
  out.labels = static_cast<long long>(all.size());
  if (out.stopped) return out;
  out.exact = ok;
  // Exact: every route was listed, or extends a dominated label, or was
  // pruned at a threshold never below min(best, sigma - eps) (the threshold
  // only falls); otherwise the walk relaxation bounds them all.
  out.min_reduced = ok ? std::min(f.best, sigma - eps) : walk;
  if (ok) out.min_reduced = std::min(out.min_reduced, empty);
  for (const auto& [c, idx] : f.list) {
    if (idx < 0) continue;
    Column col;
    col.vehicle = v;
    col.nodes = path_of(all, idx);
    col.cost = route_cost(g, col.nodes);
    out.columns.push_back(std::move(col));
  }
  return out;
}

}  // namespace spaplan::colgen::detail
