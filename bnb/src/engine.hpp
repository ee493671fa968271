// The tree search over partial traces. docs/algorithms.md ("Tree search
// (bnb)") states the arguments this code relies on: why canonical
// (start-sorted) traces are enough, why each bound is a lower bound, and why
// the dominance table is sound together with the canonical rule.
//
// Layout: the term is compiled into flat nodes with per-atom ancestor lists;
// the search state lives in flat arrays changed only through set_i/set_d,
// which log the old value on a trail, so backtracking is an undo to a mark
// and memory grows with depth, not with the number of nodes.
//
// The engine's parts, one file each: engine_setup.cpp (the term compiled
// into nodes, objectives and travel tables), engine_moves.cpp (the state
// and the moves of a node), engine_bounds.cpp (the lower bounds),
// engine_joint.cpp (joint starts after `S`, a wide one branched one pick
// per level), engine_search.cpp (the depth-first driver, leaves, dominance,
// limits).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dominance.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/schedule/structure.hpp"

namespace spaplan::bnb::detail {

using schedule::Problem;
using schedule::Status;
using spec::Op;
using spec::Term;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Same-instant orders of one joint start's objectives on one vehicle (only
// with zero durations and zero travel between them) tried per choice of
// objectives; past it the rest are cut and nothing is claimed (add_joint()).
constexpr std::size_t kMaxOrders = 100'000;
// Precomputed travel tables and predecessor lists up to this many entries.
constexpr std::size_t kMaxTable = std::size_t{16} << 20;
constexpr std::size_t kMaxPredTable = std::size_t{8} << 20;
constexpr std::size_t kMaxUnits = 1024;
// A search level with more children than this frees them while below it.
constexpr std::size_t kWideLevel = 4096;

inline double tol(double x) { return 1e-9 * std::max(1.0, std::abs(x)); }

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
  // init() of this node per the term-structure module's rule.
  schedule::structure::InitFrom init_from() const {
    return schedule::structure::init_from(start_after ? Op::StartAfter : op);
  }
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

// A move: single (obj >= 0, sync < 0), a whole joint start (obj < 0, its
// objectives in the depth's pool), or one pick of a joint start branched
// lazily (obj >= 0 and sync >= 0: obj is held for the block's common start).
struct Child {
  int obj = -1;     // single move or pick; -1 for a joint move
  int sync = -1;    // joint move or pick: the Sync node whose block starts
  int first = 0;    // joint move: objectives in the depth's pool
  int count = 0;
  double start = 0;
  double rank = 0;        // own bound + resulting cost when the children are ranked so, else 0
  double lb = kNaN;       // that bound, handed to enter() (NaN: not computed)
  double key1 = 0, key2 = 0;
  int order = 0;
  // Its step is fixed out (SearchOptions::fixed_arc): entered for the
  // dominance table only, as the search without the fixing would, so that
  // the later nodes it dominates are still cut (nodes deeper in its subtree
  // are not inserted, so those they would dominate are not).
  bool fixed = false;
};

// Lowest rank first (own bound plus resulting cost, when computed), then
// cheapest resulting cost, then earliest end, then generation order (a total order: the search is
// deterministic).
inline bool child_less(const Child& x, const Child& y) {
  if (x.rank != y.rank) return x.rank < y.rank;
  if (x.key1 != y.key1) return x.key1 < y.key1;
  if (x.key2 != y.key2) return x.key2 < y.key2;
  return x.order < y.order;
}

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
  void fixed_arc_table();  // arc_fixed_ from SearchOptions::fixed_arc
  void predecessor_lists();
  void mst_units();
  void mst_weights();
  // The bound's tables (predecessor lists, MST weights), which the greedy
  // dive does not use: run() builds them after the dive, so that a limit
  // that lets the dive finish still gets its plan. False when stopped.
  bool bound_tables();
  void set_poll_interval();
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

  // Whether the step from v's objective `from_local` (-1: its start) to
  // to_obj is fixed out (SearchOptions::fixed_arc).
  bool arc_fixed(int v, int from_local, int to_obj) const {
    const auto& f = arc_fixed_[v];
    return !f.empty() && f[static_cast<std::size_t>(from_local + 1) * veh_objs_[v].size() + objs_[to_obj].local] != 0;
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
  double arrival(int j) const {
    const int v = objs_[j].vehicle;
    return vready_[v] + travel(v, vloc_[v], j);
  }
  void place(int j, double t);
  void choose_alts(int a);
  void collect(int n);
  void init_sets(int n, std::vector<std::vector<int>>& out) const;

  // ---------------------------------------------------- joint starts (S)
  // engine_joint.cpp; docs/algorithms.md ("Joint starts after S").
  double joint_count(int n) const;
  int next_slot(int n, int extra) const;
  void slot_atoms(int n, std::vector<int>& out) const;
  int joint_need(int n, int extra) const;
  double joint_reach(int n) const;
  double joint_start() const;
  void gen_slot(int s, int depth, double floor, double sumc, double maxc);
  void add_joint(int s, std::vector<int>& combo, int depth, double floor, double sumc, double maxc);
  void note_conflict(int s, const std::vector<int>& combo, int x, int y);
  void note_width(int s, int need, int nfree);
  void hold(int s, int j);
  void end_joint();
  double node_bound();

  // ----------------------------------------- synchronized chains (S)
  // engine_chain.cpp; docs/algorithms.md ("Synchronized chains").
  void chain_tables();
  double chain_span(int n) const;
  void chain_init(int n, std::vector<int>& out) const;
  void chain_anchored(int n, std::vector<char>& out) const;
  double chain_via(int k);
  double chain_reach(int k0, int next, bool through);
  double chain_bound();
  bool chain_augment(int i, int sources, double t);
  bool chain_augment_bits(int i, std::uint64_t& seen);
  double chain_bottleneck(int sinks, int sources, int need);

  // --------------------------------------------------------------- search
  bool generate(int depth, bool canonical);
  void gen_joint(int s, int depth, double floor, double sumc, double maxc);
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
  // fixed: the node was reached by a fixed-out step (Child::fixed).
  int enter(int depth, bool fixed = false);
  bool search();
  void greedy_descent();
  bool dominated();
  bool play(int& depth, const std::vector<int>& want);
  bool moves_here(int depth, std::vector<std::vector<int>>& out);
  std::vector<int> move_atoms(const Child& c, int depth) const;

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
  std::vector<std::vector<char>> arc_fixed_;  // by vehicle, indexed like table_: SearchOptions::fixed_arc (empty: none)
  bool shortcut_ = false;
  // Whether every leg is the metric travel between its ends (euclid,
  // visibility): false for Dubins legs, which break the triangle inequality.
  bool metric_ = true;
  std::vector<std::vector<double>> reach_;  // like table_, shortest paths through task options
  // The blocks of the root's `S` chain (empty: the bound does not apply):
  // the initial atoms every selection has, the least time from the block's
  // common start to its last end, the sum of those atoms' least durations,
  // and by vehicle and initial atom of the next block the least duration
  // plus leg from one of this block's objectives.
  struct ChainSeg {
    int node = -1;
    std::vector<int> init;
    std::vector<std::vector<int>> init_objs;  // by initial atom x vehicle: its objectives
    double span = 0;
    double sumd = 0, dmin = 0;
    std::vector<double> via;
  };
  std::vector<ChainSeg> chain_;
  std::vector<double> chain_start_;  // T_k - T_1 at least, summed from the steps between blocks (k >= 1)
  std::vector<double> chain_cost_, chain_vals_;  // scratch of the bottleneck matchings (and the cumulative sums)
  std::vector<int> chain_owner_;
  std::vector<char> chain_seen_;
  std::vector<std::uint64_t> chain_adj_;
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
  // A joint start in progress (picks held, not placed; engine_joint.cpp):
  // its Sync node (-1: none), the held objectives jpick_[jbase_, jcount_), and
  // by vehicle the picks held, those of positive duration, their least
  // arrival and their total duration; over the picks: the latest atom
  // bound, the latest arrival or atom bound, and per-vehicle sums for the
  // children's keys.
  int jsync_ = -1;
  int jbase_ = 0, jcount_ = 0;
  std::vector<int> jpick_, held_, jvn_, jvpos_;
  std::vector<double> jvt_, jvdur_;
  double jta_ = -kInf, jtmax_ = -kInf;
  int jveh_ = 0;
  // By block after an `S`: its number of joint choices (fixed: nothing in a
  // pending block is chosen); listed whole (gen_joint()) up to joint_eager,
  // joint_eager_dive in the greedy dive (diving_).
  std::vector<double> choices_;
  bool diving_ = false;
  double jsumdur_ = 0, jsumcomp_ = 0, jmaxdur_ = 0;
  double last_start_ = -kInf;
  bool floor_reset_ = false;  // set by place(): the move completed a part of a non-waiting `.`
  double pending_lb_ = kNaN;  // the bound of the child applied last, if known (enter() uses it)
  double plain_lb_ = 0;       // the last node_bound() without the chain bound (children's ranks)
  double node_cost_ = 0;      // rough operations per bound evaluation
  double prefix_sum_ = 0;
  std::vector<std::pair<int*, int>> itrail_;
  std::vector<std::pair<double*, double>> dtrail_;

  // Scratch.
  std::vector<int> enabled_, pending_, slot_cands_, combo_;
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
  bool failed_ = false;  // the search itself failed (error_ says why): no model status
  bool stop_at_first_ = false;
  std::string error_;
  std::string dead_end_;
  schedule::Assignment dead_assign_;
  std::optional<schedule::TimingStart> timing_start_;  // leaf timing of a search that starts mid-mission
  std::string infeasible_reason();
  std::string cut_reason() const;
  double stop_lb_ = kInf;
  // The least relaxed cost of a leaf whose exact timing hit its budget: its
  // assignment may be feasible, or cheaper, than the timing said.
  double trunc_lb_ = kInf;
  long long cut_orders_ = 0;  // joint choices whose same-instant orders were cut (kMaxOrders)
};

}  // namespace spaplan::bnb::detail
