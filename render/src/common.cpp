// Colours, atom matching and synchronized instants shared by both pictures.
#include <algorithm>
#include <array>
#include <cmath>

#include "spaplan/render/render.hpp"
#include "spaplan/schedule/structure.hpp"
#include "spaplan/schedule/timing.hpp"
#include "svg_writer.hpp"

namespace spaplan::render {


std::string vehicle_colour(int v) {
  // Okabe-Ito, reordered so the first colours contrast most on white and
  // vermillion (close to the keep-out red) comes late; yellow is last
  // because it is faint on white.
  static constexpr std::array<const char*, 8> kPalette = {"#0072B2", "#E69F00", "#009E73", "#CC79A7",
                                                          "#56B4E9", "#D55E00", "#000000", "#F0E442"};
  if (v < 0) v = 0;
  return kPalette[static_cast<std::size_t>(v) % kPalette.size()];
}

std::vector<SyncInstant> sync_instants(const schedule::Problem& p, const schedule::Plan& plan) {
  const int n = p.atom_count();
  std::vector<bool> sel(n, false);
  std::vector<double> start(n, std::nan(""));
  auto atoms = detail::objective_atoms(p, plan);
  for (std::size_t v = 0; v < plan.vehicles.size(); ++v)
    for (std::size_t k = 0; k < plan.vehicles[v].schedule.size(); ++k) {
      int a = atoms[v][k];
      if (a < 0) continue;
      sel[a] = true;
      start[a] = plan.vehicles[v].schedule[k].start;
    }
  // The common start after each `S`: its selected initial objectives.
  std::vector<std::vector<int>> groups;
  for (auto& g : schedule::structure::gaps(p.term, sel))
    if (g.sync && !g.after_init.empty()) groups.push_back(std::move(g.after_init));

  std::vector<SyncInstant> out;
  for (auto& g : groups) {
    // All starts are equal in a valid plan; the earliest is the honest pick otherwise.
    double t = start[g.front()];
    for (int a : g) t = std::min(t, start[a]);
    if (!std::isfinite(t)) continue;
    out.push_back({t, std::move(g)});
  }
  std::sort(out.begin(), out.end(), [](const SyncInstant& a, const SyncInstant& b) { return a.time < b.time; });
  // Gaps meeting at one instant (nested S) are one line in the pictures.
  std::vector<SyncInstant> merged;
  for (auto& s : out) {
    if (!merged.empty() && std::abs(merged.back().time - s.time) <= 1e-6 * std::max(1.0, std::abs(s.time)))
      merged.back().atoms.insert(merged.back().atoms.end(), s.atoms.begin(), s.atoms.end());
    else
      merged.push_back(std::move(s));
  }
  for (auto& s : merged) {
    std::sort(s.atoms.begin(), s.atoms.end());
    s.atoms.erase(std::unique(s.atoms.begin(), s.atoms.end()), s.atoms.end());
  }
  return merged;
}

}  // namespace spaplan::render

namespace spaplan::render::detail {

std::vector<std::vector<int>> objective_atoms(const schedule::Problem& p, const schedule::Plan& plan) {
  const auto& m = p.m();
  std::vector<bool> used(p.atom_count(), false);
  std::vector<std::vector<int>> out(plan.vehicles.size());
  // First the objectives that name their atom, so matching by task and
  // vehicle cannot steal one of them.
  for (std::size_t v = 0; v < plan.vehicles.size(); ++v) {
    const auto& sch = plan.vehicles[v].schedule;
    out[v].assign(sch.size(), -1);
    for (std::size_t k = 0; k < sch.size(); ++k)
      if (sch[k].atom >= 0 && sch[k].atom < p.atom_count() && !used[sch[k].atom]) {
        out[v][k] = sch[k].atom;
        used[sch[k].atom] = true;
      }
  }
  for (std::size_t v = 0; v < plan.vehicles.size(); ++v) {
    int vi = m.vehicle_index(plan.vehicles[v].id);
    const auto& sch = plan.vehicles[v].schedule;
    for (std::size_t k = 0; k < sch.size(); ++k) {
      if (out[v][k] >= 0) continue;
      int task = m.task_index(sch[k].task);
      for (int a = 0; a < p.atom_count(); ++a) {
        const auto& ai = p.atoms[a];
        if (used[a] || ai.task != task) continue;
        if (!std::binary_search(ai.vehicles.begin(), ai.vehicles.end(), vi)) continue;
        out[v][k] = a;
        used[a] = true;
        break;
      }
    }
  }
  return out;
}

schedule::Plan with_waypoints(const schedule::Problem& p, const schedule::Plan& plan) {
  schedule::Plan copy = plan;
  bool missing = std::any_of(copy.vehicles.begin(), copy.vehicles.end(),
                             [](const schedule::VehiclePlan& v) { return v.waypoints.empty(); });
  if (missing) {
    // Keep the waypoints a plan brought (its loiter pattern); fill only the empty ones.
    schedule::Plan filled = copy;
    schedule::add_waypoints(p, filled);
    for (std::size_t v = 0; v < copy.vehicles.size(); ++v)
      if (copy.vehicles[v].waypoints.empty()) copy.vehicles[v].waypoints = std::move(filled.vehicles[v].waypoints);
  }
  return copy;
}

}  // namespace spaplan::render::detail
