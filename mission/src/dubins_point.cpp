// The shortest path of a Dubins vehicle from a pose to a point whose arrival
// heading is free (a point task has none). Such a path is a turn followed by
// a straight line (CS) or two turns the opposite way (CC) (Bui, Soueres,
// Boissonnat and Laumond, "Shortest path synthesis for Dubins nonholonomic
// robot", ICRA 1994); every candidate of both families is a real path, and
// the arrival heading of the shortest is what we need: the leg is then an
// ordinary Dubins leg to that pose (OMPL), whose path and length agree.
#include <cmath>
#include <numbers>
#include <optional>

#include "routing.hpp"

namespace spaplan::mission::routing {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

double wrap(double a) {  // into [0, 2 pi)
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

struct Candidate {
  double length = 0;
  double heading = 0;  // on arrival, local frame
};

void keep(std::optional<Candidate>& best, Candidate c) {
  if (!best || c.length < best->length) best = c;
}

// The vehicle at the origin heading along +x; s = +1 turns left first
// (circle centre (0, r)), s = -1 right (centre (0, -r)). Mirroring y by s
// makes the right turns the left ones.
void turn_straight(double x, double y, double r, double s, std::optional<Candidate>& best) {
  const double my = s * y;
  const double d = std::hypot(x, my - r);
  if (d < r) return;  // inside the turning circle: no tangent to it
  const double phi = std::atan2(my - r, x);
  const double alpha = phi - std::acos(r / d);  // tangent point, angle about the centre
  const double arc = wrap(alpha + std::numbers::pi / 2);
  keep(best, {r * arc + std::sqrt(std::max(0.0, d * d - r * r)), s * (alpha + std::numbers::pi / 2)});
}

// A turn one way (left for s = +1) by u, then the other way onto the point.
void turn_turn(double x, double y, double r, double s, std::optional<Candidate>& best) {
  const double my = s * y;
  // First circle's centre c1 = (0, r); the second's c2 lies at 2r from c1
  // and at r from the point.
  const double px = x, py = my - r;  // the point relative to c1
  const double D = std::hypot(px, py);
  if (D < r || D > 3 * r || D == 0) return;
  const double a = (4 * r * r - r * r + D * D) / (2 * D);  // along c1 -> point, from c1
  const double h2 = 4 * r * r - a * a;
  if (h2 < 0) return;
  const double h = std::sqrt(h2);
  const double ux = px / D, uy = py / D;
  for (double side : {1.0, -1.0}) {
    const double cx = a * ux - side * h * uy, cy = a * uy + side * h * ux;  // c2 relative to c1
    const double theta = std::atan2(cy, cx);  // where the turns switch, about c1
    const double u = wrap(theta + std::numbers::pi / 2);  // left turn from angle -pi/2
    // On c2, turning right (clockwise) from the switch point (angle theta +
    // pi about c2) to the point.
    const double psi = std::atan2(py - cy, px - cx);
    const double v = wrap(theta + std::numbers::pi - psi);
    keep(best, {r * (u + v), s * (psi - std::numbers::pi / 2)});
  }
}

}  // namespace

double free_arrival_yaw(Pose a, Point b, double radius) {
  const double dx = b.x - a.p.x, dy = b.y - a.p.y;
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double x = c * dx + s * dy, y = -s * dx + c * dy;  // local frame
  if (!(radius > 0)) return a.yaw + std::atan2(y, x);
  std::optional<Candidate> best;
  for (double side : {1.0, -1.0}) {
    turn_straight(x, y, radius, side, best);
    turn_turn(x, y, radius, side, best);
  }
  if (!best) return a.yaw + std::atan2(y, x);  // not reached: a CS path always exists
  return a.yaw + best->heading;
}

}  // namespace spaplan::mission::routing
