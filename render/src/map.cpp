// The map picture: tasks, keep-out zones, vehicle paths with loiters and
// synchronized starts, legend, scale bar (after Figure 3 of Nguyen et al.).
// Here: the frame, the layout and what the layers share; map_layers.cpp
// draws them.
#include "map_painter.hpp"

namespace spaplan::render {

namespace map_detail {

MapPainter::MapPainter(const schedule::Problem& problem, const schedule::Plan& plan_in, const MapOptions& options)
    : p(problem), plan(detail::with_waypoints(problem, plan_in)), m(problem.m()), sc(m.scenario()), o(options) {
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
  ww = box.x1 - box.x0;
  double wh = box.y1 - box.y0;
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
  plot_w = std::max(200.0, o.width - 2 * kMargin - legend_w);
  s = plot_w / ww;
  plot_h = wh * s;
  const double max_plot_h = std::max(150.0, o.max_height - kTitleH - kMargin);
  if (plot_h > max_plot_h) {
    s = max_plot_h / wh;
    plot_h = max_plot_h;
    plot_w = ww * s;
  }
  f = Frame{s, box.x0, box.y1, kMargin, kTitleH};
  plot = Rect{f.px0, f.py0, f.px0 + plot_w, f.py0 + plot_h};

  // Which vehicle flies each task, with the option used (for sweeps and rings).
  const auto atoms = detail::objective_atoms(p, plan);
  flown.assign(m.task_count(), {});
  atom_where.assign(p.atom_count(), {-1, 0});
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

  // Synchronized start points (several vehicles at one task: one ring).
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
  w_.emplace(width, height);
  auto& w = *w_;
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
  lab_.emplace(Rect{plot.x0 + 2, plot.y0 + 2, plot.x1 - 2, plot.y1 - 2});
}

const mission::TaskOption* MapPainter::option_of(int t, int v, int opt) const {
  if (t < 0 || v < 0) return nullptr;
  const auto& opts = m.options(t, v);
  return opt >= 0 && opt < static_cast<int>(opts.size()) ? &opts[opt] : nullptr;
}

std::string MapPainter::paint() {
  auto& w = *w_;
  auto& lab = *lab_;
  zones(w);
  tasks(w, lab);
  routes(w, lab);
  loiters(w, lab);
  markers(w, lab);
  labels(w, lab);
  scale_and_north(w);
  if (o.legend) legend(w);
  return w_->finish();
}

}  // namespace map_detail

std::string render_svg_map(const schedule::Problem& p, const schedule::Plan& plan, const MapOptions& o) {
  return map_detail::MapPainter(p, plan, o).paint();
}

}  // namespace spaplan::render
