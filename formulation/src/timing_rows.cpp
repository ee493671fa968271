#include "timing_rows.hpp"

#include "spaplan/schedule/structure.hpp"

namespace spaplan::formulation::detail {

using schedule::structure::StartAfterGap;
using schedule::structure::WindowRef;
using schedule::structure::WindowUse;

std::vector<Difference> timing_differences(const schedule::Problem& p, const schedule::Assignment& a,
                                           const std::vector<double>& start) {
  std::vector<Difference> out;
  if (!p.timed) return out;
  const auto& m = p.m();
  const int A = p.atom_count();
  std::vector<bool> selected(A, false);
  std::vector<double> dur(A, 0.0);
  for (std::size_t v = 0; v < a.sequences.size(); ++v)
    for (const schedule::Step& s : a.sequences[v]) {
      selected[s.atom] = true;
      dur[s.atom] = m.options(p.atoms[s.atom].task, static_cast<int>(v))[s.option].duration;
    }
  // The selected atom of `list` with the least start or the latest end
  // (ties: the first listed), -1 when none is selected.
  auto first_start = [&](const std::vector<int>& list) {
    int best = -1;
    for (int j : list)
      if (selected[j] && (best < 0 || start[j] < start[best])) best = j;
    return best;
  };
  auto last_end = [&](const std::vector<int>& list) {
    int best = -1;
    for (int j : list)
      if (selected[j] && (best < 0 || start[j] + dur[j] > start[best] + dur[best])) best = j;
    return best;
  };
  for (const StartAfterGap& g : schedule::structure::start_after_gaps(p.term)) {
    const int j = first_start(g.before);
    if (j < 0) continue;
    for (int k : g.after)
      if (selected[k]) out.push_back({j, k, 0.0});
  }
  for (const WindowUse& w : schedule::structure::windows(p.term)) {
    const double lo = w.window.lo, hi = w.window.hi;
    for (int k : w.atoms) {
      if (!selected[k]) continue;
      switch (w.ref) {
        case WindowRef::Origin:
          out.push_back({-1, k, lo});
          out.push_back({k, -1, dur[k] - hi});
          break;
        case WindowRef::StartOf: {
          const int j = first_start(w.ref_atoms);
          if (j < 0) break;
          out.push_back({j, k, lo});
          // t_k + dur_k <= min_j t_j + hi: against every j.
          for (int i : w.ref_atoms)
            if (selected[i]) out.push_back({k, i, dur[k] - hi});
          break;
        }
        case WindowRef::EndOf: {
          const int j = last_end(w.ref_atoms);
          if (j < 0) break;
          // t_k >= max_i (t_i + dur_i) + lo: against every i.
          for (int i : w.ref_atoms)
            if (selected[i]) out.push_back({i, k, dur[i] + lo});
          out.push_back({k, j, dur[k] - hi - dur[j]});
          break;
        }
      }
    }
  }
  return out;
}

std::vector<std::vector<double>> leg_distances(const schedule::Problem& p, const schedule::Assignment& a) {
  const auto& m = p.m();
  std::vector<std::vector<double>> out(a.sequences.size());
  for (std::size_t v = 0; v < a.sequences.size(); ++v) {
    mission::Point pos = m.vehicle(static_cast<int>(v)).position;
    for (const schedule::Step& s : a.sequences[v]) {
      const auto& opt = m.options(p.atoms[s.atom].task, static_cast<int>(v))[s.option];
      out[v].push_back(m.travel_distance(static_cast<int>(v), pos, opt.entry));
      pos = opt.exit;
    }
  }
  return out;
}

}  // namespace spaplan::formulation::detail
