// Replanning mid-mission (`spaplan replan`, docs/semantics.md "Replanning").
//
// At time T a plan splits into its past (the objectives that started before
// T: finished ones, end <= T, and ones under way, start < T < end) and its
// future (start >= T). The future is dropped and planned again as a
// *residual problem*: the residual term after the executed objectives, the
// vehicles where they are at T (from the plan, or from reported states), and
// stand-ins that keep the constraints the past still imposes. The residual
// plan is then merged with the past into a full plan of the original
// mission, whose past equals the old plan's past.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/planner.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/spec/ast.hpp"

namespace spaplan::replan {

// ------------------------------------------------------------ states file

// What a vehicle reports at replanning time (docs/formats.md, "Replanning").
struct VehicleState {
  std::string id;
  std::optional<mission::Point> position;  // where it is ready to continue
  std::optional<double> time;              // from when (>= T); default T
  std::optional<double> heading;           // degrees clockwise from north
  bool lost = false;                       // removed from the team
  std::string where;                       // JSON path, for messages
};

struct States {
  std::vector<VehicleState> vehicles;
  std::string source = "states";  // file name, for messages
};

// Strict reader; errors (mission::InputError) name the file and JSON path,
// or line:column for malformed JSON.
States parse_states_json(const std::string& text, const std::string& source = "states");
States read_states_file(const std::string& path);

// ------------------------------------------------------------ residual

struct Request {
  double at = 0;                     // T, seconds from mission start (finite, >= 0)
  States states;                     // may be empty
  std::string plan_source = "plan";  // for messages
};

// The rest of the mission cannot be flown (lost vehicles that the spec
// needs). what() names the objectives.
class Infeasible : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a vehicle of the original mission is when the residual starts.
struct VehicleStart {
  bool lost = false;
  mission::Point position;
  double time = 0;
  std::optional<double> heading;
  int under_way = -1;  // original atom under way at T on this vehicle, or -1
  double cut = 0;      // its past ends here (T, or the end of the objective under way)
  // Its past in the old plan: the objectives that started before T (with
  // their atoms) and the waypoints up to `cut` (ending at `cut`).
  std::vector<schedule::ScheduledObjective> past;
  std::vector<schedule::Waypoint> past_waypoints;
};

struct Residual {
  double at = 0;
  // Every objective of the plan started before T: nothing to replan, the
  // plan is returned unchanged.
  bool nothing_left = false;
  // The residual mission: the original vehicles that are not lost (in
  // scenario order, moved to where they are at T) followed by stand-in
  // vehicles; the tasks the residual term names followed by stand-in tasks.
  mission::Scenario scenario;
  spec::Term term;                     // atoms renumbered 0..n-1 in written order
  std::vector<int> original_atom;      // by residual atom: the original atom, -1 for a stand-in
  std::vector<std::string> label;      // by residual atom: how messages name it ("C@v3 (atom 5)")
  std::vector<VehicleStart> vehicles;  // by original vehicle index
  std::vector<int> started;            // original atoms started before T, by start time
  // `--dot assignment`: a started objective follows, in the term's order,
  // one still to fly. The residual term cannot say that the rest must keep
  // such a pair in order (docs/semantics.md, "Replanning"): it is a
  // relaxation, so a rest plan whose whole plan verifies is still an optimal
  // continuation when the rest is optimal, and one that does not verify is
  // given up (replan(): status unknown).
  bool order_relaxed = false;
  std::vector<std::string> notes;      // for the user (stderr), one line each
};

// Builds the residual problem. Throws mission::InputError (bad T, a plan
// that does not verify, states that name unknown vehicles or are
// unreachable) and Infeasible.
Residual make_residual(const schedule::Problem& original, const schedule::Plan& plan, const Request& rq);

// The full plan: the old plan's past and the residual plan mapped back to
// the original atoms and vehicles. cost and completions are recomputed;
// lower_bound is the cost minus the residual plan's gap.
schedule::Plan merge(const schedule::Problem& original, const schedule::Plan& old, const Residual& r,
                     const schedule::Plan& residual_plan);

// The residual problem bound and solved by `planner`, merged. The merged
// plan is not verified here (the caller runs schedule::verify, as `solve`
// does). Throws as make_residual, and schedule::BindError.
struct Outcome {
  schedule::CallStatus call = schedule::CallStatus::Ok;  // Error: the call failed (message says why)
  schedule::Status status = schedule::Status::Unknown;
  std::optional<schedule::Plan> plan;
  std::string message;             // why infeasible / what failed
  bool internal = false;           // the failure is a bug (the residual plan failed verification)
  bool unchanged = false;          // nothing was left to plan: `plan` is the old plan
  std::vector<std::string> notes;  // Residual::notes
};
Outcome replan(const schedule::Problem& original, const schedule::Plan& old, const Request& rq,
               schedule::Planner& planner, const schedule::SolveOptions& options, const schedule::Termination& stop);

// A planner's message about the residual problem in the original's terms:
// every "TEXT (atom N)" names the original atom or what the stand-in
// stands for.
std::string explain(const Residual& r, const schedule::Problem& residual, const std::string& message);

// The position of a vehicle at time t along its plan's waypoints (held at
// the ends). nullopt when the vehicle plan has no waypoints.
std::optional<mission::Point> position_at(const schedule::VehiclePlan& vp, double t);

}  // namespace spaplan::replan
