// A validated scenario: id indices, eligibility and the options of flying
// each task with each eligible vehicle.
//
// Options (durations use the task's duration when given, else the time to
// fly the option's path at the vehicle's nominal speed):
//   point   one option "point": entry = exit = position, path {position},
//           duration given or 0.
//   line    "forward" (path as written) and "reverse".
//   area    a back-and-forth sweep, lanes parallel to the polygon's longest
//           edge (see geometry.hpp). There are four sweeps (start at the
//           first or last lane, at either end); each polygon corner k gets
//           the option "corner k" with the sweep that starts nearest to it.
//           Corners that pick an already used sweep (or one with the same
//           entry and exit) add no option, so a rectangle has four options
//           and a polygon narrower than the swath two. Lanes are joined by
//           straight segments (turns are not modelled).
//   loiter  one option "loiter": entry = exit = the circle's east point
//           (the vehicle joins the orbit there, so no spoke to the centre);
//           the path is the closed circle as a 24-gon from that point (just
//           the centre for radius 0). Without a duration the vehicle flies
//           one orbit: 2 pi radius / speed.
#include "spaplan/mission/mission.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>

#include "geometry.hpp"
#include "routing.hpp"

namespace spaplan::mission {

namespace {

constexpr int kLoiterPoints = 24;

// Geometry of an option, before durations (which depend on the vehicle).
struct Shape {
  std::vector<Point> path;
  std::string label;
  double length = 0;  // flown length, for the default duration
};

std::vector<Shape> shapes_of(const Task& t) {
  std::vector<Shape> out;
  switch (t.kind) {
    case TaskKind::Point: out.push_back({{t.position}, "point", 0}); break;
    case TaskKind::Line: {
      const double len = geometry::polyline_length(t.path);
      out.push_back({t.path, "forward", len});
      out.push_back({std::vector<Point>(t.path.rbegin(), t.path.rend()), "reverse", len});
      break;
    }
    case TaskKind::Area: {
      const geometry::Ring ring = geometry::clean_ring(t.polygon);
      const std::vector<std::vector<Point>> sweeps = geometry::sweeps(geometry::sweep_lanes(ring.points, t.swath));
      // Sweeps equal in entry and exit to an earlier one are redundant.
      std::vector<bool> distinct(sweeps.size(), true);
      for (std::size_t i = 0; i < sweeps.size(); ++i) {
        if (sweeps[i].empty()) distinct[i] = false;
        for (std::size_t k = 0; k < i && distinct[i]; ++k) {
          if (distinct[k] && sweeps[k].front() == sweeps[i].front() && sweeps[k].back() == sweeps[i].back()) {
            distinct[i] = false;
          }
        }
      }
      std::vector<bool> used(sweeps.size(), false);
      for (std::size_t c = 0; c < t.polygon.size(); ++c) {
        std::size_t best = sweeps.size();
        double best_d = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < sweeps.size(); ++i) {
          if (!distinct[i]) continue;
          const double d = distance(t.polygon[c], sweeps[i].front());
          if (d < best_d) {
            best_d = d;
            best = i;
          }
        }
        if (best == sweeps.size() || used[best]) continue;
        used[best] = true;
        out.push_back({sweeps[best], "corner " + std::to_string(c), geometry::polyline_length(sweeps[best])});
      }
      // validate() rejects polygons without area, so there is always a lane;
      // should rounding ever leave none, the task is flown at its first corner.
      if (out.empty()) out.push_back({{t.polygon.front()}, "corner 0", 0});
      break;
    }
    case TaskKind::Loiter: {
      Shape s{{}, "loiter", 2 * std::numbers::pi * t.radius};
      if (t.radius > 0) {
        for (int k = 0; k <= kLoiterPoints; ++k) {
          const double a = 2 * std::numbers::pi * (k % kLoiterPoints) / kLoiterPoints;
          s.path.push_back({t.position.x + t.radius * std::cos(a), t.position.y + t.radius * std::sin(a)});
        }
      } else {
        s.path.push_back(t.position);
      }
      out.push_back(std::move(s));
      break;
    }
  }
  return out;
}

// Where travel to and from the task ends and starts.
std::pair<Point, Point> ends_of(const Task& t, const Shape& s) {
  if (t.kind == TaskKind::Point) return {t.position, t.position};
  return {s.path.front(), s.path.back()};
}

}  // namespace

Mission::Mission(Scenario s) : s_(std::move(s)) {
  validate(s_);
  for (Vehicle& v : s_.vehicles) {
    if (v.min_speed == 0) v.min_speed = v.speed;
    if (v.max_speed == 0) v.max_speed = v.speed;
  }
  const int nv = vehicle_count();
  const int nt = task_count();
  for (int v = 0; v < nv; ++v) vehicle_ids_.emplace(s_.vehicles[v].id, v);
  for (int t = 0; t < nt; ++t) task_ids_.emplace(s_.tasks[t].id, t);

  eligible_.assign(nt, std::vector<bool>(nv, false));
  eligible_list_.assign(nt, {});
  options_.assign(nt, std::vector<std::vector<TaskOption>>(nv));
  for (int t = 0; t < nt; ++t) {
    const Task& task = s_.tasks[t];
    if (task.vehicles.empty()) {
      std::fill(eligible_[t].begin(), eligible_[t].end(), true);
    } else {
      for (const std::string& id : task.vehicles) eligible_[t][vehicle_ids_.at(id)] = true;
    }
    const std::vector<Shape> shapes = shapes_of(task);
    for (int v = 0; v < nv; ++v) {
      if (!eligible_[t][v]) continue;
      eligible_list_[t].push_back(v);
      for (const Shape& shape : shapes) {
        TaskOption o;
        std::tie(o.entry, o.exit) = ends_of(task, shape);
        o.duration = task.duration ? *task.duration : shape.length / s_.vehicles[v].speed;
        o.path = shape.path;
        o.label = shape.label;
        options_[t][v].push_back(std::move(o));
      }
    }
  }
  // Travel: visibility by default when there are zones to avoid.
  travel_ = s_.travel != TravelModel::Auto ? s_.travel
            : s_.keep_out.empty()          ? TravelModel::Euclid
                                           : TravelModel::Visibility;
  if (travel_ != TravelModel::Euclid) router_ = Router::build(*this);
}

int Mission::vehicle_index(const std::string& id) const {
  auto it = vehicle_ids_.find(id);
  return it == vehicle_ids_.end() ? -1 : it->second;
}

int Mission::task_index(const std::string& id) const {
  auto it = task_ids_.find(id);
  return it == task_ids_.end() ? -1 : it->second;
}

Mission Mission::at_max_speed() const {
  // A copy shares the router (built from the nominal speeds) and keeps the
  // options' durations; travel_time reads the vehicles' speed.
  Mission m = *this;
  for (Vehicle& v : m.s_.vehicles) v.speed = v.min_speed = v.max_speed;
  return m;
}

// travel_distance and travel_path: routing.cpp.

}  // namespace spaplan::mission
