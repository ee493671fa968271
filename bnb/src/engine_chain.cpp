// The synchronized-chain bound (docs/algorithms.md, "Bounds", "Synchronized
// chains"): when the whole term is an `S` chain K_0 S K_1 S ... S K_m and
// every objective lasts a positive time, each common start T_k+1 is at
// least T_k plus the bottleneck of bringing distinct vehicles from the
// objectives of K_k to the initial objectives of K_k+1. The relaxation of
// route bounds does not see these waits; on the layered `sync` missions
// they are most of the cost.
#include <algorithm>
#include <bit>

#include "engine.hpp"

namespace spaplan::bnb::detail {

namespace {

// Static work allowed for one transition's edge costs (per node:
// SearchOptions::chain_node_work).
constexpr double kChainStaticWork = 4e6;

}  // namespace

// Kuhn's augmenting path for sink i over edges of cost <= t (chain_cost_:
// sinks x sources, row major).
bool Engine::chain_augment(int i, int sources, double t) {
  for (int s = 0; s < sources; ++s) {
    const auto k = static_cast<std::size_t>(s);
    if (chain_seen_[k] || chain_cost_[static_cast<std::size_t>(i) * static_cast<std::size_t>(sources) + k] > t) continue;
    chain_seen_[k] = 1;
    if (chain_owner_[k] < 0 || chain_augment(chain_owner_[k], sources, t)) {
      chain_owner_[k] = i;
      return true;
    }
  }
  return false;
}

// The same over at most 64 sources, the edges as bit masks (chain_adj_):
// the bound runs at every node.
bool Engine::chain_augment_bits(int i, std::uint64_t& seen) {
  std::uint64_t cand = chain_adj_[static_cast<std::size_t>(i)] & ~seen;
  while (cand != 0) {
    const int s = std::countr_zero(cand);
    cand &= cand - 1;
    seen |= std::uint64_t{1} << s;
    int& owner = chain_owner_[static_cast<std::size_t>(s)];
    if (owner < 0 || chain_augment_bits(owner, seen)) {
      owner = i;
      return true;
    }
  }
  return false;
}

// The least t at which `need` sinks can be matched to distinct sources along
// edges of chain_cost_ at most t: -inf when need <= 0, +inf when no matching
// is that large.
double Engine::chain_bottleneck(int sinks, int sources, int need) {
  if (need <= 0) return -kInf;
  const auto S = static_cast<std::size_t>(sources);
  auto matched = [&](double t) {
    chain_owner_.assign(S, -1);
    int n = 0;
    if (sources <= 64) {
      chain_adj_.assign(static_cast<std::size_t>(sinks), 0);
      for (int i = 0; i < sinks; ++i)
        for (std::size_t k = 0; k < S; ++k)
          if (chain_cost_[static_cast<std::size_t>(i) * S + k] <= t) chain_adj_[static_cast<std::size_t>(i)] |= std::uint64_t{1} << k;
      for (int i = 0; i < sinks && n < need; ++i) {
        std::uint64_t seen = 0;
        n += chain_augment_bits(i, seen);
      }
      return n >= need;
    }
    for (int i = 0; i < sinks && n < need; ++i) {
      chain_seen_.assign(S, 0);
      n += chain_augment(i, sources, t);
    }
    return n >= need;
  };
  // No less than the need-th least of the sinks' cheapest edges; often that.
  auto& vals = chain_vals_;
  vals.clear();
  for (int i = 0; i < sinks; ++i) {
    double c = kInf;
    for (std::size_t k = 0; k < S; ++k) c = std::min(c, chain_cost_[static_cast<std::size_t>(i) * S + k]);
    vals.push_back(c);
  }
  std::nth_element(vals.begin(), vals.begin() + (need - 1), vals.end());
  const double floor = vals[static_cast<std::size_t>(need - 1)];
  if (!(floor < kInf)) return kInf;
  if (matched(floor)) return floor;
  vals.clear();
  for (std::size_t i = 0; i < static_cast<std::size_t>(sinks) * S; ++i)
    if (chain_cost_[i] > floor && chain_cost_[i] < kInf) vals.push_back(chain_cost_[i]);
  std::sort(vals.begin(), vals.end());
  vals.erase(std::unique(vals.begin(), vals.end()), vals.end());
  if (vals.empty() || !matched(vals.back())) return kInf;
  std::size_t lo = 0, hi = vals.size() - 1;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (matched(vals[mid]))
      hi = mid;
    else
      lo = mid + 1;
  }
  return vals[lo];
}

// A lower bound on how long after t the latest of n's atoms ends when its
// anchored atoms (chain_anchored) start no earlier than t: the critical
// path of least durations. Under assignment semantics the later kids of a
// `.` may start before t, so only the first counts.
double Engine::chain_span(int n) const {
  const Node& N = nodes_[n];
  if (N.op == Op::Atom) return min_dur_[N.atom];
  if (N.kids.empty()) return 0;
  if (N.op == Op::Alt) {
    double s = kInf;
    for (int k : N.kids) s = std::min(s, chain_span(k));
    return s;
  }
  if (N.serial && !N.waits) return chain_span(N.kids[0]);
  if (N.serial) {
    double s = 0;
    for (std::size_t i = 0; i < N.kids.size(); ++i)
      s += chain_span(N.kids[i]) + (i >= 1 && N.op == Op::Sync ? N.delays[i - 1] : 0.0);
    return s;
  }
  double s = 0;  // `||` and `~`: every kid starts no earlier
  for (int k : N.kids) s = std::max(s, chain_span(k));
  return s;
}

// The initial atoms of n that every selection has (none inside a `+`).
void Engine::chain_init(int n, std::vector<int>& out) const {
  const Node& N = nodes_[n];
  switch (N.init_from()) {
    case schedule::structure::InitFrom::Self: out.push_back(N.atom); return;
    case schedule::structure::InitFrom::Branch: return;
    case schedule::structure::InitFrom::All:
      for (int k : N.kids) chain_init(k, out);
      return;
    case schedule::structure::InitFrom::First:
      if (!N.kids.empty()) chain_init(N.kids[0], out);
      return;
  }
}

// The atoms of n that start no earlier than n's common start (all but those
// after the first kid of a `.` under assignment semantics).
void Engine::chain_anchored(int n, std::vector<char>& out) const {
  const Node& N = nodes_[n];
  if (N.op == Op::Atom) {
    out[static_cast<std::size_t>(N.atom)] = 1;
    return;
  }
  for (std::size_t i = 0; i < N.kids.size(); ++i)
    if (i == 0 || !N.serial || N.waits) chain_anchored(N.kids[i], out);
}

void Engine::chain_tables() {
  chain_.clear();
  const Node& R = nodes_[root_];
  if (!o_.chain_bound || R.op != Op::Sync || R.kids.size() < 2) return;
  // A zero duration lets one vehicle fly two initial objectives at one
  // instant, and the counts below need distinct vehicles.
  for (int a : term_atoms_)
    if (!(min_dur_[a] > 0)) return;
  const int m = static_cast<int>(R.kids.size());
  chain_.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    ChainSeg& s = chain_[static_cast<std::size_t>(k)];
    s.node = R.kids[static_cast<std::size_t>(k)];
    chain_init(s.node, s.init);
    s.init_objs.assign(s.init.size() * static_cast<std::size_t>(V_), {});
    for (std::size_t ji = 0; ji < s.init.size(); ++ji)
      for (int oj : atom_objs_[s.init[ji]])
        s.init_objs[ji * static_cast<std::size_t>(V_) + static_cast<std::size_t>(objs_[oj].vehicle)].push_back(oj);
    s.span = chain_span(s.node);
    s.dmin = kInf;
    for (int a : s.init) {
      s.sumd += min_dur_[a];
      s.dmin = std::min(s.dmin, min_dur_[a]);
    }
  }
  // Delta_k: T_k+1 - T_k (k >= 1), and the edges of K_k's objectives.
  chain_start_.assign(static_cast<std::size_t>(m) + 1, 0.0);
  for (int k = 0; k + 1 < m; ++k) {
    const double gap = chain_via(k);
    const double delta = k >= 1 ? std::max(chain_[static_cast<std::size_t>(k)].span + R.delays[static_cast<std::size_t>(k)], gap) : 0.0;
    chain_start_[static_cast<std::size_t>(k) + 1] = chain_start_[static_cast<std::size_t>(k)] + delta;
  }
}

// The edges from the objectives of K_k to the initial objectives of K_k+1
// (least duration plus leg, per vehicle: ChainSeg::via) and, for k >= 1,
// the bottleneck of the step from T_k to T_k+1 (-inf when not computed).
double Engine::chain_via(int k) {
  ChainSeg& s = chain_[static_cast<std::size_t>(k)];
  const ChainSeg& nx = chain_[static_cast<std::size_t>(k) + 1];
  const Node& K = nodes_[s.node];
  const int J = static_cast<int>(nx.init.size());
  double work = 0;
  for (int q = K.lo; q < K.hi; ++q) work += static_cast<double>(atom_objs_[term_atoms_[q]].size());
  double sink_objs = 0;
  for (int j : nx.init) sink_objs += static_cast<double>(atom_objs_[j].size());
  if (work * sink_objs > kChainStaticWork) return -kInf;
  s.via.assign(static_cast<std::size_t>(V_) * static_cast<std::size_t>(J), kInf);
  std::vector<char> anchored(static_cast<std::size_t>(A_), 0);
  chain_anchored(s.node, anchored);
  // Sources: the anchored atoms of K_k; the others, and the vehicles that
  // fly nothing in it, as zero-cost slots. `via` takes every atom: a node's
  // step (chain_reach) needs only that each starts after its vehicle's
  // ready time.
  std::vector<int> source_of(static_cast<std::size_t>(K.hi - K.lo), -1);
  int S = 0;
  int free_slots = V_ - static_cast<int>(s.init.size());
  for (int q = K.lo; q < K.hi; ++q) {
    if (anchored[static_cast<std::size_t>(term_atoms_[q])])
      source_of[static_cast<std::size_t>(q - K.lo)] = S++;
    else
      ++free_slots;
  }
  auto& cost = chain_cost_;
  cost.assign(static_cast<std::size_t>(J) * static_cast<std::size_t>(S), kInf);
  for (int q = K.lo; q < K.hi; ++q) {
    const int si = source_of[static_cast<std::size_t>(q - K.lo)];
    for (int oi : atom_objs_[term_atoms_[q]]) {
      const Obj& from = objs_[oi];
      for (int ji = 0; ji < J; ++ji)
        for (int oj : nx.init_objs[static_cast<std::size_t>(ji) * static_cast<std::size_t>(V_) +
                                   static_cast<std::size_t>(from.vehicle)]) {
          const double c = from.dur + travel(from.vehicle, from.local, oj);
          auto& w = s.via[static_cast<std::size_t>(from.vehicle) * static_cast<std::size_t>(J) + static_cast<std::size_t>(ji)];
          w = std::min(w, c);
          if (si < 0) continue;
          auto& e = cost[static_cast<std::size_t>(ji) * static_cast<std::size_t>(S) + static_cast<std::size_t>(si)];
          e = std::min(e, c);
        }
    }
  }
  if (k == 0) return -kInf;
  const double b = chain_bottleneck(J, S, J - std::max(0, free_slots));
  // No matching at all: some initial objective has no vehicle to come from;
  // the search finds that out itself, this bound claims nothing.
  return b < kInf ? b : -kInf;
}

// The earliest common start of K_next's initial objectives from the node's
// vehicles: each is reached by a distinct vehicle, from its place, or
// through the objectives of the running block K_k0 still to fly
// (`through`).
double Engine::chain_reach(int k0, int next, bool through) {
  const ChainSeg& nx = chain_[static_cast<std::size_t>(next)];
  const int J = static_cast<int>(nx.init.size());
  if (J == 0) return -kInf;
  chain_cost_.assign(static_cast<std::size_t>(J) * static_cast<std::size_t>(V_), kInf);
  auto at = [&](int ji, int v) -> double& {
    return chain_cost_[static_cast<std::size_t>(ji) * static_cast<std::size_t>(V_) + static_cast<std::size_t>(v)];
  };
  for (int ji = 0; ji < J; ++ji)
    for (int oj : atom_objs_[nx.init[static_cast<std::size_t>(ji)]]) {
      const int v = objs_[oj].vehicle;
      at(ji, v) = std::min(at(ji, v), vready_[v] + travel(v, vloc_[v], oj));
    }
  if (through) {
    const ChainSeg& s = chain_[static_cast<std::size_t>(k0)];
    const Node& K = nodes_[s.node];
    std::size_t objs = 0;
    for (int q = K.lo; q < K.hi; ++q)
      if (!dead_[term_atoms_[q]]) objs += atom_objs_[term_atoms_[q]].size();
    if (objs * static_cast<std::size_t>(J) <= o_.chain_node_work) {
      for (int q = K.lo; q < K.hi; ++q) {
        const int a = term_atoms_[q];
        if (dead_[a]) continue;
        for (int oi : atom_objs_[a]) {
          const Obj& from = objs_[oi];
          const int v = from.vehicle;
          const double end =
              std::max(vready_[v] + reach(v, vloc_[v], oi), atom_bound(a)) + from.dur;
          for (int ji = 0; ji < J; ++ji)
            for (int oj : nx.init_objs[static_cast<std::size_t>(ji) * static_cast<std::size_t>(V_) + static_cast<std::size_t>(v)])
              at(ji, v) = std::min(at(ji, v), end + travel(v, from.local, oj));
        }
      }
    } else if (!s.via.empty()) {
      // Too many to walk at every node: each starts after v's ready time.
      for (int ji = 0; ji < J; ++ji)
        for (int v = 0; v < V_; ++v)
          at(ji, v) = std::min(at(ji, v), vready_[v] + s.via[static_cast<std::size_t>(v) * static_cast<std::size_t>(J) +
                                                             static_cast<std::size_t>(ji)]);
    } else {
      for (int ji = 0; ji < J; ++ji)
        for (int v = 0; v < V_; ++v) at(ji, v) = std::min(at(ji, v), vready_[v]);
    }
  }
  const double b = chain_bottleneck(J, V_, J);
  return b < kInf ? b : -kInf;
}

double Engine::chain_bound() {
  if (chain_.empty() || done_[root_]) return -kInf;
  const Node& R = nodes_[root_];
  const int m = static_cast<int>(chain_.size());
  const int k0 = active_[root_];
  // The running block has begun once one of its atoms is placed: then its
  // running end (the root waits, so place() keeps it) is finite.
  const bool begun = k0 == 0 || cur_end_[root_] > -kInf;
  int next = k0;
  double T = -kInf;
  if (begun) {
    next = k0 + 1;
    if (next >= m) return -kInf;
    // As ef(): the running block's critical path, then the S delay.
    double t = release_;
    if (k0 >= 1) t = std::max(t, prev_end_[root_] + R.delays[static_cast<std::size_t>(k0) - 1]);
    const double e = std::max(ef(R.kids[static_cast<std::size_t>(k0)], t), cur_end_[root_]);
    T = std::max(e + R.delays[static_cast<std::size_t>(k0)], chain_reach(k0, next, true));
  } else {
    T = std::max(prev_end_[root_] + R.delays[static_cast<std::size_t>(k0) - 1], chain_reach(k0, next, false));
  }
  if (!std::isfinite(T)) return -kInf;
  const auto start = [&](int k) {
    return T + chain_start_[static_cast<std::size_t>(k)] - chain_start_[static_cast<std::size_t>(next)];
  };
  if (minmax_) return start(m - 1) + chain_[static_cast<std::size_t>(m) - 1].span;
  // Cumulative. A vehicle ends no earlier than now (c_v; one that has flown
  // nothing: 0, or its start time if that is negative). (a) One block k:
  // the vehicles of I_k end no earlier than T_k plus their durations.
  // (b) All blocks: a vehicle whose last initial objective is in K_k ends no
  // earlier than g_k = T_k plus the least duration in I_k, and at least M_k
  // = max over k' >= k of |I_k'| vehicles have it in K_k or later; taking
  // the M_next with the latest, with g' the suffix minimum of g (so
  // nondecreasing), they add up to at least sum_k (M_k - M_k+1) g'_k, and
  // the other V - M_next vehicles to at least their c_v.
  // low[i]: the sum of the i least c_v (scratch reused: every node).
  auto& low = chain_vals_;
  low.assign(static_cast<std::size_t>(V_) + 1, 0.0);
  for (int v = 0; v < V_; ++v)
    low[static_cast<std::size_t>(v) + 1] = vcount_[v] > 0 || has_flown_[v] ? vready_[v] : std::min(0.0, vready_[v]);
  std::sort(low.begin() + 1, low.end());
  for (std::size_t i = 1; i < low.size(); ++i) low[i] += low[i - 1];
  double best = -kInf, layered = 0, gmin = kInf;
  int M = 0;
  for (int k = m - 1; k >= next; --k) {
    const ChainSeg& s = chain_[static_cast<std::size_t>(k)];
    const int n = std::min(V_, static_cast<int>(s.init.size()));
    if (n == 0) continue;
    best = std::max(best, n * start(k) + s.sumd + low[static_cast<std::size_t>(V_ - n)]);
    gmin = std::min(gmin, start(k) + s.dmin);
    if (n > M) {
      layered += (n - M) * gmin;
      M = n;
    }
  }
  if (M > 0 && gmin >= 0) best = std::max(best, layered + low[static_cast<std::size_t>(V_ - M)]);
  return best;
}

}  // namespace spaplan::bnb::detail
