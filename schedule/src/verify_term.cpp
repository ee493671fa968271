// The verifier's reading of the term, written from docs/semantics.md rather
// than from the planners' structure module (verify_term.hpp says why). One
// pass: each subterm reports the selected objectives it runs and its init();
// the reference instant of relative windows is handed down as "what precedes
// this position" instead of being looked up from below.
#include "verify_term.hpp"

#include <fmt/format.h>

#include <utility>

#include "spaplan/schedule/verify.hpp"
#include "spaplan/spec/parser.hpp"

namespace spaplan::schedule {

namespace verifier {

namespace {

using spec::Op;
using spec::Term;

struct Runs {
  std::vector<int> atoms;  // the selected objectives below, in written order
  std::vector<int> init;   // init() of the part that runs
};

// The nearest enclosing sequence position: a later operand of `.`/`S`
// (R = the latest end of what precedes it) or of `~` (R = its first start).
struct Preceded {
  Window::From from = Window::From::MissionStart;
  std::vector<int> atoms;
  spec::SourceLoc loc;
};

void append(std::vector<int>& to, const std::vector<int>& from) { to.insert(to.end(), from.begin(), from.end()); }

class Reader {
 public:
  explicit Reader(const std::vector<bool>& selected) : selected_(selected) {}

  Runs read(const Term& t, const Preceded& pre) {
    if (t.op == Op::Atom) {
      Runs r;
      if (selected_[t.atom]) r.atoms = r.init = {t.atom};
      if (t.window && !r.atoms.empty()) out.windows.push_back(window_on(t, r.atoms, pre));
      return r;
    }
    // Reserve this node's entries first: an operator is listed before the
    // ones inside its operands (the messages come in written order).
    const std::size_t window_at = out.windows.size();
    if (t.window) out.windows.emplace_back();
    const std::size_t orders_at = out.orders.size(), after_at = out.start_afters.size();
    const std::size_t n = t.kids.size();
    const bool ordered = t.op == Op::Seq || t.op == Op::Sync;
    if (ordered) out.orders.resize(orders_at + n - 1);
    if (t.op == Op::StartAfter) out.start_afters.resize(after_at + n - 1);

    std::vector<Runs> kids;
    std::vector<int> so_far;  // the objectives of the operands read so far
    for (std::size_t i = 0; i < n; ++i) {
      const bool later = i > 0 && (ordered || t.op == Op::StartAfter);
      if (!later) {
        kids.push_back(read(t.kids[i], pre));
      } else {
        Preceded here{t.op == Op::StartAfter ? Window::From::StartOf : Window::From::EndOf, so_far, op_loc(t, i - 1)};
        kids.push_back(read(t.kids[i], here));
      }
      append(so_far, kids.back().atoms);
    }
    Runs r;
    r.atoms = so_far;
    switch (t.op) {
      case Op::Par:
        for (const Runs& k : kids) append(r.init, k.init);
        break;
      case Op::Alt:  // only the branch that runs has objectives
        for (const Runs& k : kids)
          if (!k.atoms.empty()) append(r.init, k.init);
        break;
      default:  // `.`, `S`, `~`: the first operand starts
        r.init = kids.front().init;
        break;
    }
    const bool runs = !r.atoms.empty();
    for (std::size_t i = 0; ordered && i + 1 < n; ++i) {
      Order& o = out.orders[orders_at + i];
      o.loc = op_loc(t, i);
      o.sync = t.op == Op::Sync;
      o.delay = o.sync && i < t.delays.size() ? t.delays[i] : 0.0;
      o.before = kids[i].atoms;
      o.after = kids[i + 1].atoms;
      if (o.sync) o.after_init = kids[i + 1].init;
    }
    std::vector<int> first_ones;
    for (std::size_t i = 0; t.op == Op::StartAfter && i + 1 < n; ++i) {
      append(first_ones, kids[i].atoms);
      out.start_afters[after_at + i] = {op_loc(t, i), first_ones, kids[i + 1].atoms};
    }
    if (t.window) out.windows[window_at] = window_on(t, r.atoms, pre);
    if (!runs) {  // a branch not taken constrains nothing
      out.orders.resize(orders_at);
      out.start_afters.resize(after_at);
      out.windows.resize(window_at);
    }
    return r;
  }

  Reading out;

 private:
  static spec::SourceLoc op_loc(const Term& t, std::size_t i) { return i < t.op_locs.size() ? t.op_locs[i] : t.loc; }

  static Window window_on(const Term& t, const std::vector<int>& atoms, const Preceded& pre) {
    Window w;
    w.node = &t;
    w.window = *t.window;
    w.atoms = atoms;
    if (w.window.relative) {  // an absolute window is measured from the mission start
      w.from = pre.from;
      w.preceding = pre.atoms;
      w.from_loc = pre.loc;
    }
    return w;
  }

  const std::vector<bool>& selected_;
};

}  // namespace

Reading read_term(const Term& t, const std::vector<bool>& selected) {
  Reader r(selected);
  r.read(t, {});
  return std::move(r.out);
}

std::string describe(const Window& w) {
  const spec::WindowFrom from = w.from == Window::From::EndOf     ? spec::WindowFrom::EndOf
                                : w.from == Window::From::StartOf ? spec::WindowFrom::StartOf
                                                                  : spec::WindowFrom::MissionStart;
  return spec::describe_window(*w.node, w.window, from, w.from_loc);
}

}  // namespace verifier

// The selection: one branch of every `+` that is reached, nothing of the
// others (docs/semantics.md, "Scheduling semantics").
namespace {

using spec::Op;
using spec::Term;

// The selected objectives of t, in written order.
std::vector<int> runs_of(const Term& t, const std::vector<bool>& sel) {
  if (t.op == Op::Atom) return sel[t.atom] ? std::vector<int>{t.atom} : std::vector<int>{};
  std::vector<int> out;
  for (const Term& k : t.kids) {
    std::vector<int> r = runs_of(k, sel);
    out.insert(out.end(), r.begin(), r.end());
  }
  return out;
}

// Returns whether any atom of t is selected; appends errors when the
// selection under t is not exactly one resolution of its choices.
bool check_selection(const Problem& p, const Term& t, const std::vector<bool>& sel, std::vector<std::string>& errs,
                     bool required) {
  switch (t.op) {
    case Op::Atom:
      if (!sel[t.atom] && required)
        errs.push_back(fmt::format("objective {} (atom {}, at {}:{}) is required but was not executed",
                                   p.atoms[t.atom].text, t.atom, t.loc.line, t.loc.column));
      return sel[t.atom];
    case Op::Alt: {
      std::vector<std::size_t> taken;
      for (std::size_t i = 0; i < t.kids.size(); ++i) {
        if (!runs_of(t.kids[i], sel).empty()) taken.push_back(i);
      }
      if (taken.size() > 1) {
        std::string which;
        for (auto i : taken) {
          const std::vector<int> atoms = runs_of(t.kids[i], sel);
          which += fmt::format("{}branch {} ({}{})", which.empty() ? "" : " and ", i + 1, p.atoms[atoms[0]].text,
                               atoms.size() > 1 ? ", ..." : "");
        }
        errs.push_back(fmt::format("alternative `+` at {}:{}: more than one branch was executed: {}", t.loc.line,
                                   t.loc.column, which));
        return true;
      }
      if (taken.empty()) {
        if (required)
          errs.push_back(fmt::format("alternative `+` at {}:{}: no branch was executed", t.loc.line, t.loc.column));
        return false;
      }
      check_selection(p, t.kids[taken[0]], sel, errs, true);
      return true;
    }
    default: {
      const bool any = !runs_of(t, sel).empty();
      // A composite is either wholly absent (inside an untaken branch) or
      // complete.
      if (!any && !required) return false;
      for (const auto& k : t.kids) check_selection(p, k, sel, errs, true);
      return any;
    }
  }
}

}  // namespace

std::vector<std::string> selection_errors(const Problem& p, const std::vector<bool>& selected) {
  std::vector<std::string> errs;
  check_selection(p, p.term, selected, errs, true);
  return errs;
}


}  // namespace spaplan::schedule
