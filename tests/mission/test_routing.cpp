// Travel around keep-out zones and Dubins legs: distances on small cases,
// unreachable points, and every travel leg of every UxAS plan checked
// against the zones with an exact test of its own.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "spaplan/testing/uxas.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;
using mission::Point;
using spaplan::testing::uxas_dir;

namespace {

double cross(Point o, Point a, Point b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

double point_segment(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double segment_segment(Point a, Point b, Point c, Point d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0;
  return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b), point_segment(d, a, b)});
}

// Signed depth of p inside the polygon: > 0 inside (distance to the
// boundary), < 0 outside.
double depth(const std::vector<Point>& poly, Point p) {
  bool in = false;
  double d = 1e300;
  for (std::size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const Point a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    d = std::min(d, point_segment(p, a, b));
  }
  return in ? d : -d;
}

// How far the segment ab gets into the polygon grown by `pad`: the largest
// (pad - distance) over the segment, clipped at 0 below. Exact: the distance
// from a segment to a polygon's boundary is the least segment-to-edge
// distance, unless the segment is inside it (then a midpoint test sees it).
double incursion(const std::vector<Point>& poly, double pad, Point a, Point b) {
  double nearest = 1e300;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) nearest = std::min(nearest, segment_segment(a, b, poly[i], poly[(i + 1) % n]));
  const Point mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
  if (nearest == 0 || depth(poly, a) > 0 || depth(poly, mid) > 0) {
    // Crossing an edge, or inside: how deep does it go? Sample finely.
    double worst = 0;
    for (int k = 0; k <= 1000; ++k) {
      const Point p{a.x + (b.x - a.x) * k / 1000, a.y + (b.y - a.y) * k / 1000};
      worst = std::max(worst, depth(poly, p) + pad);
    }
    return worst;
  }
  return std::max(0.0, pad - nearest);
}

mission::Scenario parse(const std::string& json) { return mission::parse_scenario_json(json); }

const char* kSquare = R"({"name": "square", "spec": "t",
  "vehicles": [{"id": "v", "position": [-100, 0], "speed": 10, "heading": 90}],
  "tasks": [{"id": "t", "kind": "point", "position": [100, 0]}],
  "keep_out": [{"id": "z", "polygon": [[-10, -50], [10, -50], [10, 50], [-10, 50]]}]})";

// Solves a mission with bnb and checks the plan; returns it.
schedule::Plan solve_and_verify(const mission::Mission& m) {
  const schedule::Problem p = schedule::bind(m, m.scenario().objective, m.scenario().dot);
  bnb::BnbPlanner planner;
  const schedule::SolveResult r = planner.solve(p, {}, schedule::Termination::time_limit(60));
  REQUIRE(r.plan.has_value());
  const auto errs = schedule::verify(p, *r.plan);
  CHECK(errs.empty());
  for (const auto& e : errs) UNSCOPED_INFO(e);
  return *r.plan;
}

// Every travel leg of the plan stays out of every zone and its padding.
void check_legs(const mission::Mission& m, const schedule::Plan& plan) {
  const double pad = m.scenario().zone_padding;
  int legs = 0;
  for (const auto& vp : plan.vehicles) {
    for (std::size_t i = 1; i < vp.waypoints.size(); ++i) {
      if (vp.waypoints[i].kind != "travel") continue;
      const Point a{vp.waypoints[i - 1].x, vp.waypoints[i - 1].y}, b{vp.waypoints[i].x, vp.waypoints[i].y};
      ++legs;
      for (const auto& z : m.scenario().keep_out) {
        INFO("vehicle " << vp.id << " leg " << i << " (" << a.x << ", " << a.y << ") -> (" << b.x << ", " << b.y
                        << ") and zone " << z.id);
        // Padded corners are polygons around the arcs: at most a hair
        // inside the exact padding distance.
        CHECK(incursion(z.polygon, pad, a, b) <= 1e-6 + 1e-9 * pad);
      }
    }
  }
  CHECK(legs > 0);
}

}  // namespace

TEST_CASE("travel goes around a keep-out zone on the shortest path", "[routing]") {
  const mission::Mission m(parse(kSquare));
  CHECK(m.travel_model() == mission::TravelModel::Visibility);
  const Point a{-100, 0}, b{100, 0};
  // Over the corners (-10, 50) and (10, 50), or the two below: symmetric.
  const double want = 2 * std::hypot(90.0, 50.0) + 20;
  CHECK(m.travel_distance(a, b) == Approx(want));
  CHECK(m.travel_time(0, a, b) == Approx(want / 10));
  const std::vector<Point> path = m.travel_path(a, b);
  REQUIRE(path.size() == 4);
  CHECK(path.front() == a);
  CHECK(path.back() == b);
  CHECK(std::abs(path[1].x) == Approx(10));
  CHECK(std::abs(path[1].y) == Approx(50));
  // Points that see each other: straight.
  CHECK(m.travel_distance({-100, 0}, {-100, 80}) == Approx(80));
  // A query between points that are not task or vehicle points.
  CHECK(m.travel_distance({-30, 0}, {30, 0}) == Approx(2 * std::hypot(20.0, 50.0) + 20));

  mission::Scenario straight = parse(kSquare);
  straight.travel = mission::TravelModel::Euclid;
  const mission::Mission e(straight);
  CHECK(e.travel_distance(a, b) == Approx(200));
}

TEST_CASE("padding grows the zones for travel", "[routing]") {
  mission::Scenario s = parse(kSquare);
  s.zone_padding = 5;
  const mission::Mission m(s);
  const double tight = 2 * std::hypot(90.0, 50.0) + 20;
  const double d = m.travel_distance({-100, 0}, {100, 0});
  CHECK(d > tight);
  // Round corners of radius 5: shorter than the padded square's corners.
  CHECK(d < 2 * std::hypot(85.0, 55.0) + 30);
  const auto padded = mission::padded_zones(s);
  REQUIRE(padded.size() == 1);
  for (const Point p : padded[0].outer) CHECK(depth(s.keep_out[0].polygon, p) <= -5 + 1e-9);
  // The path keeps the padding.
  const std::vector<Point> path = m.travel_path({-100, 0}, {100, 0});
  for (std::size_t i = 1; i < path.size(); ++i) CHECK(incursion(s.keep_out[0].polygon, 5, path[i - 1], path[i]) <= 1e-6);
}

TEST_CASE("a point inside a keep-out zone is an error naming it", "[routing]") {
  mission::Scenario s = parse(kSquare);
  s.tasks[0].position = {0, 10};
  CHECK_THROWS_WITH(mission::Mission(s), Catch::StartsWith("tasks[0] (\"t\") point entry: (0.0, 10.0) is inside keep-out zone z"));
  s = parse(kSquare);
  s.vehicles[0].position = {5, 0};
  CHECK_THROWS_WITH(mission::Mission(s), Catch::StartsWith("vehicles[0] (\"v\") position: (5.0, 0.0) is inside keep-out zone z"));
  // Walled in: a ring of zones around the task.
  s = parse(kSquare);
  s.tasks[0].position = {0, 0};
  // (They overlap: zones that only touch leave a zero-width way out.)
  s.keep_out = {{"n", {{-20, 8}, {20, 8}, {20, 20}, {-20, 20}}},
                {"s", {{-20, -20}, {20, -20}, {20, -8}, {-20, -8}}},
                {"w", {{-20, -10}, {-8, -10}, {-8, 10}, {-20, 10}}},
                {"e", {{8, -10}, {20, -10}, {20, 10}, {8, 10}}}};
  CHECK_THROWS_WITH(mission::Mission(s), Catch::Contains("avoids the keep-out zones"));
}

TEST_CASE("the travel model is a scenario setting in the JSON file", "[routing]") {
  mission::Scenario s = parse(kSquare);
  CHECK(mission::write_scenario_json(s).find("\"travel\"") == std::string::npos);
  s.travel = mission::TravelModel::Dubins;
  const mission::Scenario back = mission::parse_scenario_json(mission::write_scenario_json(s));
  CHECK(back.travel == mission::TravelModel::Dubins);
  CHECK_THROWS_WITH(mission::parse_scenario_json(R"({"name": "x", "spec": "t", "travel": "fly",
      "vehicles": [{"id": "v", "position": [0, 0], "speed": 1}], "tasks": [{"id": "t", "position": [1, 1]}]})"),
                    Catch::Contains("travel"));
}

TEST_CASE("UxAS plans never cross a keep-out zone", "[routing][interop]") {
  for (const char* name : {"firefight", "heatmap-temporal", "assign-tasks"}) {
    INFO(name);
    const mission::Scenario s = interop::import_uxas(uxas_dir(name)).scenario;
    REQUIRE(!s.keep_out.empty());
    const mission::Mission m(s);
    CHECK(m.travel_model() == mission::TravelModel::Visibility);
    check_legs(m, solve_and_verify(m));
  }
}

TEST_CASE("visibility distances are metric and no shorter than straight lines", "[routing][interop]") {
  const mission::Mission m(interop::import_uxas(uxas_dir("firefight")).scenario);
  std::vector<Point> pts;
  for (int v = 0; v < m.vehicle_count(); ++v) pts.push_back(m.vehicle(v).position);
  for (int t = 0; t < m.task_count(); ++t)
    for (const auto& o : m.options(t, m.eligible_vehicles(t).front())) pts.push_back(o.entry);
  for (Point a : pts) {
    for (Point b : pts) {
      const double d = m.travel_distance(a, b);
      CHECK(d >= mission::distance(a, b) - 1e-9);
      CHECK(d == Approx(m.travel_distance(b, a)));
      for (Point c : {pts[0], pts[5], pts[9]}) CHECK(d <= m.travel_distance(a, c) + m.travel_distance(c, b) + 1e-6);
    }
  }
}

#ifdef SPAPLAN_HAVE_OMPL
TEST_CASE("dubins legs turn at the vehicle's turn radius", "[routing][dubins]") {
  CHECK(mission::turn_radius(22, 20) == Approx(22.0 * 22.0 / (9.80665 * std::tan(20 * std::numbers::pi / 180))));
  const char* json = R"({"name": "turns", "spec": "l", "travel": "dubins",
    "vehicles": [{"id": "v", "position": [0, 0], "speed": 20, "max_bank": 30, "heading": 90}],
    "tasks": [{"id": "l", "kind": "line", "path": [[1000, 0], [2000, 0]]}]})";
  mission::Scenario s = parse(json);
  const mission::Mission east(s);
  CHECK(east.travel_model() == mission::TravelModel::Dubins);
  const Point start{0, 0}, fwd{1000, 0}, rev{2000, 0};
  // Heading east, into the line's forward direction: straight ahead.
  CHECK(east.travel_distance(0, start, fwd) == Approx(1000));
  // Into the reverse direction (entering at x = 2000 heading west): a
  // U-turn's worth longer than the straight line.
  const double r = mission::turn_radius(20, 30);
  CHECK(east.travel_distance(0, start, rev) > 2000 + 2 * r);
  CHECK(east.travel_distance(start, rev) == Approx(2000));  // the vehicle-free distance stays straight
  // The flown path: samples of the curve, ending at the entry.
  const std::vector<Point> path = east.travel_path(0, start, rev);
  CHECK(path.size() > 4);
  CHECK(path.front() == start);
  CHECK(path.back() == rev);
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i) len += mission::distance(path[i - 1], path[i]);
  CHECK(len == Approx(east.travel_distance(0, start, rev)).epsilon(0.01));  // chords are a little shorter

  // Heading north instead: a quarter turn to the right first.
  s.vehicles[0].heading = 0;
  const mission::Mission north(s);
  CHECK(north.travel_distance(0, start, fwd) > 1000);
  CHECK(north.travel_distance(0, start, fwd) < 1000 + std::numbers::pi * r);
  const schedule::Plan plan = solve_and_verify(north);
  CHECK(plan.cost > 1000.0 / 20);
}

TEST_CASE("dubins plans of the UxAS examples verify and avoid the zones", "[routing][dubins][interop]") {
  for (const char* name : {"firefight", "heatmap-temporal"}) {
    INFO(name);
    mission::Scenario s = interop::import_uxas(uxas_dir(name)).scenario;
    const mission::Mission vis(s);
    s.travel = mission::TravelModel::Dubins;
    const mission::Mission m(s);
    const schedule::Plan plan = solve_and_verify(m);
    check_legs(m, plan);
    // Turns cost time: never cheaper than the visibility plan's optimum.
    const schedule::Plan fast = solve_and_verify(vis);
    CHECK(plan.cost >= fast.cost - 1e-6);
  }
}
#endif
