// A plan against its flight: matches the positions AMASE recorded to the
// plan's objectives and says, per vehicle, whether the objectives were flown
// in the planned order, when each one started, and whether the objectives
// after each `S` started together. docs/uxas.md, "Checking a flight", gives
// the definitions; docs/results.md the measurements.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "spaplan/interop/amase.hpp"
#include "spaplan/interop/geodesy.hpp"
#include "spaplan/render/render.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::flight {

struct CheckOptions {
  // A vehicle has reached an objective's entry point when it passes within
  // this distance of it (m). Negative: per vehicle, 2 turn radii at its
  // nominal speed and bank plus 25 m (AMASE's waypoint follower turns onto
  // the next leg up to 2 turn radii before a waypoint, and its loiter circles
  // the point at one turn radius).
  double capture_radius = -1;
  // Largest spread of the flown starts of objectives that the plan starts
  // at one instant (after an `S`), s.
  double sync_tolerance = 5;
  // Simulation time of the plan's time 0. Unset: the time the record first
  // shows a MissionCommand for a vehicle of the plan.
  std::optional<double> time_offset;
};

struct ObjectiveFlight {
  std::string vehicle;
  std::string task;
  int atom = -1;
  double planned_start = 0;
  bool reached = false;       // the vehicle passed the entry point, after the previous objective
  double flown_arrive = 0;    // closest approach to the entry point (plan time), when reached
  double miss = 0;            // m, distance at that approach
  bool held = false;          // the plan holds here (loiter or dwell) and AMASE loitered
  double flown_start = 0;     // plan time, when reached
  double difference() const { return flown_start - planned_start; }
};

struct SyncFlight {
  double planned = 0;      // the common planned start
  std::vector<int> atoms;  // starting together
  double earliest = 0;     // flown starts of those atoms
  double latest = 0;
  bool complete = false;   // every atom of the instant was reached
  double spread() const { return latest - earliest; }
};

struct FlightReport {
  double time_offset = 0;
  std::vector<ObjectiveFlight> objectives;  // by vehicle (plan order), then flight order
  std::vector<SyncFlight> syncs;
  std::vector<std::string> problems;  // one line each; empty: the flight keeps the plan
  std::vector<std::string> notes;     // facts that do not fail the check
  bool ok() const { return problems.empty(); }
};

// `frame` maps the record's latitudes and longitudes to the plan's metres
// (interop::LocalFrame::of the imported scenario). Throws mission::InputError
// when the plan names a vehicle that is not an integer id or is absent from
// the problem.
FlightReport check_flight(const schedule::Problem& p, const schedule::Plan& plan, const interop::LocalFrame& frame,
                          const interop::AmaseRecord& record, const CheckOptions& options = {});

// The report as text: one table row per objective, one line per sync
// instant, then the problems and notes.
std::string format_report(const FlightReport& r, const CheckOptions& options);

// The recorded positions of each plan vehicle in the plan's metres, for a map
// of the flight (render::MapOptions::tracks), from the plan's time 0 on.
std::vector<render::Track> flown_tracks(const schedule::Plan& plan, const interop::LocalFrame& frame,
                                const interop::AmaseRecord& record, double time_offset);

}  // namespace spaplan::flight
