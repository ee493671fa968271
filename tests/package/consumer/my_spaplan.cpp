// The spaplan command line with a planner of its own: a nearest-neighbour
// heuristic written against the planner contract every built-in keeps
// (docs/api.md, "Your own planner"). After registering it, `my_spaplan solve
// --method mine`, `my_spaplan bench --methods mine,greedy`, `my_spaplan
// options` and --help all know it, and its plans are verified.
#include <spaplan/app/cli.hpp>
#include <spaplan/mission/mission.hpp>
#include <spaplan/spaplan.hpp>

#include <algorithm>
#include <limits>
#include <memory>

namespace {

using namespace spaplan;
constexpr double kInf = std::numeric_limits<double>::infinity();

class NearestNeighbour final : public Planner {
 public:
  PlannerSpecs specs() const override {
    PlannerSpecs s;
    s.name = "mine";
    s.summary = "nearest neighbour: the task a vehicle reaches first goes next (a user planner)";
    // Nothing proven: all other claims stay false. One option, with a flag.
    schedule::OptionSpec order{"mine_order", "--mine-order", schedule::OptionType::Choice, {"nearest", "listed"},
                               {}, {}, "nearest",
                               "mine: the next task is the one reached first, or the next in the scenario's list"};
    s.options.push_back(order);
    return s;
  }

  schedule::SolveResult solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                              const schedule::Termination& stop) override {
    const mission::Mission& m = p.m();
    const bool listed = o.values.get_choice("mine_order").value_or("nearest") == "listed";
    std::vector<mission::Point> at;  // each vehicle's position and clock
    std::vector<double> clock;
    for (int v = 0; v < m.vehicle_count(); ++v) {
      at.push_back(m.vehicle(v).position);
      clock.push_back(0);
    }
    std::vector<bool> done(m.task_count(), false);
    Orders orders;
    for (int step = 0; step < m.task_count(); ++step) {
      // The contract: poll the termination; stopped without a plan, say so.
      if (stop.should_stop()) {
        schedule::SolveResult r;
        r.status = stop.reason();
        r.lower_bound = -kInf;
        r.message = "mine: stopped before every task was placed";
        return r;
      }
      int best_v = -1, best_t = -1;
      double best_arrival = kInf;
      for (int t = 0; t < m.task_count(); ++t) {
        if (done[t]) continue;
        for (int v = 0; v < m.vehicle_count(); ++v) {
          if (!may_fly(p, t, v)) continue;
          const double arrival = clock[v] + m.travel_time(v, at[v], m.options(t, v)[0].entry);
          if (arrival < best_arrival) best_arrival = arrival, best_v = v, best_t = t;
        }
        if (listed && best_t >= 0) break;
      }
      if (best_t < 0) break;  // the rest are in no objective of the spec
      const mission::TaskOption& opt = m.options(best_t, best_v)[0];
      clock[best_v] = best_arrival + opt.duration;
      at[best_v] = opt.exit;
      done[best_t] = true;
      orders[m.vehicle(best_v).id].push_back({m.task(best_t).id});
    }
    try {
      // Timed, synchronized and costed on the problem given, by the timing
      // every method uses; orders prove nothing: feasible, no bound.
      return schedule::result_of(plan_from_orders(p, orders, "mine", o.loiter));
    } catch (const InputError& e) {
      return schedule::SolveResult::failure(std::string("mine: ") + e.what());
    }
  }

 private:
  static bool may_fly(const schedule::Problem& p, int task, int v) {
    for (const auto& a : p.atoms)
      if (a.task == task && std::binary_search(a.vehicles.begin(), a.vehicles.end(), v)) return true;
    return false;
  }
};

// A planner that breaks the rules, to show that they are checked: it moves
// mine's first start earlier than the vehicle can be there. The verifier
// rejects the plan, so `solve --method broken` prints no plan (exit 4).
class Broken final : public Planner {
 public:
  PlannerSpecs specs() const override {
    PlannerSpecs s;
    s.name = "broken";
    s.summary = "mine with its first start moved too early (the verifier rejects it)";
    return s;
  }
  schedule::SolveResult solve(const schedule::Problem& p, const schedule::SolveOptions& o,
                              const schedule::Termination& stop) override {
    schedule::SolveResult r = NearestNeighbour().solve(p, o, stop);
    if (r.plan) r.plan->method = "broken";
    if (r.plan)
      for (auto& v : r.plan->vehicles)
        if (!v.schedule.empty()) {
          v.schedule.front().start = v.schedule.front().arrive = 0;
          break;
        }
    return r;
  }
};

}  // namespace

int main(int argc, char** argv) {
  spaplan::register_planner([] { return std::make_unique<NearestNeighbour>(); });
  spaplan::register_planner([] { return std::make_unique<Broken>(); });
  return spaplan::app::run_cli(argc, argv);
}
