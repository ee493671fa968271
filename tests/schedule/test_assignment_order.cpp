// `.` as assignment order (issue 15, docs/semantics.md): the two examples of
// the issue, and the verifier's and the timing's verdicts against a direct
// search for the global sequence of assignments that the definition asks for.
#include <catch2/catch.hpp>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include <fmt/format.h>

#include <functional>
#include <set>

#include "spaplan/testing/instances.hpp"
#include "spaplan/schedule/enumerate.hpp"
#include "spaplan/schedule/timing.hpp"
#include "spaplan/schedule/verify.hpp"

using namespace spaplan;
using schedule::Assignment;

namespace {

const char* kPrefix = "`.` as assignment order";

bool has_order_error(const std::vector<std::string>& errs) {
  for (const auto& e : errs)
    if (e.rfind(kPrefix, 0) == 0) return true;
  return false;
}

schedule::ScheduledObjective at(const std::string& task, const std::string& vehicle, int atom, double start,
                                double arrive) {
  schedule::ScheduledObjective so;
  so.task = task;
  so.vehicle = vehicle;
  so.atom = atom;
  so.arrive = arrive;
  so.start = start;
  so.end = start;
  so.loiter = start - arrive;
  return so;
}

// The first example of the issue: v1 near t1 and t3, v2 near t2.
testing::Instance three_tasks() {
  return testing::make_instance(
      R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 1000], "speed": 10}])",
      R"([{"id": "t1", "position": [200, 0], "duration": 0}, {"id": "t2", "position": [0, 1100], "duration": 0},
          {"id": "t3", "position": [100, 0], "duration": 0}])",
      "t1 . t2 . t3", mission::CostKind::Minmax, mission::DotSemantics::Assignment);
}

}  // namespace

TEST_CASE("assignment order: t1 . t2 . t3 orders t1 before t3 on one vehicle (issue 15)") {
  auto f = three_tasks();
  // v1 flying t3 (10 s) and then t1 (20 s) would give 20; UxAS forbids it.
  schedule::Plan bad;
  bad.objective = mission::CostKind::Minmax;
  bad.dot = mission::DotSemantics::Assignment;
  bad.vehicles.push_back({"v1", 20, {at("t3", "v1", 2, 10, 10), at("t1", "v1", 0, 20, 20)}, {}});
  bad.vehicles.push_back({"v2", 10, {at("t2", "v2", 1, 10, 10)}, {}});
  bad.cost = 20;
  auto errs = schedule::verify(f.problem, bad);
  REQUIRE(errs.size() == 1);
  CHECK(errs[0].rfind(kPrefix, 0) == 0);
  CHECK_THAT(errs[0], Catch::Contains("t1 (atom 0) comes before t2 (atom 1) (`.` at 1:4)"));
  CHECK_THAT(errs[0], Catch::Contains("t2 (atom 1) comes before t3 (atom 2) (`.` at 1:9)"));
  CHECK_THAT(errs[0], Catch::Contains("v1 flies t3 (atom 2) before t1 (atom 0)"));

  auto t = schedule::earliest_timing(f.problem, Assignment{{{{2, 0}, {0, 0}}, {{1, 0}}}});
  CHECK_FALSE(t.feasible);
  CHECK_THAT(t.reason, Catch::StartsWith(kPrefix));
  CHECK_THAT(t.reason, Catch::Contains("v1 flies t3 (atom 2) before t1 (atom 0)"));

  // The optimum is UxAS's: v1 flies t1 then t3.
  schedule::EnumeratePlanner en;
  auto r = en.solve(f.problem, {}, {});
  REQUIRE(r.plan);
  CHECK(r.status == schedule::Status::Optimal);
  CHECK(r.plan->cost == Approx(30.0));
  CHECK(schedule::verify(f.problem, *r.plan).empty());
}

TEST_CASE("assignment order: (a . b) || (c . d) forbids the cycle d < a < b < c < d (issue 15)") {
  auto f = testing::make_instance(
      R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 0], "speed": 10}])",
      R"([{"id": "a", "position": [0, 0], "duration": 0}, {"id": "b", "position": [0, 0], "duration": 0},
          {"id": "c", "position": [0, 0], "duration": 0}, {"id": "d", "position": [0, 0], "duration": 0}])",
      "(a@v1 . b@v2) || (c@v2 . d@v1)", mission::CostKind::Minmax, mission::DotSemantics::Assignment);
  // Per vehicle nothing is ordered (each `.` joins two vehicles), but no
  // global sequence of assignments has a < b, c < d, d < a and b < c.
  schedule::Plan bad;
  bad.objective = mission::CostKind::Minmax;
  bad.dot = mission::DotSemantics::Assignment;
  bad.vehicles.push_back({"v1", 0, {at("d", "v1", 3, 0, 0), at("a", "v1", 0, 0, 0)}, {}});
  bad.vehicles.push_back({"v2", 0, {at("b", "v2", 1, 0, 0), at("c", "v2", 2, 0, 0)}, {}});
  auto errs = schedule::verify(f.problem, bad);
  REQUIRE(errs.size() == 1);
  CHECK(errs[0].rfind(kPrefix, 0) == 0);
  for (const char* part : {"a@v1 (atom 0) comes before b@v2 (atom 1)", "v2 flies b@v2 (atom 1) before c@v2 (atom 2)",
                           "c@v2 (atom 2) comes before d@v1 (atom 3)", "v1 flies d@v1 (atom 3) before a@v1 (atom 0)"})
    CHECK_THAT(errs[0], Catch::Contains(part));
  CHECK_FALSE(schedule::earliest_timing(f.problem, Assignment{{{{3, 0}, {0, 0}}, {{1, 0}, {2, 0}}}}).feasible);
  // Either vehicle's order alone is fine.
  CHECK(schedule::earliest_timing(f.problem, Assignment{{{{0, 0}, {3, 0}}, {{1, 0}, {2, 0}}}}).feasible);
  CHECK(schedule::earliest_timing(f.problem, Assignment{{{{3, 0}, {0, 0}}, {{2, 0}, {1, 0}}}}).feasible);
}

TEST_CASE("assignment order: the joint step after S is one step of the sequence") {
  // x S ((i1 . w) || i2): v1 flies w before i2, v2 flies i1. The global
  // sequence would need i1 < w < i2, but i1 and i2 are one joint step.
  auto f = testing::make_instance(
      R"([{"id": "v1", "position": [0, 0], "speed": 10}, {"id": "v2", "position": [0, 0], "speed": 10}])",
      R"([{"id": "x", "position": [0, 0], "duration": 0}, {"id": "i1", "position": [0, 0], "duration": 0},
          {"id": "w", "position": [0, 0], "duration": 0}, {"id": "i2", "position": [0, 0], "duration": 0}])",
      "x@v2 S ((i1@v2 . w@v1) || i2@v1)", mission::CostKind::Minmax, mission::DotSemantics::Assignment);
  auto t = schedule::earliest_timing(f.problem, Assignment{{{{2, 0}, {3, 0}}, {{0, 0}, {1, 0}}}});
  CHECK_FALSE(t.feasible);
  CHECK_THAT(t.reason, Catch::Contains("one joint step"));
  schedule::Plan bad;
  bad.objective = mission::CostKind::Minmax;
  bad.dot = mission::DotSemantics::Assignment;
  bad.vehicles.push_back({"v1", 0, {at("w", "v1", 2, 0, 0), at("i2", "v1", 3, 0, 0)}, {}});
  bad.vehicles.push_back({"v2", 0, {at("x", "v2", 0, 0, 0), at("i1", "v2", 1, 0, 0)}, {}});
  auto errs = schedule::verify(f.problem, bad);
  REQUIRE(errs.size() == 1);
  CHECK_THAT(errs[0], Catch::Contains("are one joint step (`S` at"));
  // w after i2 is fine.
  CHECK(schedule::earliest_timing(f.problem, Assignment{{{{3, 0}, {2, 0}}, {{0, 0}, {1, 0}}}}).feasible);
}

namespace {

using spec::Op;
using spec::Term;

std::string random_order_term(int& next, int depth, bool root = false) {
  if (depth == 0 || (!root && *rc::gen::inRange(0, 3) == 0)) return "T" + std::to_string(next++);
  static const char* ops[] = {" + ", " || ", " . ", " . ", " S ", " ~ "};
  const char* op = ops[*rc::gen::inRange(0, 6)];
  const int n = *rc::gen::inRange(2, 4);
  std::string out = "(";
  for (int i = 0; i < n; ++i) out += (i ? op : "") + random_order_term(next, depth - 1);
  return out + ")";
}

// A random resolution of the choices.
void resolve(const Term& t, std::vector<bool>& sel) {
  if (t.op == Op::Atom) {
    sel[t.atom] = true;
  } else if (t.op == Op::Alt) {
    resolve(t.kids[*rc::gen::inRange<std::size_t>(0, t.kids.size())], sel);
  } else {
    for (const auto& k : t.kids) resolve(k, sel);
  }
}

bool any_selected(const Term& t, const std::vector<bool>& sel) {
  if (t.op == Op::Atom) return sel[t.atom];
  for (const auto& k : t.kids)
    if (any_selected(k, sel)) return true;
  return false;
}

// The definition, directly: (a) x before y whenever the innermost operator
// holding both is `.` or `S` with x in an earlier operand; (b) the selected
// initial objectives of each block after an `S` form one step; (c) each
// vehicle's objectives in its order.
struct Definition {
  std::vector<std::vector<std::pair<const Term*, int>>> path;  // root to atom
  std::vector<std::vector<int>> joints;
  std::vector<int> joint_of;

  void paths(const Term& t, std::vector<std::pair<const Term*, int>>& cur) {
    if (t.op == Op::Atom) {
      path[t.atom] = cur;
      return;
    }
    for (std::size_t i = 0; i < t.kids.size(); ++i) {
      cur.push_back({&t, static_cast<int>(i)});
      paths(t.kids[i], cur);
      cur.pop_back();
    }
  }
  static void init_of(const Term& t, const std::vector<bool>& sel, std::vector<int>& out) {
    switch (t.op) {
      case Op::Atom:
        if (sel[t.atom]) out.push_back(t.atom);
        return;
      case Op::Alt:
        for (const auto& k : t.kids)
          if (any_selected(k, sel)) init_of(k, sel, out);
        return;
      case Op::Par:
        for (const auto& k : t.kids) init_of(k, sel, out);
        return;
      default:  // Seq, Sync, StartAfter
        init_of(t.kids.front(), sel, out);
        return;
    }
  }
  void sync_blocks(const Term& t, const std::vector<bool>& sel) {
    if (t.op == Op::Sync)
      for (std::size_t k = 1; k < t.kids.size(); ++k) {
        std::vector<int> j;
        init_of(t.kids[k], sel, j);
        if (j.size() >= 2) joints.push_back(j);
      }
    for (const auto& k : t.kids) sync_blocks(k, sel);
  }
  bool before(int x, int y) const {
    const auto& px = path[x];
    const auto& py = path[y];
    std::size_t i = 0;
    while (i < px.size() && i < py.size() && px[i] == py[i]) ++i;
    if (i >= px.size() || i >= py.size() || px[i].first != py[i].first) return false;
    const Op op = px[i].first->op;
    return (op == Op::Seq || op == Op::Sync) && px[i].second < py[i].second;
  }

  // Whether a global sequence exists (depth first over the steps, failures memoized).
  bool exists(const Term& term, const std::vector<bool>& sel, const std::vector<std::vector<int>>& seq) {
    const int A = static_cast<int>(sel.size());
    path.assign(A, {});
    std::vector<std::pair<const Term*, int>> cur;
    paths(term, cur);
    sync_blocks(term, sel);
    joint_of.assign(A, -1);
    for (std::size_t g = 0; g < joints.size(); ++g)
      for (int a : joints[g]) joint_of[a] = static_cast<int>(g);
    std::vector<int> vehicle_of(A, -1), pos(A, -1);
    for (std::size_t v = 0; v < seq.size(); ++v)
      for (std::size_t i = 0; i < seq[v].size(); ++i) {
        vehicle_of[seq[v][i]] = static_cast<int>(v);
        pos[seq[v][i]] = static_cast<int>(i);
      }
    std::set<unsigned> failed;
    std::vector<int> head(seq.size(), 0);
    unsigned all = 0;
    for (int a = 0; a < A; ++a)
      if (sel[a]) all |= 1U << a;
    auto step_ok = [&](const std::vector<int>& step, unsigned placed) {
      for (int y : step) {
        for (int x = 0; x < A; ++x)
          if (sel[x] && !(placed >> x & 1U) && before(x, y)) return false;
      }
      // Each vehicle's objectives of the step are the next ones it flies.
      std::vector<int> count(seq.size(), 0);
      for (int y : step) ++count[vehicle_of[y]];
      for (int y : step)
        if (pos[y] >= head[vehicle_of[y]] + count[vehicle_of[y]]) return false;
      return true;
    };
    std::function<bool(unsigned)> dfs = [&](unsigned placed) {
      if (placed == all) return true;
      if (failed.count(placed)) return false;
      std::vector<std::vector<int>> steps;
      for (int a = 0; a < A; ++a) {
        if (!sel[a] || (placed >> a & 1U)) continue;
        if (joint_of[a] < 0) {
          steps.push_back({a});
        } else if (joints[joint_of[a]].front() == a) {
          steps.push_back(joints[joint_of[a]]);
        }
      }
      for (const auto& st : steps) {
        if (!step_ok(st, placed)) continue;
        unsigned next = placed;
        for (int y : st) {
          next |= 1U << y;
          ++head[vehicle_of[y]];
        }
        const bool ok = dfs(next);
        for (int y : st) --head[vehicle_of[y]];
        if (ok) return true;
      }
      failed.insert(placed);
      return false;
    };
    return dfs(0);
  }
};

}  // namespace

TEST_CASE("assignment order: verify and the timing agree with a direct search for the global sequence") {
  rc::prop("verdicts == the definition", [] {
    int next = 0;
    const std::string spec = random_order_term(next, 3, true);
    RC_PRE(next >= 2 && next <= 9);
    const int V = *rc::gen::inRange(1, 4);
    std::string vehicles = "[", tasks = "[";
    for (int v = 0; v < V; ++v)
      vehicles += fmt::format(R"({}{{"id": "v{}", "position": [0, 0], "speed": 10}})", v ? "," : "", v + 1);
    for (int i = 0; i < next; ++i)
      tasks += fmt::format(R"({}{{"id": "T{}", "position": [0, 0], "duration": 0}})", i ? "," : "", i);
    auto f = testing::make_instance(vehicles + "]", tasks + "]", spec, mission::CostKind::Minmax,
                                   mission::DotSemantics::Assignment);
    const auto& p = f.problem;
    RC_LOG() << spec << "\n";
    std::vector<bool> sel(next, false);
    resolve(p.term, sel);
    std::vector<std::vector<int>> seq(V);
    for (int a = 0; a < next; ++a)
      if (sel[a]) seq[*rc::gen::inRange(0, V)].push_back(a);
    for (auto& s : seq)
      for (std::size_t i = s.size(); i > 1; --i) std::swap(s[i - 1], s[*rc::gen::inRange<std::size_t>(0, i)]);
    for (int v = 0; v < V; ++v) {
      RC_LOG() << "v" << v + 1 << ":";
      for (int a : seq[v]) RC_LOG() << " " << a;
      RC_LOG() << "\n";
    }
    const bool valid = Definition{}.exists(p.term, sel, seq);
    RC_TAG(valid ? "valid" : "invalid");

    // The verifier's order check (times: the position in the vehicle's order).
    schedule::Plan plan;
    plan.dot = mission::DotSemantics::Assignment;
    for (int v = 0; v < V; ++v) {
      schedule::VehiclePlan vp;
      vp.id = "v" + std::to_string(v + 1);
      for (std::size_t i = 0; i < seq[v].size(); ++i)
        vp.schedule.push_back(at("T" + std::to_string(seq[v][i]), vp.id, seq[v][i], static_cast<double>(i),
                                 static_cast<double>(i)));
      plan.vehicles.push_back(vp);
    }
    const auto errs = schedule::order_violations(p, plan);
    RC_LOG() << (errs.empty() ? std::string("no errors") : errs.front()) << "\n";
    RC_ASSERT(has_order_error(errs) == !valid);

    // The timing's own reading (everything at one point, zero durations:
    // only the order can make it fail), and the verifier on its plan.
    Assignment a;
    a.sequences.resize(V);
    for (int v = 0; v < V; ++v)
      for (int x : seq[v]) a.sequences[v].push_back({x, 0});
    const auto t = schedule::earliest_timing(p, a);
    RC_ASSERT(t.feasible == valid);
    if (!valid) {
      RC_ASSERT(t.reason.rfind(kPrefix, 0) == 0);
    } else {
      RC_ASSERT(schedule::verify(p, schedule::make_plan(p, a, t)).empty());
    }
  });
}
