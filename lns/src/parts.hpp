// The parts of the neighbourhood search: the term read for what moves need
// (which atoms a vehicle must fly in which order, the `+` nodes and the
// operands of `.` and `S`), a seeded generator, the plan being changed, and
// the removal and insertion moves.
#pragma once

#include <atomic>
#include <limits>
#include <cstdint>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "spaplan/lns/lns.hpp"
#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"

namespace spaplan::lns::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// xoshiro256** seeded by splitmix64: the same numbers on every platform
// (the standard distributions are not specified bit for bit).
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  int below(int n);  // uniform in [0, n), n > 0
  double unit();     // uniform in [0, 1)

 private:
  std::uint64_t s_[4];
};

// A node of the term with the range of atom indices below it (atoms are
// numbered in written order, so every subterm's atoms are contiguous).
struct NodeSpan {
  spec::Op op = spec::Op::Atom;
  int lo = 0, hi = 0;            // atoms [lo, hi)
  std::vector<int> kid_lo;       // kids' first atoms; kid_lo.back() == hi
  const spec::Term* term = nullptr;
};

class TermIndex {
 public:
  // table: fill the pair table (code_); false only for the tests that
  // check it against the paths.
  explicit TermIndex(const spec::Term& t, int atoms, bool table = true);
  // Whether a vehicle flying both must fly x before y: they sit in
  // different operands of a `.`, `S` or `~`, x's first (a vehicle cannot
  // start y after x has started or ended while flying y first).
  bool before(int x, int y) const;
  // 1: before(x, y); -1: before(y, x); 0: neither (one split of the paths).
  int order(int x, int y) const {
    const int c = code(x, y);
    return c > 0 ? 1 : c < 0 ? -1 : 0;
  }
  // Whether x must end before y starts: different operands of an `S`, or
  // of a `.` under completion semantics (`completion`), x's first. Then a
  // vehicle flying y before x has no timing when either has a positive
  // duration (the exact repair prunes only this, docs/algorithms.md).
  bool must_end_before(int x, int y, bool completion) const;
  const std::vector<NodeSpan>& alts() const { return alts_; }
  // The `.`, `S` and `~` nodes.
  const std::vector<NodeSpan>& sequences() const { return seqs_; }
  // The block after an `S` whose initial objectives the atom is one of
  // (they start at one instant, so on different vehicles); -1: none.
  int joint(int atom) const { return joint_[static_cast<std::size_t>(atom)]; }
  // Selects every atom of the subterm, choosing a branch of each `+` with rng.
  void select_under(const spec::Term& t, std::vector<char>& selected, Rng& rng) const;
  // Every selection of the subterm (one branch of each `+`), as atom lists;
  // false (out incomplete) past `cap` selections or `max_atoms` atoms in one.
  static bool selections(const spec::Term& t, std::size_t cap, std::size_t max_atoms,
                         std::vector<std::vector<int>>& out);

 private:
  int index(const spec::Term& t, std::vector<std::pair<int, int>>& path);
  // The node where the paths to x and y part, with x's and y's kids there
  // (node -1: one is below the other, or x == y).
  std::tuple<int, int, int> split(int x, int y) const;
  // The order of a pair without walking paths: code_[x * n + y] is the op
  // where x and y part when it orders them (1 `.`, 2 `S`, 3 `~`), negative
  // when y's operand comes first, 0 otherwise. The repairs ask it for every
  // freed atom against every placed one; filled once, n^2 bytes, so only
  // up to kTableAtoms atoms (beyond that, split()).
  static constexpr int kTableAtoms = 4096;
  void fill_codes();
  int code(int x, int y) const {
    if (code_.empty()) return split_code(x, y);
    return code_[static_cast<std::size_t>(x) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(y)];
  }
  int split_code(int x, int y) const;
  int n_ = 0;
  std::vector<signed char> code_;
  std::vector<NodeSpan> nodes_;
  std::vector<NodeSpan> alts_, seqs_;
  std::vector<int> joint_;
  // path_[a]: (node, kid) pairs from the root down to atom a.
  std::vector<std::vector<std::pair<int, int>>> path_;
};

// A way to fly an atom: the vehicle and the option of its task.
struct Choice {
  int vehicle = 0, option = 0;
  mission::Point entry, exit;
  double duration = 0;
};

// The plan under change: per vehicle its (atom, option) sequence and which
// atoms are selected.
struct Solution {
  std::vector<std::vector<schedule::Step>> seq;
  std::vector<char> selected;
  std::vector<double> start;  // by atom, from its timing (NaN: not placed)
  double cost = 0;
};

// A global order of the placed objectives that every vehicle's sequence and
// the term's order (`.`, `S`, `~`) agree with, as ranks by atom (NaN: not
// placed): Kahn's algorithm over those arcs, the earliest start first.
// Empty when the arcs form a cycle (a plan the timing would reject).
std::vector<double> global_order(const Solution& s, const TermIndex& ti);

// Travel times between choices: keep-out routing and Dubins legs are
// computed once each (they are not cheap), straight legs every time.
class Legs {
 public:
  explicit Legs(const schedule::Problem& p);
  const std::vector<Choice>& choices(int atom) const { return choices_[atom]; }
  const Choice& choice(int atom, int vehicle, int option) const;
  // From the exit of (atom a, option oa) to the entry of (b, ob) on vehicle
  // v; a < 0: from v's start position.
  double time(int v, int a, int oa, int b, int ob);
  // Travel and task time of v's sequence, ignoring waits.
  double route(int v, const std::vector<schedule::Step>& s);

 private:
  const schedule::Problem& p_;
  std::vector<std::vector<Choice>> choices_;
  std::vector<int> first_;  // per atom, its first choice's global id
  // per atom and vehicle, the index in choices_ of its option 0 (-1: none);
  // a choice is then found without a scan.
  std::vector<std::vector<int>> at_;
  int index(int atom, int vehicle, int option) const;
  int ids_ = 0;
  std::unordered_map<std::uint64_t, double> memo_;
};

// Removal moves (docs/algorithms.md): each returns the atoms taken out of the
// sequences; the alternative move also changes the selection.
enum class Removal { Random, Related, Route, Worst, Operand, Alternative, Critical };
constexpr int kRemovals = 7;
std::vector<int> remove_atoms(Removal r, int q, Solution& s, const TermIndex& ti, Legs& legs, Rng& rng);

// Puts the atoms back (cheapest-insertion with regret) where the order `rank` (from global_order; empty: none)
// can be kept: an atom goes between the ranks of the atoms the term puts
// before and after it, so that vehicles and term still agree on one order;
// false when an atom fits nowhere. With `noise`, the estimates are noised.
// With `waits`, the estimate is how much later the vehicle ends, from the
// plan's last timing: an atom waits for what the term puts before it, and
// the waits after it absorb a delay (docs/algorithms.md); without, the
// added travel and task time.
bool insert_atoms(const schedule::Problem& p, std::vector<int> atoms, Solution& s, const TermIndex& ti, Legs& legs,
                  std::vector<double> rank, Rng* noise, bool waits);

// The exact repair (docs/algorithms.md, "The exact repair"): the best
// re-insertion of `atoms` into the kept plan `s` (the other atoms keep their
// vehicles, options and order on each vehicle): every allowed vehicle,
// position and option of each, every candidate timed by
// schedule::earliest_timing. Branch and bound over the atoms in turn; a
// partial insertion is cut only by a bound that holds for every completion
// of it (each vehicle's travel and task time, without waits, with the least
// change each remaining atom can make to it, negative where a leg is longer
// than a detour), and a position only where no timing exists.
struct ExactBudget {
  long long leaves = 200;     // candidates timed at most
  long long nodes = 200000;   // placements looked at at most
  const schedule::Termination* stop = nullptr;  // polled between candidates (a time limit, an interrupt)
};
struct ExactOutcome {
  bool found = false;     // a plan cheaper than `incumbent`: s holds it (timed: cost, start)
  bool complete = false;  // the search ended within its budget: nothing cheaper exists
  long long timed = 0, nodes = 0;  // candidates timed, placements looked at
};
ExactOutcome exact_insert(const schedule::Problem& p, const std::vector<int>& atoms, Solution& s, const TermIndex& ti,
                          Legs& legs, const ExactBudget& budget, double incumbent);

// The atoms of a running `+` (chosen with rng) taken out and unselected;
// null when no `+` runs. The caller selects a branch again.
const NodeSpan* free_alternative(Solution& s, const TermIndex& ti, Rng& rng);

// One search (lns/src/search.cpp): improve() with one thread. `met`: set
// when its plan meets LnsOptions::lower_bound, and its rounds end when it
// is set (by another search: nothing can beat such a plan).
LnsResult improve_one(const schedule::Problem& p, const schedule::Assignment& start, const LnsOptions& o,
                      const schedule::Termination& stop, std::atomic<bool>* met = nullptr);

}  // namespace spaplan::lns::detail
