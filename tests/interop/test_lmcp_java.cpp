// The LMCP codec byte for byte against AMASE's own LMCP library
// (lmcplib.jar): LmcpJava.java packs an object of every CMASI type, and
// reads back what we pack. Needs a JDK and an AMASE tree (SPAPLAN_AMASE_DIR,
// else ../shared/amase beside the source tree); without them the program
// exits 77, which ctest reports as skipped.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "spaplan/testing/uxas.hpp"
#include "spaplan/testing/lmcp_compare.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/interop/lmcp.hpp"
#include "spaplan/interop/lmcp_wire.hpp"
#include "spaplan/interop/uxas.hpp"
#include "spaplan/mission/mission.hpp"

using namespace spaplan;
using namespace spaplan::interop;
namespace fs = std::filesystem;

namespace {

constexpr int kSkip = 77;

struct Java {
  std::string jar;
  fs::path classes;
} g_java;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

std::string shell_quoted(const std::string& s) { return "'" + s + "'"; }

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return rc == -1 ? -1 : WEXITSTATUS(rc);
}

// The JDK and lmcplib.jar, or why not.
std::string find_java() {
  const char* env = std::getenv("SPAPLAN_AMASE_DIR");
  const fs::path amase = env && *env ? fs::path(env) : fs::path(SPAPLAN_SOURCE_DIR) / ".." / "shared" / "amase";
  for (const fs::path& jar : {amase / "OpenAMASE" / "lib" / "lmcplib.jar", amase / "lib" / "lmcplib.jar"})
    if (fs::exists(jar)) g_java.jar = jar.string();
  if (g_java.jar.empty()) return "no lmcplib.jar under " + amase.string() + " (set SPAPLAN_AMASE_DIR)";
  if (run("command -v javac >/dev/null 2>&1 && command -v java >/dev/null 2>&1") != 0) return "no JDK (javac, java)";
  g_java.classes = fs::temp_directory_path() / ("spaplan-lmcpjava-" + std::to_string(::getpid()));
  fs::create_directories(g_java.classes);
  const std::string src = std::string(SPAPLAN_SOURCE_DIR) + "/tests/interop/LmcpJava.java";
  if (run("javac -nowarn -d " + shell_quoted(g_java.classes.string()) + " -cp " + shell_quoted(g_java.jar) + " " + shell_quoted(src)) != 0)
    throw std::runtime_error("javac failed on " + src);
  return "";
}

std::string java(const std::string& args) {
  return "java -cp " + shell_quoted(g_java.jar + ":" + g_java.classes.string()) + " LmcpJava " + args;
}

lmcp::Frame only_frame(const std::string& bytes) {
  lmcp::FrameReader r;
  r.feed(bytes);
  std::string err;
  auto f = r.next(&err);
  INFO(err);
  REQUIRE(f);
  err.clear();
  CHECK(!r.next(&err));
  CHECK(err.empty());
  return *f;
}

std::string frame_of(const std::string& xml) {
  return lmcp::sentinel(lmcp::lmcp_frame(lmcp::pack(xml), lmcp::full_name_of(xml)));
}

}  // namespace

TEST_CASE("lmcplib's frames of every CMASI, IMPACT and UXTASK type decode to its objects, and ours are the same bytes",
          "[lmcp-java]") {
  testing::TempDir out;
  std::vector<std::string> names;  // full type names
  std::string args;
  for (const auto& [series, package] : {std::pair{"CMASI", "afrl.cmasi."}, std::pair{"IMPACT", "afrl.impact."},
                                  std::pair{"UXTASK", "uxas.messages.task."}})
    for (const std::string& n : lmcp::known_types(series)) {
      names.push_back(package + n);
      args += " " + names.back();
    }
  REQUIRE(names.size() == 60 + 35 + 3);
  REQUIRE(run(java("pack " + shell_quoted(out.str()) + args)) == 0);
  for (const std::string& full : names) {
    INFO(full);
    const std::string n = full.substr(full.rfind('.') + 1);
    const std::string bin = slurp(out.file(full + ".bin"));
    const std::string xml = slurp(out.file(full + ".xml"));
    const lmcp::Frame f = only_frame(bin);
    CHECK(f.address == full);
    CHECK(f.content_type == "lmcp");
    CHECK(f.descriptor == full);
    const lmcp::Decoded d = lmcp::unpack(f.payload);
    CHECK(d.type == n);
    CHECK(d.full_name == full);
    CHECK(testing::lmcp_diff_text(xml, d.xml, false) == "");
    // Java's XML packed by us: its very bytes, frame and all.
    CHECK(frame_of(xml) == bin);
  }
}

TEST_CASE("lmcplib reads our frames of the UxAS examples and a plan, and packs them again the same", "[lmcp-java]") {
  testing::TempDir out;
  std::vector<std::pair<std::string, std::string>> sent;  // file, our XML of it
  auto add = [&](const std::string& xml) {
    const std::string file = out.file(std::to_string(sent.size()) + ".bin");
    spit(file, frame_of(xml));
    sent.emplace_back(file, lmcp::unpack(lmcp::pack(xml)).xml);
  };
  for (const std::string& name : testing::uxas_folders()) {
    for (const auto& e : fs::recursive_directory_iterator(testing::uxas_dir(name))) {
      if (e.path().extension() != ".xml") continue;
      const std::string xml = slurp(e.path());
      if (xml.find("Series=\"CMASI\"") == std::string::npos || xml.find("<TemporalAutomationRequest") != std::string::npos)
        continue;
      add(xml);
    }
  }
  // An AutomationResponse as spaplan writes it.
  const mission::Scenario s = import_uxas(testing::uxas_dir("firefight")).scenario;
  mission::Mission m(s);
  const schedule::Problem p = schedule::bind(m, s.objective, s.dot);
  bnb::BnbPlanner planner;
  const schedule::SolveResult r = planner.solve(p, {}, schedule::Termination::node_limit(2000));
  REQUIRE(r.plan);
  add(write_automation_response(s, *r.plan));
  REQUIRE(sent.size() > 40);

  std::string files;
  for (const auto& [file, xml] : sent) files += " " + shell_quoted(file);
  REQUIRE(run(java("check" + files)) == 0);
  for (const auto& [file, xml] : sent) {
    INFO(file);
    CHECK(testing::lmcp_diff_text(slurp(file + ".xml"), xml, false) == "");
  }
}

int main(int argc, char** argv) {
  const std::string why = find_java();
  if (!why.empty()) {
    std::cout << "skipped: " << why << "\n";
    return kSkip;
  }
  const int rc = Catch::Session().run(argc, argv);
  std::error_code ec;
  fs::remove_all(g_java.classes, ec);
  return rc;
}
