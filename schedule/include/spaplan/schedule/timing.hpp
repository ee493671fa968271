// Earliest timing of a fixed selection and per-vehicle order.
//
// For a fixed selection of atoms and the order each vehicle flies them, the
// constraints of `.`, `S`, travel and absolute windows are difference
// constraints t_j >= t_i + w; `~` adds "at least the earliest of" (min)
// constraints, and a relative deadline after `.` a disjunction, branched on
// (docs/semantics.md, "Timing with windows"). The least solution minimizes
// every start at once, hence every completion and both cost functions. When
// none exists, the conflicting constraints are explained in words.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::schedule {

struct Step {
  int atom = -1;
  int option = 0;
};

// sequences[v]: the atoms vehicle v flies, in order, with the option used.
struct Assignment {
  std::vector<std::vector<Step>> sequences;
};

struct Timing {
  bool feasible = false;
  // The search for the least timing hit one of its budgets (branches over
  // relative deadlines, fixpoint passes): when infeasible a timing may still
  // exist, when feasible an earlier one may. Such a timing never supports
  // `optimal` or `infeasible`.
  bool truncated = false;
  std::string reason;          // when infeasible: the cycle in words
  std::vector<double> start;   // by atom index; NaN for unselected atoms
  std::vector<double> arrive;  // by atom index (nominal-speed travel)
  std::vector<double> completion;  // by vehicle
  double cost = 0;
};

// Where the vehicles start when a term is timed on its own (a segment of
// Algorithm 1, a search started mid-mission): per vehicle its position, the
// earliest departure and whether it flew before (its completion then counts
// from `ready`); every objective starts at or after `release`; with
// `synchronized_start` the term's initial objectives start at one instant.
struct TimingStart {
  std::vector<mission::Point> position;
  std::vector<double> ready;
  std::vector<bool> has_flown;
  std::optional<double> release;
  bool synchronized_start = false;
  // Relative windows with nothing before them in the term are measured from
  // this instant instead of the mission start (a segment's term: the end of
  // the segments before it).
  std::optional<double> window_origin;
};

// The earliest schedule. Precondition: the atoms in `a` are a selection of
// the term (see selection_errors in verify.hpp) and each atom sits on an allowed vehicle.
// With windows or `~` (p.timed) the constraints are no longer all
// difference constraints; see timing.cpp for how the least schedule is found.
// With `leg_time`, leg_time[v][i] is the time vehicle v takes to reach the
// entry of its i-th objective (from its start position or the previous
// exit) instead of the nominal-speed travel time (the refinement's chosen
// speeds); `arrive` reflects those times.
using LegTimes = std::vector<std::vector<double>>;
Timing earliest_timing(const Problem& p, const Assignment& a, const TimingStart* from = nullptr,
                       const LegTimes* leg_time = nullptr);

// Cost of per-vehicle completions.
double cost_of(mission::CostKind k, const std::vector<double>& completion);

// Builds the plan (schedule, completions, cost, waypoints) for an assignment
// and its timing. `method` and status are left for the caller.
Plan make_plan(const Problem& p, const Assignment& a, const Timing& t);

// Vehicle paths with times: travel legs, loiters, tasks.
enum class LoiterPattern { Hexagon, Circle };
void add_waypoints(const Problem& p, Plan& plan, LoiterPattern pattern = LoiterPattern::Hexagon);

}  // namespace spaplan::schedule
