// Speed of the tree search (docs/results.md, "Tree search speed").
//
//   cmake -S . -B build-bench -DSPAPLAN_BUILD_BENCH=ON -DCMAKE_BUILD_TYPE=Release
//   cmake --build build-bench --target bench_bnb -j2 && build-bench/bench/bench_bnb
//
// Instances: V vehicles and n point tasks, all in parallel and open to every
// vehicle, at seeded random places in a 10 km square (vehicles too), 60 s per
// task, 20 m/s. Counters: nodes, nodes per second, whether the optimum was
// proven, cost and the proven bound. The time limit (third argument) is
// wall-clock: on a loaded machine compare the CPU column.
#include <benchmark/benchmark.h>

#include <ctime>
#include <string>

#include "spaplan/bnb/planners.hpp"
#include "spaplan/bnb/tree_search.hpp"
#include "spaplan/mission/mission.hpp"
#include "spaplan/schedule/problem.hpp"
#include "spaplan/testing/instances.hpp"

namespace {

using namespace spaplan;

using spaplan::testing::Instance;
using spaplan::testing::parallel_points;

// Full search to a proof (or the time limit), minmax or cumulative.
void run_search(benchmark::State& state, mission::CostKind cost) {
  const int V = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const double limit = static_cast<double>(state.range(2));
  Instance f = parallel_points(V, n, 2024, cost);
  bnb::SearchResult r;
  double cpu = 0;
  for (auto _ : state) {
    const std::clock_t c0 = std::clock();
    r = bnb::tree_search(f.problem, {}, schedule::Termination::time_limit(limit));
    cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    benchmark::DoNotOptimize(r.stats.nodes);
  }
  // Per CPU second: the shared 2-core machine's wall clock includes waiting.
  state.counters["nodes"] = static_cast<double>(r.stats.nodes);
  state.counters["nodes_per_cpu_s"] = static_cast<double>(r.stats.nodes) / std::max(1e-9, cpu);
  state.counters["proved"] = r.status == schedule::Status::Optimal ? 1 : 0;
  state.counters["cost"] = r.timing ? r.timing->cost : 0;
  state.counters["lower_bound"] = r.lower_bound;
  state.counters["dominated"] = static_cast<double>(r.stats.dominated);
}

void BM_ProveMinmax(benchmark::State& state) { run_search(state, mission::CostKind::Minmax); }
void BM_ProveCumulative(benchmark::State& state) { run_search(state, mission::CostKind::Cumulative); }

// The greedy dive on V vehicles x n tasks (every task open to every vehicle:
// V * n atomic objectives).
void BM_Greedy(benchmark::State& state) {
  const int V = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  Instance f = parallel_points(V, n, 7, mission::CostKind::Minmax);
  bnb::SearchOptions o;
  o.first_incumbent_only = true;
  bnb::SearchResult r;
  for (auto _ : state) {
    r = bnb::tree_search(f.problem, o, {});
    benchmark::DoNotOptimize(r.stats.nodes);
  }
  state.counters["objectives"] = V * n;
  state.counters["cost"] = r.timing ? r.timing->cost : 0;
}

// The whole greedy planner (plan, timing check, waypoints) on the same case.
void BM_GreedyPlanner(benchmark::State& state) {
  const int V = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  Instance f = parallel_points(V, n, 7, mission::CostKind::Minmax);
  bnb::GreedyPlanner g;
  for (auto _ : state) {
    auto r = g.solve(f.problem, {}, {});
    benchmark::DoNotOptimize(r.plan);
  }
}

}  // namespace

// Arguments: vehicles, tasks, time limit (s). One iteration each: a search
// is deterministic, and the long ones take seconds.
BENCHMARK(BM_ProveMinmax)
    ->ArgsProduct({{2}, {8, 10, 12, 14, 16, 18, 20, 22}, {60}})
    ->ArgsProduct({{3}, {8, 10, 12, 14, 16}, {60}})
    ->ArgsProduct({{4}, {8, 10, 12, 14}, {60}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ProveCumulative)
    ->ArgsProduct({{2}, {8, 10, 12, 14, 16}, {60}})
    ->ArgsProduct({{3}, {8, 10, 12}, {60}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Greedy)->Args({8, 200})->Args({4, 100})->Args({16, 400})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GreedyPlanner)->Args({8, 200})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
