// The critical removal of lns (lns/src/moves.cpp, docs/algorithms.md "Large
// neighbourhood search"): it takes out placed objectives only, at most q,
// the same ones for the same seed; from the chain that ends a vehicle's
// route late, so that over seeds the last objective of the vehicle that
// ends last is among them; and the greedy repair puts them back into a
// plan that schedule::earliest_timing times.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "lns_test_util.hpp"
#include "parts.hpp"
#include "spaplan/bench/generator.hpp"
#include "spaplan/bnb/planners.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/testing/instances.hpp"

using namespace spaplan;
using lns::detail::Removal;
using lns::detail::Solution;

namespace {

bool placed_in(const Solution& s, int atom) {
  for (const auto& r : s.seq)
    for (const auto& st : r)
      if (st.atom == atom) return true;
  return false;
}

}  // namespace

TEST_CASE("lns critical removal: the late chain and its neighbours, put back into a timed plan") {
  for (const char* family : {"parallel", "chain", "sync", "mixed"}) {
    auto in = testing::instance_from_scenario(bench::generate({family, 4, 24, 5}), mission::CostKind::Minmax);
    const schedule::Problem& p = in.problem;
    INFO(family);
    Solution s;
    REQUIRE(testing::greedy_solution(p, s));
    lns::detail::TermIndex ti(p.term, p.atom_count());
    lns::detail::Legs legs(p);
    // The objective that ends last, by the plan's timing.
    int last = -1;
    double latest = -1;
    for (std::size_t v = 0; v < s.seq.size(); ++v) {
      if (s.seq[v].empty()) continue;
      const auto& st = s.seq[v].back();
      const double e = s.start[static_cast<std::size_t>(st.atom)] + legs.choice(st.atom, static_cast<int>(v), st.option).duration;
      if (e > latest) latest = e, last = st.atom;
    }
    REQUIRE(last >= 0);
    const std::vector<double> rank = lns::detail::global_order(s, ti);
    int with_last = 0, timed = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const int q = 2 + static_cast<int>(seed % 7);
      Solution a = s, b = s;
      lns::detail::Rng ra(seed), rb(seed);
      const auto out = lns::detail::remove_atoms(Removal::Critical, q, a, ti, legs, ra);
      const auto again = lns::detail::remove_atoms(Removal::Critical, q, b, ti, legs, rb);
      CHECK(out == again);
      REQUIRE(!out.empty());
      CHECK(static_cast<int>(out.size()) <= q);
      auto sorted = out;
      std::sort(sorted.begin(), sorted.end());
      CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
      for (int x : out) {
        CHECK(placed_in(s, x));
        CHECK_FALSE(placed_in(a, x));
        CHECK(a.selected[static_cast<std::size_t>(x)]);  // still selected: to be inserted again
      }
      with_last += std::find(out.begin(), out.end(), last) != out.end();
      if (!lns::detail::insert_atoms(p, out, a, ti, legs, rank, nullptr, false)) continue;
      for (int x : out) CHECK(placed_in(a, x));
      timed += schedule::earliest_timing(p, schedule::Assignment{a.seq}).feasible;
    }
    CHECK(with_last > 0);
    CHECK(timed > 0);
  }
}
