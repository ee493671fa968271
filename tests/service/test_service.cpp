// `spaplan serve`'s planner on the bus: the Service fed frames directly,
// and the TCP client against an in-process fake LMCP server on loopback.
#include <catch2/catch.hpp>
#include <pugixml.hpp>
#include <fmt/format.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "spaplan/bnb/planners.hpp"
#include "spaplan/interop/amase.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/interop/lmcp_wire.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/plan.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/service/service.hpp"

using namespace spaplan;
namespace fs = std::filesystem;
namespace lmcp = interop::lmcp;

namespace {

const std::string kExample = std::string(SPAPLAN_SOURCE_DIR) + "/scenarios/uxas/assign-tasks";
constexpr long long kNodes = 5000;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string frame_of(const std::string& xml) {
  return lmcp::sentinel(lmcp::lmcp_frame(lmcp::pack(xml), lmcp::full_name_of(xml)));
}

// The example's messages as frames: (file name, frame), request last.
std::vector<std::pair<std::string, std::string>> example_frames(const std::string& dir = kExample) {
  std::vector<std::pair<std::string, std::string>> out, request;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files) {
    const std::string xml = slurp(p);
    (xml.find("<AutomationRequest") != std::string::npos ? request : out).emplace_back(p.filename().string(), frame_of(xml));
  }
  REQUIRE(request.size() == 1);
  out.push_back(request.front());
  return out;
}

struct Logged {
  std::vector<std::string> lines;
  bool has(const std::string& s) const {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(s) != std::string::npos; });
  }
};

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("spaplan-service-test-" + std::to_string(::getpid()));
  Scratch() { fs::remove_all(dir); }
  ~Scratch() {
    if (std::getenv("SPAPLAN_TEST_LOG")) return;  // kept to look at
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

service::Options options(Logged& log, const Scratch& s) {
  service::Options o;
  o.make_planner = [] { return std::make_unique<bnb::BnbPlanner>(); };
  o.time_limit = 60;
  o.node_limit = kNodes;
  o.work_dir = s.dir.string();
  o.log = [&log](const std::string& l) {
    log.lines.push_back(l);
    if (std::getenv("SPAPLAN_TEST_LOG")) std::fprintf(stderr, "%s\n", l.c_str());
  };
  o.retry_min = 0.05;
  o.retry_max = 0.2;
  return o;
}

// The AutomationResponses among frames.
std::vector<std::string> responses(const std::vector<std::string>& frames) {
  std::vector<std::string> out;
  lmcp::FrameReader r;
  for (const std::string& f : frames) r.feed(f);
  std::string err;
  while (auto f = r.next(&err)) {
    const lmcp::Decoded d = lmcp::unpack(f->payload);
    REQUIRE(d.type == "AutomationResponse");
    out.push_back(d.xml);
  }
  REQUIRE(err.empty());
  return out;
}

// What `spaplan solve DIR --lmcp` writes, with the same planner and budget,
// for the folder the service kept of a request (the messages as they came
// over the wire: real32 fields are floats there, so a zone's corners may
// differ from the XML files' in the last bits, and so may a plan).
std::string solved_directly(const fs::path& dir) {
  const mission::Scenario s = interop::import_uxas(dir.string()).scenario;
  mission::Mission m(s);
  const schedule::Problem p = schedule::bind(m, s.objective, s.dot);
  bnb::BnbPlanner planner;
  const schedule::SolveResult r =
      planner.solve(p, {}, schedule::Termination::time_limit(60) | schedule::Termination::node_limit(kNodes));
  REQUIRE(r.plan);
  return interop::write_automation_response(s, *r.plan);
}

std::string remove_entities(long long id) {
  return frame_of("<RemoveEntities Series=\"CMASI\"><EntityList><int64>" + std::to_string(id) +
                  "</int64></EntityList></RemoveEntities>");
}

}  // namespace

TEST_CASE("a request on the wire gets the plan `solve` makes of the same messages", "[service]") {
  Logged log;
  Scratch scratch;
  service::Service svc(options(log, scratch));
  CHECK(svc.connected().empty());
  std::string stream;
  for (const auto& [name, frame] : example_frames()) stream += frame;
  const std::vector<std::string> out = responses(svc.receive_bytes(stream));
  REQUIRE(out.size() == 1);
  // Bit for bit what `solve` makes of the folder the service kept.
  CHECK(out.front() == lmcp::unpack(lmcp::pack(solved_directly(scratch.dir / "request-1"))).xml);
  CHECK(interop::parse_automation_response(out.front()).size() == 2);
  CHECK(svc.counters().responses == 1);
  CHECK(svc.counters().bad_frames == 0);
  // Kept for reproducing: the messages as a folder, the plan and the answer.
  CHECK(fs::exists(scratch.dir / "request-1" / "request.xml"));
  CHECK(fs::exists(scratch.dir / "request-1" / "response.xml"));
  CHECK(log.has("request 1: 2 vehicles, 6 tasks"));
}

TEST_CASE("a UniqueAutomationRequest on the wire is answered with a UniqueAutomationResponse", "[service]") {
  Logged log;
  Scratch scratch;
  service::Service svc(options(log, scratch));
  CHECK(svc.connected().empty());
  std::vector<std::pair<std::string, std::string>> frames = example_frames();
  // The example's AutomationRequest inside a UniqueAutomationRequest (UXTASK).
  pugi::xml_document rq;
  REQUIRE(rq.load_file((kExample + "/" + frames.back().first).c_str()));
  std::ostringstream inner;
  rq.document_element().print(inner);
  frames.back().second = frame_of("<UniqueAutomationRequest Series=\"UXTASK\"><RequestID>42</RequestID><OriginalRequest>" +
                                  inner.str() + "</OriginalRequest></UniqueAutomationRequest>");
  std::string stream;
  for (const auto& [name, frame] : frames) stream += frame;
  lmcp::FrameReader r;
  for (const std::string& f : svc.receive_bytes(stream)) r.feed(f);
  std::string err;
  const auto f = r.next(&err);
  REQUIRE(f);
  CHECK(f->descriptor == "uxas.messages.task.UniqueAutomationResponse");
  const lmcp::Decoded d = lmcp::unpack(f->payload);
  REQUIRE(d.type == "UniqueAutomationResponse");
  pugi::xml_document got;
  REQUIRE(got.load_string(d.xml.c_str()));
  CHECK(got.document_element().child("ResponseID").text().as_llong() == 42);
  // Its OriginalResponse is what `solve` makes of the same messages.
  std::ostringstream original;
  got.document_element().child("OriginalResponse").first_child().print(original);
  CHECK(lmcp::pack(original.str()) == lmcp::pack(solved_directly(scratch.dir / "request-1")));
  CHECK(interop::parse_automation_response(d.xml).size() == 2);
  CHECK(log.has("UniqueAutomationResponse sent"));
  CHECK(!r.next(&err));
}

TEST_CASE("SoI's TemporalAutomationRequest is decoded on the wire and answered as from its file", "[service]") {
  const std::string firefight = std::string(SPAPLAN_SOURCE_DIR) + "/scenarios/uxas/firefight";
  Logged log_wire, log_file;
  Scratch scratch;
  service::Options ow = options(log_wire, scratch), of = options(log_file, scratch);
  ow.work_dir = (scratch.dir / "wire").string();
  of.work_dir = (scratch.dir / "file").string();
  service::Service wire(ow), file(of);
  CHECK(wire.connected().empty());
  std::string stream;
  for (const auto& [name, frame] : example_frames(firefight)) stream += frame;
  const std::vector<std::string> a = responses(wire.receive_bytes(stream));
  file.preload(firefight);
  const std::vector<std::string> b = responses(file.connected());
  REQUIRE(a.size() == 1);
  REQUIRE(b.size() == 1);
  CHECK(a.front() == b.front());
  CHECK(wire.counters().skipped == 0);
  CHECK(log_wire.has("(TemporalAutomationRequest, vehicles 400, 500, 600, 700)"));
}

TEST_CASE("bad frames and bad messages are logged with their place and skipped; the request is still answered", "[service]") {
  Logged log;
  Scratch scratch;
  service::Service svc(options(log, scratch));
  svc.connected();
  const auto frames = example_frames();
  std::string corrupt_frame = frames[0].second;
  corrupt_frame[corrupt_frame.size() / 2] ^= 0x11;  // sentinel checksum wrong
  // A frame that checks, around an LMCP message that does not.
  std::string bad_lmcp = lmcp::pack(R"(<RemoveTasks Series="CMASI"><TaskList><int64>99</int64></TaskList></RemoveTasks>)");
  bad_lmcp[4] = 0x7f;  // size field wrong
  const std::string bad_message = lmcp::sentinel(lmcp::lmcp_frame(bad_lmcp, "afrl.cmasi.RemoveTasks"));
  // An object of a series this tool does not know.
  std::string unknown = lmcp::pack(R"(<SessionStatus Series="CMASI"/>)");
  unknown[8 + 1] = 'X';
  unknown.replace(unknown.size() - 4, 4, std::string(4, '\0'));
  const std::string unknown_frame = lmcp::sentinel(lmcp::lmcp_frame(unknown, "xmpl.Thing"));

  std::string stream = "hello" + corrupt_frame + bad_message + unknown_frame;
  for (const auto& [name, frame] : frames) stream += frame;
  std::vector<std::string> sent;
  // Fed in small pieces, as TCP may deliver it.
  for (std::size_t at = 0; at < stream.size(); at += 97)
    for (std::string& s : svc.receive_bytes(std::string_view(stream).substr(at, 97))) sent.push_back(std::move(s));
  CHECK(responses(sent).size() == 1);
  CHECK(svc.counters().bad_frames == 2);  // the noise, the corrupt frame
  CHECK(svc.counters().bad_messages == 1);
  CHECK(log.has("stream byte 0: 5 bytes outside any frame"));
  CHECK(log.has("stream byte 5: bad frame: checksum"));
  CHECK(log.has(fmt::format("frame at stream byte {} (afrl.cmasi.RemoveTasks): bad LMCP message: byte 4:", 5 + corrupt_frame.size())));
  CHECK(log.has("series XMASI type 46 (xmpl.Thing) are not known to this tool"));
}

TEST_CASE("a request waits for its vehicles' states, a lost vehicle replans the rest", "[service]") {
  Logged log;
  Scratch scratch;
  service::Service svc(options(log, scratch));
  svc.connected();
  auto frames = example_frames();
  // The request first, then the rest.
  std::rotate(frames.rbegin(), frames.rbegin() + 1, frames.rend());
  std::vector<std::string> sent;
  for (const auto& [name, frame] : frames)
    for (std::string& s : svc.receive_bytes(frame)) sent.push_back(std::move(s));
  REQUIRE(responses(sent).size() == 1);
  CHECK(log.has("request 1 waits for the configuration and state of vehicles"));
  const auto first = interop::parse_automation_response(responses(sent).front());
  REQUIRE(first.size() == 2);
  // The simulator reports vehicle 1 flying its command: logged.
  std::string state = slurp(kExample + "/AirVehicleState_V1.xml");
  const auto at = state.find("<CurrentCommand>0</CurrentCommand>");
  REQUIRE(at != std::string::npos);
  state.replace(at, 34, fmt::format("<CurrentCommand>{}</CurrentCommand>", first[0].command_id));
  CHECK(svc.receive_bytes(frame_of(state)).empty());
  CHECK(log.has(fmt::format("vehicle {} flies command {}", first[0].vehicle_id, first[0].command_id)));

  // Vehicle 1 is lost: the other is sent the rest, with its tasks.
  const std::vector<std::string> out = responses(svc.receive_bytes(remove_entities(first[0].vehicle_id)));
  REQUIRE(out.size() == 1);
  const auto again = interop::parse_automation_response(out.front());
  REQUIRE(again.size() == 1);
  CHECK(again[0].vehicle_id == first[1].vehicle_id);
  CHECK(svc.counters().replans == 1);
  CHECK(log.has("replanned"));
  // Removing it again changes nothing.
  CHECK(svc.receive_bytes(remove_entities(first[0].vehicle_id)).empty());
}

TEST_CASE("preloaded messages are answered on connecting", "[service]") {
  Logged log;
  Scratch scratch;
  service::Service svc(options(log, scratch));
  svc.preload(kExample);
  const std::vector<std::string> first = responses(svc.connected());
  REQUIRE(first.size() == 1);
  const auto cmds = interop::parse_automation_response(first.front());
  REQUIRE(cmds.size() == 2);
  // The simulator's clock starts with the first state heard after the
  // answer (the files' Time is not its clock): lost 50 s later.
  auto state_at = [&](const char* file, long long ms) {
    std::string st = slurp(kExample + "/" + file);
    const auto a = st.find("<Time>"), b = st.find("</Time>");
    REQUIRE(a != std::string::npos);
    st.replace(a, b - a, "<Time>" + std::to_string(ms));
    return frame_of(st);
  };
  CHECK(svc.receive_bytes(state_at("AirVehicleState_V2.xml", 100000)).empty());
  CHECK(svc.receive_bytes(state_at("AirVehicleState_V2.xml", 150000)).empty());
  CHECK(responses(svc.receive_bytes(remove_entities(cmds[0].vehicle_id))).size() == 1);
  CHECK(log.has(fmt::format("vehicles {} lost at 50.0 s: replanned", cmds[0].vehicle_id)));
  CHECK_THROWS_AS(svc.preload(kExample + "/nothing-here"), mission::InputError);
}

TEST_CASE("with loiter_seconds (serve --holds seconds), LoiterAction Durations go in whole seconds, for AMASE", "[service]") {
  // firefight's plan waits for its synchronized starts: it has holds.
  const std::string firefight = std::string(SPAPLAN_SOURCE_DIR) + "/scenarios/uxas/firefight";
  std::vector<std::vector<long long>> durations;
  for (bool seconds : {false, true}) {
    Logged log;
    Scratch scratch;
    service::Options o = options(log, scratch);
    o.loiter_seconds = seconds;
    service::Service svc(o);
    svc.preload(firefight);
    const std::vector<std::string> out = responses(svc.connected());
    REQUIRE(out.size() == 1);
    std::vector<long long> d;
    for (const auto& mc : interop::parse_automation_response(out.front()))
      for (const auto& w : mc.waypoints)
        if (w.loiter) d.push_back(w.loiter->duration_ms);
    durations.push_back(d);
  }
  REQUIRE(!durations[0].empty());
  // Holds that round to 0 s are dropped (AMASE would never end them).
  std::vector<long long> expected;
  for (long long ms : durations[0])
    if (std::llround(static_cast<double>(ms) / 1000.0) > 0) expected.push_back(std::llround(static_cast<double>(ms) / 1000.0));
  CHECK(durations[1] == expected);
  CHECK(std::find(durations[1].begin(), durations[1].end(), 0) == durations[1].end());
}

TEST_CASE("with sync_holds and release_holds (serve --sync-holds --holds release), the held plan goes out and "
          "its releases follow on the simulator's clock, as amase-scenario times them", "[service]") {
  // Four vehicles starting together (tests/amase/firefight-sync/README.md).
  const std::string sync = std::string(SPAPLAN_SOURCE_DIR) + "/tests/amase/firefight-sync";
  Logged log;
  Scratch scratch;
  service::Options o = options(log, scratch);
  o.sync_holds = true;
  o.release_holds = true;
  service::Service svc(o);
  svc.preload(sync);
  const std::vector<std::string> out = responses(svc.connected());
  REQUIRE(out.size() == 1);
  CHECK(log.has("request 1: sync start moved: "));
  // The plan kept is the held one, verified.
  const schedule::Plan held = schedule::read_plan_file((scratch.dir / "request-1" / "plan.json").string());
  CHECK(held.method.find("+sync-holds") != std::string::npos);
  // Every hold is an indefinite loiter, ended by a release.
  int holds = 0;
  for (const auto& mc : interop::parse_automation_response(out.front()))
    for (const auto& w : mc.waypoints)
      if (w.loiter) {
        CHECK(w.loiter->duration_ms == -1);
        ++holds;
      }
  REQUIRE(holds > 0);
  // The releases amase-scenario would place for the held plan's response
  // (the scenario as serve imported it from the wire), at command time 0.
  const mission::Scenario wire = interop::import_uxas((scratch.dir / "request-1").string()).scenario;
  const interop::AmaseReleasedResponse expected =
      interop::amase_release_commands(interop::write_automation_response(wire, held), "response");
  long long command = 0;  // the CurrentCommand the states report
  auto state_at = [&](long long vehicle, long long ms) {
    std::string st = slurp(fmt::format("{}/AirVehicleState_V{}.xml", sync, vehicle));
    const auto a = st.find("<Time>"), b = st.find("</Time>");
    REQUIRE(a != std::string::npos);
    st.replace(a, b - a, "<Time>" + std::to_string(ms));
    const std::string cc = "<CurrentCommand>0</CurrentCommand>";
    const auto c = st.find(cc);
    REQUIRE(c != std::string::npos);
    st.replace(c, cc.size(), fmt::format("<CurrentCommand>{}</CurrentCommand>", command));
    return frame_of(st);
  };
  // States from before the plan was taken up (still flying command 0) do
  // not start its clock; the first that reports flying it does (plan time
  // 0); then the clock runs in half seconds and each release is sent on
  // the first state at or after its time.
  command = 0;
  for (long long ms : {1000, 3000}) CHECK(svc.receive_bytes(state_at(400, ms)).empty());
  command = 1;
  const long long t0 = 5000;
  CHECK(svc.receive_bytes(state_at(400, t0)).empty());
  struct Sent {
    double at;
    interop::LmcpMissionCommand mc;
    std::string xml;
  };
  std::vector<Sent> sent;
  for (long long ms = t0 + 500; ms <= t0 + 1200000 && sent.size() < static_cast<std::size_t>(holds); ms += 500) {
    lmcp::FrameReader r;
    for (const std::string& f : svc.receive_bytes(state_at(400, ms))) r.feed(f);
    std::string err;
    while (auto f = r.next(&err)) {
      const lmcp::Decoded d = lmcp::unpack(f->payload);
      REQUIRE(d.type == "MissionCommand");
      sent.push_back({static_cast<double>(ms - t0) / 1000.0, interop::parse_automation_response(d.xml).front(), d.xml});
    }
    REQUIRE(err.empty());
  }
  REQUIRE(sent.size() == static_cast<std::size_t>(holds));
  CHECK(svc.counters().releases == holds);
  // Each one starts at a hold's waypoint, taken by flying over it, and goes
  // out within half a second (the state interval here) after its time.
  REQUIRE(expected.releases.size() == sent.size());
  for (std::size_t k = 0; k < sent.size(); ++k) {
    const Sent& x = sent[k];
    CHECK(x.mc.vehicle_id == expected.releases[k].vehicle);
    CHECK(x.at >= expected.releases[k].time - 1e-9);
    CHECK(x.at < expected.releases[k].time + 0.5 + 1e-9);
    pugi::xml_document d;
    REQUIRE(d.load_string(x.xml.c_str()));
    const std::string first = std::to_string(x.mc.first_waypoint);
    const pugi::xpath_node turn =
        d.select_node(("//Waypoint[Number='" + first + "']/TurnType").c_str());
    REQUIRE(turn);
    CHECK(std::string(turn.node().text().get()) == "FlyOver");
  }
}

TEST_CASE("with sync_holds, a held plan that fails verification is not sent: the verified plan without the "
          "holds is, and the error is logged", "[service]") {
  const fs::path sync = fs::path(SPAPLAN_SOURCE_DIR) / "tests/amase/firefight-sync";
  Scratch scratch;
  auto serve = [&](const fs::path& folder, bool holds, Logged& log) {
    service::Options o = options(log, scratch);
    o.work_dir = (scratch.dir / (holds ? "held" : "plain")).string();
    o.sync_holds = holds;
    service::Service svc(o);
    svc.preload(folder.string());
    REQUIRE(responses(svc.connected()).size() == 1);
    return schedule::read_plan_file((fs::path(o.work_dir) / "request-1" / "plan.json").string());
  };
  Logged plain_log;
  const schedule::Plan plain = serve(sync, false, plain_log);
  CHECK(plain_log.has("request 1: note: 1 synchronized start(s) sent without AMASE's sync holds (--sync-holds)"));
  // A deadline on the four line searches that the plan keeps with 5 s to
  // spare, and the held plan (77.5 s later) breaks.
  double end = 0;
  for (const auto& vp : plain.vehicles)
    for (const auto& so : vp.schedule)
      if (so.task >= "1005" && so.task <= "1008") end = std::max(end, so.end);
  const fs::path copy = scratch.dir / "firefight-sync-deadline";
  fs::create_directories(scratch.dir);
  fs::copy(sync, copy, fs::copy_options::recursive);
  const fs::path request = copy / "tasks" / "1001_AutomationRequest.xml";
  std::string text = slurp(request);
  const std::string relation = "S|(p1005 p1006 p1007 p1008)</TaskRelationships>";
  const auto at = text.find(relation);
  REQUIRE(at != std::string::npos);
  text.replace(at, relation.size(),
               fmt::format("S|(p1005 p1006 p1007 p1008)_[0,{}]</TaskRelationships>", std::llround(std::ceil(end + 5) * 1000)));
  std::ofstream(request, std::ios::binary) << text;
  Logged log;
  const schedule::Plan sent = serve(copy, true, log);
  CHECK(log.has("request 1: error: the plan with sync holds fails verification ("));
  CHECK(log.has("sending the verified plan without them"));
  CHECK(sent.method.find("+sync-holds") == std::string::npos);
  CHECK(sent.cost == plain.cost);
}

// ------------------------------------------------------------ TCP

namespace {

// A one-shot LMCP server on loopback: listen, and run a script per
// connection.
class FakeServer {
 public:
  FakeServer() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    REQUIRE(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    REQUIRE(::listen(fd_, 4) == 0);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~FakeServer() { ::close(fd_); }
  int port() const { return port_; }
  // A client, within 30 s (else -1).
  int accept() {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 30000) != 1) return -1;
    return ::accept(fd_, nullptr, nullptr);
  }

 private:
  int fd_ = -1;
  int port_ = 0;
};

void send_all(int fd, const std::string& s) {
  std::size_t at = 0;
  while (at < s.size()) {
    const ssize_t n = ::send(fd, s.data() + at, s.size() - at, MSG_NOSIGNAL);
    if (n <= 0) return;
    at += static_cast<std::size_t>(n);
  }
}

// Reads until one AutomationResponse frame has arrived (30 s at most).
std::optional<std::string> read_response(int fd, lmcp::FrameReader& r) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  char buf[4096];
  while (std::chrono::steady_clock::now() < until) {
    std::string err;
    if (auto f = r.next(&err)) return lmcp::unpack(f->payload).xml;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) != 1) continue;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return std::nullopt;
    r.feed(std::string_view(buf, static_cast<std::size_t>(n)));
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("serve over TCP: survives a disconnect mid-frame, keeps its state, answers and replans", "[service][tcp]") {
  Logged log;
  Scratch scratch;
  FakeServer server;
  const auto frames = example_frames();
  std::vector<std::string> got;
  std::thread script([&] {
    // Connection 1: half of the messages, then a frame cut in the middle.
    int c = server.accept();
    if (c < 0) return;
    for (std::size_t k = 0; k < frames.size() / 2; ++k) send_all(c, frames[k].second);
    send_all(c, frames[frames.size() / 2].second.substr(0, 20));
    ::close(c);
    // Connection 2: the rest, the answer, a lost vehicle, the new answer.
    c = server.accept();
    if (c < 0) return;
    for (std::size_t k = frames.size() / 2; k < frames.size(); ++k) send_all(c, frames[k].second);
    lmcp::FrameReader r;
    if (auto a = read_response(c, r)) {
      got.push_back(*a);
      const auto cmds = interop::parse_automation_response(*a);
      send_all(c, remove_entities(cmds.front().vehicle_id));
      if (auto b = read_response(c, r)) got.push_back(*b);
    }
    ::close(c);
  });
  service::Options o = options(log, scratch);
  o.host = "127.0.0.1";
  o.port = server.port();
  o.max_connections = 2;
  service::Service svc(o);
  CHECK(service::run(svc, o) == 0);
  script.join();
  REQUIRE(got.size() == 2);
  CHECK(got[0] == lmcp::unpack(lmcp::pack(solved_directly(scratch.dir / "request-1"))).xml);
  CHECK(interop::parse_automation_response(got[1]).size() == 1);
  CHECK(svc.counters().connections == 2);
  CHECK(log.has("connection 1: closed by the server"));
  CHECK(log.has("connected to 127.0.0.1:"));
}

TEST_CASE("serve retries a server that is not there, and stops when told", "[service][tcp]") {
  Logged log;
  Scratch scratch;
  int port = 0;
  {
    FakeServer gone;  // a port nobody listens on once it is closed
    port = gone.port();
  }
  std::atomic<bool> stop{false};
  service::Options o = options(log, scratch);
  o.host = "127.0.0.1";
  o.port = port;
  o.stop = &stop;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    stop = true;
  });
  CHECK(service::run(o) == 0);
  stopper.join();
  CHECK(log.has("cannot connect to 127.0.0.1:"));
  CHECK(log.has("retrying in"));
}
