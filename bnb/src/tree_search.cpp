// The tree search over partial traces. docs/algorithms.md ("Tree search
// (bnb)") states the arguments this code relies on: why canonical
// (start-sorted) traces are enough, why each bound is a lower bound, and why
// the dominance table is sound together with the canonical rule.
//
// Layout: the term is compiled into flat nodes with per-atom ancestor lists;
// the search state lives in flat arrays changed only through set_i/set_d,
// which log the old value on a trail, so backtracking is an undo to a mark
// and memory grows with depth, not with the number of nodes.
#include "spaplan/bnb/tree_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace spaplan::bnb {

namespace {

using schedule::Problem;
using schedule::Status;
using spec::Op;
using spec::Term;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// More joint (synchronized) moves than this at one node: refuse rather than
// exhaust memory on a pathological `S` block.
constexpr std::size_t kMaxJointMoves = 1'000'000;
// Precomputed travel tables and predecessor lists up to this many entries.
constexpr std::size_t kMaxTable = std::size_t{16} << 20;
constexpr std::size_t kMaxPredTable = std::size_t{8} << 20;
constexpr std::size_t kMaxUnits = 1024;
// A search level with more children than this frees them while below it.
constexpr std::size_t kWideLevel = 4096;

double tol(double x) { return 1e-9 * std::max(1.0, std::abs(x)); }

struct Node {
  Op op = Op::Atom;
  int parent = -1;
  int index = 0;  // position among the parent's kids
  std::vector<int> kids;
  std::vector<double> delays;  // Sync: delays[i] between kids[i] and kids[i+1]
  int atom = -1;
  int lo = 0, hi = 0;  // the subtree's atoms: term_atoms_[lo, hi)
  // Kids are played one after another (Seq and Sync): a later kid is enabled
  // once the earlier ones are complete.
  bool serial = false;
  // Later kids also start after the earlier ones end (Sync always, Seq under
  // completion semantics; under assignment semantics `.` orders the
  // assignments, not the times).
  bool waits = false;
  bool atom_alt = false;  // an Alt whose kids are all atoms (one MST unit)
  // Compiled from `~` (op Par): the search relaxes its order, but its
  // initial objectives are those of its first kid only (for an `S`'s joint
  // start).
  bool start_after = false;
  const Term* term = nullptr;
};

// One way to fly an atom: vehicle and option.
struct Obj {
  int atom = -1;
  int vehicle = -1;
  int option = 0;
  int local = 0;  // index among the vehicle's objectives
  double dur = 0;
  mission::Point entry, exit;
};

struct Child {
  int obj = -1;     // single move; -1 for a joint move
  int sync = -1;    // joint move: the Sync node whose block starts
  int first = 0;    // joint move: objectives in the depth's pool
  int count = 0;
  double start = 0;
  double rank = 0;        // own bound + resulting cost when the children are ranked so, else 0
  double lb = kNaN;       // that bound, handed to enter() (NaN: not computed)
  double key1 = 0, key2 = 0;
  int order = 0;
};

// Lowest rank first (own bound plus resulting cost, when computed), then
// cheapest resulting cost, then earliest end, then generation order (a total order: the search is
// deterministic).
bool child_less(const Child& x, const Child& y) {
  if (x.rank != y.rank) return x.rank < y.rank;
  if (x.key1 != y.key1) return x.key1 < y.key1;
  if (x.key2 != y.key2) return x.key2 < y.key2;
  return x.order < y.order;
}

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Bounded table of non-dominated partial schedules: for a key (the discrete
// state) a few frontier vectors; a state whose frontier is componentwise >=
// a stored one of the same key is dominated. Fixed ways per bucket, a
// deterministic replacement, growth by doubling up to a byte cap.
class DominanceTable {
 public:
  DominanceTable(int key_words, int dims, std::size_t max_bytes) : kw_(key_words), fd_(dims), max_bytes_(max_bytes) {
    resize(std::size_t{1} << 10);
  }
  std::size_t bytes() const { return keys_.size() * 8 + vals_.size() * 8 + used_.size() + next_.size(); }
  bool can_grow() const { return bytes() * 2 <= max_bytes_; }
  bool wants_growth() const { return count_ * 10 > buckets_ * kWays * 7; }
  void grow() {
    std::vector<std::uint64_t> k = std::move(keys_);
    std::vector<double> v = std::move(vals_);
    std::vector<std::uint8_t> u = std::move(used_);
    std::size_t old = buckets_;
    resize(old * 2);
    for (std::size_t s = 0; s < old * kWays; ++s)
      if (u[s]) insert(&k[s * kw_], &v[s * fd_], hash(&k[s * kw_]));
  }
  std::uint64_t hash(const std::uint64_t* key) const {
    std::uint64_t h = 0x12345678ULL;
    for (int i = 0; i < kw_; ++i) h = mix(h ^ key[i]);
    return h;
  }
  // True when a stored entry dominates (key, vals); otherwise stores it.
  bool check_insert(const std::uint64_t* key, const double* vals) {
    std::uint64_t h = hash(key);
    std::size_t b = h & (buckets_ - 1);
    for (int w = 0; w < kWays; ++w) {
      std::size_t s = b * kWays + w;
      if (used_[s] && same_key(s, key) && leq(&vals_[s * fd_], vals)) return true;
    }
    insert(key, vals, h);
    return false;
  }

 private:
  static constexpr int kWays = 4;
  void resize(std::size_t buckets) {
    buckets_ = buckets;
    keys_.assign(buckets * kWays * kw_, 0);
    vals_.assign(buckets * kWays * fd_, 0.0);
    used_.assign(buckets * kWays, 0);
    next_.assign(buckets, 0);
    count_ = 0;
  }
  bool same_key(std::size_t s, const std::uint64_t* key) const {
    return std::equal(key, key + kw_, keys_.begin() + static_cast<std::ptrdiff_t>(s * kw_));
  }
  bool leq(const double* a, const double* b) const {
    for (int i = 0; i < fd_; ++i)
      if (!(a[i] <= b[i])) return false;
    return true;
  }
  void insert(const std::uint64_t* key, const double* vals, std::uint64_t h) {
    std::size_t b = h & (buckets_ - 1);
    int slot = -1;
    for (int w = 0; w < kWays && slot < 0; ++w) {  // replace an entry the new one dominates
      std::size_t s = b * kWays + w;
      if (used_[s] && same_key(s, key) && leq(vals, &vals_[s * fd_])) slot = w;
    }
    for (int w = 0; w < kWays && slot < 0; ++w)
      if (!used_[b * kWays + w]) slot = w;
    if (slot < 0) {
      slot = next_[b];
      next_[b] = static_cast<std::uint8_t>((next_[b] + 1) % kWays);
    }
    std::size_t s = b * kWays + static_cast<std::size_t>(slot);
    if (!used_[s]) ++count_;
    used_[s] = 1;
    std::copy(key, key + kw_, keys_.begin() + static_cast<std::ptrdiff_t>(s * kw_));
    std::copy(vals, vals + fd_, vals_.begin() + static_cast<std::ptrdiff_t>(s * fd_));
  }

  int kw_, fd_;
  std::size_t max_bytes_;
  std::size_t buckets_ = 0, count_ = 0;
  std::vector<std::uint64_t> keys_;
  std::vector<double> vals_;
  std::vector<std::uint8_t> used_, next_;
};

class Engine {
 public:
  Engine(const Problem& p, const SearchOptions& o, const schedule::Termination& stop)
      : p_(p), m_(p.m()), o_(o), stop_(stop) {}

  SearchResult run();
  double root_bound_only();
  std::optional<std::vector<std::vector<int>>> offered(const std::vector<std::vector<int>>& prefix);

 private:
  // ---------------------------------------------------------------- setup
  bool setup(std::string& err);
  bool compile(std::string& err);
  int build(const Term& t, int parent, int index, std::string& err);
  void atom_tables();
  bool objectives(std::string& err);
  void travel_tables();
  void predecessor_lists();
  void mst_units();
  void reach_tables();
  bool can_precede(int b, int a) const;
  // The set-up's tables take seconds on 16 vehicles x 400 tasks: there it
  // polls the termination too (the flag and the clock, not the node limit).
  // Smaller set-ups take milliseconds and do not, so that a stop already
  // raised still gets the dive's plan (a rule by size: deterministic).
  bool setup_polls_ = false;
  bool setup_halted() {
    if (setup_polls_ && !stopped_ && stop_.should_stop(std::numeric_limits<long long>::min())) {
      stopped_ = true;
      stop_status_ = stop_.reason();
    }
    return stopped_;
  }

  // ---------------------------------------------------------------- state
  void set_i(int& x, int v) {
    itrail_.push_back({&x, x});
    x = v;
  }
  void set_d(double& x, double v) {
    dtrail_.push_back({&x, x});
    x = v;
  }
  struct Mark {
    std::size_t i, d;
  };
  Mark mark() const { return {itrail_.size(), dtrail_.size()}; }
  void undo(Mark mk) {
    while (itrail_.size() > mk.i) {
      *itrail_.back().first = itrail_.back().second;
      itrail_.pop_back();
    }
    while (dtrail_.size() > mk.d) {
      *dtrail_.back().first = dtrail_.back().second;
      dtrail_.pop_back();
    }
  }

  double travel(int v, int from_local, int to_obj) const {
    const Obj& t = objs_[to_obj];
    if (!table_[v].empty()) return table_[v][static_cast<std::size_t>(from_local + 1) * veh_objs_[v].size() + t.local];
    mission::Point from = from_local < 0 ? start_pos_[v] : objs_[veh_objs_[v][from_local]].exit;
    return m_.travel_time(v, from, t.entry);
  }
  // A lower bound on the time v needs from its place to the entry of to_obj,
  // through any objectives on the way. The direct flight is one only when
  // travel obeys the triangle inequality and no task option is a shortcut
  // (flown faster than the travel between its entry and exit). Otherwise:
  // shortest paths through task options; where those tables would be too
  // large, the metric travel (straight or around the zones, which every leg
  // is at least as long as) unless some option is a shortcut even for it,
  // else 0 (docs/algorithms.md, "Travel lower bounds").
  double reach(int v, int from_local, int to_obj) const {
    if (!shortcut_ && metric_) return travel(v, from_local, to_obj);
    if (!reach_[v].empty()) {
      const std::size_t n = veh_objs_[v].size();
      return reach_[v][static_cast<std::size_t>(from_local + 1) * n + objs_[to_obj].local];
    }
    if (shortcut_) return 0.0;
    const mission::Point from = from_local < 0 ? start_pos_[v] : objs_[veh_objs_[v][from_local]].exit;
    return m_.travel_distance(from, objs_[to_obj].entry) / m_.vehicle(v).speed;
  }
  double atom_bound(int a) const {
    double t = release_;
    for (const auto& [n, d] : bound_anc_[a]) t = std::max(t, prev_end_[n] + d);
    return t;
  }
  double est(int j) const {
    const Obj& ob = objs_[j];
    return std::max(vready_[ob.vehicle] + travel(ob.vehicle, vloc_[ob.vehicle], j), atom_bound(ob.atom));
  }
  bool pending_init(int a) const {
    int s = init_sync_[a];
    return s >= 0 && active_[s] == init_kid_[a] && !jdone_[s];
  }
  double completion(int v) const { return vcount_[v] > 0 || has_flown_[v] ? vready_[v] : 0.0; }
  void place(int j, double t);
  void collect(int n);
  void init_sets(int n, std::vector<std::vector<int>>& out) const;

  // --------------------------------------------------------------- search
  bool generate(int depth, bool canonical);
  void gen_joint(int s, int depth, bool canonical, double sumc, double maxc);
  void apply(const Child& c, int depth);
  void apply_move(const Child& c, const int* joint);
  bool regenerate(int depth);
  void order_children(int depth);
  double bound();
  double work(int n);
  double w_atom(int a) const;
  double mst();
  void first_legs();
  double water_level(double W, bool with_legs, std::uint64_t mask);
  bool flow_cut(double T);
  double ef(int n, double tin) const;
  void leaf();
  double leaf_cost() const;
  bool limits();
  int enter(int depth);
  bool search();
  void greedy_descent();
  bool dominated();

  const Problem& p_;
  const mission::Mission& m_;
  SearchOptions o_;
  const schedule::Termination& stop_;
  bool assignment_ = false;
  bool minmax_ = false;
  int V_ = 0;
  int A_ = 0;  // atom indices of the problem
  int root_ = -1;
  double release_ = -kInf;

  std::vector<Node> nodes_;
  std::vector<int> term_atoms_;  // atoms of the term in written order
  std::vector<int> atom_node_;   // by atom: its node, -1 if not in the term
  std::vector<int> atom_pos_;    // by atom: index in term_atoms_
  std::vector<std::vector<std::pair<int, double>>> bound_anc_;  // (waiting node, delay) gaps before the atom
  std::vector<std::vector<int>> serial_anc_;                    // waiting (timing-serial) ancestors
  std::vector<std::vector<std::pair<int, int>>> alt_anc_;       // (Alt node, kid index)
  std::vector<std::vector<std::pair<int, int>>> path_;          // (node, kid index) from the root down
  std::vector<int> init_sync_, init_kid_;
  std::vector<int> serial_nodes_;  // the waiting nodes (their ends are in the dominance frontier)

  std::vector<Obj> objs_;
  std::vector<std::vector<int>> atom_objs_;
  std::vector<std::vector<int>> veh_objs_;
  std::vector<std::vector<double>> table_;  // by vehicle: (1 + n_v) x n_v travel times, row 0 from the start
  bool shortcut_ = false;
  // Whether every leg is the metric travel between its ends (euclid,
  // visibility): false for Dubins legs, which break the triangle inequality.
  bool metric_ = true;
  std::vector<std::vector<double>> reach_;  // like table_, shortest paths through task options
  std::vector<mission::Point> start_pos_;
  std::vector<double> start_ready_;
  std::vector<int> has_flown_;
  std::vector<double> min_dur_;  // by atom
  double neg_ready_ = 0;         // sum of min(0, ready) over vehicles that have not flown
  std::vector<double> static_in_;  // by objective: cheapest travel from any other objective of its vehicle
  long long poll_mask_ = 1023;     // poll the termination when (nodes & mask) == 0
  // Predecessor lists: for objective j, the objectives of its vehicle that
  // may fly right before it, nearest first.
  std::vector<std::size_t> pred_off_;
  std::vector<std::pair<double, int>> preds_;
  // MST units: an atom, or an Alt of atoms (exactly one of them is flown).
  std::vector<int> unit_of_atom_, unit_of_node_;
  std::vector<std::vector<int>> unit_members_;
  std::vector<double> unit_dur_, unit_w_;
  bool mst_ok_ = false;

  // Search state (all changed through set_i / set_d).
  std::vector<int> placed_, dead_, aobj_, done_, donecnt_, active_, chosen_, jdone_, vloc_, vcount_, seqlen_;
  std::vector<double> astart_, prev_end_, cur_end_, vready_;
  std::vector<std::vector<int>> seq_;
  double last_start_ = -kInf;
  bool floor_reset_ = false;  // set by place(): the move completed a part of a non-waiting `.`
  double pending_lb_ = kNaN;  // the bound of the child applied last, if known (enter() uses it)
  double node_cost_ = 0;      // rough operations per bound evaluation
  double prefix_sum_ = 0;
  std::vector<std::pair<int*, int>> itrail_;
  std::vector<std::pair<double*, double>> dtrail_;

  // Scratch.
  std::vector<int> enabled_, pending_;
  std::vector<int> units_;
  std::vector<double> units_w_;  // by entry of units_: its remaining work (as in W_in)
  // Units inside an undecided `+` of composite branches: maybe never flown,
  // but any of them may be a vehicle's next (first_legs(), flow_cut()).
  std::vector<int> opt_units_;
  std::vector<double> opt_units_w_;
  bool composite_alt_ = false;
  std::uint64_t live_mask_ = 0;       // bound(): vehicles allowed on a remaining objective (V <= 64)
  // bound(), minmax: (remaining work, its vehicles) of each prefix of a `.` or `S`.
  std::vector<std::pair<double, std::uint64_t>> part_work_;
  std::vector<double> part_level_;  // levels settled inside undecided `+` (work())
  std::vector<std::uint64_t> vmask_;  // by atom: its allowed vehicles (V <= 64)
  std::vector<std::vector<Child>> buf_;
  std::vector<std::vector<int>> pool_;
  std::vector<double> lbs_;
  std::vector<double> mst_dist_;
  std::vector<char> flow_allowed_;
  std::vector<double> flow_, flow_in_, flow_out_, flow_lose_;
  std::vector<int> flow_prev_;
  std::vector<double> delta_;  // by vehicle: see first_legs()
  std::vector<char> mst_in_;

  // Incumbent.
  bool have_ = false;
  double best_ = kInf;
  double prune_ = kInf;  // min(best_, upper bound)
  std::vector<std::vector<int>> best_seq_;
  std::vector<double> best_start_;

  // Dominance.
  std::optional<DominanceTable> memo_;
  std::vector<std::uint64_t> key_;
  std::vector<double> frontier_;
  int key_words_ = 0;

  // Bookkeeping.
  SearchStats st_;
  std::chrono::steady_clock::time_point t0_;
  bool bnb_phase_ = false;
  bool stopped_ = false;
  Status stop_status_ = Status::Feasible;
  bool stop_at_first_ = false;
  std::string error_;
  std::string dead_end_;
  schedule::Assignment dead_assign_;
  std::optional<schedule::TimingStart> timing_start_;  // leaf timing of a search that starts mid-mission
  std::string infeasible_reason();
  double stop_lb_ = kInf;
  // The least relaxed cost of a leaf whose exact timing hit its budget: its
  // assignment may be feasible, or cheaper, than the timing said.
  double trunc_lb_ = kInf;
};

// ------------------------------------------------------------------ setup

int Engine::build(const Term& t, int parent, int index, std::string& err) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  // `~` and windows are timing constraints checked exactly at the leaves
  // (see leaf()); for the search itself `~` relaxes to `||`, which admits
  // every trace of `~` and more, so the bounds stay lower bounds.
  nodes_[id].op = t.op == Op::StartAfter ? Op::Par : t.op;
  nodes_[id].start_after = t.op == Op::StartAfter;
  nodes_[id].parent = parent;
  nodes_[id].index = index;
  nodes_[id].term = &t;
  nodes_[id].lo = static_cast<int>(term_atoms_.size());
  if (t.op == Op::Atom) {
    if (t.atom < 0 || t.atom >= A_ || atom_node_[t.atom] >= 0) {
      err = fmt::format("spec:{}:{}: atom index {} is out of range or repeated", t.loc.line, t.loc.column, t.atom);
      return id;
    }
    nodes_[id].atom = t.atom;
    atom_node_[t.atom] = id;
    term_atoms_.push_back(t.atom);
  } else {
    if (t.kids.empty()) {
      err = fmt::format("spec:{}:{}: an operator without operands", t.loc.line, t.loc.column);
      return id;
    }
    for (std::size_t i = 0; i < t.kids.size() && err.empty(); ++i) {
      int k = build(t.kids[i], id, static_cast<int>(i), err);
      nodes_[id].kids.push_back(k);
    }
    if (t.op == Op::Sync) {
      nodes_[id].delays = t.delays;
      nodes_[id].delays.resize(t.kids.size() > 0 ? t.kids.size() - 1 : 0, 0.0);
      for (double d : nodes_[id].delays)
        if (!std::isfinite(d) || d < 0) err = fmt::format("spec:{}:{}: bad S delay", t.loc.line, t.loc.column);
    }
    bool all_atoms = t.op == Op::Alt;
    for (const Term& k : t.kids) all_atoms = all_atoms && k.op == Op::Atom;
    nodes_[id].atom_alt = all_atoms;
  }
  nodes_[id].serial = t.op == Op::Sync || t.op == Op::Seq;
  nodes_[id].waits = t.op == Op::Sync || (t.op == Op::Seq && !assignment_);
  nodes_[id].hi = static_cast<int>(term_atoms_.size());
  return id;
}

bool Engine::compile(std::string& err) {
  A_ = p_.atom_count();
  V_ = p_.m().vehicle_count();
  assignment_ = p_.dot == mission::DotSemantics::Assignment;
  minmax_ = p_.cost == mission::CostKind::Minmax;
  atom_node_.assign(A_, -1);
  if (V_ <= 0) {
    err = "the scenario has no vehicles";
    return false;
  }
  if (o_.synchronized_start) {
    // A virtual `S` whose left side has finished: kid 0 is an empty, done
    // placeholder and the term is the pending block kid 1.
    nodes_.emplace_back();
    nodes_[0].op = Op::Sync;
    nodes_[0].serial = true;
    nodes_[0].waits = true;
    nodes_[0].delays = {0.0};
    nodes_.emplace_back();
    nodes_[1].op = Op::Par;
    nodes_[1].parent = 0;
    int r = build(p_.term, 0, 1, err);
    nodes_[0].kids = {1, r};
    nodes_[0].hi = static_cast<int>(term_atoms_.size());
    root_ = 0;
  } else {
    root_ = build(p_.term, -1, 0, err);
  }
  if (!err.empty()) return false;
  if (term_atoms_.empty()) {
    err = "the spec has no objectives";
    return false;
  }
  if (o_.release) {
    if (!std::isfinite(*o_.release)) {
      err = "the release time must be finite";
      return false;
    }
    release_ = *o_.release;
  }
  atom_tables();
  if (!objectives(err)) return false;
  std::size_t pairs = 0;
  for (const auto& vo : veh_objs_) pairs += vo.size() * vo.size();
  setup_polls_ = pairs > (std::size_t{1} << 20);
  if (setup_halted()) return false;
  travel_tables();
  if (setup_halted()) return false;
  reach_tables();
  if (setup_halted()) return false;
  if (!o_.first_incumbent_only) predecessor_lists();
  if (setup_halted()) return false;
  mst_units();
  return !setup_halted();
}

void Engine::atom_tables() {
  bound_anc_.assign(A_, {});
  serial_anc_.assign(A_, {});
  alt_anc_.assign(A_, {});
  path_.assign(A_, {});
  init_sync_.assign(A_, -1);
  init_kid_.assign(A_, -1);
  atom_pos_.assign(A_, -1);
  for (std::size_t i = 0; i < term_atoms_.size(); ++i) atom_pos_[term_atoms_[i]] = static_cast<int>(i);
  for (int a : term_atoms_) {
    bool init_open = true;  // still on an init path (only kid 0 of Seq/Sync so far)
    for (int x = atom_node_[a]; nodes_[x].parent >= 0; x = nodes_[x].parent) {
      const int pn = nodes_[x].parent;
      const Node& P = nodes_[pn];
      const int k = nodes_[x].index;
      path_[a].push_back({pn, k});
      if (P.waits) {
        serial_anc_[a].push_back(pn);
        if (k >= 1) bound_anc_[a].push_back({pn, P.op == Op::Sync ? P.delays[k - 1] : 0.0});
      }
      if (P.op == Op::Alt) alt_anc_[a].push_back({pn, k});
      if (init_open && (P.op == Op::Seq || P.op == Op::Sync || P.start_after) && k >= 1) {
        if (P.op == Op::Sync) {
          init_sync_[a] = pn;
          init_kid_[a] = k;
        }
        init_open = false;
      }
    }
    std::reverse(path_[a].begin(), path_[a].end());
  }
  for (int n = 0; n < static_cast<int>(nodes_.size()); ++n)
    if (nodes_[n].waits) serial_nodes_.push_back(n);
}

bool Engine::objectives(std::string& err) {
  atom_objs_.assign(A_, {});
  veh_objs_.assign(V_, {});
  start_pos_.resize(V_);
  start_ready_.resize(V_);
  has_flown_.assign(V_, 0);
  if (!o_.starts.empty() && static_cast<int>(o_.starts.size()) != V_) {
    err = fmt::format("{} vehicle start states given for {} vehicles", o_.starts.size(), V_);
    return false;
  }
  for (int v = 0; v < V_; ++v) {
    if (o_.starts.empty()) {
      start_pos_[v] = m_.vehicle(v).position;
      start_ready_[v] = m_.vehicle(v).start_time;
    } else {
      start_pos_[v] = o_.starts[v].position;
      start_ready_[v] = o_.starts[v].ready;
      has_flown_[v] = o_.starts[v].has_flown ? 1 : 0;
      if (!std::isfinite(start_ready_[v]) || !std::isfinite(start_pos_[v].x) || !std::isfinite(start_pos_[v].y)) {
        err = "vehicle start states must be finite";
        return false;
      }
    }
  }
  for (int v = 0; v < V_; ++v)
    if (!has_flown_[v]) neg_ready_ += std::min(0.0, start_ready_[v]);
  min_dur_.assign(A_, kInf);
  vmask_.assign(A_, 0);
  for (int a : term_atoms_) {
    const auto& info = p_.atoms[a];
    if (info.task < 0 || info.task >= m_.task_count()) {
      err = fmt::format("atom {} has no task", a);
      return false;
    }
    for (int v : info.vehicles) {
      if (v < 0 || v >= V_) continue;
      const auto& opts = m_.options(info.task, v);
      for (std::size_t o = 0; o < opts.size(); ++o) {
        Obj ob;
        ob.atom = a;
        ob.vehicle = v;
        ob.option = static_cast<int>(o);
        ob.local = static_cast<int>(veh_objs_[v].size());
        ob.dur = opts[o].duration;
        ob.entry = opts[o].entry;
        ob.exit = opts[o].exit;
        if (!std::isfinite(ob.dur) || ob.dur < 0) {
          err = fmt::format("objective {} has a bad duration", info.text);
          return false;
        }
        int id = static_cast<int>(objs_.size());
        objs_.push_back(ob);
        atom_objs_[a].push_back(id);
        veh_objs_[v].push_back(id);
        min_dur_[a] = std::min(min_dur_[a], ob.dur);
      }
    }
    if (atom_objs_[a].empty()) {
      err = fmt::format("no vehicle can fly objective {} (atom {})", info.text, a);
      return false;
    }
    for (int j : atom_objs_[a])
      if (V_ <= 64) vmask_[a] |= std::uint64_t{1} << objs_[j].vehicle;
  }
  for (int v = 0; v < V_; ++v)
    if (veh_objs_[v].size() >= 65535) err = "too many objectives for one vehicle";
  return err.empty();
}

void Engine::travel_tables() {
  table_.assign(V_, {});
  std::size_t total = 0;
  for (int v = 0; v < V_; ++v) total += (veh_objs_[v].size() + 1) * veh_objs_[v].size();
  if (total > kMaxTable) return;  // computed on the fly instead
  for (int v = 0; v < V_; ++v) {
    if (setup_halted()) return;
    const std::size_t n = veh_objs_[v].size();
    table_[v].resize((n + 1) * n);
    for (std::size_t f = 0; f <= n; ++f) {
      mission::Point from = f == 0 ? start_pos_[v] : objs_[veh_objs_[v][f - 1]].exit;
      for (std::size_t t = 0; t < n; ++t) table_[v][f * n + t] = m_.travel_time(v, from, objs_[veh_objs_[v][t]].entry);
    }
  }
}

void Engine::reach_tables() {
  // Entries are never departure points, so this is the metric travel even
  // under the dubins model.
  for (const Obj& ob : objs_)
    if (ob.dur < m_.travel_time(ob.vehicle, ob.entry, ob.exit) * (1 - 1e-12)) shortcut_ = true;
  // A Dubins leg from a heading to a heading can be longer than flying
  // through a headingless point on the way (issue 10).
  metric_ = m_.travel_model() != mission::TravelModel::Dubins;
  reach_.assign(V_, {});
  if (!shortcut_ && metric_) return;
  for (int v = 0; v < V_; ++v) {
    const std::size_t n = veh_objs_[v].size();
    if (n > 60) continue;  // reach() falls back to the metric travel, or 0
    // Points: 0 the start, 1..n exits, n+1..2n entries; Floyd-Warshall.
    const std::size_t P = 2 * n + 1;
    auto pt = [&](std::size_t i) {
      return i == 0 ? start_pos_[v] : i <= n ? objs_[veh_objs_[v][i - 1]].exit : objs_[veh_objs_[v][i - n - 1]].entry;
    };
    std::vector<double> d(P * P);
    for (std::size_t i = 0; i < P; ++i)
      for (std::size_t j = 0; j < P; ++j) d[i * P + j] = m_.travel_time(v, pt(i), pt(j));
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t en = n + 1 + j, ex = 1 + j;
      d[en * P + ex] = std::min(d[en * P + ex], objs_[veh_objs_[v][j]].dur);
    }
    for (std::size_t k = 0; k < P; ++k)
      for (std::size_t i = 0; i < P; ++i)
        for (std::size_t j = 0; j < P; ++j) d[i * P + j] = std::min(d[i * P + j], d[i * P + k] + d[k * P + j]);
    reach_[v].resize((n + 1) * n);
    for (std::size_t f = 0; f <= n; ++f)
      for (std::size_t t = 0; t < n; ++t) reach_[v][f * n + t] = d[f * P + (n + 1 + t)];
  }
}

// Whether b may be flown right before a by one vehicle in some plan: not when
// they sit in different branches of one `+`, nor when b comes after a in the
// term's order (a later kid of a `.` or `S`: under either meaning of `.` a
// vehicle flies them in that order).
bool Engine::can_precede(int b, int a) const {
  if (a == b) return false;
  const auto& pa = path_[a];
  const auto& pb = path_[b];
  std::size_t i = 0;
  while (i < pa.size() && i < pb.size() && pa[i] == pb[i]) ++i;
  // pa[i], pb[i] share the node and differ in the kid index.
  if (i >= pa.size() || i >= pb.size()) return true;
  const Node& c = nodes_[pa[i].first];
  const int ka = pa[i].second, kb = pb[i].second;
  if (c.op == Op::Alt) return false;
  if (c.serial && kb > ka) return false;
  return true;
}

void Engine::predecessor_lists() {
  std::size_t total = 0;
  for (int v = 0; v < V_; ++v) total += veh_objs_[v].size() * veh_objs_[v].size();
  if (total > kMaxPredTable) {
    // Too large for sorted lists: a static cheapest incoming leg (from any
    // other objective of the vehicle, whether still possible or not) keeps
    // the bound linear in the number of objectives.
    static_in_.assign(objs_.size(), kInf);
    for (int v = 0; v < V_; ++v) {
      const auto& vo = veh_objs_[v];
      for (std::size_t q = 0; q < vo.size(); ++q)
        for (int j : vo)
          if (objs_[vo[q]].atom != objs_[j].atom) static_in_[j] = std::min(static_in_[j], travel(v, static_cast<int>(q), j));
    }
    return;
  }
  pred_off_.assign(objs_.size() + 1, 0);
  std::vector<std::vector<std::pair<double, int>>> lists(objs_.size());
  for (int v = 0; v < V_; ++v) {
    const auto& vo = veh_objs_[v];
    if (setup_halted()) return;
    for (int j : vo) {
      for (std::size_t q = 0; q < vo.size(); ++q) {
        int jp = vo[q];
        if (!can_precede(objs_[jp].atom, objs_[j].atom)) continue;
        lists[j].push_back({travel(v, static_cast<int>(q), j), static_cast<int>(q)});
      }
      std::sort(lists[j].begin(), lists[j].end());
    }
  }
  for (std::size_t j = 0; j < objs_.size(); ++j) {
    pred_off_[j + 1] = pred_off_[j] + lists[j].size();
    preds_.insert(preds_.end(), lists[j].begin(), lists[j].end());
  }
}

void Engine::mst_units() {
  unit_of_atom_.assign(A_, -1);
  unit_of_node_.assign(nodes_.size(), -1);
  for (int a : term_atoms_) {
    int n = atom_node_[a];
    int pn = nodes_[n].parent;
    if (pn >= 0 && nodes_[pn].atom_alt) {
      if (unit_of_node_[pn] < 0) {
        unit_of_node_[pn] = static_cast<int>(unit_members_.size());
        unit_members_.push_back({});
      }
      unit_members_[unit_of_node_[pn]].push_back(a);
      unit_of_atom_[a] = unit_of_node_[pn];
    } else {
      unit_of_atom_[a] = static_cast<int>(unit_members_.size());
      unit_members_.push_back({a});
    }
  }
  const std::size_t U = unit_members_.size();
  if (U > kMaxUnits || o_.first_incumbent_only) return;
  unit_dur_.assign(U, kInf);
  for (std::size_t u = 0; u < U; ++u)
    for (int a : unit_members_[u]) unit_dur_[u] = std::min(unit_dur_[u], min_dur_[a]);
  // Symmetric weights: a path edge between two units, either direction, on
  // any vehicle that may fly both, costs at least this.
  unit_w_.assign(U * U, kInf);
  for (std::size_t u = 0; u < U; ++u) {
    if (setup_halted()) return;
    for (std::size_t w = u + 1; w < U; ++w) {
      double best = kInf;
      for (int a : unit_members_[u])
        for (int b : unit_members_[w])
          for (int ja : atom_objs_[a])
            for (int jb : atom_objs_[b]) {
              if (objs_[ja].vehicle != objs_[jb].vehicle) continue;
              int v = objs_[ja].vehicle;
              best = std::min(best, travel(v, objs_[ja].local, jb));
              best = std::min(best, travel(v, objs_[jb].local, ja));
            }
      unit_w_[u * U + w] = unit_w_[w * U + u] = best;
    }
  }
  mst_dist_.resize(U);
  mst_in_.resize(U);
  mst_ok_ = true;
}

// ------------------------------------------------------------------ state

void Engine::place(int j, double t) {
  const Obj& ob = objs_[j];
  const int a = ob.atom, v = ob.vehicle;
  const double e = t + ob.dur;
  set_i(placed_[a], 1);
  set_i(dead_[a], 1);
  set_i(aobj_[a], j);
  set_d(astart_[a], t);
  seq_[v][seqlen_[v]] = j;
  set_i(seqlen_[v], seqlen_[v] + 1);
  set_i(vloc_[v], ob.local);
  set_d(vready_[v], e);
  set_i(vcount_[v], vcount_[v] + 1);
  set_d(prefix_sum_, prefix_sum_ + t);
  for (const auto& [n, k] : alt_anc_[a]) {
    if (chosen_[n] >= 0) continue;
    set_i(chosen_[n], k);
    // The other branches are out of the plan for good (on this path).
    for (std::size_t i = 0; i < nodes_[n].kids.size(); ++i) {
      if (static_cast<int>(i) == k) continue;
      const Node& K = nodes_[nodes_[n].kids[i]];
      for (int q = K.lo; q < K.hi; ++q) set_i(dead_[term_atoms_[q]], 1);
    }
  }
  for (int n : serial_anc_[a])
    if (e > cur_end_[n]) set_d(cur_end_[n], e);
  // Completion propagates up: a serial node moves to its next kid (whose
  // start waits for the end of this one when the node waits), others count
  // finished kids. A `.` under assignment semantics that moves on lifts the
  // canonical floor (docs/algorithms.md).
  int x = atom_node_[a];
  set_i(done_[x], 1);
  while (nodes_[x].parent >= 0) {
    const int pn = nodes_[x].parent;
    const Node& P = nodes_[pn];
    if (P.serial) {
      const int k = active_[pn] + 1;
      set_i(active_[pn], k);
      if (P.waits) {
        set_d(prev_end_[pn], cur_end_[pn]);
        set_d(cur_end_[pn], -kInf);
      } else {
        floor_reset_ = true;
      }
      if (P.op == Op::Sync) set_i(jdone_[pn], 0);
      if (k < static_cast<int>(P.kids.size())) break;
    } else if (P.op != Op::Alt) {
      const int c = donecnt_[pn] + 1;
      set_i(donecnt_[pn], c);
      if (c < static_cast<int>(P.kids.size())) break;
    }
    set_i(done_[pn], 1);
    x = pn;
  }
}

// Enabled atoms (those not held back for a joint start) and pending blocks.
void Engine::collect(int n) {
  if (done_[n]) return;
  const Node& N = nodes_[n];
  switch (N.op) {
    case Op::Atom:
      if (!placed_[N.atom] && !pending_init(N.atom)) enabled_.push_back(N.atom);
      return;
    case Op::Alt:
      if (chosen_[n] >= 0) {
        collect(N.kids[chosen_[n]]);
      } else {
        for (int k : N.kids) collect(k);
      }
      return;
    default:
      if (N.serial) {
        const int k = active_[n];
        if (N.op == Op::Sync && k >= 1 && !jdone_[n]) pending_.push_back(n);
        collect(N.kids[k]);
      } else {
        for (int k : N.kids) collect(k);
      }
      return;
  }
}

// init(): the possible sets of initial atoms of node n under the current
// choices (Alt branches already taken are respected), each sorted.
void Engine::init_sets(int n, std::vector<std::vector<int>>& out) const {
  const Node& N = nodes_[n];
  switch (N.op) {
    case Op::Atom:
      out.push_back({N.atom});
      return;
    case Op::Alt:
      if (chosen_[n] >= 0) {
        init_sets(N.kids[chosen_[n]], out);
      } else {
        for (int k : N.kids) init_sets(k, out);
      }
      return;
    case Op::Par: {
      if (N.start_after) {
        init_sets(N.kids[0], out);
        return;
      }
      std::vector<std::vector<int>> acc{{}};
      for (int k : N.kids) {
        std::vector<std::vector<int>> kid;
        init_sets(k, kid);
        std::vector<std::vector<int>> next;
        for (const auto& x : acc)
          for (const auto& y : kid) {
            if (next.size() > kMaxJointMoves) break;
            std::vector<int> u;
            std::merge(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(u));
            next.push_back(std::move(u));
          }
        acc = std::move(next);
      }
      for (auto& s : acc) out.push_back(std::move(s));
      return;
    }
    default:  // Seq, Sync: the first block
      init_sets(N.kids[0], out);
      return;
  }
}

// ----------------------------------------------------------------- search

bool Engine::generate(int depth, bool canonical) {
  auto& kids = buf_[depth];
  kids.clear();
  pool_[depth].clear();
  enabled_.clear();
  pending_.clear();
  collect(root_);
  double sumc = 0, maxc = 0;
  for (int v = 0; v < V_; ++v) {
    sumc += completion(v);
    maxc = std::max(maxc, completion(v));
  }
  const double floor = canonical ? last_start_ - tol(last_start_) : -kInf;
  int order = 0;
  for (int a : enabled_) {
    const double ab = atom_bound(a);
    for (int j : atom_objs_[a]) {
      const Obj& ob = objs_[j];
      const int v = ob.vehicle;
      const double t = std::max(vready_[v] + travel(v, vloc_[v], j), ab);
      if (t < floor) continue;
      const double e = t + ob.dur;
      Child c;
      c.obj = j;
      c.start = t;
      c.key1 = minmax_ ? std::max(maxc, e) : sumc - completion(v) + e;
      c.key2 = e;
      c.order = order++;
      kids.push_back(c);
    }
  }
  for (int s : pending_) {
    gen_joint(s, depth, canonical, sumc, maxc);
    if (!error_.empty()) return false;
  }
  return true;
}

// Joint moves for the pending block of Sync node s: every init set, every
// vehicle/option per atom, and (when one vehicle flies several atoms of the
// set, possible only with zero durations and zero travel between them)
// every order of those atoms; the common start is the latest of the
// individual earliest starts.
void Engine::gen_joint(int s, int depth, bool canonical, double sumc, double maxc) {
  auto& kids = buf_[depth];
  auto& pool = pool_[depth];
  std::vector<std::vector<int>> sets;
  init_sets(nodes_[s].kids[active_[s]], sets);
  const double floor = canonical ? last_start_ - tol(last_start_) : -kInf;
  std::size_t made = 0;
  std::vector<int> pick, combo, perm_vehicles;
  for (const auto& set : sets) {
    const std::size_t k = set.size();
    pick.assign(k, 0);
    for (;;) {
      combo.clear();
      for (std::size_t i = 0; i < k; ++i) combo.push_back(atom_objs_[set[i]][pick[i]]);
      // Group by vehicle (stable: by vehicle, then objective id).
      std::sort(combo.begin(), combo.end(), [&](int x, int y) {
        return objs_[x].vehicle != objs_[y].vehicle ? objs_[x].vehicle < objs_[y].vehicle : x < y;
      });
      // Enumerate the orders within each vehicle group (odometer of
      // permutations, usually all groups have one objective).
      std::vector<std::pair<std::size_t, std::size_t>> groups;
      for (std::size_t i = 0; i < combo.size();) {
        std::size_t e = i;
        while (e < combo.size() && objs_[combo[e]].vehicle == objs_[combo[i]].vehicle) ++e;
        groups.push_back({i, e});
        i = e;
      }
      for (;;) {
        // Evaluate this order (counted: most combinations of a large block
        // put two objectives on one vehicle and are never made).
        if (++made > kMaxJointMoves) {
          error_ = fmt::format("the synchronized start after `S` at {}:{} has more than {} joint choices",
                               nodes_[s].term ? nodes_[s].term->loc.line : 1,
                               nodes_[s].term ? nodes_[s].term->loc.column : 1, kMaxJointMoves);
          return;
        }
        double T = -kInf;
        bool ok = true;
        double maxend = -kInf, newsum = sumc, newmax = maxc;
        for (const auto& [gb, ge] : groups) {
          const int v = objs_[combo[gb]].vehicle;
          T = std::max(T, vready_[v] + travel(v, vloc_[v], combo[gb]));
          for (std::size_t i = gb; i + 1 < ge && ok; ++i) {
            // Same vehicle, same instant: only with no time in between.
            if (objs_[combo[i]].dur + travel(v, objs_[combo[i]].local, combo[i + 1]) > 0) ok = false;
          }
          if (!ok && dead_end_.empty()) {
            // Keep the conflicting partial plan: its timing explains why.
            dead_assign_.sequences.assign(V_, {});
            for (int u = 0; u < V_; ++u)
              for (int q = 0; q < seqlen_[u]; ++q)
                dead_assign_.sequences[u].push_back({objs_[seq_[u][q]].atom, objs_[seq_[u][q]].option});
            for (int j : combo) dead_assign_.sequences[objs_[j].vehicle].push_back({objs_[j].atom, objs_[j].option});
            dead_end_ = fmt::format(
                "no timing exists: {} (atom {}) and {} (atom {}) must start at the same instant (`S` at {}:{}) but "
                "are both flown by {}",
                p_.atoms[objs_[combo[gb]].atom].text, objs_[combo[gb]].atom, p_.atoms[objs_[combo[gb + 1]].atom].text,
                objs_[combo[gb + 1]].atom, nodes_[s].term ? nodes_[s].term->loc.line : 1,
                nodes_[s].term ? nodes_[s].term->loc.column : 1, m_.vehicle(v).id);
          }
          if (!ok) break;
        }
        if (ok) {
          for (int j : combo) T = std::max(T, atom_bound(objs_[j].atom));
          for (const auto& [gb, ge] : groups) {
            const int v = objs_[combo[gb]].vehicle;
            double e = T;
            for (std::size_t i = gb; i < ge; ++i) e += objs_[combo[i]].dur;
            maxend = std::max(maxend, e);
            newsum += e - completion(v);
            newmax = std::max(newmax, e);
          }
          if (T >= floor) {
            Child c;
            c.sync = s;
            c.first = static_cast<int>(pool.size());
            c.count = static_cast<int>(combo.size());
            pool.insert(pool.end(), combo.begin(), combo.end());
            c.start = T;
            c.key1 = minmax_ ? newmax : newsum;
            c.key2 = maxend;
            c.order = static_cast<int>(kids.size());
            kids.push_back(c);
          }
        }
        // Next order: advance the first group that has one.
        bool more = false;
        for (const auto& [gb, ge] : groups) {
          if (ge - gb < 2) continue;
          auto b = combo.begin() + static_cast<std::ptrdiff_t>(gb), e = combo.begin() + static_cast<std::ptrdiff_t>(ge);
          if (std::next_permutation(b, e)) {
            more = true;
            break;
          }
        }
        if (!more) break;
      }
      // Next combination of vehicle/option choices.
      std::size_t i = 0;
      for (; i < k; ++i) {
        if (++pick[i] < static_cast<int>(atom_objs_[set[i]].size())) break;
        pick[i] = 0;
      }
      if (i == k) break;
    }
  }
}

void Engine::apply(const Child& c, int depth) {
  apply_move(c, pool_[depth].data() + c.first);
  pending_lb_ = c.lb;
}

void Engine::apply_move(const Child& c, const int* joint) {
  floor_reset_ = false;
  if (c.obj >= 0) {
    place(c.obj, c.start);
  } else {
    set_i(jdone_[c.sync], 1);
    for (int i = 0; i < c.count; ++i) place(joint[i], c.start);
  }
  // After a move that completes a part of a `.` (assignment semantics) the
  // next move may start earlier (docs/algorithms.md, "Canonical traces").
  set_d(last_start_, floor_reset_ ? -kInf : c.start);
}

// ---------------------------------------------------------------- bounds

double Engine::w_atom(int a) const {
  double best = kInf;
  for (int j : atom_objs_[a]) {
    const Obj& ob = objs_[j];
    const int v = ob.vehicle;
    double in = travel(v, vloc_[v], j);
    if (!static_in_.empty()) {
      in = std::min(in, static_in_[j]);
    } else if (!pred_off_.empty()) {
      for (std::size_t q = pred_off_[j]; q < pred_off_[j + 1]; ++q) {
        if (preds_[q].first >= in) break;
        if (!dead_[objs_[veh_objs_[v][preds_[q].second]].atom]) {
          in = preds_[q].first;
          break;
        }
      }
    } else {
      const auto& vo = veh_objs_[v];
      for (std::size_t q = 0; q < vo.size(); ++q) {
        const int b = objs_[vo[q]].atom;
        if (b != a && !dead_[b]) in = std::min(in, travel(v, static_cast<int>(q), j));
      }
    }
    best = std::min(best, ob.dur + in);
  }
  return best;
}

// Remaining work: each unplaced atom's cheapest duration plus its cheapest
// incoming travel; an undecided `+` takes its cheapest branch. Collects the
// MST units on the way.
double Engine::work(int n) {
  if (done_[n]) return 0.0;
  const Node& N = nodes_[n];
  switch (N.op) {
    case Op::Atom:
      if (placed_[N.atom]) return 0.0;
      units_.push_back(unit_of_atom_[N.atom]);
      live_mask_ |= vmask_[N.atom];
      units_w_.push_back(w_atom(N.atom));
      return units_w_.back();
    case Op::Alt: {
      if (chosen_[n] >= 0) return work(N.kids[chosen_[n]]);
      if (N.atom_alt) {
        double b = kInf;
        for (int k : N.kids) {
          b = std::min(b, w_atom(nodes_[k].atom));
          live_mask_ |= vmask_[nodes_[k].atom];
        }
        if (unit_of_node_[n] >= 0) {
          units_.push_back(unit_of_node_[n]);
          units_w_.push_back(b);
        }
        return b;
      }
      composite_alt_ = true;
      // Levels found inside a branch hold only if it is chosen: keep the
      // least over the branches of each branch's highest level. Its units
      // are optional: the MST and the flow cover the others only.
      double b = kInf, lowest = kInf;
      for (int k : N.kids) {
        const std::size_t parts = part_work_.size(), levels = part_level_.size(), mark = units_.size();
        b = std::min(b, work(k));
        opt_units_.insert(opt_units_.end(), units_.begin() + static_cast<std::ptrdiff_t>(mark), units_.end());
        opt_units_w_.insert(opt_units_w_.end(), units_w_.begin() + static_cast<std::ptrdiff_t>(mark), units_w_.end());
        units_.resize(mark);
        units_w_.resize(mark);
        double high = -kInf;
        for (std::size_t i = parts; i < part_work_.size(); ++i)
          high = std::max(high, water_level(part_work_[i].first, false, part_work_[i].second));
        for (std::size_t i = levels; i < part_level_.size(); ++i) high = std::max(high, part_level_[i]);
        part_work_.resize(parts);
        part_level_.resize(levels);
        lowest = std::min(lowest, high);
      }
      if (lowest > -kInf && lowest < kInf) part_level_.push_back(lowest);
      return b;
    }
    default: {
      // Minmax: the work of each prefix of a `.` or `S` can only go to the
      // vehicles allowed on that prefix (a water level per gap, bound()).
      const bool gaps = minmax_ && V_ <= 64 && (N.op == Op::Seq || N.op == Op::Sync);
      double s = 0;
      std::uint64_t m = 0;
      for (int k : N.kids) {
        const std::uint64_t outer = live_mask_;
        if (gaps) live_mask_ = 0;
        s += work(k);
        if (!gaps) continue;
        m |= live_mask_;
        live_mask_ |= outer;
        if (s > 0) part_work_.emplace_back(s, m);
      }
      return s;
    }
  }
}

// Durations plus a minimum spanning tree over the remaining units and a root
// joined to each unit by its cheapest first leg from a vehicle's current
// place: the vehicles' remaining paths form such a spanning tree.
double Engine::mst() {
  const std::size_t L = units_.size();
  const std::size_t U = unit_members_.size();
  double total = 0;
  for (std::size_t i = 0; i < L; ++i) {
    const int u = units_[i];
    total += unit_dur_[u];
    double r = kInf;
    for (int a : unit_members_[u])
      for (int j : atom_objs_[a]) r = std::min(r, travel(objs_[j].vehicle, vloc_[objs_[j].vehicle], j));
    mst_dist_[i] = r;
    mst_in_[i] = 0;
  }
  for (std::size_t step = 0; step < L; ++step) {
    std::size_t bi = L;
    double bd = kInf;
    for (std::size_t i = 0; i < L; ++i)
      if (!mst_in_[i] && (bi == L || mst_dist_[i] < bd)) {
        bd = mst_dist_[i];
        bi = i;
      }
    if (bi == L || !std::isfinite(bd)) return total + (bi == L ? 0.0 : 0.0);
    mst_in_[bi] = 1;
    total += bd;
    const std::size_t row = static_cast<std::size_t>(units_[bi]) * U;
    for (std::size_t i = 0; i < L; ++i)
      if (!mst_in_[i]) mst_dist_[i] = std::min(mst_dist_[i], unit_w_[row + units_[i]]);
  }
  return total;
}

// Earliest possible end of everything left under n, none of it starting
// before tin: the critical path through serial nodes, the vehicles' ready
// times and travel for single atoms.
double Engine::ef(int n, double tin) const {
  if (done_[n]) return -kInf;
  const Node& N = nodes_[n];
  switch (N.op) {
    case Op::Atom: {
      if (placed_[N.atom]) return -kInf;
      double best = kInf;
      for (int j : atom_objs_[N.atom]) {
        const Obj& ob = objs_[j];
        best = std::min(best, std::max(tin, vready_[ob.vehicle] + reach(ob.vehicle, vloc_[ob.vehicle], j)) + ob.dur);
      }
      return best;
    }
    case Op::Alt: {
      if (chosen_[n] >= 0) return ef(N.kids[chosen_[n]], tin);
      double b = kInf;
      for (int k : N.kids) b = std::min(b, ef(k, tin));
      return b;
    }
    default: {
      if (!N.waits) {
        double e = -kInf;
        for (int k : N.kids) e = std::max(e, ef(k, tin));
        return e;
      }
      const int k0 = active_[n];
      double t = tin;
      if (k0 >= 1) t = std::max(t, prev_end_[n] + (N.op == Op::Sync ? N.delays[k0 - 1] : 0.0));
      double e = std::max(ef(N.kids[k0], t), cur_end_[n]);
      for (std::size_t i = static_cast<std::size_t>(k0) + 1; i < N.kids.size(); ++i) {
        t = e + (N.op == Op::Sync ? N.delays[i - 1] : 0.0);
        e = ef(N.kids[i], t);
      }
      return e;
    }
  }
}

double Engine::bound() {
  units_.clear();
  units_w_.clear();
  opt_units_.clear();
  opt_units_w_.clear();
  part_work_.clear();
  part_level_.clear();
  composite_alt_ = false;
  live_mask_ = 0;
  const double W_in = work(root_);
  double W = W_in;
  // Over the units that must be flown, the vehicles' paths cut short past
  // optional ones: no longer only where travel is metric.
  if (mst_ok_ && (metric_ || opt_units_.empty())) W = std::max(W, mst());
  double sumc = 0, maxc = 0;
  for (int v = 0; v < V_; ++v) {
    sumc += completion(v);
    maxc = std::max(maxc, completion(v));
  }
  // A vehicle that has flown nothing adds its start time to its completion
  // when it flies; that is at least 0 unless a start state has ready < 0.
  if (!minmax_) return sumc + W + neg_ready_;
  // Water level: the vehicles together must absorb W after their ready times.
  // Only the vehicles allowed on some remaining objective absorb work.
  first_legs();
  double level = water_level(W, false, live_mask_);
  // A prefix whose vehicles are all of them is covered by W.
  for (const auto& [w, mask] : part_work_)
    if (mask != live_mask_) level = std::max(level, water_level(w, false, mask));
  for (double l : part_level_) level = std::max(level, l);
  // A vehicle that flies anything more first flies from its place to it:
  // W_in counts that unit at its cheapest, so the vehicle loses the excess
  // of its cheapest first leg (delta_) on top of its share of W_in.
  level = std::max(level, water_level(W_in, true, live_mask_));
  const double lb = std::max({maxc, level, ef(root_, release_)});
  // Below the incumbent, ask whether the remaining work fits at all.
  const double T = prune_ - tol(prune_);
  if (std::isfinite(T) && lb < T && flow_cut(T)) return T;
  return lb;
}

// delta_[v]: the least excess, over the remaining units v may fly, of
// flying the unit first (its duration plus v's direct leg from its place)
// over the unit's work in W_in; 0 when V > 64 or no unit is left.
void Engine::first_legs() {
  delta_.assign(V_, V_ > 64 ? 0.0 : kInf);
  if (V_ > 64) return;
  for (const auto* list : {&units_, &opt_units_}) {
    const auto& w = list == &units_ ? units_w_ : opt_units_w_;
    for (std::size_t u = 0; u < list->size(); ++u)
      for (int a : unit_members_[(*list)[u]]) {
        if (dead_[a]) continue;
        for (int j : atom_objs_[a]) {
          const Obj& ob = objs_[j];
          const int v = ob.vehicle;
          delta_[v] = std::min(delta_[v], std::max(0.0, ob.dur + travel(v, vloc_[v], j) - w[u]));
        }
      }
  }
  for (double& d : delta_)
    if (!std::isfinite(d)) d = 0.0;
}

// The least T with sum over the vehicles of `mask` (all when V > 64) of
// max(0, T - r_v (- delta_v)) >= W; -inf when W <= 0.
double Engine::water_level(double W, bool with_legs, std::uint64_t mask) {
  if (W <= 0) return -kInf;
  double r[64];
  std::vector<double> rv;
  double* rr = r;
  if (V_ > 64) {
    rv.resize(V_);
    rr = rv.data();
  }
  int n = 0;
  for (int v = 0; v < V_; ++v)
    if (V_ > 64 || ((mask >> v) & 1U)) rr[n++] = vready_[v] + (with_legs ? delta_[v] : 0.0);
  std::sort(rr, rr + n);
  double acc = 0;
  for (int i = 0; i < n; ++i) {
    acc += rr[i];
    const double T = (W + acc) / (i + 1);
    if (i + 1 == n || T <= rr[i + 1]) return T;
  }
  return -kInf;
}

// Minmax: can the remaining work be shared out so that every vehicle ends by
// T? Each remaining unit (an atom, or an undecided `+` of atoms) needs its
// work w (as in W_in) from one vehicle that could end it by T on its own
// (ready time, time to reach it, gap bounds); vehicle v has T - r_v to
// give, less the excess of its cheapest first leg among those units (see
// first_legs()). The fractional version is a flow from units to vehicles;
// when its maximum falls short of the total work, no completion ends by T
// (every real completion is an integral such flow). True = cut.
bool Engine::flow_cut(double T) {
  const std::size_t U = units_.size();
  if (U == 0 || U > 64 || V_ > 64) return false;
  const std::size_t NV = static_cast<std::size_t>(V_);
  flow_allowed_.assign(U * NV, 0);
  flow_.assign(U * NV, 0.0);
  // The first-leg excess over the units v could still end by T only.
  std::vector<double>& lose = flow_lose_;
  lose.assign(NV, kInf);
  double W = 0;
  for (std::size_t u = 0; u < U; ++u) {
    W += units_w_[u];
    bool any = false;
    for (int a : unit_members_[units_[u]]) {
      if (dead_[a]) continue;
      const double ab = atom_bound(a);
      for (int j : atom_objs_[a]) {
        const Obj& ob = objs_[j];
        const int v = ob.vehicle;
        const double e = std::max(vready_[v] + reach(v, vloc_[v], j), ab) + ob.dur;
        if (e <= T + tol(T)) {
          flow_allowed_[u * NV + static_cast<std::size_t>(v)] = 1;
          any = true;
          lose[static_cast<std::size_t>(v)] =
              std::min(lose[static_cast<std::size_t>(v)], std::max(0.0, ob.dur + travel(v, vloc_[v], j) - units_w_[u]));
        }
      }
    }
    if (!any) return true;
  }
  // A unit inside an undecided `+` need not be flown, but may come first.
  for (std::size_t u = 0; u < opt_units_.size(); ++u)
    for (int a : unit_members_[opt_units_[u]]) {
      if (dead_[a]) continue;
      const double ab = atom_bound(a);
      for (int j : atom_objs_[a]) {
        const Obj& ob = objs_[j];
        const std::size_t v = static_cast<std::size_t>(ob.vehicle);
        if (std::max(vready_[v] + reach(ob.vehicle, vloc_[v], j), ab) + ob.dur <= T + tol(T))
          lose[v] = std::min(lose[v], std::max(0.0, ob.dur + travel(ob.vehicle, vloc_[v], j) - opt_units_w_[u]));
      }
    }
  if (!(W > 0)) return false;
  const double eps = 1e-12 * std::max(1.0, W);
  std::vector<double>& in = flow_in_;    // by unit: work routed so far
  std::vector<double>& out = flow_out_;  // by vehicle: time used so far
  in.assign(U, 0.0);
  out.assign(NV, 0.0);
  // Augmenting paths (BFS): s -> unit -> vehicle (-> unit back along flow -> vehicle)* -> t.
  std::vector<int>& prev = flow_prev_;  // nodes: units 0..U-1, vehicles U..U+V-1
  std::vector<int> queue;
  double total = 0;
  for (int iter = 0; iter < 4 * static_cast<int>(U * NV) + 8; ++iter) {
    prev.assign(U + NV, -2);
    queue.clear();
    for (std::size_t u = 0; u < U; ++u)
      if (units_w_[u] - in[u] > eps) {
        prev[u] = -1;
        queue.push_back(static_cast<int>(u));
      }
    int sink_from = -1;
    for (std::size_t qi = 0; qi < queue.size() && sink_from < 0; ++qi) {
      const int x = queue[qi];
      if (x < static_cast<int>(U)) {
        for (std::size_t v = 0; v < NV; ++v) {
          const int y = static_cast<int>(U + v);
          if (!flow_allowed_[static_cast<std::size_t>(x) * NV + v] || prev[y] != -2) continue;
          prev[y] = x;
          if (T - vready_[v] - lose[v] - out[v] > eps) {
            sink_from = y;
            break;
          }
          queue.push_back(y);
        }
      } else {
        const std::size_t v = static_cast<std::size_t>(x) - U;
        for (std::size_t u = 0; u < U; ++u)
          if (prev[u] == -2 && flow_[u * NV + v] > eps) {
            prev[u] = x;
            queue.push_back(static_cast<int>(u));
          }
      }
    }
    if (sink_from < 0) break;
    // Bottleneck along the path.
    const std::size_t vt = static_cast<std::size_t>(sink_from) - U;
    double d = T - vready_[vt] - lose[vt] - out[vt];
    int y = sink_from;
    while (prev[y] != -1) {
      const int x = prev[y];
      if (x >= static_cast<int>(U))  // backward: vehicle x -> unit y undoes flow y -> x
        d = std::min(d, flow_[static_cast<std::size_t>(y) * NV + (static_cast<std::size_t>(x) - U)]);
      y = x;
    }
    d = std::min(d, units_w_[static_cast<std::size_t>(y)] - in[static_cast<std::size_t>(y)]);
    in[static_cast<std::size_t>(y)] += d;
    out[vt] += d;
    y = sink_from;
    while (prev[y] != -1) {
      const int x = prev[y];
      if (x < static_cast<int>(U))
        flow_[static_cast<std::size_t>(x) * NV + (static_cast<std::size_t>(y) - U)] += d;
      else
        flow_[static_cast<std::size_t>(y) * NV + (static_cast<std::size_t>(x) - U)] -= d;
      y = x;
    }
    total += d;
    if (total >= W - eps) return false;
  }
  return total < W - 1e-6 * std::max(1.0, W);
}

// ---------------------------------------------------------------- driver

double Engine::leaf_cost() const {
  double c = 0;
  for (int v = 0; v < V_; ++v) c = minmax_ ? std::max(c, completion(v)) : c + completion(v);
  return c;
}

void Engine::leaf() {
  double c = leaf_cost();
  if (have_ && !(c < best_)) return;
  if (p_.timed) {
    // Windows and `~`: the search's times ignore them (a relaxation, so c
    // is a lower bound); the leaf's assignment is timed exactly.
    schedule::Assignment a;
    a.sequences.resize(V_);
    for (int v = 0; v < V_; ++v)
      for (int i = 0; i < seqlen_[v]; ++i) a.sequences[v].push_back({objs_[seq_[v][i]].atom, objs_[seq_[v][i]].option});
    schedule::Timing t = schedule::earliest_timing(p_, a, timing_start_ ? &*timing_start_ : nullptr);
    if (t.truncated) {
      ++st_.truncated_leaves;
      trunc_lb_ = std::min(trunc_lb_, c);
    }
    if (!t.feasible) {
      ++st_.infeasible_leaves;
      if (dead_end_.empty()) dead_end_ = "no trace of the spec admits a timing; the first one tried: " + t.reason;
      return;
    }
    c = t.cost;
    if (have_ && !(c < best_)) return;
    have_ = true;
    best_ = c;
    prune_ = std::min(prune_, c);
    for (int v = 0; v < V_; ++v) best_seq_[v].assign(seq_[v].begin(), seq_[v].begin() + seqlen_[v]);
    for (int x : term_atoms_) best_start_[x] = t.start[x];
  } else {
    have_ = true;
    best_ = c;
    prune_ = std::min(prune_, c);
    for (int v = 0; v < V_; ++v) best_seq_[v].assign(seq_[v].begin(), seq_[v].begin() + seqlen_[v]);
    for (int a : term_atoms_) best_start_[a] = astart_[a];
  }
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  if (st_.incumbents == 0) st_.seconds_to_first = now;
  st_.seconds_to_best = now;
  ++st_.incumbents;
  if (stop_at_first_) {
    stopped_ = true;
    stop_status_ = Status::Feasible;
  }
}

// Termination: the node limit only once there is an incumbent (node limit 0
// = the first incumbent); time, interrupt and memory every 1024 nodes.
bool Engine::limits() {
  if (have_ && bnb_phase_) {
    if (auto lim = stop_.nodes_allowed(); lim && st_.nodes > *lim) {
      stopped_ = true;
      stop_status_ = Status::NodeLimit;
      return true;
    }
  }
  if ((st_.nodes & poll_mask_) == 0) {
    std::size_t bytes = (itrail_.capacity() * sizeof(itrail_[0])) + (dtrail_.capacity() * sizeof(dtrail_[0])) +
                        (memo_ ? memo_->bytes() : 0);
    if (stop_.should_stop(std::numeric_limits<long long>::min(), bytes)) {
      stopped_ = true;
      stop_status_ = stop_.reason();
      return true;
    }
  }
  return false;
}

bool Engine::dominated() {
  if (!memo_) return false;
  std::fill(key_.begin(), key_.end(), 0);
  for (std::size_t i = 0; i < term_atoms_.size(); ++i)
    if (placed_[term_atoms_[i]]) key_[0] |= std::uint64_t{1} << i;
  for (int v = 0; v < V_; ++v) {
    const std::uint64_t last = vcount_[v] > 0 ? static_cast<std::uint64_t>(vloc_[v] + 1) : 0;
    key_[1 + v / 4] |= last << (16 * (v % 4));
  }
  std::size_t f = 0;
  for (int v = 0; v < V_; ++v) frontier_[f++] = vready_[v];
  for (int n : serial_nodes_) {
    const bool live = !done_[n] && (active_[n] >= 1 || cur_end_[n] > -kInf);
    frontier_[f++] = live && active_[n] >= 1 ? prev_end_[n] : -kInf;
    frontier_[f++] = live ? cur_end_[n] : -kInf;
  }
  frontier_[f++] = last_start_;
  frontier_[f++] = prefix_sum_;
  if (memo_->check_insert(key_.data(), frontier_.data())) return true;
  if (memo_->wants_growth() && memo_->can_grow() &&
      !stop_.should_stop(std::numeric_limits<long long>::min(), memo_->bytes() * 3))
    memo_->grow();
  return false;
}

// Visits the node at `depth` (the current state): counts it, checks the
// limits, evaluates a leaf, cuts by bound or dominance, or generates its
// sorted children into buf_[depth]. Returns -1 to stop, 0 when there is
// nothing to expand, 1 when it has children.
int Engine::enter(int depth) {
  ++st_.nodes;
  st_.max_depth = std::max(st_.max_depth, depth);
  if (limits()) {
    // This node is open: its bound covers its whole subtree (a leaf that was
    // not evaluated: its cost, which the search's times bound from below).
    if (stop_status_ != Status::Error) stop_lb_ = std::min(stop_lb_, done_[root_] ? leaf_cost() : bound());
    return -1;
  }
  if (done_[root_]) {
    leaf();
    return stopped_ ? -1 : 0;
  }
  const double known = pending_lb_;
  pending_lb_ = kNaN;
  const double lb = std::isnan(known) ? bound() : known;
  if (lb >= prune_ - tol(prune_)) {
    ++st_.pruned;
    return 0;
  }
  if (dominated()) {
    ++st_.pruned;
    ++st_.dominated;
    return 0;
  }
  lbs_[depth] = lb;
  if (!generate(depth, true)) {
    stopped_ = true;
    stop_status_ = Status::Error;
    return -1;
  }
  order_children(depth);
  return buf_[depth].empty() ? 0 : 1;
}

// When it is cheap (few children times the cost of one bound), each child's
// own bound is computed and the children are explored by that bound plus
// their resulting cost; enter() then reuses the bound. Otherwise by
// resulting cost.
void Engine::order_children(int depth) {
  auto& kids = buf_[depth];
  if (kids.size() > 1 && static_cast<double>(kids.size()) * node_cost_ <= 2e6) {
    for (Child& c : kids) {
      // Its resulting cost is a lower bound already; past the incumbent the
      // child is cut on entry whatever its bound.
      if (c.key1 >= prune_ - tol(prune_)) {
        c.lb = c.key1;
        c.rank = kInf;
        continue;
      }
      const Mark mk = mark();
      apply(c, depth);
      c.lb = done_[root_] ? leaf_cost() : bound();
      // The bound alone prefers children that postpone work; adding the
      // resulting cost found optima earlier on the layered missions
      // (docs/results.md).
      c.rank = c.lb + c.key1;
      undo(mk);
    }
    pending_lb_ = kNaN;
  }
  std::sort(kids.begin(), kids.end(), child_less);
}

bool Engine::regenerate(int depth) {
  if (!generate(depth, true)) {
    stopped_ = true;
    stop_status_ = Status::Error;
    return false;
  }
  order_children(depth);
  return true;
}

// Depth-first branch and bound with an explicit stack (the depth is the
// number of moves, which a large spec makes deep). Returns false if stopped.
bool Engine::search() {
  const std::size_t D = buf_.size();
  std::vector<std::size_t> next(D, 0);
  std::vector<Mark> marks(D, Mark{0, 0});
  // Levels with very many children give up their buffer while the search is
  // below them and regenerate it (the same sorted list: same state) on the
  // way back, so the stored children stay bounded on huge instances.
  std::vector<char> freed(D, 0);
  int r = enter(0);
  if (r <= 0) return r == 0;
  int depth = 0;
  while (depth >= 0) {
    if (freed[depth]) {
      freed[depth] = 0;
      if (!regenerate(depth)) return false;
    }
    auto& kids = buf_[depth];
    if (next[depth] >= kids.size()) {
      if (depth == 0) break;
      --depth;
      undo(marks[depth]);
      continue;
    }
    const std::size_t i = next[depth]++;
    marks[depth] = mark();
    apply(kids[i], depth);
    r = enter(depth + 1);
    if (r == 1) {
      if (kids.size() > kWideLevel) {
        std::vector<Child>().swap(buf_[depth]);
        std::vector<int>().swap(pool_[depth]);
        freed[depth] = 1;
      }
      ++depth;
      next[depth] = 0;
      continue;
    }
    if (r == 0) {
      undo(marks[depth]);
      continue;
    }
    // Stopped: the deepest node accounted for itself; every node on the
    // stack still has its unexplored children open.
    // Each child's own bound is tighter than its parent's, but on a wide,
    // deep stack computing them all would take long after the limit; past a
    // budget a node's bound covers its remaining children.
    long long budget = std::max<long long>(64, poll_mask_ + 1);
    for (int d = depth; d >= 0; --d) {
      undo(marks[d]);
      if (stop_status_ == Status::Error) continue;
      if (stop_at_first_) {
        // Greedy mode does not bound the open siblings: only the root's
        // bound covers them (issue 10).
        stop_lb_ = std::min(stop_lb_, lbs_[0]);
        continue;
      }
      const std::size_t left = freed[d] ? kWideLevel + 1 : buf_[d].size() - std::min(buf_[d].size(), next[d]);
      if (left == 0) continue;
      if (static_cast<long long>(left) > budget) {
        stop_lb_ = std::min(stop_lb_, lbs_[d]);
        continue;
      }
      budget -= static_cast<long long>(left);
      for (std::size_t q = next[d]; q < buf_[d].size(); ++q) {
        const Mark m2 = mark();
        apply(buf_[d][q], d);
        stop_lb_ = std::min(stop_lb_, done_[root_] ? leaf_cost() : bound());
        undo(m2);
      }
    }
    return false;
  }
  return true;
}

// The first incumbent: at each step the child with the cheapest resulting
// cost (ties: earliest end), no backtracking; a dead end leaves it to the
// branch and bound.
void Engine::greedy_descent() {
  const Mark root = mark();
  int depth = 0;
  while (true) {
    ++st_.nodes;
    if ((st_.nodes & poll_mask_) == 0 && stop_.should_stop(std::numeric_limits<long long>::min())) {
      stopped_ = true;
      stop_status_ = stop_.reason();
      break;
    }
    if (done_[root_]) {
      const bool saved = stop_at_first_;
      stop_at_first_ = false;
      leaf();
      stop_at_first_ = saved;
      break;
    }
    // No backtracking: one child buffer serves every step.
    if (!generate(0, false)) {
      stopped_ = true;
      stop_status_ = Status::Error;
      break;
    }
    const auto& kids = buf_[0];
    if (kids.empty()) break;
    const Child* best = &kids[0];
    for (const Child& c : kids)
      if (c.key1 < best->key1 || (c.key1 == best->key1 && c.key2 < best->key2)) best = &c;
    apply(*best, 0);
    ++depth;
    st_.max_depth = std::max(st_.max_depth, depth);
  }
  undo(root);
}

bool Engine::setup(std::string& err) {
  t0_ = std::chrono::steady_clock::now();
  if (!compile(err)) return false;
  const std::size_t N = nodes_.size();
  placed_.assign(A_, 0);
  dead_.assign(A_, 0);
  aobj_.assign(A_, -1);
  astart_.assign(A_, kNaN);
  done_.assign(N, 0);
  donecnt_.assign(N, 0);
  active_.assign(N, 0);
  chosen_.assign(N, -1);
  jdone_.assign(N, 0);
  prev_end_.assign(N, -kInf);
  cur_end_.assign(N, -kInf);
  vloc_.assign(V_, -1);
  vcount_.assign(V_, 0);
  seqlen_.assign(V_, 0);
  vready_ = start_ready_;
  seq_.assign(V_, std::vector<int>(term_atoms_.size() + 1, -1));
  best_seq_.assign(V_, {});
  best_start_.assign(A_, kNaN);
  if (p_.timed && (!o_.starts.empty() || o_.release || o_.synchronized_start || o_.window_origin)) {
    schedule::TimingStart ts;
    ts.position = start_pos_;
    ts.ready = start_ready_;
    for (int v = 0; v < V_; ++v) ts.has_flown.push_back(has_flown_[v] != 0);
    ts.release = o_.release;
    ts.synchronized_start = o_.synchronized_start;
    ts.window_origin = o_.window_origin;
    timing_start_ = std::move(ts);
  }
  if (o_.synchronized_start) {
    done_[1] = 1;
    active_[0] = 1;
    prev_end_[0] = release_;
  }
  const std::size_t depth_max = term_atoms_.size() + 2;
  buf_.resize(depth_max);
  pool_.resize(depth_max);
  lbs_.assign(depth_max, kInf);
  itrail_.reserve(4096);
  dtrail_.reserve(4096);
  // Poll the termination about every few million operations: every 1024
  // nodes on small instances, every node on huge ones (a node costs about
  // one bound evaluation).
  std::size_t widest = 0;
  for (const auto& vo : veh_objs_) widest = std::max(widest, vo.size());
  const double per_obj = !pred_off_.empty() ? 8.0 : !static_in_.empty() ? 2.0 : static_cast<double>(widest);
  const double units = mst_ok_ ? static_cast<double>(unit_members_.size()) : 0.0;
  const double node_cost = static_cast<double>(objs_.size()) * per_obj + units * units + static_cast<double>(N);
  node_cost_ = node_cost;
  long long interval = 1024;
  while (interval > 1 && static_cast<double>(interval) * node_cost > 4e6) interval /= 2;
  poll_mask_ = interval - 1;

  return true;
}

double Engine::root_bound_only() {
  std::string err;
  if (!setup(err)) return 0.0;
  return bound();
}

std::optional<std::vector<std::vector<int>>> Engine::offered(const std::vector<std::vector<int>>& prefix) {
  std::string err;
  if (!setup(err)) return std::nullopt;
  auto sets_of = [&](int depth) {
    std::vector<std::pair<std::vector<int>, int>> out;
    const auto& kids = buf_[depth];
    for (std::size_t i = 0; i < kids.size(); ++i) {
      std::vector<int> s;
      if (kids[i].obj >= 0) {
        s.push_back(objs_[kids[i].obj].atom);
      } else {
        for (int q = 0; q < kids[i].count; ++q) s.push_back(objs_[pool_[depth][kids[i].first + q]].atom);
      }
      std::sort(s.begin(), s.end());
      out.push_back({s, static_cast<int>(i)});
    }
    return out;
  };
  int depth = 0;
  for (const auto& mv : prefix) {
    if (!generate(depth, false)) return std::nullopt;
    std::vector<int> want = mv;
    std::sort(want.begin(), want.end());
    int found = -1;
    for (const auto& [s, i] : sets_of(depth))
      if (s == want && found < 0) found = i;
    if (found < 0) return std::nullopt;
    apply(buf_[depth][found], depth);
    ++depth;
  }
  if (!generate(depth, false)) return std::nullopt;
  std::vector<std::vector<int>> out;
  for (auto& [s, i] : sets_of(depth)) out.push_back(s);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Why no plan exists: the timing module's explanation of the first
// conflicting partial plan when it finds one (so the wording matches
// `verify` and enumerate), else the search's own.
std::string Engine::infeasible_reason() {
  if (!dead_end_.empty() && !o_.synchronized_start && o_.starts.empty()) {
    schedule::Timing t = schedule::earliest_timing(p_, dead_assign_);
    if (!t.feasible && !t.reason.empty()) return t.reason;
  }
  return dead_end_.empty() ? "no trace of the spec admits a schedule" : dead_end_;
}

SearchResult Engine::run() {
  SearchResult res;
  std::string err;
  if (!setup(err)) {
    // Stopped while setting up: nothing searched, nothing claimed.
    res.status = stopped_ ? stop_status_ : Status::Error;
    res.message = stopped_ ? "the search stopped while it set up its tables, before it found a plan" : err;
    return res;
  }
  const bool ub_given = o_.upper_bound.has_value() && std::isfinite(*o_.upper_bound);
  if (ub_given) prune_ = *o_.upper_bound;
  const double root_lb = bound();
  st_.root_bound = root_lb;

  // Dominance pays off (and keys stay exact) on small instances only.
  // Not with windows or `~`: exact leaf timing can move earlier objectives
  // (deadlines pull them), so partial schedules no longer compare.
  if (o_.dominance && !p_.timed && !o_.first_incumbent_only && term_atoms_.size() <= 64 && V_ <= 64) {
    key_words_ = 1 + (V_ + 3) / 4;
    key_.assign(key_words_, 0);
    frontier_.assign(V_ + 2 * serial_nodes_.size() + 2, 0.0);
    memo_.emplace(key_words_, static_cast<int>(frontier_.size()), o_.dominance_bytes);
  }

  greedy_descent();
  // A dive stopped by the clock or an interrupt leaves the whole tree open:
  // only the root bound is proven (with an upper bound given, prune_ alone
  // would claim that nothing below it exists).
  if (stopped_ && stop_status_ != Status::Feasible) stop_lb_ = std::min(stop_lb_, root_lb);
  if (!stopped_ && !(o_.first_incumbent_only && have_)) {
    bnb_phase_ = true;
    stop_at_first_ = o_.first_incumbent_only;
    // Node limit 0 and an incumbent already: nothing to search.
    auto lim = stop_.nodes_allowed();
    if (have_ && lim && st_.nodes > *lim && root_lb < prune_ - tol(prune_)) {
      stopped_ = true;
      stop_status_ = Status::NodeLimit;
      stop_lb_ = root_lb;
    } else {
      --st_.nodes;  // the root was counted by the dive
      search();
    }
  }
  st_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  res.stats = st_;

  if (!error_.empty() || (stopped_ && stop_status_ == Status::Error)) {
    res.status = Status::Error;
    res.message = error_;
    return res;
  }
  if (have_) {
    schedule::Assignment a;
    a.sequences.resize(V_);
    schedule::Timing t;
    t.feasible = true;
    t.start.assign(A_, kNaN);
    t.arrive.assign(A_, kNaN);
    t.completion.assign(V_, 0.0);
    for (int v = 0; v < V_; ++v) {
      double ready = start_ready_[v];
      mission::Point pos = start_pos_[v];
      for (int j : best_seq_[v]) {
        const Obj& ob = objs_[j];
        a.sequences[v].push_back({ob.atom, ob.option});
        t.start[ob.atom] = best_start_[ob.atom];
        t.arrive[ob.atom] = ready + m_.travel_time(v, pos, ob.entry);
        ready = best_start_[ob.atom] + ob.dur;
        pos = ob.exit;
      }
      t.completion[v] = best_seq_[v].empty() && !has_flown_[v] ? 0.0 : ready;
    }
    t.cost = schedule::cost_of(p_.cost, t.completion);
    res.best = std::move(a);
    res.timing = std::move(t);
  }
  if (stopped_ && stop_status_ != Status::Feasible) {
    res.status = stop_status_;
    res.lower_bound = std::min({have_ ? best_ : kInf, stop_lb_, prune_, trunc_lb_});
    if (!std::isfinite(res.lower_bound)) res.lower_bound = root_lb;
    res.lower_bound = std::max(res.lower_bound, std::min(root_lb, have_ ? best_ : kInf));
    if (!have_) res.message = "the search stopped before it found a plan";
    return res;
  }
  // (With an upper bound given, "nothing below it" is what Infeasible says.)
  if (!have_ && std::isfinite(trunc_lb_) && (!std::isfinite(prune_) || trunc_lb_ < prune_ - tol(prune_))) {
    res.status = Status::Unknown;
    res.lower_bound = trunc_lb_;
    res.message = fmt::format("no plan found, but {} leaves were timed only up to the timing's budget, so "
                              "infeasibility is not proven",
                              st_.truncated_leaves);
    return res;
  }
  if (o_.first_incumbent_only) {
    if (!have_) {
      res.status = Status::Infeasible;
      res.message = infeasible_reason();
      return res;
    }
    res.status = Status::Feasible;
    res.lower_bound = std::min(root_lb, best_);
    return res;
  }
  if (!have_) {
    res.status = Status::Infeasible;
    res.message = infeasible_reason();
    return res;
  }
  if (trunc_lb_ < std::min(best_, prune_) - tol(best_)) {
    // A leaf below the plan found was not timed to the end.
    res.status = Status::Feasible;
    res.lower_bound = trunc_lb_;
    res.message = fmt::format("{} leaves were timed only up to the timing's budget: the optimum is not proven",
                              st_.truncated_leaves);
    return res;
  }
  if (ub_given && best_ > *o_.upper_bound + tol(*o_.upper_bound)) {
    // Everything below the given bound was searched: the optimum is at least
    // that bound (or the plan found).
    res.status = Status::Feasible;
    res.lower_bound = std::min(best_, *o_.upper_bound);
    return res;
  }
  res.status = Status::Optimal;
  res.lower_bound = best_;
  return res;
}

}  // namespace

SearchResult tree_search(const Problem& p, const SearchOptions& o, const schedule::Termination& stop) {
  if (p.mission == nullptr) {
    SearchResult r;
    r.status = Status::Error;
    r.message = "the problem has no mission";
    return r;
  }
  Engine e(p, o, stop);
  return e.run();
}

namespace testing {
std::optional<std::vector<std::vector<int>>> offered_moves(const Problem& p,
                                                           const std::vector<std::vector<int>>& prefix) {
  if (p.mission == nullptr) return std::nullopt;
  schedule::Termination none;
  Engine e(p, SearchOptions{}, none);
  return e.offered(prefix);
}
}  // namespace testing

double root_lower_bound(const Problem& p, const SearchOptions& o, const schedule::Termination& stop) {
  if (p.mission == nullptr) return 0.0;
  SearchOptions ro = o;
  ro.first_incumbent_only = false;  // with the MST and predecessor tables
  Engine e(p, ro, stop);
  return e.root_bound_only();
}

}  // namespace spaplan::bnb
