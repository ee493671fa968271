// The Gantt picture: one row per vehicle with travel, loiter and task bars,
// synchronized instants as dashed lines, a time axis.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "spaplan/render/render.hpp"
#include "svg_writer.hpp"

namespace spaplan::render {

namespace {

using detail::Attrs;
using detail::box;
using detail::cat;
using detail::num;
using detail::segment;

constexpr double kMargin = 16;
constexpr double kTitleH = 56;
constexpr double kLabelW = 64;  // vehicle ids left of the rows
constexpr double kSyncH = 20;   // room for the "S" labels above the rows
constexpr double kAxisH = 40;
constexpr double kLegendH = 28;

// Tick labels with as many decimals as the step needs, no more.
std::string tick_label(double v, double step) {
  int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos) s = fmt::format("{:.{}f}", 0.0, decimals);  // no "-0"
  return s;
}

Attrs halo(Attrs a) {
  a.push_back({"stroke", "#FFFFFF"});
  a.push_back({"stroke-width", "3"});
  a.push_back({"stroke-linejoin", "round"});
  a.push_back({"paint-order", "stroke"});
  return a;
}

// The bars' looks: in the vehicle's colour in the rows, grey in the legend.
Attrs travel_look(const std::string& colour) { return {{"fill", colour}, {"fill-opacity", "0.5"}}; }
Attrs loiter_look(const std::string& colour) { return {{"fill", "url(#loiter-hatch)"}, {"stroke", colour}}; }
Attrs task_look(const std::string& colour) {
  return {{"fill", colour}, {"stroke", "#000000"}, {"stroke-width", "0.6"}};
}
const Attrs kSyncLook = {{"stroke", "#000000"}, {"stroke-width", "1.4"}, {"stroke-dasharray", "6 4"}};

// Where things go: the time axis (from the mission start, or an earlier
// vehicle start, to the last end, ending on a tick) and the plot's boxes.
struct Frame {
  double t0 = 0, t1 = 0;
  bool minutes = false;  // tick labels in minutes
  double unit = 1, step = 1;
  double rh = 0;  // row height
  double x0 = 0, plot_w = 0, rows_y = 0, rows_h = 0, axis_y = 0, height = 0;
  double X(double t) const { return x0 + (t - t0) / (t1 - t0) * plot_w; }
};

Frame make_frame(const mission::Mission& m, const schedule::Plan& plan, const GanttOptions& o) {
  Frame f;
  const int nveh = static_cast<int>(plan.vehicles.size());
  f.rh = std::max(o.row_height, 20.0);
  double t0 = 0, t1 = 0;
  for (const auto& vp : plan.vehicles) {
    int v = m.vehicle_index(vp.id);
    if (v >= 0) t0 = std::min(t0, m.vehicle(v).start_time);
    if (std::isfinite(vp.completion)) t1 = std::max(t1, vp.completion);
    for (const auto& so : vp.schedule)
      if (std::isfinite(so.end)) t1 = std::max(t1, so.end);
  }
  if (!(t1 > t0)) t1 = t0 + 1;
  // Minutes once the plan is longer than 20 minutes, so tick labels stay short.
  const bool minutes = t1 - t0 > 1200;
  const double unit = minutes ? 60 : 1;
  const double step = detail::nice_ceil((t1 - t0) / unit / 8);
  t1 = std::ceil(t1 / unit / step - 1e-9) * step * unit;  // end the axis on a tick
  t0 = std::floor(t0 / unit / step + 1e-9) * step * unit;

  f.t0 = t0;
  f.t1 = t1;
  f.minutes = minutes;
  f.unit = unit;
  f.step = step;
  f.x0 = kMargin + kLabelW;
  f.plot_w = std::max(200.0, o.width - f.x0 - kMargin - 10);
  f.rows_y = kTitleH + kSyncH;
  f.rows_h = f.rh * nveh;
  f.axis_y = f.rows_y + f.rows_h;
  f.height = f.rows_y + f.rows_h + kAxisH + kLegendH + kMargin;
  return f;
}

// The hatch pattern of loiter bars, the background and the two title lines.
void draw_header(detail::SvgWriter& w, const mission::Scenario& sc, const schedule::Plan& plan, const GanttOptions& o,
                 const Frame& f) {
  w.raw(
      "  <defs>\n"
      "    <pattern id=\"loiter-hatch\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\" "
      "patternTransform=\"rotate(45)\">\n"
      "      <rect width=\"6\" height=\"6\" fill=\"#FFFFFF\"/>\n"
      "      <line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#555555\" stroke-width=\"2\"/>\n"
      "    </pattern>\n"
      "  </defs>\n");
  w.leaf("rect", {{"x", "0"}, {"y", "0"}, {"width", num(o.width)}, {"height", num(f.height)}, {"fill", "#FFFFFF"}});
  w.text(fmt::format("{}: {} cost {:.2f}", sc.name.empty() ? plan.scenario : sc.name,
                     mission::to_string(plan.objective), plan.cost),
         {{"class", "title"}, {"x", num(kMargin)}, {"y", "24"}, {"font-size", "18"}, {"font-weight", "bold"}});
  w.text(fmt::format("method {}, objective {}, status {}, lower bound {:.2f}", plan.method,
                     mission::to_string(plan.objective), schedule::to_string(plan.status), plan.lower_bound),
         {{"class", "subtitle"}, {"x", num(kMargin)}, {"y", "44"}, {"font-size", "13"}});
}

// Row stripes, grid lines, ticks and the axis with its label.
void draw_axis(detail::SvgWriter& w, const Frame& f, int nveh) {
  const double t0 = f.t0, t1 = f.t1, unit = f.unit, step = f.step, x0 = f.x0, plot_w = f.plot_w, rows_y = f.rows_y,
               rh = f.rh, axis_y = f.axis_y;
  const bool minutes = f.minutes;
  auto X = [&](double t) { return f.X(t); };
  w.open("g", {{"id", "axis"}, {"font-size", "11"}});
  for (int r = 0; r < nveh; ++r)
    w.leaf("rect",
           cat(box(num(x0), num(rows_y + r * rh), num(plot_w), num(rh)), {{"fill", r % 2 ? "#FFFFFF" : "#F3F3F3"}}));
  const long long nticks = std::llround((t1 - t0) / unit / step);
  for (long long k = 0; k <= nticks; ++k) {
    const double tu = t0 / unit + static_cast<double>(k) * step;
    const double x = X(tu * unit);
    w.leaf("line", cat({{"class", "grid"}}, segment(num(x), num(rows_y), num(x), num(axis_y)),
                       {{"stroke", "#DDDDDD"}, {"stroke-width", "1"}}));
    w.leaf("line",
           cat({{"class", "tick"}}, segment(num(x), num(axis_y), num(x), num(axis_y + 5)), {{"stroke", "#000000"}}));
    w.text(tick_label(tu, step), {{"x", num(x)}, {"y", num(axis_y + 17)}, {"text-anchor", "middle"}});
  }
  w.leaf("line", cat(segment(num(x0), num(axis_y), num(x0 + plot_w), num(axis_y)), {{"stroke", "#000000"}}));
  w.text(minutes ? "time (min)" : "time (s)",
         {{"x", num(x0 + plot_w / 2)}, {"y", num(axis_y + 33)}, {"text-anchor", "middle"}, {"font-size", "12"}});
  w.close();
}

// One row per vehicle: travel, loiter and task bars with their labels.
void draw_rows(detail::SvgWriter& w, const mission::Mission& m, const schedule::Plan& plan, const Frame& f) {
  const int nveh = static_cast<int>(plan.vehicles.size());
  const double rows_y = f.rows_y, rh = f.rh;
  auto X = [&](double t) { return f.X(t); };
  w.open("g", {{"id", "rows"}});
  for (int r = 0; r < nveh; ++r) {
    const auto& vp = plan.vehicles[r];
    const int v = m.vehicle_index(vp.id);
    const std::string colour = vehicle_colour(v);
    const double cy = rows_y + r * rh + rh / 2;
    w.open("g", {{"class", "row"}, {"data-vehicle", vp.id}});
    w.leaf("rect", cat(box(num(kMargin), num(cy - 6), "10", "12"), {{"fill", colour}}));
    w.text(vp.id, {{"class", "row-label"},
                   {"x", num(kMargin + 16)},
                   {"y", num(cy + 4)},
                   {"font-size", "12"},
                   {"font-weight", "bold"}});
    double prev = v >= 0 ? m.vehicle(v).start_time : 0;
    const double task_h = std::min(20.0, rh - 12), loiter_h = task_h * 0.7, travel_h = 6;
    for (const auto& so : vp.schedule) {
      if (so.arrive > prev + 1e-9)
        w.leaf("rect", cat({{"class", "bar travel"}},
                           box(num(X(prev)), num(cy - travel_h / 2), num(X(so.arrive) - X(prev)), num(travel_h)),
                           travel_look(colour)));
      if (so.start > so.arrive + 1e-9)
        w.leaf("rect",
               cat({{"class", "bar loiter"}, {"data-task", so.task}},
                   box(num(X(so.arrive)), num(cy - loiter_h / 2), num(X(so.start) - X(so.arrive)), num(loiter_h)),
                   loiter_look(colour), {{"stroke-width", "1.2"}}));
      // Zero-length tasks still get a visible sliver.
      const double bx = X(so.start), bw = std::max(X(so.end) - bx, 2.0);
      w.leaf("rect", cat({{"class", "bar task"}, {"data-task", so.task}},
                         box(num(bx), num(cy - task_h / 2), num(bw), num(task_h)), task_look(colour)));
      // Inside the bar when it fits, else small above it.
      const bool fits = detail::text_width(so.task, 11) + 4 <= bw;
      Attrs la{{"class", "bar-label"},           {"data-task", so.task},
               {"x", num(bx + bw / 2)},          {"y", num(fits ? cy + 4 : cy - task_h / 2 - 2)},
               {"font-size", fits ? "11" : "9"}, {"font-weight", "bold"},
               {"text-anchor", "middle"}};
      if (fits)
        la.push_back({"fill", detail::ink_on(colour)});
      else
        la = halo(std::move(la));
      w.text(so.task, la);
      prev = std::max(prev, so.end);
    }
    w.close();
  }
  w.close();
}

// Synchronized instants: dashed lines marked "S".
void draw_sync(detail::SvgWriter& w, const schedule::Problem& p, const schedule::Plan& plan, const Frame& f) {
  const double rows_y = f.rows_y, axis_y = f.axis_y;
  w.open("g", {{"id", "sync"}});
  for (const auto& si : sync_instants(p, plan)) {
    const double x = f.X(si.time);
    w.leaf("line", cat({{"class", "sync"}}, segment(num(x), num(rows_y - 4), num(x), num(axis_y)), kSyncLook));
    w.text("S", {{"class", "sync-label"},
                 {"x", num(x)},
                 {"y", num(rows_y - 7)},
                 {"font-size", "12"},
                 {"font-weight", "bold"},
                 {"text-anchor", "middle"}});
  }
  w.close();
}

// The legend under the axis.
void draw_legend(detail::SvgWriter& w, const Frame& f) {
  const double y = f.axis_y + kAxisH + 14;
  double x = f.x0;
  w.open("g", {{"id", "legend"}, {"font-size", "12"}});
  // Each entry: its symbol at x, the text after it, the next entry 100 px on.
  auto entry = [&](const char* text) {
    w.text(text, {{"x", num(x + 34)}, {"y", num(y)}});
    x += 100;
  };
  w.leaf("rect", cat(box(num(x), num(y - 7), "28", "6"), travel_look("#777777")));
  entry("travel");
  w.leaf("rect", cat(box(num(x), num(y - 11), "28", "14"), loiter_look("#555555")));
  entry("loiter");
  w.leaf("rect", cat(box(num(x), num(y - 13), "28", "18"), task_look("#777777")));
  entry("task");
  w.leaf("line", cat(segment(num(x + 14), num(y - 14), num(x + 14), num(y + 4)), kSyncLook));
  entry("S: synchronized start");
  w.close();
}

}  // namespace

std::string render_gantt(const schedule::Problem& p, const schedule::Plan& plan, const GanttOptions& o) {
  const auto& m = p.m();
  const Frame f = make_frame(m, plan, o);
  detail::SvgWriter w(o.width, f.height);
  draw_header(w, m.scenario(), plan, o, f);
  draw_axis(w, f, static_cast<int>(plan.vehicles.size()));
  draw_rows(w, m, plan, f);
  draw_sync(w, p, plan, f);
  draw_legend(w, f);
  return w.finish();
}

}  // namespace spaplan::render
