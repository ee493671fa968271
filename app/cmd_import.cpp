// `spaplan import-uxas DIR`: a folder of UxAS messages as a scenario file.
#include <iostream>

#include "common.hpp"
#include "spaplan/interop/uxas.hpp"

namespace spaplan::app {

namespace {

struct ImportArgs {
  std::string dir;
  std::string output;
  double swath = interop::ImportOptions{}.area_swath;
  std::string inside_zone = "move";
  UxasChoice uxas;
};

int run_import(const ImportArgs& a) {
  interop::ImportOptions o;
  o.area_swath = a.swath;
  o.inside_zone = a.inside_zone == "error" ? interop::InsideZone::Error : interop::InsideZone::Move;
  o.uxas_cfg = a.uxas.cfg;
  o.request = a.uxas.request;
  const interop::ImportResult r = interop::import_uxas(a.dir, o);
  for (const std::string& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (!r.cfg_file.empty()) {
    std::cerr << "note: UxAS configuration " << r.cfg_file << ": objective " << mission::to_string(r.scenario.objective);
    // The scenario file has no place for a node budget; say how to apply it.
    if (r.node_limit && *r.node_limit >= 0)
      std::cerr << "; its NumberNodesMaximum " << *r.node_limit << " is `spaplan solve --node-limit " << *r.node_limit
                << "` (solve on the folder applies it)";
    std::cerr << "\n";
  }
  const std::string text = mission::write_scenario_json(r.scenario);
  if (a.output.empty()) {
    std::cout << text;
  } else {
    write_file_atomic(a.output, text);
  }
  return kOk;
}

}  // namespace

void add_import_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("import-uxas", "Convert a folder of UxAS messages (LMCP XML) into a scenario file");
  auto a = std::make_shared<ImportArgs>();
  cmd->add_option("DIR", a->dir, "Folder of UxAS *.xml messages (read recursively)")->required();
  cmd->add_option("-o,--output", a->output, "Write the scenario (JSON) here instead of stdout");
  cmd->add_option("--swath", a->swath, "Sweep width of area searches, m")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--inside-zone", a->inside_zone,
                  "A task point inside a keep-out zone: move it just outside (with a warning), or refuse")
      ->check(CLI::IsMember({"move", "error"}))
      ->capture_default_str();
  add_uxas_options(*cmd, a->uxas);
  cmd->callback([&run, a] { run = [a] { return run_import(*a); }; });
}

}  // namespace spaplan::app
