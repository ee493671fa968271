// Internal: a tiny SVG writer and the helpers both pictures share.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::render::detail {

// A point in picture coordinates (px, y down).
struct P {
  double x = 0;
  double y = 0;
};

// Fixed formatting so the bytes never depend on the locale or on -0.
std::string num(double v);
std::string points_attr(const std::vector<P>& pts);  // "x,y x,y ..."
std::string path_d(const std::vector<P>& pts, bool closed = false);

// Round lengths: the largest 1/2/5 x 10^k not above x, the smallest not below.
double nice_floor(double x);
double nice_ceil(double x);

// Rough text extent for label placement (no font metrics at hand).
double text_width(std::string_view s, double font_size);

// Black or white, whichever reads better on the fill "#RRGGBB".
const char* ink_on(const std::string& fill);

using Attrs = std::vector<std::pair<std::string, std::string>>;

// Attribute lists joined in order (an element's attributes are written in
// the order given: identity, then geometry, then look).
inline Attrs cat(Attrs a, const Attrs& b, const Attrs& c = {}, const Attrs& d = {}) {
  for (const Attrs* more : {&b, &c, &d}) a.insert(a.end(), more->begin(), more->end());
  return a;
}
// The geometry of a <rect> and of a <line>.
inline Attrs box(std::string x, std::string y, std::string width, std::string height) {
  return {{"x", std::move(x)}, {"y", std::move(y)}, {"width", std::move(width)}, {"height", std::move(height)}};
}
inline Attrs segment(std::string x1, std::string y1, std::string x2, std::string y2) {
  return {{"x1", std::move(x1)}, {"y1", std::move(y1)}, {"x2", std::move(x2)}, {"y2", std::move(y2)}};
}

class SvgWriter {
 public:
  SvgWriter(double width, double height);
  void open(std::string_view tag, const Attrs& a = {});
  void close();
  void leaf(std::string_view tag, const Attrs& a);
  void text(std::string_view content, const Attrs& a);
  void raw(std::string_view s);  // trusted markup (defs), indented as is
  std::string finish();

 private:
  void indent();
  void start_tag(std::string_view tag, const Attrs& a);
  std::string out_;
  std::vector<std::string> stack_;
};

// The atom index of every scheduled objective, by plan vehicle then flight
// order (-1 when it matches none).
std::vector<std::vector<int>> objective_atoms(const schedule::Problem& p, const schedule::Plan& plan);

// The plan with waypoints, added when a plan file came without them.
schedule::Plan with_waypoints(const schedule::Problem& p, const schedule::Plan& plan);

}  // namespace spaplan::render::detail
