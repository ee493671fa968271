// What `serve` sends: a response framed, the part of a plan still to fly
// after a replan, and what it changes for AMASE: the synchronized starts
// held (Options::sync_holds), the holds' Durations in seconds
// (loiter_seconds) or ended by releases (release_holds).
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::service::detail {

// The part of a plan from time `at` on: each vehicle's waypoints from `at`
// (one past its last waypoint holds there). Every vehicle that flies gets
// a command, also one with nothing new, so that none keeps flying an old
// command to objectives the replan gave to another. Lost vehicles and
// vehicles without waypoints get none.
schedule::Plan future_of(const schedule::Plan& p, double at, const std::set<std::string>& lost);

// The AutomationResponse XML framed for the wire; with a unique_id (a
// UniqueAutomationRequest's RequestID), as a UniqueAutomationResponse.
std::string frame_response(const std::string& xml, const std::optional<long long>& unique_id);
const char* response_word(const std::optional<long long>& unique_id);

// A MissionCommand to send at plan time `at` (s) to end a hold.
struct Release {
  double at = 0;
  long long vehicle = 0;
  std::string frame;  // sentinel-framed LMCP
};

// `plan` (verified) with every vehicle of each synchronized start held
// (flight::with_sync_holds), verified again. When the held plan fails
// verification, logs the violation, located by `name` (the request), and
// returns `plan` unchanged: a plan that fails is never sent.
schedule::Plan with_verified_sync_holds(const schedule::Problem& p, const schedule::Plan& plan, const std::string& name,
                                        const std::function<void(const std::string&)>& log);

// How many synchronized starts `plan` has (render::sync_instants).
std::size_t sync_start_count(const schedule::Problem& p, const schedule::Plan& plan);

// LoiterAction Durations from milliseconds to whole seconds (for AMASE).
std::string durations_in_seconds(const std::string& xml);

// The response with its holds made indefinite and the releases that end
// them (interop::amase_release_commands), framed.
struct Released {
  std::string xml;
  std::vector<Release> releases;
};
Released with_releases(const std::string& xml, const std::string& name);

}  // namespace spaplan::service::detail
