// `.` as assignment order (docs/semantics.md, "`.` as assignment order"):
// whether the vehicles' flight orders admit one global sequence of
// assignments. This is the reading the timing (hence enumerate and every
// planner's final plan) uses: it plays the sequence, Kahn-style, through
// the term; the verifier checks the same condition with its own graph
// (verify.cpp), so the two readings test each other.
#include <fmt/format.h>

#include <algorithm>

#include "assignment_order.hpp"
#include "spaplan/schedule/structure.hpp"

namespace spaplan::schedule::detail {

using spec::Op;
using spec::Term;

namespace {

struct SerialNode {
  const Term* term = nullptr;
  std::vector<std::vector<int>> kid_atoms;  // selected atoms per kid
  std::vector<int> remaining;               // per kid: not yet played
  int first_open = 0;                       // the first kid with remaining atoms
};

class OrderPlay {
 public:
  OrderPlay(const Problem& p, const std::vector<std::vector<int>>& by_vehicle) : p_(p), seq_(by_vehicle) {
    const int A = p.atom_count();
    selected_.assign(A, false);
    vehicle_of_.assign(A, -1);
    pos_.assign(A, -1);
    for (int v = 0; v < static_cast<int>(seq_.size()); ++v)
      for (int i = 0; i < static_cast<int>(seq_[v].size()); ++i) {
        const int a = seq_[v][i];
        selected_[a] = true;
        vehicle_of_[a] = v;
        pos_[a] = i;
      }
    anc_.assign(A, {});
    group_of_.assign(A, -1);
    played_.assign(A, false);
    index(p.term);
    head_.assign(seq_.size(), 0);
  }

  std::string run() {
    for (bool moved = true; moved;) {
      moved = false;
      for (int v = 0; v < static_cast<int>(seq_.size()); ++v)
        while (head_[v] < static_cast<int>(seq_[v].size()) && try_play(seq_[v][head_[v]])) moved = true;
    }
    for (int v = 0; v < static_cast<int>(seq_.size()); ++v)
      if (head_[v] < static_cast<int>(seq_[v].size())) return explain(seq_[v][head_[v]]);
    return {};
  }

 private:
  // Returns the selected atoms below t; records every `.`/`S` node.
  std::vector<int> index(const Term& t) {
    if (t.op == Op::Atom) {
      if (t.atom >= 0 && t.atom < static_cast<int>(selected_.size()) && selected_[t.atom]) return {t.atom};
      return {};
    }
    std::vector<std::vector<int>> kids;
    std::vector<int> all;
    for (const auto& k : t.kids) {
      kids.push_back(index(k));
      all.insert(all.end(), kids.back().begin(), kids.back().end());
    }
    if (structure::has_gaps(t.op) && !all.empty()) {
      const int id = static_cast<int>(nodes_.size());
      SerialNode n;
      n.term = &t;
      for (std::size_t k = 0; k < kids.size(); ++k) {
        for (int a : kids[k]) anc_[a].push_back({id, static_cast<int>(k)});
        n.remaining.push_back(static_cast<int>(kids[k].size()));
      }
      n.kid_atoms = std::move(kids);
      advance(n);
      nodes_.push_back(std::move(n));
      if (t.op == Op::Sync) {
        // The joint step after each `S`: its selected initial objectives.
        for (std::size_t k = 1; k < t.kids.size(); ++k) {
          std::vector<int> init;
          structure::init_selected(t.kids[k], selected_, init);
          if (init.size() < 2) continue;
          int g = static_cast<int>(groups_.size());
          groups_.push_back({});
          for (int a : init)
            if (group_of_[a] >= 0 && group_of_[a] != g) merge(group_of_[a], g);
          for (int a : init)
            if (group_of_[a] < 0) {
              group_of_[a] = g;
              groups_[g].push_back(a);
            }
          group_loc_.resize(groups_.size());
          group_loc_[g] = k - 1 < t.op_locs.size() ? t.op_locs[k - 1] : t.loc;
        }
      }
    }
    return all;
  }
  void merge(int from, int into) {
    for (int a : groups_[from]) {
      group_of_[a] = into;
      groups_[into].push_back(a);
    }
    groups_[from].clear();
  }
  static void advance(SerialNode& n) {
    while (n.first_open < static_cast<int>(n.remaining.size()) && n.remaining[n.first_open] == 0) ++n.first_open;
  }
  bool enabled(int a) const {
    for (auto [n, k] : anc_[a])
      if (nodes_[n].first_open < k) return false;
    return true;
  }
  void play(int a) {
    played_[a] = true;
    ++head_[vehicle_of_[a]];
    for (auto [n, k] : anc_[a]) {
      --nodes_[n].remaining[k];
      advance(nodes_[n]);
    }
  }
  // The atoms of a joint group that a vehicle flies are the next ones it flies.
  bool group_ready(int g) const {
    for (int y : groups_[g]) {
      if (!enabled(y)) return false;
      const int w = vehicle_of_[y];
      for (int i = head_[w]; i < pos_[y]; ++i)
        if (group_of_[seq_[w][i]] != g) return false;
    }
    return true;
  }
  bool try_play(int x) {
    if (!enabled(x)) return false;
    const int g = group_of_[x];
    if (g < 0) {
      play(x);
      return true;
    }
    if (!group_ready(g)) return false;
    // Vehicle by vehicle, in flight order, so that heads advance correctly.
    std::vector<int> members = groups_[g];
    std::sort(members.begin(), members.end(), [&](int a, int b) {
      return vehicle_of_[a] != vehicle_of_[b] ? vehicle_of_[a] < vehicle_of_[b] : pos_[a] < pos_[b];
    });
    for (int y : members) play(y);
    return true;
  }

  std::string name(int a) const { return fmt::format("{} (atom {})", p_.atoms[a].text, a); }
  std::string vehicle(int a) const { return p_.m().vehicle(vehicle_of_[a]).id; }

  // Stuck: every unplayed objective waits for another unplayed one; follow
  // the waits until one repeats, which closes a cycle of the precedence.
  std::string explain(int start) const {
    std::vector<int> seen_at(selected_.size(), -1);
    std::vector<int> chain;
    std::vector<std::string> why;  // why[i]: chain[i + 1] must come before chain[i]
    int x = start;
    while (seen_at[x] < 0) {
      seen_at[x] = static_cast<int>(chain.size());
      chain.push_back(x);
      const int w = vehicle_of_[x];
      int y = -1;
      std::string reason;
      if (head_[w] < pos_[x]) {
        y = seq_[w][pos_[x] - 1];
        reason = fmt::format("{} flies {} before {}", vehicle(x), name(y), name(x));
      } else if (!enabled(x)) {
        for (auto [n, k] : anc_[x]) {
          const SerialNode& N = nodes_[n];
          if (N.first_open >= k) continue;
          const int j = N.first_open;
          for (int c : N.kid_atoms[j])
            if (!played_[c]) {
              y = c;
              break;
            }
          const auto loc = static_cast<std::size_t>(j) < N.term->op_locs.size() ? N.term->op_locs[j] : N.term->loc;
          reason = fmt::format("{} must be assigned before {} (`{}` at {}:{})", name(y), name(x),
                               N.term->op == Op::Sync ? "S" : ".", loc.line, loc.column);
          break;
        }
      } else {
        const int g = group_of_[x];
        for (int m : groups_[g]) {
          const int u = vehicle_of_[m];
          for (int i = head_[u]; i < pos_[m] && y < 0; ++i)
            if (group_of_[seq_[u][i]] != g) {
              y = seq_[u][i];
              reason = fmt::format("{} starts in one joint step with {} (`S` at {}:{}), which {} flies after {}",
                                   name(x), name(m), group_loc_[g].line, group_loc_[g].column,
                                   p_.m().vehicle(u).id, name(y));
            }
          if (y >= 0) break;
        }
      }
      if (y < 0) return "no global sequence of assignments exists";  // not reached: a stuck play always waits
      why.push_back(std::move(reason));
      x = y;
    }
    // The cycle is chain[seen_at[x]..]; state it in precedence order.
    std::string text;
    for (std::size_t i = why.size(); i-- > static_cast<std::size_t>(seen_at[x]);)
      text += (text.empty() ? "" : "; ") + why[i];
    return "`.` as assignment order: no global sequence of assignments exists (the flight orders contradict the "
           "spec's order): " +
           text;
  }

  const Problem& p_;
  const std::vector<std::vector<int>>& seq_;
  std::vector<bool> selected_, played_;
  std::vector<int> vehicle_of_, pos_, head_, group_of_;
  std::vector<std::vector<std::pair<int, int>>> anc_;  // per atom: (serial node, kid)
  std::vector<SerialNode> nodes_;
  std::vector<std::vector<int>> groups_;
  std::vector<spec::SourceLoc> group_loc_;
};

}  // namespace

std::string assignment_order_conflict(const Problem& p, const std::vector<std::vector<int>>& by_vehicle) {
  return OrderPlay(p, by_vehicle).run();
}

}  // namespace spaplan::schedule::detail
