// `spaplan serve`: a planner on the LMCP bus (docs/formats.md, "LMCP on the
// wire"). It connects to an LMCP TCP server (AMASE's TcpServer, port 5555,
// where UxAS's LmcpObjectNetworkTcpBridge connects), keeps the latest
// vehicle configurations and states, tasks, zones and operating regions,
// and answers each AutomationRequest with a verified AutomationResponse.
// When a vehicle is removed (RemoveEntities) it replans the rest of the
// current plan (replan/), and a new request is planned afresh.
//
// Two layers: Service, the state and the planning, fed with frames and
// returning the frames to send (no sockets: tests drive it directly); and
// run(), the TCP client that feeds it, reconnecting with a backoff and
// keeping the Service (so no state is lost across disconnects).
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spaplan/interop/lmcp_wire.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/scenario.hpp"
#include "spaplan/schedule/planner.hpp"

namespace spaplan::service {

struct Options {
  // Planning.
  std::function<std::unique_ptr<schedule::Planner>()> make_planner;
  double time_limit = 10;     // seconds per request (and per replan)
  long long node_limit = -1;  // -1: none; with a node limit, answers are bit for bit repeatable
  std::optional<mission::CostKind> objective;  // default: the imported scenario's
  std::string travel;                          // "euclid", "visibility", "dubins"; "" keeps the scenario's
  interop::ImportOptions import;
  // CMASI's LoiterAction.Duration is in milliseconds (UxAS and `solve
  // --lmcp` write that), but AMASE's LoiterControl counts it in seconds and
  // would hold 1000 times too long (docs/uxas.md, "Holds"). True: send
  // Durations in whole seconds, for AMASE.
  bool loiter_seconds = false;
  // True: holds as AMASE needs them to end on time (AmaseScenarioOptions::
  // Holds::Release, interop::amase_release_commands): each hold is an
  // indefinite loiter, and its release, the command again from the hold's
  // waypoint (FlyOver), is sent when the simulator's clock (AirVehicleState
  // Time on the wire) reaches half a loiter circle before the planned
  // departure. Replans send their holds in seconds instead (AMASE counts).
  bool release_holds = false;
  // True: each request's plan is made ready for AMASE's synchronized starts
  // (flight::with_sync_holds: every vehicle of a start holds 4 pi R / v at
  // its entry, the start moved later where needed), verified again; a held
  // plan that fails verification is never sent: the verified plan without
  // the holds is, with a logged error. Off by default: serve answers any
  // LMCP peer (UxAS too) with the plan as planned (docs/uxas.md).
  bool sync_holds = false;
  // Each request's messages are written to WORK_DIR/request-N/ as LMCP XML
  // and imported from there (`spaplan solve` plans that folder the same).
  std::string work_dir;
  // Network.
  std::string host = "localhost";
  int port = 5555;
  double retry_min = 0.25, retry_max = 8;  // reconnect backoff, seconds
  int max_connections = -1;               // stop after this many ended connections (-1: never)
  const std::atomic<bool>* stop = nullptr;  // set to end run() (e.g. by SIGINT)
  std::function<void(const std::string&)> log;  // one line each; default: stderr
};

struct Counters {
  long long frames = 0;       // frames read
  long long bad_frames = 0;   // framing errors
  long long bad_messages = 0;  // frames whose LMCP object did not decode
  long long skipped = 0;      // objects of types the planner does not use
  long long requests = 0;
  long long responses = 0;
  long long replans = 0;
  long long releases = 0;     // MissionCommands sent to end holds (release_holds)
  long long failures = 0;     // requests (or replans) that got no response
  long long connections = 0;
};

class Service {
 public:
  explicit Service(Options o);
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  // A framed LMCP message received; returns the sentinel-framed messages
  // to send (AutomationResponses). Never throws on bad input: it logs a
  // located error and goes on.
  std::vector<std::string> receive(const interop::lmcp::Frame& f);
  // Bytes from the stream (framing errors are logged with their offset).
  std::vector<std::string> receive_bytes(std::string_view bytes);
  // A new connection: forget any partial frame; answer what waits.
  std::vector<std::string> connected();
  // The LMCP XML messages of a folder, as if received (e.g. a UxAS
  // MessagesToSend folder). Throws mission::InputError on malformed files.
  void preload(const std::string& dir);

  const Counters& counters() const { return counters_; }
  Counters& counters() { return counters_; }
  void log(const std::string& line) const;

 private:
  struct Impl;
  std::vector<std::string> handle(const std::string& type, const std::string& xml, const std::string& where);
  std::vector<std::string> answer_pending();
  std::optional<std::string> plan_request(std::size_t pending_index);
  std::vector<std::string> due_releases();
  std::optional<std::string> replan_lost(const std::vector<long long>& ids, const std::string& where);
  std::unique_ptr<Impl> impl_;
  Counters counters_;
};

// The TCP client. Returns 0 when stopped (Options::stop or
// max_connections), 2 on bad options (an unknown host is retried, not bad).
int run(const Options& o);
// The same with a Service of the caller's (preloaded, or to inspect after).
int run(Service& svc, const Options& o);

}  // namespace spaplan::service
