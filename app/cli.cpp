// run_cli: the `spaplan` command line (main.cpp calls it; so can a user's
// program that registers its own planners first). Each subcommand is in
// cmd_*.cpp.
#include <fmt/format.h>

#include <iostream>
#include <string>

#include "common.hpp"
#include "spaplan/app/cli.hpp"
#include "spaplan/mission/scenario.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/spec/parser.hpp"

namespace {

// Messages quote the input (JSON tokens, spec lines); a byte that is not
// UTF-8 there becomes U+FFFD, so that stderr is always valid text.
std::string printable(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = n > 0 && i + n <= s.size();
    for (std::size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
    if (ok) {
      out.append(s, i, n);
      i += n;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

}  // namespace

namespace spaplan::app {

int run_cli(int argc, char** argv) {
  CLI::App app{"spaplan: mission planning for teams of unmanned vehicles (Synchronized Process Algebra)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "spaplan " SPAPLAN_VERSION_STRING);
  Runner run;
  // One line per subcommand (each in its cmd_*.cpp).
  add_parse_command(app, run);
  add_solve_command(app, run);
  add_verify_command(app, run);
  add_replan_command(app, run);
  add_import_command(app, run);
  add_bench_command(app, run);
  add_gap_command(app, run);
  add_generate_command(app, run);
  add_amase_commands(app, run);
  add_serve_command(app, run);
  add_options_command(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    return run ? run() : kBadInput;
  } catch (const spec::ParseError& e) {
    std::cerr << printable(e.what()) << "\n";
  } catch (const schedule::BindError& e) {
    std::cerr << printable(e.what()) << "\n";
  } catch (const mission::InputError& e) {
    std::cerr << "error: " << printable(e.what()) << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << "error: " << printable(e.what()) << "\n";
    return kInternal;
  }
  return kBadInput;
}

}  // namespace spaplan::app
