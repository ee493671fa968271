#include "spaplan/schedule/structure.hpp"


#include <utility>

#include "spaplan/spec/parser.hpp"

namespace spaplan::schedule::structure {

using spec::Op;
using spec::Term;

namespace {

// Only test builds set this (tests/schedule/CMakeLists.txt): it breaks one
// rule, so that a test can show the verifier rejecting what the broken
// structure times. 1: an `S` has no gap (no order, no common start);
// 2: relative windows are measured from the mission start; 3: a `.` has no
// gap (completion order).
#ifndef SPAPLAN_STRUCTURE_MUTANT
#define SPAPLAN_STRUCTURE_MUTANT 0
#endif
constexpr int kMutant = SPAPLAN_STRUCTURE_MUTANT;

// A selection, or none: the whole term (every atom counts as selected).
struct Sel {
  const std::vector<bool>* v = nullptr;
  bool has(int atom) const { return !v || (*v)[atom]; }
};

void collect(const Term& t, Sel sel, std::vector<int>& out) {
  if (t.op == Op::Atom) {
    if (sel.has(t.atom)) out.push_back(t.atom);
    return;
  }
  for (const auto& k : t.kids) collect(k, sel, out);
}

bool any_selected(const Term& t, Sel sel) {
  if (!sel.v) return true;
  if (t.op == Op::Atom) return sel.has(t.atom);
  for (const auto& k : t.kids)
    if (any_selected(k, sel)) return true;
  return false;
}

void init_of(const Term& t, Sel sel, std::vector<int>& out) {
  switch (init_from(t.op)) {
    case InitFrom::Self:
      if (sel.has(t.atom)) out.push_back(t.atom);
      return;
    case InitFrom::Branch:
      // Of a selection only the branch that runs has selected atoms.
      for (const auto& k : t.kids)
        if (any_selected(k, sel)) init_of(k, sel, out);
      return;
    case InitFrom::All:
      for (const auto& k : t.kids) init_of(k, sel, out);
      return;
    case InitFrom::First:
      if (!t.kids.empty()) init_of(t.kids.front(), sel, out);
      return;
  }
}

spec::SourceLoc op_loc(const Term& t, std::size_t i) { return i < t.op_locs.size() ? t.op_locs[i] : t.loc; }

void walk_gaps(const Term& t, Sel sel, std::vector<Gap>& out) {
  if (t.op == Op::Atom || !any_selected(t, sel)) return;
  if (has_gaps(t.op) && !(kMutant == 1 && t.op == Op::Sync) && !(kMutant == 3 && t.op == Op::Seq)) {
    for (std::size_t i = 0; i + 1 < t.kids.size(); ++i) {
      Gap g;
      g.node = &t;
      g.index = static_cast<int>(i);
      g.loc = op_loc(t, i);
      g.sync = t.op == Op::Sync;
      g.delay = g.sync && i < t.delays.size() ? t.delays[i] : 0.0;
      collect(t.kids[i], sel, g.before);
      collect(t.kids[i + 1], sel, g.after);
      if (g.sync) init_of(t.kids[i + 1], sel, g.after_init);
      out.push_back(std::move(g));
    }
  }
  for (const auto& k : t.kids) walk_gaps(k, sel, out);
}

void walk_start_after(const Term& t, Sel sel, std::vector<StartAfterGap>& out) {
  if (t.op == Op::Atom || !any_selected(t, sel)) return;
  if (t.op == Op::StartAfter) {
    std::vector<int> before;
    for (std::size_t i = 0; i + 1 < t.kids.size(); ++i) {
      collect(t.kids[i], sel, before);
      StartAfterGap g;
      g.node = &t;
      g.index = static_cast<int>(i);
      g.loc = op_loc(t, i);
      g.before = before;
      collect(t.kids[i + 1], sel, g.after);
      out.push_back(std::move(g));
    }
  }
  for (const auto& k : t.kids) walk_start_after(k, sel, out);
}

// `path`: (node, kid index) from the root down to t's parent.
void walk_windows(const Term& t, Sel sel, std::vector<std::pair<const Term*, int>>& path,
                  std::vector<WindowUse>& out) {
  if (!any_selected(t, sel)) return;
  if (t.window) {
    WindowUse w;
    w.node = &t;
    w.window = *t.window;
    collect(t, sel, w.atoms);
    if (w.window.relative) {
      // The nearest enclosing sequence position: the innermost ancestor (or
      // t itself) that is a later operand of a `.`, `S` or `~`.
      for (auto it = path.rbegin(); it != path.rend(); ++it) {
        const Term& parent = *it->first;
        const int i = it->second;
        const WindowRef ref = kMutant == 2 ? WindowRef::Origin : later_operand_ref(parent.op);
        if (i == 0 || ref == WindowRef::Origin) continue;
        w.ref = ref;
        for (int j = 0; j < i; ++j) collect(parent.kids[j], sel, w.ref_atoms);
        w.ref_loc = op_loc(parent, static_cast<std::size_t>(i - 1));
        break;
      }
    }
    out.push_back(std::move(w));
  }
  for (std::size_t i = 0; i < t.kids.size(); ++i) {
    path.emplace_back(&t, static_cast<int>(i));
    walk_windows(t.kids[i], sel, path, out);
    path.pop_back();
  }
}

std::vector<Gap> gaps_of(const Term& t, Sel sel) {
  std::vector<Gap> out;
  walk_gaps(t, sel, out);
  return out;
}

std::vector<StartAfterGap> start_after_of(const Term& t, Sel sel) {
  std::vector<StartAfterGap> out;
  walk_start_after(t, sel, out);
  return out;
}

std::vector<WindowUse> windows_of(const Term& t, Sel sel) {
  std::vector<WindowUse> out;
  std::vector<std::pair<const Term*, int>> path;
  walk_windows(t, sel, path, out);
  return out;
}

}  // namespace

void collect_selected(const Term& t, const std::vector<bool>& selected, std::vector<int>& out) {
  collect(t, {&selected}, out);
}
void atoms_under(const Term& t, std::vector<int>& out) { collect(t, {}, out); }
void init_selected(const Term& t, const std::vector<bool>& selected, std::vector<int>& out) {
  init_of(t, {&selected}, out);
}
void init_all(const Term& t, std::vector<int>& out) { init_of(t, {}, out); }

std::vector<Gap> gaps(const Term& t, const std::vector<bool>& selected) { return gaps_of(t, {&selected}); }
std::vector<Gap> gaps(const Term& t) { return gaps_of(t, {}); }
std::vector<StartAfterGap> start_after_gaps(const Term& t, const std::vector<bool>& selected) {
  return start_after_of(t, {&selected});
}
std::vector<StartAfterGap> start_after_gaps(const Term& t) { return start_after_of(t, {}); }
std::vector<WindowUse> windows(const Term& t, const std::vector<bool>& selected) { return windows_of(t, {&selected}); }
std::vector<WindowUse> windows(const Term& t) { return windows_of(t, {}); }

std::string describe(const WindowUse& w) {
  const spec::WindowFrom from = w.ref == WindowRef::EndOf     ? spec::WindowFrom::EndOf
                                : w.ref == WindowRef::StartOf ? spec::WindowFrom::StartOf
                                                              : spec::WindowFrom::MissionStart;
  return spec::describe_window(*w.node, w.window, from, w.ref_loc);
}

}  // namespace spaplan::schedule::structure
