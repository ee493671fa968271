// Importing the OpenUxAS examples (scenarios/uxas/<example>/MessagesToSend,
// with their cfg beside): every task type, the ids tasks name, the UxAS
// configuration, the request chosen and TaskRelationships checked at import.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "spaplan/testing/uxas.hpp"
#include "spaplan/interop/geodesy.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"
#include "import_util.hpp"

using namespace spaplan;
using spaplan::testing::TempDir;
using spaplan::testing::error_of;
using spaplan::testing::has_warning;
using spaplan::testing::task;
using spaplan::testing::uxas_dir;

namespace {

std::string messages(const std::string& example) { return uxas_dir(example) + "/MessagesToSend"; }

mission::Point local(const mission::Scenario& s, double lat, double lon) {
  return interop::LocalFrame::of(s).to_local({lat, lon});
}

// A folder with one vehicle, point task 7 and a request whose
// TaskRelationships is `relationships`.
void write_minimal(const TempDir& d, const std::string& relationships) {
  d.write("AirVehicleConfiguration_V1.xml",
          "<AirVehicleConfiguration "
          "Series=\"CMASI\"><ID>1</ID><NominalSpeed>20</NominalSpeed></AirVehicleConfiguration>\n");
  d.write("AirVehicleState_V1.xml", R"(<AirVehicleState Series="CMASI"><ID>1</ID>
  <Location><Location3D Series="CMASI"><Latitude>45.0</Latitude><Longitude>-121.0</Longitude></Location3D></Location>
</AirVehicleState>
)");
  d.write("PointSearchTask_7.xml", R"(<PointSearchTask Series="CMASI"><TaskID>7</TaskID>
  <SearchLocation><Location3D Series="CMASI"><Latitude>45.01</Latitude><Longitude>-121.0</Longitude></Location3D></SearchLocation>
</PointSearchTask>
)");
  d.write("Request.xml",
          "<AutomationRequest Series=\"CMASI\"><EntityList><int64>1</int64></EntityList>\n"
          "  <TaskList><int64>7</int64></TaskList>\n"
          "  <TaskRelationships>" +
              relationships + "</TaskRelationships>\n</AutomationRequest>\n");
}

const char* kCfgCumulative = R"(<UxAS FormatVersion="1.0" EntityID="100">
  <Service Type="AssignmentTreeBranchBoundService" NumberNodesMaximum="250" CostFunction="CUMULATIVE"/>
</UxAS>
)";

}  // namespace

TEST_CASE("06_AutomationDiagram: 4 vehicles, 20 tasks of 8 types, UxAS's settings", "[interop][import][openuxas]") {
  const interop::ImportResult r = interop::import_uxas(messages("06_AutomationDiagram"));
  const mission::Scenario& s = r.scenario;
  CHECK(s.name == "06_AutomationDiagram");  // the example, not "MessagesToSend"
  CHECK(s.vehicles.size() == 4);            // EntityConfiguration 1, 2 are targets, not vehicles
  CHECK(s.tasks.size() == 20);
  CHECK(s.objective == mission::CostKind::Minmax);  // CostFunction="MINMAX"
  REQUIRE(r.node_limit.has_value());
  CHECK(*r.node_limit == 0);
  CHECK(r.cfg_file.find("AutomationDiagram_cfg.xml") != std::string::npos);
  // The cfg files are not messages of an unknown type.
  CHECK_FALSE(has_warning(r, "types: UxAS"));
  CHECK_FALSE(has_warning(r, ", UxAS"));
  // AngledAreaSearchTask 24: AreaOfInterest 124's polygon.
  CHECK(task(s, "24").kind == mission::TaskKind::Area);
  CHECK(task(s, "24").polygon.size() >= 3);
  CHECK(has_warning(r, "AngledAreaSearchTask 24"));
  // ImpactLineSearchTask 29: LineOfInterest 129.
  CHECK(task(s, "29").kind == mission::TaskKind::Line);
  // ImpactPointSearchTask 33: PointOfInterest 133 (its LoiterAction has no <Location>).
  const mission::Point p133 = local(s, 25.329151760019545, -80.52222036521432);
  CHECK(mission::distance(task(s, "33").position, p133) < 1e-6);
  CHECK(has_warning(r, "its LoiterAction has no <Location>"));
  // PatternSearchTask 37: a disc of radius Extent + 0.55 swath around PointOfInterest 137.
  CHECK(task(s, "37").kind == mission::TaskKind::Area);
  // WatchTask 39 watches entity 1 (an EntityState): a visit to its position, no duration.
  const mission::Task& w = task(s, "39");
  CHECK(w.kind == mission::TaskKind::Point);
  REQUIRE(w.duration.has_value());
  CHECK(*w.duration == 0);
  CHECK(mission::distance(w.position, local(s, 25.295627258612505, -80.48851723546046)) < 1e-6);
  CHECK(has_warning(r, "WatchTask 39"));
}

TEST_CASE("IMPACT task geometry follows the UxAS task services", "[interop][import][openuxas]") {
  SECTION("ImpactPointSearchTask with a LoiterAction: a loiter of its radius and duration") {
    const mission::Scenario s = interop::import_uxas(messages("99_Tasks-ImpactPointSearchTask")).scenario;
    const mission::Task& t = task(s, "100");
    CHECK(t.kind == mission::TaskKind::Loiter);
    CHECK(t.radius == 60);
    REQUIRE(t.duration.has_value());
    CHECK(*t.duration == Approx(30.0));  // 30000 ms
  }
  SECTION("ImpactLineSearchTask: the LineOfInterest's points") {
    const mission::Scenario s = interop::import_uxas(messages("99_Tasks-ImpactLineSearchTask")).scenario;
    CHECK(task(s, "100").kind == mission::TaskKind::Line);
    CHECK(task(s, "100").path.size() == 6);
  }
  SECTION("PatternSearchTask: the disc UxAS's spiral covers, Extent + 0.55 swath") {
    interop::ImportOptions o;
    o.area_swath = 200;
    const mission::Scenario s = interop::import_uxas(messages("99_Tasks-PatternSearchTask"), o).scenario;
    const mission::Task& t = task(s, "100");
    REQUIRE(t.kind == mission::TaskKind::Area);
    const mission::Point c = local(s, 30.525723268898915, -87.20688664886517);
    for (const mission::Point& p : t.polygon) CHECK(mission::distance(p, c) == Approx(0 + 0.55 * 200).epsilon(1e-6));
  }
  SECTION("EscortTask: StandoffDistance along the escorted vehicle's heading, with a warning") {
    interop::ImportOptions o;
    o.request = "AutomationRequest_EscortTask_Ahead.xml";
    const interop::ImportResult r = interop::import_uxas(messages("99_Tasks-EscortTask"), o);
    const mission::Task& t = task(r.scenario, "200");
    // Vehicle 101 heads east (90 degrees): 100 m east of it.
    const mission::Point v101 = local(r.scenario, 30.54388004451919, -87.25883371332793);
    CHECK(t.position.x - v101.x == Approx(100).margin(0.5));
    CHECK(t.position.y - v101.y == Approx(0).margin(0.5));
    CHECK(has_warning(r, "EscortTask 200"));
  }
  SECTION("MultiVehicleWatchTask and BlockadeTask: one visit, and a warning about the other vehicles") {
    const interop::ImportResult r = interop::import_uxas(messages("99_Tasks-MultiVehicleWatchTask"));
    CHECK(has_warning(r, "NumberVehicles"));
    CHECK(task(r.scenario, "100").vehicles == std::vector<std::string>{"101", "102"});
  }
  SECTION("CordonTask on ground vehicles") {
    const interop::ImportResult r = interop::import_uxas(messages("99_Tasks-CordonTask"));
    CHECK(r.scenario.vehicles.size() == 4);  // GroundVehicleConfiguration/State
    CHECK(has_warning(r, "CordonTask 100"));
  }
}

TEST_CASE("every OpenUxAS example with MessagesToSend imports", "[interop][import][openuxas]") {
  for (const auto& e : std::filesystem::directory_iterator(std::string(SPAPLAN_SOURCE_DIR) + "/scenarios/uxas")) {
    if (!std::filesystem::is_directory(e.path() / "MessagesToSend")) continue;
    const std::string name = e.path().filename().string();
    INFO(name);
    interop::ImportResult r;
    REQUIRE_NOTHROW(r = interop::import_uxas(messages(name)));
    CHECK(r.scenario.name == name);
    CHECK(r.scenario.objective == mission::CostKind::Minmax);  // every example's cfg asks for MINMAX
    CHECK(!r.cfg_file.empty());
    CHECK_NOTHROW(mission::Mission(r.scenario));
    CHECK(mission::write_scenario_json(interop::import_uxas(messages(name)).scenario) ==
          mission::write_scenario_json(r.scenario));
  }
}

TEST_CASE("tasks naming undefined points, lines, areas or entities are errors", "[interop][import][openuxas]") {
  TempDir d;
  d.copy_from("99_Tasks-PatternSearchTask");
  d.remove("MessagesToSend/PointOfInterest_1.xml");
  CHECK(error_of(d.file("MessagesToSend")) ==
        d.file("MessagesToSend") +
            "/PatternSearchTask_100.xml:2:1: PatternSearchTask 100: SearchLocationID 1 names no PointOfInterest (no "
            "PointOfInterest has PointID 1)");
  TempDir w;
  w.copy_from("99_Tasks-WatchTask");
  w.remove("MessagesToSend/AirVehicleState_V103.xml");
  CHECK(error_of(w.file("MessagesToSend"))
            .find("MultiVehicleWatchTask 100: its WatchedEntityID is 103, but no entity state") != std::string::npos);
}

TEST_CASE("several requests: the cfg's last one, --request, or an error", "[interop][import][openuxas]") {
  const interop::ImportResult r = interop::import_uxas(messages("99_Tasks-BlockadeTask"));
  CHECK(r.request_file.find("AutomationRequest_Blockade.xml") != std::string::npos);  // sent at 9000 ms
  CHECK(r.scenario.tasks.size() == 1);
  CHECK(r.scenario.tasks[0].id == "100");
  interop::ImportOptions o;
  o.request = "AutomationRequest_PointSearch.xml";
  CHECK(interop::import_uxas(messages("99_Tasks-BlockadeTask"), o).scenario.tasks[0].id == "200");
  o.request = "Nope.xml";
  CHECK(error_of(messages("99_Tasks-BlockadeTask"), o).find("--request Nope.xml: no automation request") !=
        std::string::npos);
  // Without the cfg nothing says which one UxAS plans last.
  interop::ImportOptions none;
  none.uxas_cfg = "none";
  CHECK(error_of(messages("99_Tasks-BlockadeTask"), none).find("choose one with --request FILE") != std::string::npos);
}

TEST_CASE("the UxAS cfg: found beside the folder, given, or none", "[interop][import][openuxas]") {
  TempDir d;
  write_minimal(d, "");
  SECTION("none found: spaplan's defaults") {
    const interop::ImportResult r = interop::import_uxas(d.str());
    CHECK(r.cfg_file.empty());
    CHECK_FALSE(r.node_limit.has_value());
    CHECK(r.scenario.objective == mission::CostKind::Cumulative);
  }
  SECTION("a cfg in the folder sets the objective and node limit, and is not a message") {
    d.write("cfg_test.xml", kCfgCumulative);
    const interop::ImportResult r = interop::import_uxas(d.str());
    CHECK(r.scenario.objective == mission::CostKind::Cumulative);
    REQUIRE(r.node_limit.has_value());
    CHECK(*r.node_limit == 250);
    CHECK_FALSE(has_warning(r, "unknown types"));
  }
  SECTION("--uxas-cfg names one; none ignores the one found") {
    TempDir c;
    c.write("settings.xml", R"(<UxAS><Service Type="AssignmentTreeBranchBoundService" CostFunction="MINMAX"/></UxAS>)");
    interop::ImportOptions o;
    o.uxas_cfg = c.file("settings.xml");
    const interop::ImportResult r = interop::import_uxas(d.str(), o);
    CHECK(r.scenario.objective == mission::CostKind::Minmax);
    REQUIRE(r.node_limit.has_value());
    CHECK(*r.node_limit == 0);  // UxAS's default
    o.uxas_cfg = "none";
    CHECK(interop::import_uxas(messages("06_AutomationDiagram"), o).scenario.objective ==
          mission::CostKind::Cumulative);
  }
  SECTION("bad cfg files are located errors") {
    d.write("cfg_bad.xml", R"(<UxAS>
  <Service Type="AssignmentTreeBranchBoundService" NumberNodesMaximum="many"/>
</UxAS>)");
    CHECK(error_of(d.str()) == d.str() +
                                   "/cfg_bad.xml:2:3: UxAS/Service[@Type=\"AssignmentTreeBranchBoundService\"]: "
                                   "NumberNodesMaximum: expected an integer, got \"many\"");
    interop::ImportOptions o;
    o.uxas_cfg = d.file("PointSearchTask_7.xml");
    CHECK(error_of(d.str(), o).find("expected a UxAS configuration file") != std::string::npos);
  }
  SECTION("two cfg files that disagree") {
    d.write("cfg_a.xml", kCfgCumulative);
    d.write("cfg_b.xml", R"(<UxAS><Service Type="AssignmentTreeBranchBoundService" CostFunction="MINMAX"/></UxAS>)");
    CHECK(error_of(d.str()).find("disagree; choose one with --uxas-cfg FILE") != std::string::npos);
  }
}

TEST_CASE("a malformed TaskRelationships fails the import at its place", "[interop][import]") {
  TempDir d;
  write_minimal(d, ".(p7");
  const std::string e = error_of(d.str());
  // The element, then line:column inside its text.
  CHECK(e.rfind(d.str() + "/Request.xml:3:3: TaskRelationships:1:5: error:", 0) == 0);
  TempDir ok;
  write_minimal(ok, ".(p7)");
  CHECK_NOTHROW(interop::import_uxas(ok.str()));
}
