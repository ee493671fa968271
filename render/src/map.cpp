// The map picture: tasks, keep-out zones, vehicle paths with loiters and
// synchronized starts, legend, scale bar (after Figure 3 of Nguyen et al.).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "spaplan/render/render.hpp"
#include "svg_writer.hpp"

namespace spaplan::render {

namespace {

using detail::Attrs;
using detail::num;
using detail::P;
using mission::Point;
using mission::TaskKind;

constexpr double kMargin = 16;    // px around everything
constexpr double kTitleH = 56;    // px above the plot
constexpr double kLegendW = 200;  // px of the legend panel
constexpr double kLabelFont = 12;
constexpr const char* kTaskInk = "#333333";
constexpr const char* kZoneInk = "#C00000";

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

Rect around(P c, double r) { return {c.x - r, c.y - r, c.x + r, c.y + r}; }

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
Attrs label_attrs(const Spot& s, double fs, const char* cls, const char* fill = kTaskInk) {
  return {{"class", cls},           {"x", num(s.x)},           {"y", num(s.y)},
          {"font-size", num(fs)},   {"text-anchor", s.anchor}, {"fill", fill},
          {"stroke", "#FFFFFF"},    {"stroke-width", "3"},     {"stroke-linejoin", "round"},
          {"paint-order", "stroke"}};
}

std::vector<P> to_px(const Frame& f, const std::vector<Point>& pts) {
  std::vector<P> out;
  out.reserve(pts.size());
  for (const Point& p : pts) out.push_back(f(p));
  return out;
}

std::string task_summary(const schedule::Plan& plan) {
  return fmt::format("method {}, {} cost {:.2f}, status {}", plan.method, mission::to_string(plan.objective), plan.cost,
                     schedule::to_string(plan.status));
}

// A small triangle pointing from a to b, centred on their midpoint.
std::vector<P> arrow_head(P a, P b, double size) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  const double ux = dx / len, uy = dy / len;
  const P m{(a.x + b.x) / 2, (a.y + b.y) / 2};
  return {{m.x + ux * size, m.y + uy * size},
          {m.x - ux * size * 0.6 - uy * size * 0.6, m.y - uy * size * 0.6 + ux * size * 0.6},
          {m.x - ux * size * 0.6 + uy * size * 0.6, m.y - uy * size * 0.6 - ux * size * 0.6}};
}

// Past the eight palette colours, routes repeat a colour: dash them apart.
Attrs route_style(int v, Attrs a) {
  if (v >= 8) a.push_back({"stroke-dasharray", v >= 16 ? "2 3" : "8 3"});
  return a;
}

std::vector<P> triangle(P c, double r) {
  return {{c.x, c.y - r}, {c.x + r * 0.866, c.y + r * 0.5}, {c.x - r * 0.866, c.y + r * 0.5}};
}

std::vector<P> diamond(P c, double r) { return {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}}; }

// Scale bar lengths are 1/2/5 x 10^k, so km and m values are whole numbers
// above one metre.
std::string length_label(double metres) {
  if (metres >= 1000) return fmt::format("{:.0f} km", metres / 1000);
  if (metres >= 1) return fmt::format("{:.0f} m", metres);
  return fmt::format("{:g} m", metres);
}

}  // namespace

std::string render_svg_map(const schedule::Problem& p, const schedule::Plan& plan_in, const MapOptions& o) {
  const schedule::Plan plan = detail::with_waypoints(p, plan_in);
  const auto& m = p.m();
  const auto& sc = m.scenario();

  // --- extent of everything drawn, in metres
  Box box;
  for (const auto& v : sc.vehicles) box.add(v.position);
  for (const auto& t : sc.tasks) {
    box.add(t.position.x - t.radius, t.position.y - t.radius);
    box.add(t.position.x + t.radius, t.position.y + t.radius);
    for (const auto& q : t.path) box.add(q);
    for (const auto& q : t.polygon) box.add(q);
  }
  for (const auto& z : sc.keep_out)
    for (const auto& q : z.polygon) box.add(q);
  for (const auto& vp : plan.vehicles)
    for (const auto& w : vp.waypoints) box.add(w.x, w.y);
  for (const auto& tr : o.tracks)
    for (const auto& q : tr.points) box.add(q);
  if (box.empty()) box.add(0, 0);
  double ww = box.x1 - box.x0, wh = box.y1 - box.y0;
  const double big = std::max({ww, wh, 1.0});
  // A degenerate (all on a line) mission still gets a readable band.
  const double min_side = 0.3 * big;
  if (ww < min_side) box.x0 -= (min_side - ww) / 2, box.x1 += (min_side - ww) / 2, ww = min_side;
  if (wh < min_side) box.y0 -= (min_side - wh) / 2, box.y1 += (min_side - wh) / 2, wh = min_side;
  const double pad = 0.07 * big;
  box.x0 -= pad, box.x1 += pad, box.y0 -= pad, box.y1 += pad;
  ww += 2 * pad, wh += 2 * pad;

  // --- layout: title on top, plot, legend panel on the right
  const double legend_w = o.legend ? kLegendW : 0;
  double plot_w = std::max(200.0, o.width - 2 * kMargin - legend_w);
  double s = plot_w / ww;
  double plot_h = wh * s;
  const double max_plot_h = std::max(150.0, o.max_height - kTitleH - kMargin);
  if (plot_h > max_plot_h) {
    s = max_plot_h / wh;
    plot_h = max_plot_h;
    plot_w = ww * s;
  }
  Frame f{s, box.x0, box.y1, kMargin, kTitleH};
  const Rect plot{f.px0, f.py0, f.px0 + plot_w, f.py0 + plot_h};

  // Which vehicle flies each task, with the option used (for sweeps and rings).
  struct Flown {
    int vehicle = -1;
    int option = 0;
  };
  const auto atoms = detail::objective_atoms(p, plan);
  std::vector<std::vector<Flown>> flown(m.task_count());
  std::vector<std::pair<int, int>> atom_where(p.atom_count(), {-1, 0});  // atom -> (vehicle, option)
  for (std::size_t pv = 0; pv < plan.vehicles.size(); ++pv) {
    int v = m.vehicle_index(plan.vehicles[pv].id);
    for (std::size_t k = 0; k < plan.vehicles[pv].schedule.size(); ++k) {
      const auto& so = plan.vehicles[pv].schedule[k];
      int t = m.task_index(so.task);
      if (t < 0 || v < 0) continue;
      flown[t].push_back({v, so.option});
      if (atoms[pv][k] >= 0) atom_where[atoms[pv][k]] = {v, so.option};
    }
  }
  auto option_of = [&](int t, int v, int opt) -> const mission::TaskOption* {
    if (t < 0 || v < 0) return nullptr;
    const auto& opts = m.options(t, v);
    return opt >= 0 && opt < static_cast<int>(opts.size()) ? &opts[opt] : nullptr;
  };

  // Synchronized start points (several vehicles at one task: one ring).
  std::vector<P> rings;
  for (const auto& si : sync_instants(p, plan))
    for (int a : si.atoms) {
      auto [v, opt] = atom_where[a];
      const auto* op = option_of(p.atoms[a].task, v, opt);
      if (!op) continue;
      P q = f(op->entry);
      if (std::none_of(rings.begin(), rings.end(), [&](P r) { return std::hypot(r.x - q.x, r.y - q.y) < 1; }))
        rings.push_back(q);
    }

  // Legend entries shown only when the picture has such a thing.
  bool has[8] = {};
  enum { kPoint, kLine, kArea, kLoiterTask, kZone, kLoiter, kSync, kStart };
  has[kStart] = !sc.vehicles.empty();
  has[kZone] = !sc.keep_out.empty();
  has[kSync] = !rings.empty();
  for (const auto& vp : plan.vehicles)
    for (const auto& wp : vp.waypoints) has[kLoiter] = has[kLoiter] || wp.kind == "loiter";
  for (const auto& t : sc.tasks) {
    has[t.kind == TaskKind::Point  ? kPoint
        : t.kind == TaskKind::Line ? kLine
        : t.kind == TaskKind::Area ? kArea
                                   : kLoiterTask] = true;
  }

  const int nveh = static_cast<int>(plan.vehicles.size());
  const double legend_h = 40 + 20.0 * nveh + 30 + 20.0 * 8;
  const double height = std::max(kTitleH + plot_h + kMargin, kTitleH + legend_h + kMargin);
  const double width = kMargin + plot_w + (o.legend ? 20 + legend_w : 0) + kMargin;

  detail::SvgWriter w(width, height);
  w.raw(
      "  <defs>\n"
      "    <pattern id=\"hatch\" patternUnits=\"userSpaceOnUse\" width=\"8\" height=\"8\" "
      "patternTransform=\"rotate(45)\">\n"
      "      <line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" stroke=\"#C00000\" stroke-width=\"2\" "
      "stroke-opacity=\"0.55\"/>\n"
      "    </pattern>\n"
      "  </defs>\n");
  w.leaf("rect", {{"x", "0"}, {"y", "0"}, {"width", num(width)}, {"height", num(height)}, {"fill", "#FFFFFF"}});
  w.text(sc.name.empty() ? plan.scenario : sc.name,
         {{"class", "title"}, {"x", num(kMargin)}, {"y", "24"}, {"font-size", "18"}, {"font-weight", "bold"}});
  w.text(task_summary(plan), {{"class", "subtitle"}, {"x", num(kMargin)}, {"y", "44"}, {"font-size", "13"}});

  w.leaf("rect", {{"class", "frame"},
                  {"x", num(plot.x0)},
                  {"y", num(plot.y0)},
                  {"width", num(plot_w)},
                  {"height", num(plot_h)},
                  {"fill", "#FAFAFA"},
                  {"stroke", "#BBBBBB"}});

  Labeller lab({plot.x0 + 2, plot.y0 + 2, plot.x1 - 2, plot.y1 - 2});

  // --- keep-out zones: translucent red with a hatch, under everything
  w.open("g", {{"id", "zones"}});
  for (const auto& z : sc.keep_out) {
    std::string pts = detail::points_attr(to_px(f, z.polygon));
    w.leaf("polygon", {{"class", "keep-out"},
                       {"data-zone", z.id},
                       {"points", pts},
                       {"fill", "#E03030"},
                       {"fill-opacity", "0.15"},
                       {"stroke", kZoneInk},
                       {"stroke-width", "1.5"}});
    w.leaf("polygon", {{"class", "keep-out-hatch"}, {"points", pts}, {"fill", "url(#hatch)"}, {"stroke", "none"}});
  }
  w.close();

  // --- tasks (markers later, above the paths)
  w.open("g", {{"id", "tasks"}});
  for (int t = 0; t < m.task_count(); ++t) {
    const auto& task = m.task(t);
    switch (task.kind) {
      case TaskKind::Area: {
        w.leaf("polygon", {{"class", "task task-area"},
                           {"data-task", task.id},
                           {"points", detail::points_attr(to_px(f, task.polygon))},
                           {"fill", "#8C8C8C"},
                           {"fill-opacity", "0.25"},
                           {"stroke", "#555555"},
                           {"stroke-width", "1.2"}});
        // The sweep flown (or the first option when nobody flies it), thin
        // under the route, so the lanes show even where the route is on top.
        const mission::TaskOption* op = nullptr;
        if (!flown[t].empty()) op = option_of(t, flown[t].front().vehicle, flown[t].front().option);
        for (int v = 0; !op && v < m.vehicle_count(); ++v)
          if (m.eligible(t, v) && !m.options(t, v).empty()) op = &m.options(t, v).front();
        if (op && op->path.size() > 1)
          w.leaf("path", {{"class", "sweep"},
                          {"data-task", task.id},
                          {"d", detail::path_d(to_px(f, op->path))},
                          {"fill", "none"},
                          {"stroke", "#555555"},
                          {"stroke-width", "0.8"},
                          {"stroke-dasharray", "3 2"}});
        break;
      }
      case TaskKind::Line:
        lab.soft_block(to_px(f, task.path));
        w.leaf("polyline", {{"class", "task task-line"},
                            {"data-task", task.id},
                            {"points", detail::points_attr(to_px(f, task.path))},
                            {"fill", "none"},
                            {"stroke", "#555555"},
                            {"stroke-width", "5"},
                            {"stroke-opacity", "0.35"},
                            {"stroke-linecap", "round"},
                            {"stroke-linejoin", "round"}});
        break;
      case TaskKind::Loiter:
        w.leaf("circle", {{"class", "task task-loiter"},
                          {"data-task", task.id},
                          {"cx", num(f(task.position).x)},
                          {"cy", num(f(task.position).y)},
                          {"r", num(std::max(task.radius * s, 4.0))},
                          {"fill", "none"},
                          {"stroke", "#555555"},
                          {"stroke-width", "1.5"},
                          {"stroke-dasharray", "5 3"}});
        break;
      case TaskKind::Point:
        break;
    }
  }
  w.close();

  // --- routes: travel and task legs of each vehicle as one path
  w.open("g", {{"id", "routes"}, {"fill", "none"}, {"stroke-linejoin", "round"}, {"stroke-linecap", "round"}});
  for (const auto& vp : plan.vehicles) {
    const std::string colour = vehicle_colour(m.vehicle_index(vp.id));
    std::vector<P> pts;
    for (const auto& wp : vp.waypoints)
      if (wp.kind != "loiter") pts.push_back(f(wp.x, wp.y));
    lab.soft_block(pts);
    w.leaf("path", route_style(m.vehicle_index(vp.id), {{"class", "route"},
                                                        {"data-vehicle", vp.id},
                                                        {"d", detail::path_d(pts)},
                                                        {"stroke", colour},
                                                        {"stroke-width", "2.2"},
                                                        {"stroke-opacity", "0.9"}}));
  }
  w.close();
  // --- flown tracks (MapOptions::tracks): thin dashed lines over the routes
  if (!o.tracks.empty()) {
    w.open("g", {{"id", "tracks"}, {"fill", "none"}, {"stroke-linejoin", "round"}});
    for (const auto& tr : o.tracks) {
      if (tr.points.size() < 2) continue;
      w.leaf("path", {{"class", "flown"},
                      {"data-vehicle", tr.vehicle},
                      {"d", detail::path_d(to_px(f, tr.points))},
                      {"stroke", vehicle_colour(std::max(0, m.vehicle_index(tr.vehicle)))},
                      {"stroke-width", "1.2"},
                      {"stroke-dasharray", "5 3"}});
    }
    w.close();
  }
  if (o.arrows) {
    w.open("g", {{"id", "arrows"}});
    for (const auto& vp : plan.vehicles) {
      const std::string colour = vehicle_colour(m.vehicle_index(vp.id));
      for (std::size_t i = 1; i < vp.waypoints.size(); ++i) {
        if (vp.waypoints[i].kind != "travel") continue;
        P a = f(vp.waypoints[i - 1].x, vp.waypoints[i - 1].y), b = f(vp.waypoints[i].x, vp.waypoints[i].y);
        if (std::hypot(b.x - a.x, b.y - a.y) < 60) continue;
        w.leaf("polygon", {{"class", "arrow"}, {"points", detail::points_attr(arrow_head(a, b, 6))}, {"fill", colour}});
      }
    }
    w.close();
  }

  // --- loiter patterns (waypoints of kind "loiter"), one polygon each, above
  // the routes since they are small at map scale
  w.open("g", {{"id", "loiters"}});
  for (std::size_t pv = 0; pv < plan.vehicles.size(); ++pv) {
    const auto& vp = plan.vehicles[pv];
    const std::string colour = vehicle_colour(m.vehicle_index(vp.id));
    const auto& wps = vp.waypoints;
    for (std::size_t i = 0; i < wps.size();) {
      if (wps[i].kind != "loiter") {
        ++i;
        continue;
      }
      // The pattern starts at the waypoint before the run (the entry point).
      std::vector<P> poly;
      if (i > 0) poly.push_back(f(wps[i - 1].x, wps[i - 1].y));
      const std::string task = wps[i].task;
      while (i < wps.size() && wps[i].kind == "loiter" && wps[i].task == task)
        poly.push_back(f(wps[i].x, wps[i].y)), ++i;
      Box pb;
      for (P q : poly) pb.add(q.x, q.y);
      lab.block({pb.x0, pb.y0, pb.x1, pb.y1});  // keep labels off the pattern
      w.leaf("polygon", {{"class", "loiter"},
                         {"data-vehicle", vp.id},
                         {"data-task", task},
                         {"points", detail::points_attr(poly)},
                         {"fill", colour},
                         {"fill-opacity", "0.25"},
                         {"stroke", colour},
                         {"stroke-width", "1.6"},
                         {"stroke-linejoin", "round"}});
      // A loiter of a few seconds is a speck at map scale: ring it.
      if (pb.x1 - pb.x0 < 6 && pb.y1 - pb.y0 < 6)
        w.leaf("circle", {{"class", "loiter-mark"},
                          {"data-vehicle", vp.id},
                          {"cx", num(poly.front().x)},
                          {"cy", num(poly.front().y)},
                          {"r", "5"},
                          {"fill", "none"},
                          {"stroke", colour},
                          {"stroke-width", "1.6"},
                          {"stroke-dasharray", "2 2"}});
    }
  }
  w.close();

  // --- markers above the paths; they block label spots
  w.open("g", {{"id", "markers"}});
  for (int t = 0; t < m.task_count(); ++t) {
    const auto& task = m.task(t);
    if (task.kind == TaskKind::Point) {
      P c = f(task.position);
      w.leaf("polygon", {{"class", "task task-point"},
                         {"data-task", task.id},
                         {"points", detail::points_attr(diamond(c, 6))},
                         {"fill", kTaskInk},
                         {"stroke", "#FFFFFF"},
                         {"stroke-width", "1"}});
      lab.block(around(c, 6));
    } else if (task.kind == TaskKind::Loiter) {
      P c = f(task.position);
      w.leaf("circle",
             {{"class", "task-centre"}, {"cx", num(c.x)}, {"cy", num(c.y)}, {"r", "2.5"}, {"fill", kTaskInk}});
      lab.block(around(c, 3));
    }
  }
  for (P r : rings) {
    w.leaf("circle", {{"class", "sync"},
                      {"cx", num(r.x)},
                      {"cy", num(r.y)},
                      {"r", "9"},
                      {"fill", "none"},
                      {"stroke", "#000000"},
                      {"stroke-width", "2"}});
    lab.block(around(r, 10));
  }
  for (const auto& v : sc.vehicles) {
    P c = f(v.position);
    w.leaf("polygon", {{"class", "start"},
                       {"data-vehicle", v.id},
                       {"points", detail::points_attr(triangle(c, 8))},
                       {"fill", vehicle_colour(m.vehicle_index(v.id))},
                       {"stroke", "#000000"},
                       {"stroke-width", "1"}});
    lab.block(around(c, 7));
  }
  w.close();

  // --- labels: tasks, vehicles, zones
  w.open("g", {{"id", "labels"}});
  for (int t = 0; t < m.task_count(); ++t) {
    const auto& task = m.task(t);
    P at;
    double clear = 8;
    switch (task.kind) {
      case TaskKind::Point:
        at = f(task.position);
        break;
      case TaskKind::Loiter:
        at = f(task.position);
        clear = std::max(task.radius * s, 4.0) + 3;
        break;
      case TaskKind::Line: {
        // Middle of the polyline by length, not by vertex count.
        double total = 0;
        for (std::size_t i = 1; i < task.path.size(); ++i) total += mission::distance(task.path[i - 1], task.path[i]);
        Point mid = task.path.empty() ? task.position : task.path.front();
        double run = 0;
        for (std::size_t i = 1; i < task.path.size(); ++i) {
          double d = mission::distance(task.path[i - 1], task.path[i]);
          if (run + d >= total / 2 && d > 0) {
            double u = (total / 2 - run) / d;
            mid = {task.path[i - 1].x + u * (task.path[i].x - task.path[i - 1].x),
                   task.path[i - 1].y + u * (task.path[i].y - task.path[i - 1].y)};
            break;
          }
          run += d;
        }
        at = f(mid);
        clear = 5;
        break;
      }
      case TaskKind::Area: {
        Box ab;
        for (const auto& q : task.polygon) ab.add(q);
        at = ab.empty() ? f(task.position) : f((ab.x0 + ab.x1) / 2, (ab.y0 + ab.y1) / 2);
        clear = 0;
        break;
      }
    }
    Spot sp =
        task.kind == TaskKind::Area ? lab.place(at, 0, task.id, kLabelFont) : lab.place(at, clear, task.id, kLabelFont);
    Attrs a = label_attrs(sp, kLabelFont, "label task-label");
    a.push_back({"font-weight", "bold"});
    a.push_back({"data-task", task.id});
    w.text(task.id, a);
  }
  for (const auto& v : sc.vehicles) {
    Spot sp = lab.place(f(v.position), 8, v.id, 11);
    Attrs a = label_attrs(sp, 11, "label vehicle-label", "#000000");
    a.push_back({"data-vehicle", v.id});
    w.text(v.id, a);
  }
  for (const auto& z : sc.keep_out) {
    Box zb;
    for (const auto& q : z.polygon) zb.add(q);
    if (zb.empty()) continue;
    Spot sp = lab.place(f((zb.x0 + zb.x1) / 2, (zb.y0 + zb.y1) / 2), 0, z.id, 11);
    Attrs a = label_attrs(sp, 11, "label zone-label", kZoneInk);
    a.push_back({"font-style", "italic"});
    w.text(z.id, a);
  }
  w.close();

  // --- scale bar (bottom left) and north arrow (top right), inside the plot
  if (o.scale_bar) {
    const double len = detail::nice_floor(0.2 * ww);
    const double lpx = len * s;
    const double x0 = plot.x0 + 14, y0 = plot.y1 - 14;
    w.open("g", {{"id", "scale-bar"}});
    w.leaf("rect", {{"x", num(x0 - 6)},
                    {"y", num(y0 - 24)},
                    {"width", num(lpx + 12)},
                    {"height", "32"},
                    {"fill", "#FFFFFF"},
                    {"fill-opacity", "0.8"}});
    w.leaf("path", {{"d", fmt::format("M{} {} L{} {} L{} {} L{} {}", num(x0), num(y0 - 5), num(x0), num(y0),
                                      num(x0 + lpx), num(y0), num(x0 + lpx), num(y0 - 5))},
                    {"fill", "none"},
                    {"stroke", "#000000"},
                    {"stroke-width", "2"}});
    w.text(length_label(len),
           {{"x", num(x0 + lpx / 2)}, {"y", num(y0 - 9)}, {"font-size", "11"}, {"text-anchor", "middle"}});
    w.close();
  }
  if (o.north_arrow) {
    const double cx = plot.x1 - 22, cy = plot.y0 + 16;
    w.open("g", {{"id", "north-arrow"}});
    w.leaf("polygon", {{"points", detail::points_attr({{cx, cy}, {cx + 7, cy + 22}, {cx, cy + 17}, {cx - 7, cy + 22}})},
                       {"fill", "#000000"}});
    w.text(
        "N",
        {{"x", num(cx)}, {"y", num(cy + 36)}, {"font-size", "12"}, {"font-weight", "bold"}, {"text-anchor", "middle"}});
    w.close();
  }

  // --- legend
  if (o.legend) {
    const double x = plot.x1 + 20;
    double y = kTitleH + 12;
    w.open("g", {{"id", "legend"}, {"font-size", "12"}});
    w.text("Vehicles", {{"x", num(x)}, {"y", num(y)}, {"font-weight", "bold"}});
    y += 20;
    for (const auto& vp : plan.vehicles) {
      const std::string colour = vehicle_colour(m.vehicle_index(vp.id));
      w.leaf("line", route_style(m.vehicle_index(vp.id), {{"class", "legend-vehicle"},
                                                          {"data-vehicle", vp.id},
                                                          {"x1", num(x)},
                                                          {"y1", num(y - 4)},
                                                          {"x2", num(x + 26)},
                                                          {"y2", num(y - 4)},
                                                          {"stroke", colour},
                                                          {"stroke-width", "3"}}));
      w.text(fmt::format("{}  (done {:.1f} s)", vp.id, vp.completion), {{"x", num(x + 34)}, {"y", num(y)}});
      y += 20;
    }
    y += 10;
    w.text("Symbols", {{"x", num(x)}, {"y", num(y)}, {"font-weight", "bold"}});
    y += 20;
    auto entry = [&](const std::string& text) {
      w.text(text, {{"x", num(x + 34)}, {"y", num(y)}});
      y += 20;
    };
    if (has[kStart]) {
      w.leaf(
          "polygon",
          {{"points", detail::points_attr(triangle({x + 13, y - 4}, 7))}, {"fill", "#FFFFFF"}, {"stroke", "#000000"}});
      entry("vehicle start");
    }
    if (has[kPoint]) {
      w.leaf("polygon", {{"points", detail::points_attr(diamond({x + 13, y - 4}, 6))}, {"fill", kTaskInk}});
      entry("point task");
    }
    if (has[kLine]) {
      w.leaf("line", {{"x1", num(x)},
                      {"y1", num(y - 4)},
                      {"x2", num(x + 26)},
                      {"y2", num(y - 4)},
                      {"stroke", "#555555"},
                      {"stroke-width", "5"},
                      {"stroke-opacity", "0.35"}});
      entry("line task");
    }
    if (has[kArea]) {
      w.leaf("rect", {{"x", num(x + 2)},
                      {"y", num(y - 11)},
                      {"width", "22"},
                      {"height", "14"},
                      {"fill", "#8C8C8C"},
                      {"fill-opacity", "0.25"},
                      {"stroke", "#555555"}});
      entry("area task, sweep");
    }
    if (has[kLoiterTask]) {
      w.leaf("circle", {{"cx", num(x + 13)},
                        {"cy", num(y - 4)},
                        {"r", "7"},
                        {"fill", "none"},
                        {"stroke", "#555555"},
                        {"stroke-width", "1.5"},
                        {"stroke-dasharray", "3 2"}});
      entry("loiter task");
    }
    if (has[kZone]) {
      w.leaf("rect", {{"x", num(x + 2)},
                      {"y", num(y - 11)},
                      {"width", "22"},
                      {"height", "14"},
                      {"fill", "#E03030"},
                      {"fill-opacity", "0.15"},
                      {"stroke", kZoneInk}});
      w.leaf("rect",
             {{"x", num(x + 2)}, {"y", num(y - 11)}, {"width", "22"}, {"height", "14"}, {"fill", "url(#hatch)"}});
      entry("keep-out zone");
    }
    if (has[kLoiter]) {
      std::vector<P> hex;
      for (int k = 0; k < 6; ++k)
        hex.push_back(
            {x + 13 + 8 * std::cos(std::numbers::pi * k / 3), y - 4 + 7 * std::sin(std::numbers::pi * k / 3)});
      w.leaf("polygon", {{"points", detail::points_attr(hex)},
                         {"fill", "#777777"},
                         {"fill-opacity", "0.25"},
                         {"stroke", "#777777"},
                         {"stroke-width", "1.4"}});
      entry("loiter (waiting)");
    }
    if (has[kSync]) {
      w.leaf("circle", {{"cx", num(x + 13)},
                        {"cy", num(y - 4)},
                        {"r", "7"},
                        {"fill", "none"},
                        {"stroke", "#000000"},
                        {"stroke-width", "2.2"}});
      entry("S: synchronized start");
    }
    if (!o.tracks.empty()) {
      w.leaf("line", {{"x1", num(x)}, {"y1", num(y - 4)}, {"x2", num(x + 26)}, {"y2", num(y - 4)},
                      {"stroke", "#000000"}, {"stroke-width", "1.2"}, {"stroke-dasharray", "5 3"}});
      entry("flown (recorded)");
    }
    w.close();
  }
  return w.finish();
}

}  // namespace spaplan::render
