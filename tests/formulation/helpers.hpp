// Instances for the formulation tests: missions from JSON text, the
// scenarios shipped in scenarios/, and random small instances.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "spaplan/pipeline/registry.hpp"
#include "spaplan/pipeline/scenario.hpp"  // pipeline::load_scenario (JSON files and UxAS folders)
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/problem.hpp"

namespace spaplan::testing {

struct Instance {
  std::string name;
  std::unique_ptr<mission::Mission> mission;
  schedule::Problem problem;
};

inline Instance instance_from_json(const std::string& text, mission::CostKind cost,
                                   mission::DotSemantics dot = mission::DotSemantics::Completion) {
  Instance in;
  in.name = "inline";
  in.mission = std::make_unique<mission::Mission>(mission::parse_scenario_json(text));
  in.problem = schedule::bind(*in.mission, cost, dot);
  return in;
}

inline Instance instance_from_scenario(mission::Scenario s, mission::CostKind cost,
                                       mission::DotSemantics dot = mission::DotSemantics::Completion) {
  Instance in;
  in.name = s.name;
  in.mission = std::make_unique<mission::Mission>(std::move(s));
  in.problem = schedule::bind(*in.mission, cost, dot);
  return in;
}

inline std::string source_dir() { return SPAPLAN_SOURCE_DIR; }

inline mission::Scenario load(const std::string& relative) { return pipeline::load_scenario(source_dir() + "/" + relative); }

// Every scenario under scenarios/: JSON files and folders of UxAS messages.
inline std::vector<std::string> scenario_paths() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  const fs::path root = fs::path(source_dir()) / "scenarios";
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
    if (e.is_directory()) {
      bool has_xml = false;
      for (const auto& f : fs::directory_iterator(e.path()))
        if (f.path().extension() == ".xml") has_xml = true;
      if (has_xml) out.push_back(e.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A random small mission: 2-3 vehicles, 2-4 tasks and a term of `atoms`
// atoms over + || . S S[d], with bare tasks and TASK@VEHICLE atoms. With
// `timed`, also `~` and windows (`_[a,b]`, `-[a,b]`, `within(T)`) on atoms
// and subterms.
inline std::string random_scenario_json(unsigned seed, int vehicles, int atoms, mission::CostKind cost,
                                        bool timed = false) {
  std::mt19937 rng(seed);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  std::string vj = "[";
  for (int v = 0; v < vehicles; ++v)
    vj += fmt::format(R"({}{{"id": "v{}", "position": [{}, {}], "speed": {}, "start_time": {}}})", v ? ", " : "", v,
                      pick(0, 10) * 100, pick(0, 10) * 100, pick(1, 2) * 10, pick(0, 3) == 0 ? 30 : 0);
  vj += "]";
  const int tasks = pick(2, 4);
  std::vector<std::vector<int>> eligible(tasks);
  std::string tj = "[";
  for (int t = 0; t < tasks; ++t) {
    std::string elig;
    if (pick(0, 2) == 0) {
      // A restricted task: one or two eligible vehicles.
      std::vector<int> vs;
      for (int v = 0; v < vehicles; ++v)
        if (pick(0, 1) == 0) vs.push_back(v);
      if (vs.empty()) vs.push_back(pick(0, vehicles - 1));
      eligible[t] = vs;
      elig = ", \"vehicles\": [";
      for (std::size_t i = 0; i < vs.size(); ++i) elig += fmt::format("{}\"v{}\"", i ? ", " : "", vs[i]);
      elig += "]";
    } else {
      for (int v = 0; v < vehicles; ++v) eligible[t].push_back(v);
    }
    const int durations[] = {0, 5, 20, 60};
    tj += fmt::format(R"({}{{"id": "T{}", "position": [{}, {}], "duration": {}{}}})", t ? ", " : "", t,
                      pick(0, 10) * 100, pick(0, 10) * 100, durations[pick(0, 3)], elig);
  }
  tj += "]";
  // A window for a term (timed only, one term in three).
  auto window = [&]() -> std::string {
    if (!timed || pick(0, 2) != 0) return "";
    switch (pick(0, 2)) {
      case 0: {
        const int lo = pick(0, 4) * 50;
        return fmt::format(" _[{},{}]", lo, lo + pick(1, 8) * 100);
      }
      case 1: return fmt::format(" -[{},{}]", pick(0, 2) * 20, pick(1, 8) * 100);
      default: return fmt::format(" within({})", pick(1, 10) * 100);
    }
  };
  // The term: split the atoms among 2-3 kids under a random operator.
  std::function<std::string(int)> term = [&](int n) -> std::string {
    if (n == 1) {
      const int t = pick(0, tasks - 1);
      if (pick(0, 1) == 0) return fmt::format("T{}", t) + window();
      return fmt::format("T{}@v{}", t, eligible[t][pick(0, static_cast<int>(eligible[t].size()) - 1)]) + window();
    }
    const int k = std::min(n, pick(2, 3));
    std::vector<int> sizes(k, 1);
    for (int i = k; i < n; ++i) ++sizes[pick(0, k - 1)];
    const char* ops[] = {" + ", " || ", " . ", " S ", " S[15] ", " ~ "};
    const std::string op = ops[pick(0, timed ? 5 : 4)];
    std::string out = "(";
    for (int i = 0; i < k; ++i) out += (i ? op : "") + term(sizes[i]);
    return out + ")" + window();
  };
  const std::string spec = term(atoms);
  return fmt::format(R"({{"name": "random-{}", "vehicles": {}, "tasks": {}, "spec": "{}", "objective": "{}"}})", seed,
                     vj, tj, spec, cost == mission::CostKind::Minmax ? "minmax" : "cumulative");
}

}  // namespace spaplan::testing
