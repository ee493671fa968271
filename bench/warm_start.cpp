// Warm against cold: the MILP (Cbc) on each scenario given, three ways:
//   warm     the tree search's first plan handed to Cbc as its incumbent
//            (what `--method milp` does), its cost also bounding the horizon;
//   horizon  the same horizon, no start (what the start alone is worth);
//   cold     no incumbent at all.
// Prints one Markdown row per scenario and mode: status, seconds, nodes,
// objective, bound and what Cbc did with the start. Not a test.
//
//   bench_warm_start TIME_LIMIT [--minmax] SCENARIO...
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/formulation/milp.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/schedule/timing.hpp"

using namespace spaplan;

namespace {

void run(const std::string& file, double limit, mission::CostKind cost) {
  mission::Mission m(mission::read_scenario_file(file));
  const schedule::Problem p = schedule::bind(m, cost, mission::DotSemantics::Completion);
  bnb::SearchOptions so;
  so.first_incumbent_only = true;
  const bnb::SearchResult sr = bnb::tree_search(p, so, {});
  const std::string start = sr.best ? fmt::format("{:.2f}", schedule::earliest_timing(p, *sr.best).cost) : "-";
  for (const char* mode : {"warm", "horizon", "cold"}) {
    formulation::MilpSettings s;
    s.time_limit = limit;
    if (std::string(mode) != "cold") s.incumbent = sr.best;
    s.start_to_cbc = std::string(mode) == "warm";
    const auto t0 = std::chrono::steady_clock::now();
    const formulation::MilpOutcome r = formulation::solve_milp(p, s);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("| %s | %s | %s | %s | %.2f | %lld | %s | %.2f | %s |\n", file.c_str(), mode, start.c_str(),
                r.word(), secs, r.stats.value("nodes", 0LL),
                r.timing ? fmt::format("{:.2f}", r.timing->cost).c_str() : "-", r.lower_bound,
                r.stats.value("start_outcome", std::string("-")).c_str());
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s TIME_LIMIT [--minmax] SCENARIO...\n", argv[0]);
    return 2;
  }
  const double limit = std::atof(argv[1]);
  mission::CostKind cost = mission::CostKind::Cumulative;
  std::printf("| scenario | mode | start cost | status | seconds | nodes | cost | lower bound | start |\n");
  std::printf("|---|---|---:|---|---:|---:|---:|---:|---|\n");
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--minmax") {
      cost = mission::CostKind::Minmax;
      continue;
    }
    try {
      run(argv[i], limit, cost);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", argv[i], e.what());
    }
  }
  return 0;
}
