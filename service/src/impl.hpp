// Service's state (Service::Impl) and what its two source files share:
// service.cpp (the messages heard, the requests kept) and plan.cpp
// (planning a request, replanning for lost vehicles).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "responses.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/service/service.hpp"

namespace spaplan::service {

namespace lmcp = interop::lmcp;

namespace detail {

// "1, 2, 3", for log lines.
inline std::string join(const std::vector<long long>& ids) {
  std::string s;
  for (long long id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

}  // namespace detail

// Named, not anonymous: Service::Impl holds them (GCC's subobject-linkage
// rule, which a unity build applies to every file but the first).
namespace state {

struct Pending {
  int number = 0;
  std::string xml;
  std::string where;  // "stream byte N" or the file it was read from
  std::vector<long long> entities;
  std::vector<long long> tasks;
  long long region = 0;  // its OperatingRegion (0: none)
  std::optional<long long> unique_id;  // a UniqueAutomationRequest's RequestID
  bool waiting_logged = false;
};

// The plan last sent, with what it was planned on.
struct Current {
  int request = 0;
  std::unique_ptr<mission::Mission> mission;
  std::unique_ptr<schedule::Problem> problem;
  schedule::Plan plan;
  // Simulator time (ms) when it was sent: the latest state time heard on
  // the wire then, or, if none had come yet (planned from preloaded
  // messages), the time of the first one heard after.
  std::optional<long long> t0_ms;
  std::set<std::string> lost;
  std::optional<long long> cfg_nodes;  // the UxAS cfg's NumberNodesMaximum
  // A UniqueAutomationRequest's RequestID: answered with a
  // UniqueAutomationResponse, as UxAS's planners answer one.
  std::optional<long long> unique_id;
  // Releases still to send (release_holds), by time: plan time (s), the
  // vehicle, the framed MissionCommand.
  std::vector<detail::Release> releases;
  // The CommandIDs sent with the plan, and the simulator time (ms) of the
  // first state that reports flying one: the releases' time 0. Not the
  // time the plan was sent: states queued on the link while it was planned
  // come after it with older times (seen at 20 x real time under load: the
  // releases went out up to 20 s early).
  std::set<long long> commands;
  std::optional<long long> taken_ms;
};

}  // namespace state


struct Service::Impl {
  Options o;
  lmcp::FrameReader reader;
  std::map<std::string, std::string> store;  // "AirVehicleState-400" -> LMCP XML
  std::map<long long, long long> state_time;  // vehicle -> its last state's Time (ms), from the wire
  std::optional<long long> live_time;         // the latest of those
  bool preloading = false;
  std::vector<state::Pending> pending;
  std::optional<state::Current> current;
  long long next_command = 1;
  int requests = 0;
  std::map<long long, long long> sent;  // CommandID -> vehicle, of every command sent
  std::set<long long> flying;           // commands a vehicle has reported flying
  bool online = false;  // requests are planned once connected (not while preloading)
  std::set<std::string> skip_logged;
};

}  // namespace spaplan::service
