// Plan pictures: a map of the vehicle paths and a Gantt timeline, both as
// standalone SVG text. Output is deterministic (same plan, same bytes).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::render {

// A path actually flown (for example recorded in AMASE), drawn over the plan.
struct Track {
  std::string vehicle;                 // plan vehicle id (its colour)
  std::vector<mission::Point> points;  // in the plan's metres
};

struct MapOptions {
  double width = 1000;      // px, whole picture (plot plus legend panel)
  double max_height = 900;  // px, the plot is scaled down to fit
  bool legend = true;
  bool scale_bar = true;
  bool north_arrow = true;
  bool arrows = true;  // direction arrows on travel legs
  std::vector<Track> tracks;  // flown paths, dashed over the planned routes
};

struct GanttOptions {
  double width = 1000;     // px
  double row_height = 36;  // px per vehicle
};

// One synchronized instant: the common start of the initial objectives after
// an `S` gap (several gaps at the same instant are merged).
struct SyncInstant {
  double time = 0;
  std::vector<int> atoms;  // atom indices starting together, ascending
};

// The synchronized instants of a plan, in time order. Atoms are taken from
// the plan's schedule (ScheduledObjective::atom; matched by task and vehicle
// when absent).
std::vector<SyncInstant> sync_instants(const schedule::Problem& p, const schedule::Plan& plan);

// The colour of the vehicle with scenario index v: a fixed colour-blind-safe
// palette (Okabe-Ito), cycled.
std::string vehicle_colour(int v);

// Text with &, <, >, " and ' replaced by entities (for text and attributes).
std::string escape_xml(std::string_view s);

// A convergence chart (docs/results.md): for each series, the cost of the
// best plan found so far against the time it was found, drawn as the excess
// over `reference` in percent, on a log time axis from t_min to t_max.
struct ConvergenceSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (seconds, cost), in time order
  double reference = 0;                           // e.g. the best known cost
  double end = 0;                                 // when the run ended (the line goes on to there)
};
struct ConvergenceOptions {
  double width = 900, height = 420;  // px
  double t_min = 0.01, t_max = 10;   // seconds
};
std::string render_convergence(const std::string& title, const std::vector<ConvergenceSeries>& series,
                               const ConvergenceOptions& o = {});

std::string render_svg_map(const schedule::Problem& p, const schedule::Plan& plan, const MapOptions& o = {});
std::string render_gantt(const schedule::Problem& p, const schedule::Plan& plan, const GanttOptions& o = {});

}  // namespace spaplan::render
