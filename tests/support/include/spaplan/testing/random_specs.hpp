// Random small missions for property tests: task eligibility, atoms and a
// random term over them (rapidcheck generators, call inside a property or
// rc::gen::exec), and a seeded JSON scenario (std::mt19937).
#pragma once

#include <fmt/format.h>
#include <rapidcheck.h>

#include <algorithm>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "spaplan/mission/mission.hpp"

namespace spaplan::testing {

// Three times in ten a task is open to a random non-empty subset of the V
// vehicles: fills `eligible` (0-based vehicle indices) and returns the
// task's `, "vehicles": [...]` JSON text ("" when open to all).
inline std::string gen_eligibility(int V, std::vector<int>& eligible) {
  eligible.clear();
  if (*rc::gen::inRange(0, 10) < 3) {
    for (int v = 0; v < V; ++v)
      if (*rc::gen::arbitrary<bool>()) eligible.push_back(v);
    if (eligible.empty()) eligible.push_back(*rc::gen::inRange(0, V));
    std::string elig = ", \"vehicles\": [";
    for (std::size_t i = 0; i < eligible.size(); ++i) elig += fmt::format("{}\"v{}\"", i ? "," : "", eligible[i] + 1);
    return elig + "]";
  }
  for (int v = 0; v < V; ++v) eligible.push_back(v);
  return "";
}

// N atoms over tasks T0..: bare, or (four times in ten) pinned to one of
// the task's eligible vehicles v1, v2, ...
inline std::vector<std::string> gen_atoms(int N, const std::vector<std::vector<int>>& eligible) {
  std::vector<std::string> atoms;
  const int T = static_cast<int>(eligible.size());
  for (int i = 0; i < N; ++i) {
    const int t = *rc::gen::inRange(0, T);
    if (*rc::gen::inRange(0, 10) < 4) {
      const int v = eligible[t][*rc::gen::inRange(0, static_cast<int>(eligible[t].size()))];
      atoms.push_back(fmt::format("T{}@v{}", t, v + 1));
    } else {
      atoms.push_back(fmt::format("T{}", t));
    }
  }
  return atoms;
}

// A random binary tree over the atoms in order, operators +, ||, ., S and
// S[d] (d below max_delay). timed: also `~` and, three times in ten, a window
// on a subterm (absolute from below max_lo, relative, within).
inline std::string gen_term_text(const std::vector<std::string>& atoms, bool timed, int max_lo, int max_delay) {
  auto window = [&](std::string t) {
    if (!timed || *rc::gen::inRange(0, 10) >= 3) return t;
    const int lo = *rc::gen::inRange(0, max_lo);
    const int hi = lo + *rc::gen::inRange(0, 900);
    switch (*rc::gen::inRange(0, 3)) {
      case 0:
        return fmt::format("{} _[{},{}]", t, lo, hi);
      case 1:
        return fmt::format("{} -[{},{}]", t, lo / 3, hi);
      default:
        return fmt::format("{} within({})", t, hi);
    }
  };
  std::function<std::string(int, int)> build = [&](int lo, int hi) -> std::string {
    if (hi - lo == 1) return window(atoms[lo]);
    const int mid = *rc::gen::inRange(lo + 1, hi);
    const int op = *rc::gen::inRange(0, timed ? 7 : 6);
    static const char* ops[] = {" + ", " || ", " . ", " S ", " S[", " || ", " ~ "};
    std::string o = ops[op];
    if (op == 4) o += fmt::format("{}] ", *rc::gen::inRange(0, max_delay));
    return window("(" + build(lo, mid) + o + build(mid, hi) + ")");
  };
  return build(0, static_cast<int>(atoms.size()));
}

// A random small instance: 2-3 vehicles, 2-5 tasks (points, sometimes a
// line), 3-max_atoms atoms (bare or with a vehicle, tasks may repeat),
// random operators; some tasks closed to some vehicles; some zero durations.
struct RandomSpec {
  std::string vehicles, tasks, spec;
};

// V vehicles v1..vV (scenario JSON), each at (coord(), coord()) with a
// speed of 5 to 29: one expression, so the values are drawn in one order.
template <class Coord>
std::string gen_vehicles(int V, Coord coord) {
  std::string out = "[";
  for (int v = 0; v < V; ++v)
    out += fmt::format("{}{{\"id\": \"v{}\", \"position\": [{}, {}], \"speed\": {}}}", v ? "," : "", v + 1, coord(),
                       coord(), *rc::gen::inRange(5, 30));
  return out + "]";
}

// A random world for a travel model ("euclid", "visibility": with one or
// two keep-out zones, "dubins": headings and a smaller square): 1 to
// max_vehicles vehicles (speeds 8-29, sometimes a start time), 2 to
// max_tasks tasks (points, lines, areas; eligibility as gen_eligibility),
// durations 1-89, or 0 one time in eight unless `positive`. JSON arrays.
struct RandomWorld {
  std::string vehicles, tasks, zones;
  std::vector<std::vector<int>> eligible;
};
inline std::string random_task_json(int t, int side, const std::string& elig, bool positive) {
  auto coord = [side] { return *rc::gen::inRange(0, side); };
  const int dur = !positive && *rc::gen::inRange(0, 8) == 0 ? 0 : *rc::gen::inRange(1, 90);
  const int x = coord(), y = coord();
  switch (*rc::gen::inRange(0, 10)) {
    case 0:
    case 1:
      return fmt::format(R"({{"id": "T{}", "kind": "line", "path": [[{}, {}], [{}, {}]], "duration": {}{}}})", t, x, y,
                         coord(), coord(), std::max(dur, 1), elig);
    case 2:
      return fmt::format(R"({{"id": "T{}", "kind": "area", "polygon": [[{}, {}], [{}, {}], [{}, {}], [{}, {}]], )"
                         R"("swath": 40, "duration": {}{}}})",
                         t, x, y, x + 80, y, x + 80, y + 60, x, y + 60, std::max(dur, 1), elig);
    default:
      return fmt::format(R"({{"id": "T{}", "position": [{}, {}], "duration": {}{}}})", t, x, y, dur, elig);
  }
}
inline RandomWorld gen_world(const std::string& travel, int max_vehicles, int max_tasks, bool positive) {
  const int side = travel == "dubins" ? 500 : 1000;
  auto coord = [side] { return *rc::gen::inRange(0, side); };
  RandomWorld w;
  const int V = *rc::gen::inRange(1, max_vehicles + 1);
  w.vehicles = "[";
  for (int v = 0; v < V; ++v) {
    const int x = coord(), y = coord(), speed = *rc::gen::inRange(8, 30), heading = *rc::gen::inRange(0, 360);
    const int start = *rc::gen::inRange(0, 10) < 3 ? *rc::gen::inRange(0, 120) : 0;
    w.vehicles += fmt::format(
        R"({}{{"id": "v{}", "position": [{}, {}], "speed": {}, "max_bank": {}, "start_time": {}{}}})", v ? ", " : "",
        v + 1, x, y, speed, *rc::gen::inRange(15, 46), start,
        travel == "dubins" ? fmt::format(R"(, "heading": {})", heading) : "");
  }
  w.vehicles += "]";
  const int T = *rc::gen::inRange(2, max_tasks + 1);
  w.eligible.resize(static_cast<std::size_t>(T));
  w.tasks = "[";
  for (int t = 0; t < T; ++t)
    w.tasks += (t ? ", " : "") + random_task_json(t, side, gen_eligibility(V, w.eligible[static_cast<std::size_t>(t)]), positive);
  w.tasks += "]";
  w.zones = "[";
  if (travel == "visibility")
    for (int z = 0, Z = *rc::gen::inRange(1, 3); z < Z; ++z) {
      const int x = coord(), y = coord(), wd = *rc::gen::inRange(50, 300), h = *rc::gen::inRange(50, 300);
      w.zones += fmt::format(R"({}{{"id": "Z{}", "polygon": [[{}, {}], [{}, {}], [{}, {}], [{}, {}]]}})", z ? ", " : "",
                             z, x, y, x, y + h, x + wd, y + h, x + wd, y);
    }
  w.zones += "]";
  return w;
}

// The scenario JSON of a world under `travel` with its spec, objective and
// meaning of `.`.
inline std::string world_scenario(const std::string& name, const std::string& travel, const RandomWorld& w,
                                  const std::string& spec, const std::string& objective, const std::string& dot) {
  return fmt::format(
      R"({{"name": "{}", "travel": "{}", "vehicles": {}, "tasks": {}, "keep_out": {}, "spec": "{}", )"
      R"("objective": "{}", "dot": "{}"}})",
      name, travel, w.vehicles, w.tasks, w.zones, spec, objective, dot);
}

// timed: also `~` and windows (absolute, relative, within) on subterms.
inline rc::Gen<RandomSpec> gen_random_spec(int max_atoms = 6, bool timed = false) {
  return rc::gen::exec([max_atoms, timed] {
    const int V = *rc::gen::inRange(2, 4);
    const int T = *rc::gen::inRange(2, 6);
    const int N = *rc::gen::inRange(3, max_atoms + 1);
    RandomSpec r;
    r.vehicles = gen_vehicles(V, [] { return *rc::gen::inRange(0, 1000); });
    std::vector<std::vector<int>> eligible(T);
    r.tasks = "[";
    for (int t = 0; t < T; ++t) {
      const std::string elig = gen_eligibility(V, eligible[t]);
      const int dur = *rc::gen::inRange(0, 10) == 0 ? 0 : *rc::gen::inRange(1, 100);
      if (*rc::gen::inRange(0, 10) == 0) {
        r.tasks += fmt::format(
            "{}{{\"id\": \"T{}\", \"kind\": \"line\", \"path\": [[{}, {}], [{}, {}]], \"duration\": {}{}}}", t ? "," : "",
            t, *rc::gen::inRange(0, 1000), *rc::gen::inRange(0, 1000), *rc::gen::inRange(0, 1000),
            *rc::gen::inRange(0, 1000), std::max(dur, 1), elig);
      } else {
        r.tasks += fmt::format("{}{{\"id\": \"T{}\", \"position\": [{}, {}], \"duration\": {}{}}}", t ? "," : "", t,
                               *rc::gen::inRange(0, 1000), *rc::gen::inRange(0, 1000), dur, elig);
      }
    }
    r.tasks += "]";
    r.spec = gen_term_text(gen_atoms(N, eligible), timed, 300, 50);
    return r;
  });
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
