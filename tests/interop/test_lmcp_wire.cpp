// The LMCP binary codec and its TCP framing (lmcp_wire.hpp).
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <rapidcheck/catch.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "spaplan/testing/uxas.hpp"
#include "spaplan/testing/lmcp_compare.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/interop/lmcp_wire.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/mission/scenario.hpp"

using namespace spaplan;
using namespace spaplan::interop;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> xml_files(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".xml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

const char* kLocation = R"(<Location3D Series="CMASI"><Latitude>45.5</Latitude><Longitude>-121.25</Longitude>
  <Altitude>700</Altitude><AltitudeType>AGL</AltitudeType></Location3D>)";

// A message of a series the codec knows (not SoI's TEMPORAL requests).
bool known(const std::string& xml) {
  pugi::xml_document d;
  d.load_string(xml.c_str());
  const pugi::xml_node root = d.document_element();
  const pugi::xml_attribute series = root.attribute("Series");
  const auto names = lmcp::known_types(series ? series.value() : "CMASI");
  return std::find(names.begin(), names.end(), root.name()) != names.end();
}

bool same_json(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    if (std::abs(x - y) <= 1e-6 * std::max({1.0, std::abs(x), std::abs(y)})) return true;
  } else if (a.type() == b.type() && (a.is_object() || a.is_array()) && a.size() == b.size()) {
    bool ok = true;
    if (a.is_object()) {
      for (auto it = a.begin(); it != a.end(); ++it)
        ok = ok && b.contains(it.key()) && same_json(it.value(), b.at(it.key()), path + "/" + it.key());
    } else {
      for (std::size_t k = 0; k < a.size(); ++k) ok = ok && same_json(a[k], b[k], path + "/" + std::to_string(k));
    }
    return ok;
  } else if (a == b) {
    return true;
  }
  UNSCOPED_INFO("differs at " << path << ": " << a.dump() << " vs " << b.dump());
  return false;
}

std::string frame_of(const std::string& xml) {
  return lmcp::sentinel(lmcp::lmcp_frame(lmcp::pack(xml), lmcp::full_name_of(xml)));
}

}  // namespace

TEST_CASE("a Location3D packs as lmcplib writes it", "[interop][lmcp-wire]") {
  const std::string m = lmcp::pack(kLocation);
  // "LMCP", size 39, not-null, "CMASI\0\0\0", type 3, version 3, fields, checksum.
  REQUIRE(m.size() == 8 + 39 + 4);
  CHECK(m.substr(0, 4) == "LMCP");
  CHECK(m.substr(4, 4) == std::string("\0\0\0\x27", 4));
  CHECK(m.substr(8, 15) == std::string("\x01" "CMASI\0\0\0" "\0\0\0\x03" "\0\x03", 15));
  const lmcp::Decoded d = lmcp::unpack(m);
  CHECK(d.type == "Location3D");
  CHECK(d.full_name == "afrl.cmasi.Location3D");
  CHECK(testing::lmcp_diff_text(kLocation, d.xml, false) == "");
}

TEST_CASE("every message of the UxAS examples packs, unpacks to the same fields and packs again the same",
          "[interop][lmcp-wire]") {
  int count = 0;
  for (const std::string& name : testing::uxas_folders()) {
    for (const fs::path& p : xml_files(testing::uxas_dir(name))) {
      const std::string xml = slurp(p);
      if (!known(xml)) continue;
      const std::string type = lmcp::full_name_of(xml, p.string());
      INFO(p.string() << " " << type);
      const std::string m = lmcp::pack(xml, p.string());
      const lmcp::Decoded d = lmcp::unpack(m);
      CHECK(d.full_name == type);
      // The file may leave fields out (they take their defaults); every
      // field it gives comes back with its value.
      CHECK(testing::lmcp_diff_text(xml, d.xml, true) == "");
      CHECK(lmcp::pack(d.xml) == m);
      ++count;
    }
  }
  CHECK(count > 50);
}

TEST_CASE("a folder decoded from the wire imports as the folder itself", "[interop][lmcp-wire]") {
  for (const std::string& name : testing::uxas_folders()) {
    INFO(name);
    testing::TempDir wire;
    int k = 0;
    for (const fs::path& p : xml_files(testing::uxas_dir(name))) {
      // Named as in the original, so file order (and warnings) match; a
      // message of a series the codec does not know stays as it is.
      const std::string xml = slurp(p);
      wire.write(fs::relative(p, testing::uxas_dir(name)).string(),
                 known(xml) ? lmcp::unpack(lmcp::pack(xml, p.string())).xml : xml);
      ++k;
    }
    REQUIRE(k > 0);
    ImportResult a = import_uxas(testing::uxas_dir(name));
    ImportResult b = import_uxas(wire.str());
    b.scenario.name = a.scenario.name;
    // real32 fields travel as floats: the same to float precision.
    CHECK(same_json(nlohmann::json::parse(mission::write_scenario_json(a.scenario)),
                    nlohmann::json::parse(mission::write_scenario_json(b.scenario)), ""));
    // And bit for bit: the importer reads a file's real32 fields as floats.
    CHECK(mission::write_scenario_json(a.scenario) == mission::write_scenario_json(b.scenario));
    // The same warnings, but for the folder's name.
    auto relative = [](std::vector<std::string> ws, const std::string& dir) {
      for (std::string& w : ws)
        for (std::size_t at; (at = w.find(dir)) != std::string::npos;) w.replace(at, dir.size(), "DIR");
      return ws;
    };
    CHECK(relative(a.warnings, testing::uxas_dir(name)) == relative(b.warnings, wire.str()));
  }
}

TEST_CASE("assign-tasks plans to the same cost from its files and from the wire", "[interop][lmcp-wire]") {
  // Its visibility graph has an edge that a real32 Radius's last bits
  // decide: read as written, the files gave 9561.7 where the wire gave
  // 9495.8.
  const std::string dir = testing::uxas_dir("assign-tasks");
  testing::TempDir wire;
  for (const fs::path& p : xml_files(dir)) {
    const std::string xml = slurp(p);
    wire.write(fs::relative(p, dir).string(), known(xml) ? lmcp::unpack(lmcp::pack(xml, p.string())).xml : xml);
  }
  auto cost = [](const std::string& folder) {
    const mission::Scenario s = import_uxas(folder).scenario;
    const mission::Mission m(s);
    const schedule::Problem problem = schedule::bind(m, s.objective, s.dot);
    bnb::BnbPlanner planner;
    const schedule::SolveResult r = planner.solve(problem, {}, schedule::Termination::time_limit(60));
    REQUIRE(r.plan.has_value());
    CHECK(r.status == schedule::Status::Optimal);
    return r.plan->cost;
  };
  CHECK(cost(dir) == cost(wire.str()));
}

TEST_CASE("the OpenUxAS examples (IMPACT tasks among them) import the same through the wire", "[interop][lmcp-wire]") {
  int examples = 0, impact = 0;
  for (const auto& e : fs::directory_iterator(std::string(SPAPLAN_SOURCE_DIR) + "/scenarios/uxas")) {
    const fs::path messages = e.path() / "MessagesToSend";
    if (!fs::is_directory(messages)) continue;
    const std::string name = e.path().filename().string();
    INFO(name);
    // The same layout (the cfg beside MessagesToSend), every message of a
    // series the codec knows through the wire.
    testing::TempDir wire;
    bool loiter_without_location = false;
    for (const auto& f : fs::recursive_directory_iterator(e.path())) {
      if (!f.is_regular_file()) continue;
      const std::string rel = (fs::path(name) / fs::relative(f.path(), e.path())).string();
      const std::string xml = slurp(f.path());
      const bool message = f.path().extension() == ".xml" && fs::relative(f.path(), messages).string().rfind("..", 0) != 0;
      // A file may hold several messages: each goes through the wire.
      std::vector<std::string> objects;
      pugi::xml_document doc;
      if (message && doc.load_string(xml.c_str()))
        for (pugi::xml_node n : doc.children())
          if (n.type() == pugi::node_element) {
            std::ostringstream out;
            n.print(out);
            objects.push_back(out.str());
          }
      for (pugi::xpath_node x : doc.select_nodes("//LoiterAction"))
        if (!x.node().child("Location")) loiter_without_location = true;
      if (!objects.empty() && std::all_of(objects.begin(), objects.end(), known)) {
        std::string decoded;
        for (const std::string& o : objects) {
          const std::string m = lmcp::pack(o, f.path().string());
          const lmcp::Decoded d = lmcp::unpack(m);
          CHECK(testing::lmcp_diff_text(o, d.xml, true) == "");
          CHECK(lmcp::pack(d.xml) == m);
          impact += d.series == "IMPACT";
          decoded += d.xml;
        }
        wire.write(rel, decoded);
      } else {
        wire.write(rel, xml);
      }
    }
    std::string a, b;
    try {
      a = mission::write_scenario_json(import_uxas(messages.string()).scenario);
    } catch (const mission::InputError& err) {
      a = std::string("error: ") + err.what();
    }
    try {
      b = mission::write_scenario_json(import_uxas(wire.str() + "/" + name + "/MessagesToSend").scenario);
    } catch (const mission::InputError& err) {
      b = std::string("error: ") + err.what();
    }
    if (loiter_without_location) {
      // A LoiterAction without its Location (OpenUxAS 06 writes
      // <LoiterAction><Location3D>): on the wire, as lmcplib packs it too,
      // the field takes its default, a Location3D at 0, 0, which the
      // importer then reads as given. Only that differs.
      CHECK(a.substr(0, 7) == b.substr(0, 7));
    } else if (a.rfind("error: ", 0) == 0 || b.rfind("error: ", 0) == 0) {
      CHECK(a.substr(0, 7) == b.substr(0, 7));
    } else {
      CHECK(same_json(nlohmann::json::parse(a), nlohmann::json::parse(b), ""));
      CHECK(a == b);  // bit for bit (real32 fields read as floats from files too)
    }
    ++examples;
  }
  CHECK(examples >= 25);
  CHECK(impact > 0);
}

TEST_CASE("bad LMCP messages are located errors", "[interop][lmcp-wire]") {
  const std::string m = lmcp::pack(kLocation);
  CHECK_THROWS_WITH(lmcp::unpack(m.substr(0, 10)), Catch::Contains("shorter than its header"));
  std::string bad = m;
  bad[0] = 'X';
  CHECK_THROWS_WITH(lmcp::unpack(bad), Catch::Contains("byte 0: expected the LMCP control string"));
  bad = m;
  bad[30] = static_cast<char>(bad[30] + 1);
  CHECK_THROWS_WITH(lmcp::unpack(bad), Catch::Contains("checksum"));
  // Checksum 0: not computed, accepted.
  bad = m;
  for (std::size_t k = bad.size() - 4; k < bad.size(); ++k) bad[k] = 0;
  CHECK(lmcp::unpack(bad).type == "Location3D");
  // A bad enum value, with the checksum fixed: located by byte and field.
  bad = m.substr(0, m.size() - 4);
  bad[8 + 39 - 1] = 9;
  std::uint32_t sum = 0;
  for (unsigned char c : bad) sum += c;
  for (int k = 3; k >= 0; --k) bad.push_back(static_cast<char>((sum >> (8 * k)) & 0xff));
  CHECK_THROWS_WITH(lmcp::unpack(bad), Catch::Contains("byte 43 (Location3D/AltitudeType): AltitudeType has no value 9"));
  // An unknown top-level type is returned without a type, to be skipped.
  bad = m.substr(0, m.size() - 4);
  bad[8 + 12] = 99;
  sum = 0;
  for (unsigned char c : bad) sum += c;
  for (int k = 3; k >= 0; --k) bad.push_back(static_cast<char>((sum >> (8 * k)) & 0xff));
  const lmcp::Decoded u = lmcp::unpack(bad);
  CHECK(u.type.empty());
  CHECK(u.type_id == 99);
  CHECK(u.series == "CMASI");
}

TEST_CASE("bad LMCP XML is a located input error", "[interop][lmcp-wire]") {
  CHECK_THROWS_WITH(lmcp::pack("<Location3D><Latitude>north</Latitude></Location3D>", "m.xml"),
                    Catch::Contains("m.xml:1:13: Location3D/Latitude: expected a finite real64 number"));
  CHECK_THROWS_WITH(lmcp::pack("<Nothing/>", "m.xml"), Catch::Contains("Nothing is not an LMCP object"));
  CHECK_THROWS_WITH(lmcp::pack("<KeepInZone><Boundary><Location3D/></Boundary></KeepInZone>", "m.xml"),
                    Catch::Contains("expected a AbstractGeometry"));
}

TEST_CASE("frames are read from a stream cut anywhere, bad ones skipped with their offset", "[interop][lmcp-wire]") {
  const std::string a = frame_of(kLocation);
  const std::string b = frame_of(R"(<RemoveEntities><EntityList><int64>7</int64></EntityList></RemoveEntities>)");
  std::string corrupt = a;
  corrupt[a.find("LMCP") + 20] ^= 0x5a;  // the sentinel checksum no longer matches
  const std::string stream = a + "noise" + corrupt + b;
  for (std::size_t piece : {std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
    INFO("pieces of " << piece);
    lmcp::FrameReader r;
    std::vector<lmcp::Frame> frames;
    std::vector<std::string> errors;
    for (std::size_t at = 0; at < stream.size(); at += piece) {
      r.feed(std::string_view(stream).substr(at, piece));
      for (;;) {
        std::string err;
        auto f = r.next(&err);
        if (f) {
          frames.push_back(*f);
        } else if (!err.empty()) {
          errors.push_back(err);
        } else {
          break;
        }
      }
    }
    REQUIRE(frames.size() == 2);
    CHECK(frames[0].address == "afrl.cmasi.Location3D");
    CHECK(frames[0].content_type == "lmcp");
    CHECK(frames[0].offset == 0);
    CHECK(lmcp::unpack(frames[0].payload).type == "Location3D");
    CHECK(lmcp::unpack(frames[1].payload).type == "RemoveEntities");
    CHECK(frames[1].offset == a.size() + 5 + corrupt.size());
    REQUIRE(errors.size() == 2);
    CHECK(errors[0] == fmt::format("stream byte {}: 5 bytes outside any frame; skipped", a.size()));
    CHECK_THAT(errors[1], Catch::StartsWith(fmt::format("stream byte {}: bad frame: checksum", a.size() + 5)));
  }
}

TEST_CASE("a frame whose size is garbage or huge is skipped", "[interop][lmcp-wire]") {
  const std::string good = frame_of(kLocation);
  lmcp::FrameReader r(1000);
  r.feed("+=+=+=+=12x4#@#@#@#@" + std::string("+=+=+=+=99999#@#@#@#@") + good);
  std::vector<std::string> errors;
  std::optional<lmcp::Frame> f;
  for (int k = 0; k < 10 && !f; ++k) {
    std::string err;
    f = r.next(&err);
    if (!err.empty()) errors.push_back(err);
  }
  REQUIRE(f);
  CHECK(lmcp::unpack(f->payload).type == "Location3D");
  REQUIRE(errors.size() >= 2);
  CHECK_THAT(errors[0], Catch::Contains("the size \"12x4\" is not a decimal number"));
  CHECK_THAT(errors[1], Catch::Contains("a frame of 99999 bytes, above the limit of 1000"));
}

TEST_CASE("random bytes never crash the frame reader or the decoder", "[interop][lmcp-wire][property]") {
  const std::string good = lmcp::pack(R"(<AutomationRequest><EntityList><int64>1</int64></EntityList>
    <TaskRelationships>|(p1 p2)</TaskRelationships></AutomationRequest>)");
  rc::prop("mutated messages unpack or throw WireError", [&](std::vector<std::pair<std::uint16_t, char>> edits) {
    std::string m = good;
    for (auto [at, c] : edits) m[at % m.size()] = c;
    for (auto* msg : {&m}) {
      try {
        lmcp::unpack(*msg);
        // Unchecked (zero) checksums let mutations through: still no crash.
      } catch (const lmcp::WireError&) {
      }
    }
  });
  rc::prop("random streams give frames or errors", [](const std::string& junk) {
    lmcp::FrameReader r(4096);
    r.feed("+=+=+=+=" + junk);
    for (int k = 0; k < 1000; ++k) {
      std::string err;
      if (!r.next(&err) && err.empty()) break;
    }
  });
}
