// The map picture's parts (map.cpp: the frame and set-up; map_layers.cpp:
// the layers). Private to render/.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spaplan/render/render.hpp"
#include "svg_writer.hpp"

namespace spaplan::render::map_detail {

using detail::Attrs;
using detail::box;
using detail::cat;
using detail::num;
using detail::segment;
using detail::P;
using mission::Point;
using mission::TaskKind;

constexpr double kMargin = 16;    // px around everything
constexpr double kTitleH = 56;    // px above the plot
constexpr double kLegendW = 200;  // px of the legend panel
constexpr double kLabelFont = 12;
constexpr const char* kTaskInk = "#333333";
constexpr const char* kZoneInk = "#C00000";

// The looks the map and its legend share (each adds its own to them).
inline const Attrs kAreaLook = {{"fill", "#8C8C8C"}, {"fill-opacity", "0.25"}, {"stroke", "#555555"}};
inline const Attrs kLineTaskLook = {{"stroke", "#555555"}, {"stroke-width", "5"}, {"stroke-opacity", "0.35"}};
inline const Attrs kLoiterTaskLook = {{"fill", "none"}, {"stroke", "#555555"}, {"stroke-width", "1.5"}};
inline const Attrs kZoneLook = {{"fill", "#E03030"}, {"fill-opacity", "0.15"}, {"stroke", kZoneInk}};
inline const Attrs kFlownLook = {{"stroke-width", "1.2"}, {"stroke-dasharray", "5 3"}};  // after the stroke

struct Box {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = std::numeric_limits<double>::infinity();
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = -std::numeric_limits<double>::infinity();
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  void add(Point p) { add(p.x, p.y); }
  bool empty() const { return !(x0 <= x1); }
};

// World metres to picture px, y flipped so north is up.
struct Frame {
  double s = 1;    // px per metre
  double wx0 = 0;  // world x at the plot's left edge
  double wy1 = 0;  // world y at the plot's top edge
  double px0 = 0;  // plot's left edge, px
  double py0 = 0;  // plot's top edge, px
  P operator()(Point p) const { return {px0 + (p.x - wx0) * s, py0 + (wy1 - p.y) * s}; }
  P operator()(double x, double y) const { return (*this)(Point{x, y}); }
};

struct Rect {
  double x0, y0, x1, y1;
  bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

inline Rect around(P c, double r) { return {c.x - r, c.y - r, c.x + r, c.y + r}; }

// Where a label goes: its anchor point and SVG text-anchor.
struct Spot {
  double x, y;
  const char* anchor;
};

// Greedy label placement: the first of eight spots around the anchor that
// hits no earlier label or marker, then the same farther out. Paths are soft
// obstacles: avoided when some spot allows it, else ignored (a label on a
// line beats one far from its marker). Deterministic and good enough for the
// few dozen labels of a mission.
class Labeller {
 public:
  explicit Labeller(Rect bounds) : bounds_(bounds) {}
  void block(Rect r) { taken_.push_back(r); }
  // A polyline as small boxes every few px.
  void soft_block(const std::vector<P>& pts) {
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const double len = std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
      const int n = std::max(1, static_cast<int>(len / 4));
      for (int k = 0; k <= n; ++k) {
        const double u = static_cast<double>(k) / n;
        soft_.push_back(
            around({pts[i - 1].x + u * (pts[i].x - pts[i - 1].x), pts[i - 1].y + u * (pts[i].y - pts[i - 1].y)}, 1.5));
      }
    }
  }

  Spot place(P at, double clearance, const std::string& text, double fs) {
    if (auto s = try_place(at, clearance, text, fs, true)) return *s;
    if (auto s = try_place(at, clearance, text, fs, false)) return *s;
    const Spot first{at.x + clearance + 2, at.y + fs * 0.35, "start"};
    taken_.push_back(extent(first, detail::text_width(text, fs), fs));
    return first;
  }

 private:
  std::optional<Spot> try_place(P at, double clearance, const std::string& text, double fs, bool avoid_soft) {
    const double w = detail::text_width(text, fs);
    auto hits = [](const std::vector<Rect>& v, const Rect& b) {
      return std::any_of(v.begin(), v.end(), [&](const Rect& t) { return t.overlaps(b); });
    };
    for (double r : {clearance, clearance * 2 + 4, clearance * 3 + 10}) {
      const double d = r * 0.7071;
      const Spot cands[] = {
          {at.x + r + 2, at.y + fs * 0.35, "start"},
          {at.x + d, at.y - d, "start"},
          {at.x - d, at.y - d, "end"},
          {at.x - r - 2, at.y + fs * 0.35, "end"},
          {at.x + d, at.y + d + fs * 0.7, "start"},
          {at.x - d, at.y + d + fs * 0.7, "end"},
          {at.x, at.y - r - 3, "middle"},
          {at.x, at.y + r + fs, "middle"},
      };
      for (const Spot& c : cands) {
        Rect box = extent(c, w, fs);
        if (box.x0 < bounds_.x0 || box.x1 > bounds_.x1 || box.y0 < bounds_.y0 || box.y1 > bounds_.y1) continue;
        if (hits(taken_, box) || (avoid_soft && hits(soft_, box))) continue;
        taken_.push_back(box);
        return c;
      }
    }
    return std::nullopt;
  }

  static Rect extent(const Spot& s, double w, double fs) {
    double x0 = s.anchor[0] == 's' ? s.x : s.anchor[0] == 'e' ? s.x - w : s.x - w / 2;
    return {x0 - 1, s.y - fs * 0.8, x0 + w + 1, s.y + fs * 0.25};
  }
  Rect bounds_;
  std::vector<Rect> taken_;
  std::vector<Rect> soft_;
};

// Text with a white halo, readable over paths.
inline Attrs label_attrs(const Spot& s, double fs, const char* cls, const char* fill = kTaskInk) {
  return {{"class", cls},           {"x", num(s.x)},           {"y", num(s.y)},
          {"font-size", num(fs)},   {"text-anchor", s.anchor}, {"fill", fill},
          {"stroke", "#FFFFFF"},    {"stroke-width", "3"},     {"stroke-linejoin", "round"},
          {"paint-order", "stroke"}};
}

inline std::vector<P> to_px(const Frame& f, const std::vector<Point>& pts) {
  std::vector<P> out;
  out.reserve(pts.size());
  for (const Point& p : pts) out.push_back(f(p));
  return out;
}

inline std::string task_summary(const schedule::Plan& plan) {
  return fmt::format("method {}, {} cost {:.2f}, status {}", plan.method, mission::to_string(plan.objective), plan.cost,
                     schedule::to_string(plan.status));
}

// A small triangle pointing from a to b, centred on their midpoint.
inline std::vector<P> arrow_head(P a, P b, double size) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  const double ux = dx / len, uy = dy / len;
  const P m{(a.x + b.x) / 2, (a.y + b.y) / 2};
  return {{m.x + ux * size, m.y + uy * size},
          {m.x - ux * size * 0.6 - uy * size * 0.6, m.y - uy * size * 0.6 + ux * size * 0.6},
          {m.x - ux * size * 0.6 + uy * size * 0.6, m.y - uy * size * 0.6 - ux * size * 0.6}};
}

// Past the eight palette colours, routes repeat a colour: dash them apart.
inline Attrs route_style(int v, Attrs a) {
  if (v >= 8) a.push_back({"stroke-dasharray", v >= 16 ? "2 3" : "8 3"});
  return a;
}

inline std::vector<P> triangle(P c, double r) {
  return {{c.x, c.y - r}, {c.x + r * 0.866, c.y + r * 0.5}, {c.x - r * 0.866, c.y + r * 0.5}};
}

inline std::vector<P> diamond(P c, double r) { return {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}}; }

// Scale bar lengths are 1/2/5 x 10^k, so km and m values are whole numbers
// above one metre.
inline std::string length_label(double metres) {
  if (metres >= 1000) return fmt::format("{:.0f} km", metres / 1000);
  if (metres >= 1) return fmt::format("{:.0f} m", metres);
  return fmt::format("{:g} m", metres);
}

// Which vehicle flies a task, with the option it uses (for sweeps and rings).
struct Flown {
  int vehicle = -1;
  int option = 0;
};

// Legend entries, shown only when the picture has such a thing.
enum LegendKind { kPoint, kLine, kArea, kLoiterTask, kZone, kLoiter, kSync, kStart, kLegendKinds };

// One map picture, drawn layer by layer (map_layers.cpp) on a frame and a
// label placer set up once (map.cpp).
class MapPainter {
 public:
  MapPainter(const schedule::Problem& problem, const schedule::Plan& plan_in, const MapOptions& options);
  std::string paint();

 private:
  // The layers, bottom to top; those that place labels or keep them off
  // what they draw take the label placer.
  void zones(detail::SvgWriter& w);
  void tasks(detail::SvgWriter& w, Labeller& lab);
  void routes(detail::SvgWriter& w, Labeller& lab);
  void loiters(detail::SvgWriter& w, Labeller& lab);
  void markers(detail::SvgWriter& w, Labeller& lab);
  void labels(detail::SvgWriter& w, Labeller& lab);
  void scale_and_north(detail::SvgWriter& w);
  void legend(detail::SvgWriter& w);
  const mission::TaskOption* option_of(int t, int v, int opt) const;

  const schedule::Problem& p;
  const schedule::Plan plan;  // with waypoints
  const mission::Mission& m;
  const mission::Scenario& sc;
  const MapOptions& o;
  // The frame: world metres to plot pixels.
  Frame f;
  Rect plot{0, 0, 0, 0};
  double s = 1, ww = 0, plot_w = 0, plot_h = 0;
  std::vector<std::vector<Flown>> flown;          // by task
  std::vector<std::pair<int, int>> atom_where;    // atom -> (vehicle, option)
  std::vector<P> rings;                           // synchronized start points, one ring each
  bool has[kLegendKinds] = {};
  std::optional<detail::SvgWriter> w_;
  std::optional<Labeller> lab_;
};

}  // namespace spaplan::render::map_detail
