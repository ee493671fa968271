// Zones of the UxAS import: the keep-out zones of the request's operating
// region as polygons, task points moved out of them, keep-in zones checked.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "spaplan/mission/mission.hpp"
#include "uxas_reader.hpp"

namespace spaplan::interop::detail {

using mission::InputError;
using mission::Point;

// Zones: those of the request's operating region, or all of them. Adds the
// keep-out zones to `s`; returns the keep-in zone ids.
std::vector<long long> Reader::add_zones(mission::Scenario& s, const RequestRec* req, const LocalFrame& frame,
                                         const std::vector<long long>& entity_ids) {
  std::vector<long long> out_ids, in_ids;
  if (req && req->region) {
    auto it = regions_.find(*req->region);
    if (it == regions_.end()) {
      throw InputError(req->where, fmt::format("OperatingRegion {} is not defined by any OperatingRegion message", *req->region));
    }
    const RegionRec& reg = it->second;
    for (long long id : reg.keep_out) {
      if (!keep_out_.count(id)) {
        throw InputError(reg.where, fmt::format("OperatingRegion {}: KeepOutAreas lists zone {}, but no KeepOutZone has ZoneID {}",
                                                *req->region, id, id));
      }
      out_ids.push_back(id);
    }
    for (long long id : reg.keep_in) {
      if (!keep_in_.count(id)) {
        throw InputError(reg.where, fmt::format("OperatingRegion {}: KeepInAreas lists zone {}, but no KeepInZone has ZoneID {}",
                                                *req->region, id, id));
      }
      in_ids.push_back(id);
    }
    std::vector<long long> unused;
    for (const auto& [id, z] : keep_out_)
      if (std::find(out_ids.begin(), out_ids.end(), id) == out_ids.end()) unused.push_back(id);
    if (!unused.empty()) {
      warn(fmt::format("keep-out {} {} {} not in operating region {}: ignored", unused.size() == 1 ? "zone" : "zones",
                       join_ids(unused), unused.size() == 1 ? "is" : "are", *req->region));
    }
  } else {
    for (const auto& [id, z] : keep_out_) out_ids.push_back(id);
    for (const auto& [id, z] : keep_in_) in_ids.push_back(id);
    if (!regions_.empty() && (!out_ids.empty() || !in_ids.empty())) {
      warn(fmt::format("the request names no OperatingRegion: using every zone ({} keep-out, {} keep-in)", out_ids.size(),
                       in_ids.size()));
    }
  }

  double padding = 0;
  std::set<double> paddings;
  for (long long id : out_ids) {
    const ZoneRec& z = keep_out_.at(id);
    paddings.insert(z.padding);
    padding = std::max(padding, z.padding);
    if (!z.affected.empty()) {
      bool all = true;
      for (long long v : entity_ids) all = all && std::find(z.affected.begin(), z.affected.end(), v) != z.affected.end();
      if (!all) warn(fmt::format("keep-out zone {} lists AffectedAircraft {}; it is applied to every vehicle", id, join_ids(z.affected)));
    }
    if (z.start != 0 || z.end != 0) warn(fmt::format("keep-out zone {} has StartTime/EndTime; it is treated as always active", id));
    const planar::Ring ring = to_ring(z.boundary, frame, o_.circle_sides, true);
    if (ring.size() < 3 || std::abs(planar::signed_area(ring)) < 1e-6) {
      throw InputError(z.where, fmt::format("keep-out zone {}: the Boundary has no area", id));
    }
    if (auto c = planar::first_crossing(ring)) {
      // Split a self-crossing boundary into its loops: the area it encloses
      // stays keep-out, and each loop is a simple polygon.
      const std::vector<planar::Ring> loops = planar::split_simple(ring);
      std::vector<std::string> names;
      for (std::size_t k = 0; k < loops.size(); ++k) {
        names.push_back(fmt::format("{}{}", id, static_cast<char>('a' + std::min<std::size_t>(k, 25))));
        s.keep_out.push_back({names.back(), loops[k]});
      }
      const LatLon g = frame.to_geodetic(c->at);
      warn(fmt::format("keep-out zone {} ({}): its boundary crosses itself near {:.6f}, {:.6f}; its {} loops are used as zones {}",
                       id, z.where, g.lat, g.lon, loops.size(), join(names)));
    } else {
      s.keep_out.push_back({std::to_string(id), ring});
    }
  }
  if (paddings.size() > 1) {
    warn(fmt::format("keep-out zones have different Padding; the largest, {} m, is used for all", padding));
  }
  s.zone_padding = padding;

  return in_ids;
}

// Vehicles starting in a keep-out zone are an error; task points inside
// one are moved out (or refused); keep-in zones are checked.
void Reader::place_tasks(mission::Scenario& s, const LocalFrame& frame, const std::vector<long long>& entity_ids,
                         const std::vector<long long>& task_ids, const std::vector<long long>& in_ids) {
  // Points no travel can reach: inside a zone grown by its padding, exactly
  // as the router sees it (mission::padded_zones).
  const std::vector<mission::PaddedZone> padded = mission::padded_zones(s);
  auto inside = [&](Point p) -> const mission::PaddedZone* {
    for (const mission::PaddedZone& z : padded) {
      if (!planar::contains(z.outer, p)) continue;
      if (std::none_of(z.holes.begin(), z.holes.end(), [&](const planar::Ring& h) { return planar::contains(h, p); })) {
        return &z;
      }
    }
    return nullptr;
  };
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    if (const mission::PaddedZone* z = inside(s.vehicles[i].position)) {
      throw InputError(states_.at(entity_ids[i]).where,
                       fmt::format("vehicle {} starts inside keep-out zone {}{}", s.vehicles[i].id, z->id,
                                   s.zone_padding > 0 ? fmt::format(" (or within its {} m padding)", s.zone_padding) : ""));
    }
  }
  // Moves p out of every zone: to the nearest point of the padded boundary
  // (outer ring or hole) and a metre beyond it; repeated, as that may enter
  // another zone.
  auto move_out = [&](Point p) -> std::optional<Point> {
    for (int step = 0; step < 16; ++step) {
      const mission::PaddedZone* z = inside(p);
      if (!z) return p;
      Point q;
      double best = planar::boundary_distance(z->outer, p, &q);
      for (const planar::Ring& h : z->holes) {
        Point qh;
        if (const double d = planar::boundary_distance(h, p, &qh); d < best) {
          best = d;
          q = qh;
        }
      }
      const double len = std::hypot(q.x - p.x, q.y - p.y);
      if (len < 1e-9) return std::nullopt;  // inside means strictly inside, so this cannot happen
      p = {q.x + (q.x - p.x) / len, q.y + (q.y - p.y) / len};
    }
    return std::nullopt;
  };
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    mission::Task& t = s.tasks[i];
    const TaskRec& r = tasks_.at(task_ids[i]);
    std::vector<std::pair<Point*, const char*>> ends;
    if (t.kind == mission::TaskKind::Point || t.kind == mission::TaskKind::Loiter) {
      ends.push_back({&t.position, t.kind == mission::TaskKind::Point ? "point" : "loiter centre"});
    } else if (t.kind == mission::TaskKind::Line) {
      ends.push_back({&t.path.front(), "first point"});
      ends.push_back({&t.path.back(), "last point"});
    }
    for (auto [p, what] : ends) {
      const mission::PaddedZone* z = inside(*p);
      if (!z) continue;
      const std::string zone_id = z->id;
      std::optional<Point> moved = o_.inside_zone == InsideZone::Move ? move_out(*p) : std::nullopt;
      if (!moved) {
        throw InputError(r.where, fmt::format("{} {}: its {} lies inside keep-out zone {}, where no travel can reach it",
                                              r.type, t.id, what, zone_id));
      }
      warn(fmt::format("{} {} ({}): its {} lies inside keep-out zone {}, where no travel can reach it; moved {:.0f} m "
                       "to just outside",
                       r.type, t.id, r.where, what, zone_id, mission::distance(*p, *moved)));
      *p = *moved;
    }
  }

  // Keep-in zones are checked, not enforced on travel.
  if (!in_ids.empty()) {
    std::vector<planar::Ring> rings;
    for (long long id : in_ids) rings.push_back(to_ring(keep_in_.at(id).boundary, frame, o_.circle_sides, false));
    auto in_some = [&](Point p) {
      return std::any_of(rings.begin(), rings.end(), [&](const planar::Ring& r) {
        return planar::contains(r, p) || planar::boundary_distance(r, p) < 1e-6;
      });
    };
    std::vector<std::string> outside;
    for (const auto& v : s.vehicles)
      if (!in_some(v.position)) outside.push_back("vehicle " + v.id);
    for (const auto& t : s.tasks) {
      std::vector<Point> pts = t.kind == mission::TaskKind::Line   ? t.path
                               : t.kind == mission::TaskKind::Area ? t.polygon
                                                                   : std::vector<Point>{t.position};
      if (!std::all_of(pts.begin(), pts.end(), in_some)) outside.push_back("task " + t.id);
    }
    warn(fmt::format("keep-in {} {} {} checked for start and task points but not enforced on travel{}",
                     in_ids.size() == 1 ? "zone" : "zones", join_ids(in_ids), in_ids.size() == 1 ? "is" : "are",
                     outside.empty() ? std::string() : "; outside: " + join(outside)));
  }

}

}  // namespace spaplan::interop::detail
