// The exact repair of lns (lns/src/exact.cpp, docs/algorithms.md "The exact
// repair"): on small random instances its re-insertion of a freed set costs
// what a brute force over every vehicle, position and option costs (with
// Dubins travel too, where a detour can be shorter than a leg), and never
// more than the greedy repair of the same set.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lns_test_util.hpp"
#include "parts.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/testing/instances.hpp"
#include "spaplan/testing/random_specs.hpp"

using namespace spaplan;
using lns::detail::Solution;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Every way to insert atoms[i..] into s (each on any vehicle it allows, at
// any position, with any option; no pruning at all), each timed: the least cost.
double brute_force(const schedule::Problem& p, const std::vector<int>& atoms, std::size_t i,
                   std::vector<std::vector<schedule::Step>>& seq) {
  if (i == atoms.size()) {
    const auto t = schedule::earliest_timing(p, schedule::Assignment{seq});
    return t.feasible ? t.cost : kInf;
  }
  const int x = atoms[i];
  const auto& m = p.m();
  double best = kInf;
  for (int v : p.atoms[static_cast<std::size_t>(x)].vehicles) {
    const int options = static_cast<int>(m.options(p.atoms[static_cast<std::size_t>(x)].task, v).size());
    auto& r = seq[static_cast<std::size_t>(v)];
    for (std::size_t pos = 0; pos <= r.size(); ++pos)
      for (int o = 0; o < options; ++o) {
        r.insert(r.begin() + static_cast<std::ptrdiff_t>(pos), schedule::Step{x, o});
        best = std::min(best, brute_force(p, atoms, i + 1, seq));
        r.erase(r.begin() + static_cast<std::ptrdiff_t>(pos));
      }
  }
  return best;
}

std::vector<int> take_out(Solution& s, int q, lns::detail::Rng& rng) {
  std::vector<int> placed;
  for (const auto& r : s.seq)
    for (const auto& st : r) placed.push_back(st.atom);
  std::vector<int> out;
  while (static_cast<int>(out.size()) < q && !placed.empty()) {
    const int k = rng.below(static_cast<int>(placed.size()));
    out.push_back(placed[static_cast<std::size_t>(k)]);
    placed.erase(placed.begin() + k);
  }
  for (auto& r : s.seq)
    r.erase(std::remove_if(r.begin(), r.end(),
                           [&](const schedule::Step& st) { return std::find(out.begin(), out.end(), st.atom) != out.end(); }),
            r.end());
  return out;
}

}  // namespace

TEST_CASE("lns exact repair: the brute-force re-insertion, never worse than the greedy one") {
  int cases = 0, beat_greedy = 0, dubins_cases = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    for (auto cost : {mission::CostKind::Cumulative, mission::CostKind::Minmax}) {
      for (bool dubins : {false, true}) {
        const bool timed = seed % 4 == 0;
        auto j = nlohmann::json::parse(testing::random_scenario_json(seed, 2 + seed % 2, 6, cost, timed));
        if (dubins) j["travel"] = "dubins";
        const auto dot = seed % 5 == 0 ? mission::DotSemantics::Assignment : mission::DotSemantics::Completion;
        auto in = testing::instance_from_json(j.dump(), cost, dot);
        const schedule::Problem& p = in.problem;
        INFO(fmt::format("seed {} cost {} dubins {} timed {}", seed, mission::to_string(cost), dubins, timed));
        Solution s;
        if (!testing::greedy_solution(p, s)) continue;
        lns::detail::TermIndex ti(p.term, p.atom_count());
        lns::detail::Legs legs(p);
        lns::detail::Rng rng(seed);
        const auto freed = take_out(s, 2 + static_cast<int>(seed % 2), rng);

        std::vector<std::vector<schedule::Step>> seq = s.seq;
        const double brute = brute_force(p, freed, 0, seq);

        Solution exact = s;
        const auto e = lns::detail::exact_insert(p, freed, exact, ti, legs, {1000000, 100000000}, kInf);
        REQUIRE(e.complete);
        if (std::isinf(brute)) {
          CHECK_FALSE(e.found);
          continue;
        }
        REQUIRE(e.found);
        CHECK(exact.cost == Approx(brute).epsilon(1e-9));
        const auto t = schedule::earliest_timing(p, schedule::Assignment{exact.seq});
        REQUIRE(t.feasible);
        CHECK(t.cost == Approx(exact.cost).epsilon(1e-12));

        Solution greedy = s;
        if (lns::detail::insert_atoms(p, freed, greedy, ti, legs, lns::detail::global_order(s, ti), nullptr, false)) {
          const auto tg = schedule::earliest_timing(p, schedule::Assignment{greedy.seq});
          if (tg.feasible) {
            CHECK(exact.cost <= tg.cost + 1e-9 * std::max(1.0, tg.cost));
            beat_greedy += exact.cost < tg.cost - 1e-6;
          }
        }
        ++cases;
        dubins_cases += dubins;
      }
    }
  }
  WARN("exact repair: " << cases << " cases (" << dubins_cases << " with Dubins travel), better than greedy on "
                        << beat_greedy);
  CHECK(cases >= 100);
  CHECK(dubins_cases >= 40);
}

TEST_CASE("lns exact repair: an incumbent to beat is kept when nothing is cheaper") {
  auto in = testing::instance_from_json(testing::random_scenario_json(3, 3, 6, mission::CostKind::Minmax),
                                        mission::CostKind::Minmax);
  const schedule::Problem& p = in.problem;
  Solution s;
  REQUIRE(testing::greedy_solution(p, s));
  lns::detail::TermIndex ti(p.term, p.atom_count());
  lns::detail::Legs legs(p);
  lns::detail::Rng rng(9);
  const auto freed = take_out(s, 2, rng);
  Solution a = s;
  const auto best = lns::detail::exact_insert(p, freed, a, ti, legs, {1000000, 100000000}, kInf);
  REQUIRE(best.found);
  // The optimum as the incumbent: nothing strictly cheaper, s unchanged.
  Solution b = s;
  const auto again = lns::detail::exact_insert(p, freed, b, ti, legs, {1000000, 100000000}, a.cost);
  CHECK(again.complete);
  CHECK_FALSE(again.found);
  CHECK(b.seq.size() == s.seq.size());
  for (std::size_t v = 0; v < s.seq.size(); ++v) CHECK(b.seq[v].size() == s.seq[v].size());
}
