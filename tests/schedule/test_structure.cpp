// The term-structure module (spaplan/schedule/structure.hpp): its two forms
// agree. The MILP uses the whole-term lists and relies on this: under any
// selection, a whole-term list restricted to the selected atoms is the list
// of the selected resolution (and a gap whose sides are then empty is not in
// the selected part of the term).
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "spaplan/testing/instances.hpp"
#include "spaplan/schedule/structure.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;
namespace st = schedule::structure;

namespace {

const char* kStructVehicles = R"([{"id": "v1", "position": [0, 0], "speed": 10}])";
const char* kStructTasks = R"([{"id": "A", "position": [1, 0]}, {"id": "B", "position": [2, 0]},
                         {"id": "C", "position": [3, 0]}, {"id": "D", "position": [4, 0]}])";

std::vector<int> keep(std::vector<int> v, const std::vector<bool>& sel) {
  v.erase(std::remove_if(v.begin(), v.end(), [&](int a) { return !sel[a]; }), v.end());
  return v;
}

}  // namespace

TEST_CASE("structure: the whole-term lists restricted to a selection are the selection's lists") {
  const char* specs[] = {
      "(A + B) S (C || D)",
      "A . (B + C S D)",
      "(A ~ B) S (C + D)",
      "A . (B -[1,50] + C) . D _[0,90]",
      "(A + B) ~ (C -[0,9] || D)",
      "A S[2] (B . C + D)",
  };
  for (const char* spec : specs) {
    INFO("spec: " << spec);
    auto f = testing::make_instance(kStructVehicles, kStructTasks, spec);
    const auto& t = f.problem.term;
    const int A = f.problem.atom_count();
    int selections = 0;
    for (int mask = 0; mask < (1 << A); ++mask) {
      std::vector<bool> sel(A);
      for (int a = 0; a < A; ++a) sel[a] = (mask >> a) & 1;
      if (!schedule::selection_errors(f.problem, sel).empty()) continue;
      ++selections;
      INFO("selection mask " << mask);
      std::vector<int> init, init_whole;
      st::init_selected(t, sel, init);
      st::init_all(t, init_whole);
      CHECK(init == keep(init_whole, sel));

      std::vector<st::Gap> restricted;
      for (st::Gap g : st::gaps(t)) {
        g.before = keep(g.before, sel);
        g.after = keep(g.after, sel);
        g.after_init = keep(g.after_init, sel);
        if (!g.before.empty() && !g.after.empty()) restricted.push_back(g);
      }
      const auto selected = st::gaps(t, sel);
      REQUIRE(selected.size() == restricted.size());
      for (std::size_t i = 0; i < selected.size(); ++i) {
        CHECK(selected[i].node == restricted[i].node);
        CHECK(selected[i].index == restricted[i].index);
        CHECK(selected[i].before == restricted[i].before);
        CHECK(selected[i].after == restricted[i].after);
        CHECK(selected[i].after_init == restricted[i].after_init);
      }

      std::vector<st::WindowUse> wins;
      for (st::WindowUse w : st::windows(t)) {
        w.atoms = keep(w.atoms, sel);
        w.ref_atoms = keep(w.ref_atoms, sel);
        if (!w.atoms.empty()) wins.push_back(w);
      }
      const auto sel_wins = st::windows(t, sel);
      REQUIRE(sel_wins.size() == wins.size());
      for (std::size_t i = 0; i < wins.size(); ++i) {
        CHECK(sel_wins[i].node == wins[i].node);
        CHECK(sel_wins[i].atoms == wins[i].atoms);
        CHECK(sel_wins[i].ref == wins[i].ref);
        CHECK(sel_wins[i].ref_atoms == wins[i].ref_atoms);
      }

      std::vector<st::StartAfterGap> sas;
      for (st::StartAfterGap g : st::start_after_gaps(t)) {
        g.before = keep(g.before, sel);
        g.after = keep(g.after, sel);
        if (!g.before.empty() && !g.after.empty()) sas.push_back(g);
      }
      const auto sel_sas = st::start_after_gaps(t, sel);
      REQUIRE(sel_sas.size() == sas.size());
      for (std::size_t i = 0; i < sas.size(); ++i) {
        CHECK(sel_sas[i].before == sas[i].before);
        CHECK(sel_sas[i].after == sas[i].after);
      }
    }
    CHECK(selections >= 1);
  }
}
