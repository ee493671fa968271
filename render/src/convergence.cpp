// A convergence chart: excess over a reference cost against time, one
// stepped line per series, on a log time axis (most of the improvement comes
// in the first fraction of a second).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "spaplan/render/render.hpp"
#include "svg_writer.hpp"

namespace spaplan::render {

namespace {
using detail::box;
using detail::num;
using detail::P;
using detail::segment;
}  // namespace

std::string render_convergence(const std::string& title, const std::vector<ConvergenceSeries>& series,
                               const ConvergenceOptions& o) {
  const double W = o.width, H = o.height, left = 70, right = 200, top = 48, bottom = 48;
  const double pw = W - left - right, ph = H - top - bottom;
  const double t0 = o.t_min, t1 = std::max(o.t_max, o.t_min * 10);
  // The excess axis: 0 to the largest excess shown, rounded up.
  double ymax = 0;
  for (const auto& s : series)
    for (const auto& [t, c] : s.points)
      if (s.reference > 0) ymax = std::max(ymax, 100 * (c / s.reference - 1));
  ymax = detail::nice_ceil(std::max(ymax, 1.0));
  auto X = [&](double t) { return left + (std::log10(std::clamp(t, t0, t1)) - std::log10(t0)) / (std::log10(t1) - std::log10(t0)) * pw; };
  auto Y = [&](double pct) { return top + ph - std::clamp(pct, 0.0, ymax) / ymax * ph; };

  detail::SvgWriter w(W, H);
  w.leaf("rect", detail::cat(box("0", "0", num(W), num(H)), {{"fill", "#FFFFFF"}}));
  w.text(title, {{"class", "title"}, {"x", num(left)}, {"y", "28"}, {"font-size", "16"}, {"font-weight", "bold"}});
  // Grid and ticks (decades of seconds, fifths of the excess), then the axes over them.
  for (double t = t0; t <= t1 * 1.0001; t *= 10) {
    w.leaf("line", detail::cat(segment(num(X(t)), num(top), num(X(t)), num(top + ph)), {{"stroke", "#DDDDDD"}}));
    w.text(t >= 1 ? fmt::format("{:.0f}", t) : fmt::format("{:g}", t),
           {{"x", num(X(t))}, {"y", num(top + ph + 18)}, {"font-size", "11"}, {"text-anchor", "middle"}});
  }
  for (int k = 0; k <= 5; ++k) {
    const double pct = ymax * k / 5;
    w.leaf("line", detail::cat(segment(num(left), num(Y(pct)), num(left + pw), num(Y(pct))), {{"stroke", "#EEEEEE"}}));
    w.text(fmt::format("{:g}%", pct), {{"x", num(left - 6)}, {"y", num(Y(pct) + 4)}, {"font-size", "11"}, {"text-anchor", "end"}});
  }
  w.open("g", {{"stroke", "#000000"}, {"stroke-width", "1"}});
  w.leaf("line", segment(num(left), num(top + ph), num(left + pw), num(top + ph)));
  w.leaf("line", segment(num(left), num(top), num(left), num(top + ph)));
  w.close();
  w.text("seconds (log scale)", {{"x", num(left + pw / 2)}, {"y", num(H - 10)}, {"font-size", "12"}, {"text-anchor", "middle"}});
  w.text("above the reference", {{"x", "14"}, {"y", num(top + ph / 2)}, {"font-size", "12"}, {"text-anchor", "middle"},
                                 {"transform", fmt::format("rotate(-90 14 {})", num(top + ph / 2))}});
  // The series: the best cost so far as a step line, to the end of its run.
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& s = series[i];
    if (s.points.empty() || !(s.reference > 0)) continue;
    const std::string colour = vehicle_colour(static_cast<int>(i));
    std::vector<P> pts;
    for (std::size_t j = 0; j < s.points.size(); ++j) {
      const double y = Y(100 * (s.points[j].second / s.reference - 1));
      if (j > 0) pts.push_back({X(s.points[j].first), pts.back().y});
      pts.push_back({X(s.points[j].first), y});
    }
    pts.push_back({X(std::max(s.end, s.points.back().first)), pts.back().y});
    w.leaf("polyline", {{"class", "series"}, {"points", detail::points_attr(pts)}, {"fill", "none"}, {"stroke", colour}, {"stroke-width", "1.8"}});
    const double ly = top + 14 + 18 * static_cast<double>(i);
    w.leaf("line", detail::cat(segment(num(left + pw + 16), num(ly - 4), num(left + pw + 40), num(ly - 4)),
                               {{"stroke", colour}, {"stroke-width", "2"}}));
    w.text(s.name, {{"class", "legend"}, {"x", num(left + pw + 46)}, {"y", num(ly)}, {"font-size", "11"}});
  }
  return w.finish();
}

}  // namespace spaplan::render
