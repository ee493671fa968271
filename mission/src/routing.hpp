// Travel around keep-out zones (a visibility graph) and Dubins legs.
// Private to the mission module: solvers only see Mission::travel_*.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <optional>
#include <vector>

#include "spaplan/mission/mission.hpp"

namespace spaplan::mission::routing {

// Points on the corners of padded zones: arcs are drawn with this many
// points per full circle (circumscribed, so the padding is never cut).
constexpr int kCirclePoints = 16;

// A point travel starts or ends at, with a name for messages
// ("tasks[3] (\"1014\") entry").
struct Key {
  Point p;
  std::string label;
};

struct PointHash {
  std::size_t operator()(Point p) const;
};
struct PairHash {
  std::size_t operator()(const std::pair<Point, Point>& ab) const;
};

// Shortest paths around polygonal obstacles. The graph's nodes are the
// convex corners of the obstacles (and every corner of their holes) plus
// the key points; edges join nodes that see each other (the segment does
// not meet an obstacle's interior). Shortest paths bend only at convex
// corners, so this is exact. Key-to-key distances and paths come from one
// Dijkstra per key at construction; other points get a Dijkstra per query.
class Visibility {
 public:
  // Throws InputError naming a key inside a zone, or two keys no path joins.
  Visibility(const std::vector<PaddedZone>& zones, const std::vector<Key>& keys);
  ~Visibility();

  double distance(Point a, Point b) const;
  std::vector<Point> path(Point a, Point b) const;
  // True when the segment meets no obstacle's interior.
  bool free(Point a, Point b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Dubins paths (OMPL's DubinsStateSpace). Poses: yaw in radians,
// counter-clockwise from east (+x).
struct Pose {
  Point p;
  double yaw = 0;
};
bool have_dubins();  // false when built without OMPL
double dubins_length(Pose a, Pose b, double radius);
// Sampled every 10 degrees of turn (straight parts: their ends); a and b included.
std::vector<Point> dubins_path(Pose a, Pose b, double radius);
// The arrival yaw of the shortest path from a to the point b when the
// heading there is free (dubins_point.cpp); the straight-line yaw for a
// radius of 0.
double free_arrival_yaw(Pose a, Point b, double radius);

}  // namespace spaplan::mission::routing

namespace spaplan::mission {

struct Mission::Router {
  struct DubinsLeg {
    double length = 0;
    routing::Pose from, to;
    // Around zones: the Dubins turn to the first corner of the shortest path
    // around them (to.p), then that path on to `end`.
    std::optional<Point> end;
  };
  std::unique_ptr<routing::Visibility> visibility;  // null without zones
  // By vehicle: the Dubins legs that stay clear of the zones.
  std::vector<std::unordered_map<std::pair<Point, Point>, DubinsLeg, routing::PairHash>> dubins;

  static std::shared_ptr<const Router> build(const Mission& m);
};

}  // namespace spaplan::mission
