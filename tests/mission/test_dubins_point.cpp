// Dubins legs to a point without a heading (mission/src/dubins_point.cpp):
// the arrival heading chosen is the one of the shortest path, checked
// against a dense sweep of arrival headings with OMPL's own lengths.
#include <catch2/catch.hpp>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include <cmath>
#include <numbers>

#include "routing.hpp"

using namespace spaplan::mission;
using routing::Pose;

namespace {

double best_by_sweep(Pose a, Point b, double r) {
  double best = INFINITY;
  for (int k = 0; k < 720; ++k)
    best = std::min(best, routing::dubins_length(a, {b, k * std::numbers::pi / 360}, r));
  return best;
}

}  // namespace

TEST_CASE("dubins to a point: straight ahead needs no turn") {
  const Pose a{{0, 0}, 0};
  CHECK(routing::free_arrival_yaw(a, {100, 0}, 20) == Approx(0).margin(1e-12));
  CHECK(routing::dubins_length(a, {{100, 0}, routing::free_arrival_yaw(a, {100, 0}, 20)}, 20) == Approx(100));
}

TEST_CASE("dubins to a point: a point behind costs a turn") {
  // Heading east, the point 100 m west: at least a half turn of radius 50.
  const Pose a{{0, 0}, 0};
  const double len = routing::dubins_length(a, {{-100, 0}, routing::free_arrival_yaw(a, {-100, 0}, 50)}, 50);
  CHECK(len > 100 + 50 * std::numbers::pi / 2);
  CHECK(len == Approx(best_by_sweep(a, {-100, 0}, 50)).epsilon(1e-3));
}

TEST_CASE("dubins to a point: no arrival heading gives a shorter path") {
  if (!routing::have_dubins()) return;
  rc::prop("free_arrival_yaw is the best arrival heading", [] {
    const double r = *rc::gen::inRange(1, 200);
    const double yaw = *rc::gen::inRange(0, 628) / 100.0;
    const Point b{*rc::gen::inRange(-600, 600) * 1.0, *rc::gen::inRange(-600, 600) * 1.0};
    RC_PRE(std::hypot(b.x, b.y) > 1e-6);
    const Pose a{{0, 0}, yaw};
    const double chosen = routing::dubins_length(a, {b, routing::free_arrival_yaw(a, b, r)}, r);
    const double sweep = best_by_sweep(a, b, r);
    // The sweep's step (0.5 degree) can only miss the optimum from above.
    RC_ASSERT(chosen <= sweep + 1e-6 * std::max(1.0, sweep));
    RC_ASSERT(chosen >= std::hypot(b.x, b.y) - 1e-9);
  });
}
