#include "parts.hpp"

#include <algorithm>
#include <cmath>

#include "spaplan/schedule/structure.hpp"

namespace spaplan::lns::detail {

// ------------------------------------------------------------------ Rng

namespace {
std::uint64_t splitmix(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (auto& w : s_) w = splitmix(seed);
}

std::uint64_t Rng::next() {
  const std::uint64_t out = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return out;
}

int Rng::below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

double Rng::unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

// ------------------------------------------------------------ TermIndex

TermIndex::TermIndex(const spec::Term& t, int atoms, bool table)
    : joint_(static_cast<std::size_t>(atoms), -1), path_(static_cast<std::size_t>(atoms)) {
  std::vector<std::pair<int, int>> path;
  index(t, path);
  int blocks = 0;
  for (const NodeSpan& n : nodes_) {
    if (n.op == spec::Op::Alt) alts_.push_back(n);
    if (n.op == spec::Op::Seq || n.op == spec::Op::Sync || n.op == spec::Op::StartAfter) seqs_.push_back(n);
    if (n.op != spec::Op::Sync) continue;
    // An atom is initial in at most one block: init() never enters a later
    // operand of an `S`.
    for (std::size_t k = 1; k < n.term->kids.size(); ++k) {
      std::vector<int> init;
      schedule::structure::init_all(n.term->kids[k], init);
      for (int a : init) joint_[static_cast<std::size_t>(a)] = blocks;
      ++blocks;
    }
  }
  if (table) fill_codes();
}

namespace {
signed char op_code(spec::Op op) {
  return op == spec::Op::Seq ? 1 : op == spec::Op::Sync ? 2 : op == spec::Op::StartAfter ? 3 : 0;
}
}  // namespace

void TermIndex::fill_codes() {
  n_ = static_cast<int>(path_.size());
  if (n_ > kTableAtoms) return;
  // The spans are the atoms' numbers in term order, so each pair parts at
  // exactly one node: the kids of a `.`, `S` or `~` give every later kid's
  // atoms their order against an earlier kid's.
  int next = 0;  // nodes_ is in preorder: its atoms must come 0, 1, 2, ...
  for (const NodeSpan& s : nodes_)
    if (s.op == spec::Op::Atom && s.lo != next++) return;
  code_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_), 0);
  for (const NodeSpan& s : seqs_) {
    const signed char c = op_code(s.op);
    for (std::size_t k = 0; k + 1 < s.kid_lo.size(); ++k)
      for (int x = s.kid_lo[k]; x < s.kid_lo[k + 1]; ++x)
        for (int y = s.kid_lo[k + 1]; y < s.hi; ++y) {
          code_[static_cast<std::size_t>(x) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(y)] = c;
          code_[static_cast<std::size_t>(y) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(x)] =
              static_cast<signed char>(-c);
        }
  }
}

int TermIndex::split_code(int x, int y) const {
  const auto [node, kx, ky] = split(x, y);
  if (node < 0) return 0;
  const int c = op_code(nodes_[static_cast<std::size_t>(node)].op);
  return kx < ky ? c : -c;
}

int TermIndex::index(const spec::Term& t, std::vector<std::pair<int, int>>& path) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  nodes_[id].op = t.op;
  nodes_[id].term = &t;
  if (t.is_atom()) {
    path_[static_cast<std::size_t>(t.atom)] = path;
    nodes_[id].lo = t.atom;
    nodes_[id].hi = t.atom + 1;
    return id;
  }
  std::vector<int> kid_lo;
  int lo = -1, hi = -1;
  for (std::size_t k = 0; k < t.kids.size(); ++k) {
    path.push_back({id, static_cast<int>(k)});
    const int kid = index(t.kids[k], path);
    path.pop_back();
    kid_lo.push_back(nodes_[kid].lo);
    if (lo < 0) lo = nodes_[kid].lo;
    hi = nodes_[kid].hi;
  }
  kid_lo.push_back(hi);
  nodes_[id].lo = lo;
  nodes_[id].hi = hi;
  nodes_[id].kid_lo = std::move(kid_lo);
  return id;
}

std::tuple<int, int, int> TermIndex::split(int x, int y) const {
  const auto& px = path_[static_cast<std::size_t>(x)];
  const auto& py = path_[static_cast<std::size_t>(y)];
  std::size_t i = 0;
  while (i < px.size() && i < py.size() && px[i] == py[i]) ++i;
  if (i >= px.size() || i >= py.size()) return {-1, 0, 0};
  return {px[i].first, px[i].second, py[i].second};
}

bool TermIndex::before(int x, int y) const { return order(x, y) > 0; }

bool TermIndex::must_end_before(int x, int y, bool completion) const {
  // `~` is left out: its later operand waits only for the first start of
  // the earlier one, so one atom of each may be flown in either order.
  const int c = code(x, y);
  return c == 2 || (completion && c == 1);
}

bool TermIndex::selections(const spec::Term& t, std::size_t cap, std::size_t max_atoms,
                           std::vector<std::vector<int>>& out) {
  out.clear();
  if (t.is_atom()) {
    out.push_back({t.atom});
    return max_atoms >= 1;
  }
  if (t.op == spec::Op::Alt) {
    for (const auto& k : t.kids) {
      std::vector<std::vector<int>> sub;
      if (!selections(k, cap, max_atoms, sub)) return false;
      out.insert(out.end(), sub.begin(), sub.end());
      if (out.size() > cap) return false;
    }
    return true;
  }
  out.push_back({});
  for (const auto& k : t.kids) {
    std::vector<std::vector<int>> sub, next;
    if (!selections(k, cap, max_atoms, sub)) return false;
    for (const auto& a : out)
      for (const auto& b : sub) {
        if (a.size() + b.size() > max_atoms) return false;
        next.push_back(a);
        next.back().insert(next.back().end(), b.begin(), b.end());
        if (next.size() > cap) return false;
      }
    out = std::move(next);
  }
  return true;
}

void TermIndex::select_under(const spec::Term& t, std::vector<char>& selected, Rng& rng) const {
  if (t.is_atom()) {
    selected[static_cast<std::size_t>(t.atom)] = 1;
  } else if (t.op == spec::Op::Alt) {
    select_under(t.kids[static_cast<std::size_t>(rng.below(static_cast<int>(t.kids.size())))], selected, rng);
  } else {
    for (const auto& k : t.kids) select_under(k, selected, rng);
  }
}

// ----------------------------------------------------------------- Legs

Legs::Legs(const schedule::Problem& p) : p_(p) {
  const mission::Mission& m = p.m();
  for (const auto& a : p.atoms) {
    first_.push_back(ids_);
    std::vector<Choice> cs;
    std::vector<int> at(static_cast<std::size_t>(m.vehicle_count()), -1);
    for (int v : a.vehicles) {
      const auto& opts = m.options(a.task, v);
      at[static_cast<std::size_t>(v)] = static_cast<int>(cs.size());
      for (std::size_t o = 0; o < opts.size(); ++o)
        cs.push_back({v, static_cast<int>(o), opts[o].entry, opts[o].exit, opts[o].duration});
    }
    ids_ += static_cast<int>(cs.size());
    choices_.push_back(std::move(cs));
    at_.push_back(std::move(at));
  }
}

int Legs::index(int atom, int vehicle, int option) const {
  const int i = at_[static_cast<std::size_t>(atom)][static_cast<std::size_t>(vehicle)];
  // Out of range only for a step that is not of the problem (never, for a plan of it).
  const int n = static_cast<int>(choices_[static_cast<std::size_t>(atom)].size());
  return i >= 0 && i + option < n ? i + option : 0;
}

const Choice& Legs::choice(int atom, int vehicle, int option) const {
  return choices_[static_cast<std::size_t>(atom)][static_cast<std::size_t>(index(atom, vehicle, option))];
}

double Legs::time(int v, int a, int oa, int b, int ob) {
  const mission::Mission& m = p_.m();
  // A straight leg costs less to compute than to look up (on 16 x 400 the
  // memo's lookups were 15% of an lns run), and a square root less than
  // std::hypot (the timing's), which was then over a third. The two may
  // differ in the last bit; the repairs only estimate with these (the exact
  // repair's cut keeps a margin of 1e-9), and every plan is timed by the
  // timing.
  if (m.travel_model() == mission::TravelModel::Euclid) {
    const mission::Point s = a < 0 ? m.vehicle(v).position : choice(a, v, oa).exit, e = choice(b, v, ob).entry;
    const double dx = e.x - s.x, dy = e.y - s.y;
    return std::sqrt(dx * dx + dy * dy) / m.vehicle(v).speed;
  }
  auto id = [&](int atom, int option, int vehicle) { return first_[static_cast<std::size_t>(atom)] + index(atom, vehicle, option); };
  const auto n = static_cast<std::uint64_t>(ids_ + 1);
  const std::uint64_t from = a < 0 ? 0 : static_cast<std::uint64_t>(id(a, oa, v)) + 1;
  const std::uint64_t key = (static_cast<std::uint64_t>(v) * n + from) * n + static_cast<std::uint64_t>(id(b, ob, v));
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  const mission::Point src = a < 0 ? m.vehicle(v).position : choice(a, v, oa).exit;
  const double t = m.travel_time(v, src, choice(b, v, ob).entry);
  memo_.emplace(key, t);
  return t;
}

double Legs::route(int v, const std::vector<schedule::Step>& s) {
  double total = 0;
  int pa = -1, po = 0;
  for (const auto& st : s) {
    total += time(v, pa, po, st.atom, st.option) + choice(st.atom, v, st.option).duration;
    pa = st.atom;
    po = st.option;
  }
  return total;
}

}  // namespace spaplan::lns::detail
