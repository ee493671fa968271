// Parse-level checks of the plan pictures: the SVG text is well-formed and
// carries the elements the pictures promise (paths, labels, loiters, sync).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <pugixml.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "spaplan/mission/mission.hpp"
#include "spaplan/render/render.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;

namespace {

struct Solved {
  std::unique_ptr<mission::Mission> mission;
  schedule::Problem problem;
  schedule::Plan plan;
};

Solved solve(const std::string& json) {
  Solved s;
  s.mission = std::make_unique<mission::Mission>(mission::parse_scenario_json(json));
  s.problem = schedule::bind(*s.mission, s.mission->scenario().objective, s.mission->scenario().dot);
  schedule::EnumeratePlanner e;
  auto r = e.solve(s.problem, {}, {});
  REQUIRE(r.plan);
  REQUIRE(schedule::verify(s.problem, *r.plan).empty());
  s.plan = *r.plan;
  return s;
}

// Example 3.2 with S: the three vehicles start C together, so two of them loiter.
const char* kSync = R"json({
  "name": "example-3-2-sync",
  "vehicles": [
    {"id": "v1", "position": [0, 0], "speed": 20},
    {"id": "v2", "position": [3000, 0], "speed": 20},
    {"id": "v3", "position": [0, 3000], "speed": 20}
  ],
  "tasks": [
    {"id": "A", "kind": "point", "position": [2000, 1500], "duration": 60, "vehicles": ["v1", "v2"]},
    {"id": "B", "kind": "point", "position": [500, 2500], "duration": 60, "vehicles": ["v3"]},
    {"id": "C", "kind": "point", "position": [2500, 2500], "duration": 60}
  ],
  "spec": "((A@v1 + A@v2) || B@v3) S (C@v1 || C@v2 || C@v3)"
})json";

// Every kind of task and a keep-out zone, no synchronization: nobody waits.
const char* kMixed = R"json({
  "name": "mixed",
  "vehicles": [
    {"id": "v1", "position": [0, 0], "speed": 20},
    {"id": "v2", "position": [2000, 0], "speed": 25}
  ],
  "tasks": [
    {"id": "P1", "kind": "point", "position": [300, 800], "duration": 10},
    {"id": "L1", "kind": "line", "path": [[1000, 1000], [1500, 1200], [1800, 900]]},
    {"id": "A1", "kind": "area", "polygon": [[0, 1500], [600, 1500], [600, 1900], [0, 1900]], "swath": 100},
    {"id": "R1", "kind": "loiter", "position": [2200, 1600], "radius": 150, "duration": 60}
  ],
  "keep_out": [{"id": "Z1", "polygon": [[900, -600], [1300, -600], [1300, -300], [900, -300]]}],
  "spec": "P1 || L1 || A1 || R1"
})json";

pugi::xml_document parse(const std::string& svg) {
  pugi::xml_document doc;
  pugi::xml_parse_result r = doc.load_string(svg.c_str());
  INFO(r.description() << " at offset " << r.offset);
  REQUIRE(r);
  REQUIRE(std::string(doc.document_element().name()) == "svg");
  return doc;
}

std::size_t count(const pugi::xml_document& doc, const char* xpath) { return doc.select_nodes(xpath).size(); }

bool has_text(const pugi::xml_document& doc, const char* cls, const std::string& content) {
  for (const auto& n : doc.select_nodes(("//text[contains(@class, '" + std::string(cls) + "')]").c_str()))
    if (n.node().child_value() == content) return true;
  return false;
}

std::string fmt_cost(double c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", c);
  return buf;
}

double loitering(const schedule::Plan& plan) {
  double total = 0;
  for (const auto& v : plan.vehicles)
    for (const auto& so : v.schedule) total += so.loiter;
  return total;
}

}  // namespace

TEST_CASE("map: well-formed svg, one route per vehicle in its colour") {
  for (const char* json : {kSync, kMixed}) {
    auto s = solve(json);
    auto doc = parse(render::render_svg_map(s.problem, s.plan));
    auto routes = doc.select_nodes("//path[@class='route']");
    REQUIRE(routes.size() == s.plan.vehicles.size());
    for (std::size_t i = 0; i < routes.size(); ++i) {
      CHECK(std::string(routes[i].node().attribute("data-vehicle").value()) == s.plan.vehicles[i].id);
      CHECK(std::string(routes[i].node().attribute("stroke").value()) == render::vehicle_colour(static_cast<int>(i)));
    }
    CHECK(count(doc, "//polygon[@class='start']") == s.plan.vehicles.size());
    CHECK(count(doc, "//g[@id='legend']") == 1);
  }
}

TEST_CASE("map: every task id is a label, tasks drawn by kind, zones drawn") {
  auto s = solve(kMixed);
  auto doc = parse(render::render_svg_map(s.problem, s.plan));
  for (const auto& t : s.mission->scenario().tasks) CHECK(has_text(doc, "task-label", t.id));
  for (const auto& v : s.mission->scenario().vehicles) CHECK(has_text(doc, "vehicle-label", v.id));
  CHECK(count(doc, "//polygon[@class='task task-point']") == 1);
  CHECK(count(doc, "//polyline[@class='task task-line']") == 1);
  CHECK(count(doc, "//polygon[@class='task task-area']") == 1);
  CHECK(count(doc, "//path[@class='sweep']") == 1);
  CHECK(count(doc, "//circle[@class='task task-loiter']") == 1);
  CHECK(count(doc, "//polygon[@class='keep-out']") == 1);
}

TEST_CASE("map: loiter patterns exactly where the plan waits") {
  auto sync = solve(kSync);
  REQUIRE(loitering(sync.plan) > 0);
  std::size_t waits = 0;
  for (const auto& v : sync.plan.vehicles)
    for (const auto& so : v.schedule) waits += so.start - so.arrive > 1e-9 ? 1 : 0;
  auto doc = parse(render::render_svg_map(sync.problem, sync.plan));
  CHECK(count(doc, "//polygon[@class='loiter']") == waits);
  CHECK(count(doc, "//circle[@class='sync']") == 1);  // all three start C at one place
  CHECK(has_text(doc, "", "S: synchronized start"));

  auto mixed = solve(kMixed);
  REQUIRE(std::abs(loitering(mixed.plan)) < 1e-9);  // start - arrive may be -1e-13
  auto doc2 = parse(render::render_svg_map(mixed.problem, mixed.plan));
  CHECK(count(doc2, "//polygon[@class='loiter']") == 0);
  CHECK(count(doc2, "//circle[@class='sync']") == 0);
}

TEST_CASE("map: geometry fits the view box, north is up, the scale bar is round") {
  auto s = solve(kSync);
  auto doc = parse(render::render_svg_map(s.problem, s.plan));
  auto root = doc.document_element();
  const double width = root.attribute("width").as_double(), height = root.attribute("height").as_double();
  REQUIRE(width > 0);
  REQUIRE(height > 0);
  for (const auto& n : doc.select_nodes("//path[@class='route'] | //polygon[@class='loiter']")) {
    std::string d = n.node().attribute("d") ? n.node().attribute("d").value() : n.node().attribute("points").value();
    std::regex number(R"(-?[0-9]+\.[0-9]+)");
    int k = 0;
    for (auto it = std::sregex_iterator(d.begin(), d.end(), number); it != std::sregex_iterator(); ++it, ++k) {
      double v = std::stod(it->str());
      CHECK(v >= 0);
      CHECK(v <= (k % 2 == 0 ? width : height));
    }
  }
  // v3 starts north of v1: smaller picture y.
  auto y_of = [&](const char* id) {
    auto n = doc.select_node((std::string("//text[@class='label vehicle-label'][@data-vehicle='") + id + "']").c_str());
    REQUIRE(n);
    return n.node().attribute("y").as_double();
  };
  CHECK(y_of("v3") < y_of("v1"));
  auto bar = doc.select_node("//g[@id='scale-bar']/text");
  REQUIRE(bar);
  CHECK(std::regex_match(std::string(bar.node().child_value()), std::regex("(1|2|5)0* (m|km)")));
}

TEST_CASE("gantt: one row per vehicle, bars labelled, a dashed line per synchronized instant") {
  auto s = solve(kSync);
  auto inst = render::sync_instants(s.problem, s.plan);
  REQUIRE(inst.size() == 1);
  CHECK(inst[0].atoms.size() == 3);
  for (const auto& v : s.plan.vehicles)
    for (const auto& so : v.schedule)
      if (so.task == "C") CHECK(so.start == Approx(inst[0].time));

  auto doc = parse(render::render_gantt(s.problem, s.plan));
  auto rows = doc.select_nodes("//g[@class='row']");
  REQUIRE(rows.size() == s.plan.vehicles.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    CHECK(std::string(rows[i].node().attribute("data-vehicle").value()) == s.plan.vehicles[i].id);
  auto lines = doc.select_nodes("//line[@class='sync']");
  REQUIRE(lines.size() == inst.size());
  CHECK(std::string(lines[0].node().attribute("stroke-dasharray").value()) != "");
  CHECK(has_text(doc, "sync-label", "S"));
  std::size_t objectives = 0;
  for (const auto& v : s.plan.vehicles) {
    objectives += v.schedule.size();
    for (const auto& so : v.schedule) CHECK(has_text(doc, "bar-label", so.task));
  }
  CHECK(count(doc, "//rect[@class='bar task']") == objectives);
  CHECK(count(doc, "//rect[@class='bar loiter']") > 0);
  // The title names the cost and the objective.
  std::string title = doc.select_node("//text[@class='title']").node().child_value();
  CHECK_THAT(title, Catch::Contains("cumulative") && Catch::Contains(fmt_cost(s.plan.cost)));
}

TEST_CASE("gantt: no synchronization, no dashed lines or loiter bars") {
  auto s = solve(kMixed);
  CHECK(render::sync_instants(s.problem, s.plan).empty());
  auto doc = parse(render::render_gantt(s.problem, s.plan));
  CHECK(count(doc, "//g[@class='row']") == 2);
  CHECK(count(doc, "//line[@class='sync']") == 0);
  CHECK(count(doc, "//rect[@class='bar loiter']") == 0);
}

TEST_CASE("pictures escape the scenario name and are deterministic") {
  std::string json = kSync;
  json.replace(json.find("example-3-2-sync"), 16, R"(a<b & \"c\" 'd'>)");
  auto s = solve(json);
  const std::string map = render::render_svg_map(s.problem, s.plan);
  const std::string gantt = render::render_gantt(s.problem, s.plan);
  CHECK(map.find("a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;") != std::string::npos);
  CHECK(map.find("a<b") == std::string::npos);
  auto doc = parse(map);
  CHECK(std::string(doc.select_node("//text[@class='title']").node().child_value()) == R"(a<b & "c" 'd'>)");
  auto gdoc = parse(gantt);
  CHECK_THAT(std::string(gdoc.select_node("//text[@class='title']").node().child_value()),
             Catch::StartsWith(R"(a<b & "c" 'd'>)"));

  // Same plan, same bytes; a fresh solve gives the same plan.
  CHECK(render::render_svg_map(s.problem, s.plan) == map);
  auto again = solve(json);
  CHECK(render::render_svg_map(again.problem, again.plan) == map);
  CHECK(render::render_gantt(again.problem, again.plan) == gantt);
  CHECK(render::escape_xml("x<&>\"'y") == "x&lt;&amp;&gt;&quot;&apos;y");
}

TEST_CASE("a plan without waypoints is drawn from its schedule") {
  auto s = solve(kSync);
  schedule::Plan bare = s.plan;
  for (auto& v : bare.vehicles) v.waypoints.clear();
  CHECK(render::render_svg_map(s.problem, bare) == render::render_svg_map(s.problem, s.plan));
}

TEST_CASE("convergence chart: one step line per series, labelled, inside the plot, deterministic") {
  std::vector<render::ConvergenceSeries> series{
      {"a<1>", {{0.005, 150}, {0.2, 120}, {3, 101}}, 100, 10},
      {"b", {{0.02, 110}, {0.5, 100}}, 100, 2},
      {"no reference", {{0.1, 5}}, 0, 1},  // left out: nothing to measure it against
  };
  const std::string svg = render::render_convergence("t & u", series);
  auto doc = parse(svg);
  CHECK(std::string(doc.select_node("//text[@class='title']").node().child_value()) == "t & u");
  CHECK(count(doc, "//polyline[@class='series']") == 2);
  CHECK(count(doc, "//text[@class='legend']") == 2);
  CHECK(std::string(doc.select_node("//text[@class='legend']").node().child_value()) == "a<1>");
  // Every point of every line lies in the picture.
  for (auto n : doc.select_nodes("//polyline[@class='series']")) {
    std::string pts = n.node().attribute("points").value();
    std::replace(pts.begin(), pts.end(), ',', ' ');
    std::istringstream in(pts);
    double x = 0, y = 0;
    int k = 0;
    while (in >> x >> y) {
      CHECK(x >= 0);
      CHECK(x <= 900);
      CHECK(y >= 0);
      CHECK(y <= 420);
      ++k;
    }
    CHECK(k >= 3);
  }
  CHECK(render::render_convergence("t & u", series) == svg);
}
