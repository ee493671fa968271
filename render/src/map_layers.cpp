// The map's layers, bottom to top (map_painter.hpp).
#include "map_painter.hpp"

namespace spaplan::render::map_detail {

void MapPainter::zones(detail::SvgWriter& w) {
  // --- keep-out zones: translucent red with a hatch, under everything
  w.open("g", {{"id", "zones"}});
  for (const auto& z : sc.keep_out) {
    std::string pts = detail::points_attr(to_px(f, z.polygon));
    w.leaf("polygon",
           cat({{"class", "keep-out"}, {"data-zone", z.id}, {"points", pts}}, kZoneLook, {{"stroke-width", "1.5"}}));
    w.leaf("polygon", {{"class", "keep-out-hatch"}, {"points", pts}, {"fill", "url(#hatch)"}, {"stroke", "none"}});
  }
  w.close();
}

void MapPainter::tasks(detail::SvgWriter& w, Labeller& lab) {
  // --- tasks (markers later, above the paths)
  w.open("g", {{"id", "tasks"}});
  for (int t = 0; t < m.task_count(); ++t) {
    const auto& task = m.task(t);
    switch (task.kind) {
      case TaskKind::Area: {
        w.leaf("polygon", cat({{"class", "task task-area"},
                               {"data-task", task.id},
                               {"points", detail::points_attr(to_px(f, task.polygon))}},
                              kAreaLook, {{"stroke-width", "1.2"}}));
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
        w.leaf("polyline", cat({{"class", "task task-line"},
                                {"data-task", task.id},
                                {"points", detail::points_attr(to_px(f, task.path))},
                                {"fill", "none"}},
                               kLineTaskLook, {{"stroke-linecap", "round"}, {"stroke-linejoin", "round"}}));
        break;
      case TaskKind::Loiter:
        w.leaf("circle", cat({{"class", "task task-loiter"},
                              {"data-task", task.id},
                              {"cx", num(f(task.position).x)},
                              {"cy", num(f(task.position).y)},
                              {"r", num(std::max(task.radius * s, 4.0))}},
                             kLoiterTaskLook, {{"stroke-dasharray", "5 3"}}));
        break;
      case TaskKind::Point:
        break;
    }
  }
  w.close();
}

// Routes, flown tracks over them, and direction arrows.
void MapPainter::routes(detail::SvgWriter& w, Labeller& lab) {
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
      w.leaf("path", cat({{"class", "flown"},
                          {"data-vehicle", tr.vehicle},
                          {"d", detail::path_d(to_px(f, tr.points))},
                          {"stroke", vehicle_colour(std::max(0, m.vehicle_index(tr.vehicle)))}},
                         kFlownLook));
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
}

void MapPainter::loiters(detail::SvgWriter& w, Labeller& lab) {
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
}

void MapPainter::markers(detail::SvgWriter& w, Labeller& lab) {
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
}

void MapPainter::labels(detail::SvgWriter& w, Labeller& lab) {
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
}

void MapPainter::scale_and_north(detail::SvgWriter& w) {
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
}

void MapPainter::legend(detail::SvgWriter& w) {
  // --- legend
  {
    const double x = plot.x1 + 20;
    double y = kTitleH + 12;
    w.open("g", {{"id", "legend"}, {"font-size", "12"}});
    w.text("Vehicles", {{"x", num(x)}, {"y", num(y)}, {"font-weight", "bold"}});
    y += 20;
    // Each entry's symbol on its row: a 26 px line, a 22 x 14 px box or a
    // ring about the same point.
    auto line_here = [&] { return segment(num(x), num(y - 4), num(x + 26), num(y - 4)); };
    auto box_here = [&] { return box(num(x + 2), num(y - 11), "22", "14"); };
    auto ring_here = [&](const char* r) { return Attrs{{"cx", num(x + 13)}, {"cy", num(y - 4)}, {"r", r}}; };
    for (const auto& vp : plan.vehicles) {
      const std::string colour = vehicle_colour(m.vehicle_index(vp.id));
      w.leaf("line", route_style(m.vehicle_index(vp.id),
                                 cat({{"class", "legend-vehicle"}, {"data-vehicle", vp.id}}, line_here(),
                                     {{"stroke", colour}, {"stroke-width", "3"}})));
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
      w.leaf("line", cat(line_here(), kLineTaskLook));
      entry("line task");
    }
    if (has[kArea]) {
      w.leaf("rect", cat(box_here(), kAreaLook));
      entry("area task, sweep");
    }
    if (has[kLoiterTask]) {
      w.leaf("circle", cat(ring_here("7"), kLoiterTaskLook, {{"stroke-dasharray", "3 2"}}));
      entry("loiter task");
    }
    if (has[kZone]) {
      w.leaf("rect", cat(box_here(), kZoneLook));
      w.leaf("rect", cat(box_here(), {{"fill", "url(#hatch)"}}));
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
      w.leaf("circle", cat(ring_here("7"), {{"fill", "none"}, {"stroke", "#000000"}, {"stroke-width", "2.2"}}));
      entry("S: synchronized start");
    }
    if (!o.tracks.empty()) {
      w.leaf("line", cat(line_here(), {{"stroke", "#000000"}}, kFlownLook));
      entry("flown (recorded)");
    }
    w.close();
  }
}

}  // namespace spaplan::render::map_detail
