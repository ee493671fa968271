// One global order that the vehicles' sequences and the term agree on
// (docs/algorithms.md, "Large neighbourhood search"): inserting within it
// keeps the plan free of order cycles.
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

#include "parts.hpp"

namespace spaplan::lns::detail {

std::vector<double> global_order(const Solution& s, const TermIndex& ti) {
  const int n = static_cast<int>(s.selected.size());
  std::vector<char> placed(static_cast<std::size_t>(n), 0);
  int count = 0;
  for (const auto& q : s.seq)
    for (const auto& st : q) {
      placed[static_cast<std::size_t>(st.atom)] = 1;
      ++count;
    }
  // Nodes: the atoms, then one per gap of a `.`, `S` or `~` (every atom of
  // the operands before it -> gap -> every atom of the next operand; gap ->
  // next gap), so the arcs number O(atoms x depth), not pairs.
  std::vector<std::vector<int>> out(static_cast<std::size_t>(n));
  auto arc = [&](int a, int b) { out[static_cast<std::size_t>(a)].push_back(b); };
  for (const auto& q : s.seq)
    for (std::size_t i = 0; i + 1 < q.size(); ++i) arc(q[i].atom, q[i + 1].atom);
  for (const NodeSpan& node : ti.sequences()) {
    const int kids = static_cast<int>(node.kid_lo.size()) - 1;
    int prev_gap = -1;
    for (int k = 0; k + 1 < kids; ++k) {
      const int g = static_cast<int>(out.size());
      out.emplace_back();
      if (prev_gap >= 0) arc(prev_gap, g);
      for (int a = node.kid_lo[static_cast<std::size_t>(k)]; a < node.kid_lo[static_cast<std::size_t>(k) + 1]; ++a)
        if (placed[static_cast<std::size_t>(a)]) arc(a, g);
      for (int b = node.kid_lo[static_cast<std::size_t>(k) + 1]; b < node.kid_lo[static_cast<std::size_t>(k) + 2]; ++b)
        if (placed[static_cast<std::size_t>(b)]) arc(g, b);
      prev_gap = g;
    }
  }
  std::vector<int> indeg(out.size(), 0);
  for (const auto& arcs : out)
    for (int b : arcs) ++indeg[static_cast<std::size_t>(b)];
  // Gaps first (they order nothing by themselves), then the earliest start,
  // then the atom index.
  using Key = std::tuple<double, int>;
  std::priority_queue<Key, std::vector<Key>, std::greater<>> ready;
  const double kGap = -std::numeric_limits<double>::infinity();
  auto key = [&](int v) -> Key {
    if (v >= n) return {kGap, v};
    const double t = s.start.empty() ? 0 : s.start[static_cast<std::size_t>(v)];
    return {std::isnan(t) ? 0 : t, v};
  };
  for (int v = 0; v < static_cast<int>(out.size()); ++v)
    if (indeg[static_cast<std::size_t>(v)] == 0 && (v >= n || placed[static_cast<std::size_t>(v)])) ready.push(key(v));
  std::vector<double> rank(static_cast<std::size_t>(n), std::numeric_limits<double>::quiet_NaN());
  int next = 0;
  while (!ready.empty()) {
    const int v = std::get<1>(ready.top());
    ready.pop();
    if (v < n) rank[static_cast<std::size_t>(v)] = next++;
    for (int b : out[static_cast<std::size_t>(v)])
      if (--indeg[static_cast<std::size_t>(b)] == 0) ready.push(key(b));
  }
  if (next < count) return {};
  return rank;
}

}  // namespace spaplan::lns::detail
