// Importing UxAS message folders: the real examples, the local frame, and
// the error and warning messages.
#include <GeographicLib/LocalCartesian.hpp>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "spaplan/testing/uxas.hpp"
#include "spaplan/interop/geodesy.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/problem.hpp"
#include "import_util.hpp"

using namespace spaplan;
using spaplan::testing::TempDir;
using spaplan::testing::error_of;
using spaplan::testing::has_warning;
using spaplan::testing::task;
using spaplan::testing::uxas_dir;

namespace {

std::vector<std::string> ids_of(const std::vector<mission::Zone>& zones) {
  std::vector<std::string> out;
  for (const auto& z : zones) out.push_back(z.id);
  return out;
}

// A minimal valid folder: one vehicle, one point task, a request.
void write_minimal(const TempDir& d) {
  d.write("AirVehicleConfiguration_V1.xml", R"(<AirVehicleConfiguration Series="CMASI">
  <ID>1</ID>
  <NominalSpeed>20</NominalSpeed>
</AirVehicleConfiguration>
)");
  d.write("AirVehicleState_V1.xml", R"(<AirVehicleState Series="CMASI">
  <ID>1</ID>
  <Location><Location3D Series="CMASI"><Latitude>45.0</Latitude><Longitude>-121.0</Longitude></Location3D></Location>
</AirVehicleState>
)");
  d.write("PointSearchTask_7.xml", R"(<PointSearchTask Series="CMASI">
  <SearchLocation><Location3D Series="CMASI"><Latitude>45.01</Latitude><Longitude>-121.0</Longitude></Location3D></SearchLocation>
  <DwellTime>2500</DwellTime>
  <TaskID>7</TaskID>
</PointSearchTask>
)");
}

}  // namespace

TEST_CASE("every UxAS example folder imports into a valid scenario", "[interop][import]") {
  for (const std::string& name : spaplan::testing::uxas_folders()) {
    INFO(name);
    const interop::ImportResult r = interop::import_uxas(uxas_dir(name));
    const mission::Scenario& s = r.scenario;
    CHECK(s.name == name);
    CHECK(!s.vehicles.empty());
    CHECK(!s.tasks.empty());
    CHECK(s.dot == mission::DotSemantics::Assignment);
    CHECK(s.objective == mission::CostKind::Cumulative);
    REQUIRE(s.origin_lat.has_value());
    REQUIRE(s.origin_lon.has_value());
    CHECK(!r.request_file.empty());
    CHECK_NOTHROW(mission::Mission(s));
    // Deterministic: a second import writes the same file.
    CHECK(mission::write_scenario_json(interop::import_uxas(uxas_dir(name)).scenario) == mission::write_scenario_json(s));
    // And the JSON form reads back to the same scenario.
    CHECK(mission::write_scenario_json(mission::parse_scenario_json(mission::write_scenario_json(s))) ==
          mission::write_scenario_json(s));
  }
}

TEST_CASE("firefight: vehicles, tasks, zones and the request", "[interop][import]") {
  const interop::ImportResult r = interop::import_uxas(uxas_dir("firefight"));
  const mission::Scenario& s = r.scenario;
  REQUIRE(s.vehicles.size() == 4);
  CHECK(s.vehicles[0].id == "400");
  CHECK(s.vehicles[3].id == "700");
  CHECK(s.vehicles[0].speed == 22.0);
  CHECK(s.vehicles[0].min_speed == Approx(18.0055561065674));
  CHECK(s.vehicles[0].max_speed == Approx(33.4388885498047));
  CHECK(s.vehicles[0].max_bank == 20.0);
  CHECK(s.vehicles[0].altitude == 700.0);
  REQUIRE(s.vehicles[0].heading.has_value());
  CHECK(*s.vehicles[0].heading == 90.0);

  REQUIRE(s.tasks.size() == 12);
  const auto points = std::count_if(s.tasks.begin(), s.tasks.end(), [](const auto& t) { return t.kind == mission::TaskKind::Point; });
  const auto lines = std::count_if(s.tasks.begin(), s.tasks.end(), [](const auto& t) { return t.kind == mission::TaskKind::Line; });
  CHECK(points == 8);
  CHECK(lines == 4);
  // DwellTime is milliseconds (CMASI 3).
  REQUIRE(task(s, "1009").duration.has_value());
  CHECK(*task(s, "1009").duration == Approx(0.005));
  CHECK(task(s, "1009").vehicles == std::vector<std::string>{"400"});
  // 1005 lists EligibleEntities twice (empty, then 400): the lists merge.
  CHECK(task(s, "1005").vehicles == std::vector<std::string>{"400"});
  CHECK(task(s, "1005").path.size() == 2);

  // Three UxAS keep-out zones; zone 2's boundary crosses itself, so its
  // two loops become zones 2a and 2b.
  CHECK(ids_of(s.keep_out) == std::vector<std::string>{"1", "2a", "2b", "3"});
  CHECK(s.keep_out[0].polygon.size() == 4);  // a Rectangle
  CHECK(has_warning(r, "keep-out zone 2 ("));
  CHECK(s.zone_padding == 0);

  CHECK(s.dot == mission::DotSemantics::Assignment);
  CHECK(s.spec == ".(p1009 p1010 p1011 p1012 p1013 p1014 p1015 p1016)S.(p1005 p1006 p1007 p1008)");
  CHECK(r.request_file == uxas_dir("firefight") + "/tasks/1001_AutomationRequest.xml");

  // Point searches inside fire zones are viewed from just outside them.
  CHECK(has_warning(r, "PointSearchTask 1014"));
  CHECK(has_warning(r, "PointSearchTask 1016"));
  mission::Mission m(s);
  const auto p = schedule::bind(m, s.objective, s.dot);
  CHECK(p.atom_count() == 12);
}

TEST_CASE("heatmap-temporal: the operating region picks the zones, later task ids win", "[interop][import]") {
  const interop::ImportResult r = interop::import_uxas(uxas_dir("heatmap-temporal"));
  const mission::Scenario& s = r.scenario;
  // OperatingRegion 314 lists keep-out zones 1-4 of the 12 in the folder.
  CHECK(ids_of(s.keep_out) == std::vector<std::string>{"1", "2", "3", "4"});
  CHECK(has_warning(r, "keep-out zones 5, 6, 7, 8, 9, 10, 11, 12 are not in operating region 314: ignored"));
  CHECK(s.zone_padding == Approx(60.9599990844727));
  // 1002_LineSearch.xml and 5010_LineSearch.xml both define task 5010.
  CHECK(has_warning(r, "task 5010 is defined twice"));
  CHECK(s.tasks.size() == 4);
  CHECK(s.spec == ".(p1000 p5010)S.(p1001 p1003)");
}

TEST_CASE("assign-tasks: areas from polygons and circles, keep-in zones checked", "[interop][import]") {
  const interop::ImportResult r = interop::import_uxas(uxas_dir("assign-tasks"));
  const mission::Scenario& s = r.scenario;
  CHECK(task(s, "5").kind == mission::TaskKind::Area);
  CHECK(task(s, "5").polygon.size() == 6);
  CHECK(task(s, "6").polygon.size() == 32);  // a Circle as a 32-gon
  CHECK(task(s, "6").swath == interop::ImportOptions{}.area_swath);
  // The 32-gon's corners lie on the circle (an area is not enlarged).
  const mission::Point c = [&] {
    mission::Point sum;
    for (const auto& p : task(s, "6").polygon) sum = {sum.x + p.x / 32, sum.y + p.y / 32};
    return sum;
  }();
  for (const auto& p : task(s, "6").polygon) CHECK(mission::distance(c, p) == Approx(3374.1794).epsilon(1e-6));
  CHECK(ids_of(s.keep_out) == std::vector<std::string>{"1", "2"});
  CHECK(has_warning(r, "keep-in zone 3 is checked"));
  CHECK(s.spec == "|(.(p1 +(p3 p5)) .(p2 p4 p6))");
}

TEST_CASE("waterway-search: no TaskRelationships means all tasks in parallel", "[interop][import]") {
  const mission::Scenario s = interop::import_uxas(uxas_dir("waterway-search")).scenario;
  CHECK(s.spec == "p1000");
  REQUIRE(s.tasks.size() == 1);
  CHECK(s.tasks[0].path.size() == 90);

  TempDir d;
  d.copy_from("temporal-test-1");
  d.remove("AutomationRequest_All.xml");
  const interop::ImportResult r = interop::import_uxas(d.str());
  CHECK(r.scenario.spec == "|(p1 p2 p3)");
  CHECK(r.request_file.empty());
  CHECK(has_warning(r, "no AutomationRequest"));
}

TEST_CASE("the local frame is GeographicLib's LocalCartesian at the vehicles' mean position", "[interop][geodesy]") {
  const mission::Scenario s = interop::import_uxas(uxas_dir("firefight")).scenario;
  // The four AirVehicleState positions of the firefight folder.
  const double lats[] = {45.33, 45.3507, 45.295, 45.2772};
  const double lons[] = {-121.0409, -120.9593, -120.9056, -120.9728};
  double lat0 = 0, lon0 = 0;
  for (int i = 0; i < 4; ++i) {
    lat0 += lats[i] / 4;
    lon0 += lons[i] / 4;
  }
  REQUIRE(s.origin_lat.has_value());
  CHECK(*s.origin_lat == Approx(lat0).margin(1e-12));
  CHECK(*s.origin_lon == Approx(lon0).margin(1e-12));

  // Task 1009's SearchLocation, 45.351 N 121.035 W, against GeographicLib.
  const GeographicLib::LocalCartesian lc(*s.origin_lat, *s.origin_lon, s.origin_alt);
  double x = 0, y = 0, z = 0;
  lc.Forward(45.351, -121.035, s.origin_alt, x, y, z);
  CHECK(task(s, "1009").position.x == Approx(x).margin(1e-6));
  CHECK(task(s, "1009").position.y == Approx(y).margin(1e-6));
  // About 5.1 km west and 4.2 km north of the origin (a sanity check of
  // the axes: x east, y north).
  CHECK(x == Approx(-(121.035 + lon0) * 111320 * std::cos(lat0 * 3.141592653589793 / 180)).epsilon(0.01));
  CHECK(y == Approx((45.351 - lat0) * 111130).epsilon(0.01));

  // Round trip to 1e-9 degrees.
  const interop::LocalFrame frame = interop::LocalFrame::of(s);
  const interop::LatLon back = frame.to_geodetic(task(s, "1009").position);
  CHECK(back.lat == Approx(45.351).margin(1e-9));
  CHECK(back.lon == Approx(-121.035).margin(1e-9));
  for (const auto& v : s.vehicles) {
    const interop::LatLon g = frame.to_geodetic(v.position);
    const mission::Point p = frame.to_local(g);
    CHECK(p.x == Approx(v.position.x).margin(1e-6));
    CHECK(p.y == Approx(v.position.y).margin(1e-6));
  }
  CHECK(lats[0] == Approx(frame.to_geodetic(s.vehicles[0].position).lat).margin(1e-9));
}

TEST_CASE("malformed XML is an error naming the file, line and column", "[interop][errors]") {
  TempDir d;
  write_minimal(d);
  d.write("tasks/Broken.xml", "<PointSearchTask Series=\"CMASI\">\n  <TaskID>8</TaskID>\n  <Label>x</Lable>\n</PointSearchTask>\n");
  const std::string msg = error_of(d.str());
  CHECK(msg == d.str() + "/tasks/Broken.xml:3:13: malformed XML: Start-end tags mismatch");
}

TEST_CASE("missing or bad elements are errors naming file, place and element path", "[interop][errors]") {
  TempDir d;
  write_minimal(d);
  SECTION("missing SearchLocation") {
    d.write("PointSearchTask_7.xml", "<PointSearchTask Series=\"CMASI\">\n  <TaskID>7</TaskID>\n</PointSearchTask>\n");
    CHECK(error_of(d.str()) == d.str() + "/PointSearchTask_7.xml:1:1: PointSearchTask: missing <SearchLocation>");
  }
  SECTION("missing Latitude") {
    d.write("PointSearchTask_7.xml", R"(<PointSearchTask Series="CMASI">
  <TaskID>7</TaskID>
  <SearchLocation>
    <Location3D Series="CMASI"><Longitude>-121.0</Longitude></Location3D>
  </SearchLocation>
</PointSearchTask>
)");
    CHECK(error_of(d.str()) ==
          d.str() + "/PointSearchTask_7.xml:4:5: PointSearchTask/SearchLocation/Location3D: missing <Latitude>");
  }
  SECTION("not a number") {
    d.write("AirVehicleConfiguration_V1.xml",
            "<AirVehicleConfiguration Series=\"CMASI\">\n  <ID>1</ID>\n  <NominalSpeed>fast</NominalSpeed>\n</AirVehicleConfiguration>\n");
    CHECK(error_of(d.str()) == d.str() +
                                   "/AirVehicleConfiguration_V1.xml:3:3: AirVehicleConfiguration/NominalSpeed: expected a "
                                   "finite number, got \"fast\"");
  }
  SECTION("a request naming an unknown vehicle") {
    d.write("Request.xml",
            "<AutomationRequest Series=\"CMASI\">\n  <EntityList><int64>1</int64><int64>9</int64></EntityList>\n"
            "</AutomationRequest>\n");
    CHECK(error_of(d.str()) ==
          d.str() + "/Request.xml:1:1: EntityList names vehicle 9, but no AirVehicleConfiguration has ID 9");
  }
  SECTION("a relationship naming a task outside the TaskList") {
    d.write("Request.xml",
            "<AutomationRequest Series=\"CMASI\">\n  <TaskList><int64>7</int64></TaskList>\n"
            "  <TaskRelationships>.(p7 p8)</TaskRelationships>\n</AutomationRequest>\n");
    CHECK(error_of(d.str()) == d.str() + "/Request.xml:1:1: TaskRelationships names p8, which is not in the TaskList");
  }
  SECTION("not a folder") {
    CHECK(error_of(d.file("PointSearchTask_7.xml")) ==
          d.file("PointSearchTask_7.xml") + ": not a folder (expected a folder of UxAS *.xml messages)");
  }
}

TEST_CASE("unknown message types are listed and skipped", "[interop][warnings]") {
  TempDir d;
  write_minimal(d);
  d.write("Gimbal.xml", "<GimbalConfiguration Series=\"CMASI\"><PayloadID>1</PayloadID></GimbalConfiguration>\n");
  d.write("more/Other.xml", "<SessionStatus Series=\"CMASI\"/>\n<SessionStatus Series=\"CMASI\"/>\n");
  const interop::ImportResult r = interop::import_uxas(d.str());
  REQUIRE(!r.warnings.empty());
  CHECK(r.warnings.front() == "skipped 3 messages of unknown types: GimbalConfiguration, SessionStatus");
  CHECK(r.scenario.tasks.size() == 1);
  CHECK(*r.scenario.tasks[0].duration == Approx(2.5));
  CHECK(r.scenario.spec == "p7");
}

TEST_CASE("a task point inside a keep-out zone is moved out, or refused", "[interop][zones]") {
  TempDir d;
  write_minimal(d);
  // A 400 m square around the task point (45.01 N), padded by 50 m.
  d.write("KeepOutZone_1.xml", R"(<KeepOutZone Series="CMASI">
  <ZoneID>1</ZoneID>
  <Padding>50</Padding>
  <Boundary><Rectangle Series="CMASI">
    <CenterPoint><Location3D Series="CMASI"><Latitude>45.0101</Latitude><Longitude>-121.0</Longitude></Location3D></CenterPoint>
    <Width>400</Width><Height>400</Height>
  </Rectangle></Boundary>
</KeepOutZone>
)");
  const interop::ImportResult r = interop::import_uxas(d.str());
  CHECK(has_warning(r, "PointSearchTask 7"));
  const mission::Scenario& s = r.scenario;
  CHECK(s.zone_padding == 50);
  // Now outside the square by more than the padding.
  const auto& sq = s.keep_out[0].polygon;
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const auto& p : sq) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  const mission::Point p = s.tasks[0].position;
  const double dx = std::max({min_x - p.x, 0.0, p.x - max_x}), dy = std::max({min_y - p.y, 0.0, p.y - max_y});
  CHECK(std::hypot(dx, dy) >= 50);
  CHECK(std::hypot(dx, dy) <= 52);

  interop::ImportOptions o;
  o.inside_zone = interop::InsideZone::Error;
  CHECK_THROWS_WITH(interop::import_uxas(d.str(), o),
                    Catch::Contains("PointSearchTask 7: its point lies inside keep-out zone 1"));
}

TEST_CASE("UxAS timing operators bind with their meaning", "[interop][import][timing]") {
  // `~(p1 ~(p2 p3))`: start-after-start, nested to the right.
  {
    const mission::Scenario s = interop::import_uxas(uxas_dir("temporal-test-3")).scenario;
    mission::Mission m(s);
    const schedule::Problem p = schedule::bind(m, s.objective, s.dot);
    CHECK(p.timed);
    CHECK(p.term.op == spec::Op::StartAfter);
    REQUIRE(p.term.kids.size() == 2);
    CHECK(p.term.kids[1].op == spec::Op::StartAfter);
  }
  // `|(p1 |(p2 p3)_[400000,4500000])`: a window in milliseconds on `p2 || p3`.
  {
    const mission::Scenario s = interop::import_uxas(uxas_dir("temporal-test-4")).scenario;
    mission::Mission m(s);
    const schedule::Problem p = schedule::bind(m, s.objective, s.dot);
    CHECK(p.timed);
    const spec::Term* windowed = nullptr;
    for (const auto& k : p.term.kids)
      if (k.window) windowed = &k;
    REQUIRE(windowed != nullptr);
    CHECK_FALSE(windowed->window->relative);
    CHECK(windowed->window->lo == 400.0);
    CHECK(windowed->window->hi == 4500.0);
  }
}
