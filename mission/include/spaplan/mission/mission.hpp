// A validated scenario with indices, task options and travel times.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "spaplan/mission/scenario.hpp"

namespace spaplan::mission {

// A keep-out zone grown by Scenario::zone_padding, as travel avoids it: a
// polygon (clockwise, not closed) with possible holes. Rounded corners are
// polygons around their arcs, so the boundary is everywhere at least the
// padding away from the zone.
struct PaddedZone {
  std::string id;
  std::vector<Point> outer;
  std::vector<std::vector<Point>> holes;
};
std::vector<PaddedZone> padded_zones(const Scenario& s);

// Turn radius of a coordinated turn at `speed` (m/s) and bank angle (deg):
// v^2 / (g tan(bank)).
double turn_radius(double speed, double bank_deg);

// One way of flying a task with a given vehicle: where it enters and leaves,
// how long it takes, and the path flown (for lines and areas). A point task
// has one option; a line two (either direction); an area one per corner.
struct TaskOption {
  Point entry;
  Point exit;
  double duration = 0;
  std::vector<Point> path;  // from entry to exit
  std::string label;        // e.g. "forward", "reverse", "corner 2"
};

class Mission {
 public:
  explicit Mission(Scenario s);  // validates; throws InputError

  const Scenario& scenario() const { return s_; }
  int vehicle_count() const { return static_cast<int>(s_.vehicles.size()); }
  int task_count() const { return static_cast<int>(s_.tasks.size()); }
  const Vehicle& vehicle(int v) const { return s_.vehicles[v]; }
  const Task& task(int t) const { return s_.tasks[t]; }
  // -1 when absent.
  int vehicle_index(const std::string& id) const;
  int task_index(const std::string& id) const;

  bool eligible(int task, int vehicle) const { return eligible_[task][vehicle]; }
  const std::vector<int>& eligible_vehicles(int task) const { return eligible_list_[task]; }
  const std::vector<TaskOption>& options(int task, int vehicle) const { return options_[task][vehicle]; }

  // The travel model in use (never Auto).
  TravelModel travel_model() const { return travel_; }
  // Length of the travel path from a to b: a straight line, or the shortest
  // path around the keep-out zones (visibility and dubins models).
  double travel_distance(Point a, Point b) const;
  // The same for vehicle v: with the dubins model, a leg from a point with
  // a heading (v's start, the exit of a line or area) to a point with one
  // (the entry of a line or area) is the Dubins path at v's turn radius
  // (nominal speed), unless that path would enter a keep-out zone.
  double travel_distance(int v, Point a, Point b) const;
  // Seconds for vehicle v at its nominal speed.
  double travel_time(int v, Point a, Point b) const { return travel_distance(v, a, b) / s_.vehicles[v].speed; }
  // Seconds for vehicle v at its maximum speed (what the verifier accepts).
  double min_travel_time(int v, Point a, Point b) const { return travel_distance(v, a, b) / s_.vehicles[v].max_speed; }
  // The same mission with every vehicle travelling at its maximum speed:
  // the same legs (distances, Dubins radii) and task durations, only
  // travel_time changes (it then equals min_travel_time). A relaxation of
  // the variable-speed problem, for lower bounds; its travel paths are not
  // meant for plans.
  Mission at_max_speed() const;
  // The polyline actually flown from a to b (a and b included).
  std::vector<Point> travel_path(Point a, Point b) const;
  std::vector<Point> travel_path(int v, Point a, Point b) const;

 private:
  Scenario s_;
  std::vector<std::vector<bool>> eligible_;
  std::vector<std::vector<int>> eligible_list_;
  std::vector<std::vector<std::vector<TaskOption>>> options_;
  std::unordered_map<std::string, int> vehicle_ids_;
  std::unordered_map<std::string, int> task_ids_;
  // Keep-out routing and Dubins legs (routing.cpp), built at construction.
  // Null for euclid travel.
  TravelModel travel_ = TravelModel::Euclid;
  struct Router;
  std::shared_ptr<const Router> router_;
};

}  // namespace spaplan::mission
