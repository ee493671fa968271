// Several searches at once (LnsOptions::threads): independent runs of the
// one search from the same plan with different seeds, the best plan of
// them kept (docs/algorithms.md, "Several searches at once").
// Runs of one search from one plan differ mostly by where their seed
// leads them (docs/results.md, session 15), so a second core is best spent
// on a second seed.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <system_error>
#include <thread>

#ifdef __linux__
#include <sched.h>
#endif

#include "parts.hpp"
#include "spaplan/lns/lns.hpp"

namespace spaplan::lns {

namespace {

// Worker k's seed; worker 0 keeps the caller's, so that its run is the
// single-threaded one.
std::uint64_t worker_seed(std::uint64_t seed, int k) {
  return seed + static_cast<std::uint64_t>(k) * 0x9e3779b97f4a7c15ULL;
}

// The new best plans of all workers as one list: by round, then worker
// (deterministic under a round budget, unlike the clock), each entry kept
// only where it beats every earlier one.
std::vector<TrajectoryPoint> merged(const std::vector<LnsResult>& runs) {
  std::vector<std::pair<int, TrajectoryPoint>> all;
  for (std::size_t k = 0; k < runs.size(); ++k)
    for (const TrajectoryPoint& t : runs[k].stats.trajectory) all.push_back({static_cast<int>(k), t});
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return a.second.round != b.second.round ? a.second.round < b.second.round : a.first < b.first;
  });
  std::vector<TrajectoryPoint> out;
  for (const auto& [k, t] : all)
    if (out.empty() || t.cost < out.back().cost - 1e-9 * std::max(1.0, std::abs(out.back().cost))) out.push_back(t);
  return out;
}

// The cores this process may run on: its affinity mask (taskset, a cpuset)
// where the system has one, which std::thread::hardware_concurrency ignores.
int usable_cores() {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

// The cheapest run (ties: the lowest), with the counts of all of them.
LnsResult best_of(const std::vector<LnsResult>& runs, const schedule::Termination& stop) {
  std::size_t win = 0;
  for (std::size_t k = 1; k < runs.size(); ++k)
    if (runs[k].cost < runs[win].cost - 1e-9 * std::max(1.0, std::abs(runs[win].cost))) win = k;
  LnsResult res = runs[win];
  res.stats = runs[0].stats;
  res.stats.trajectory = merged(runs);
  res.stats.seconds_to_best = 0;
  for (const TrajectoryPoint& t : res.stats.trajectory)
    if (t.cost <= res.cost + 1e-9 * std::max(1.0, std::abs(res.cost))) {
      res.stats.seconds_to_best = t.seconds;
      break;
    }
  for (std::size_t k = 1; k < runs.size(); ++k) {
    const LnsStats& s = runs[k].stats;
    res.stats.iterations += s.iterations;
    res.stats.improved += s.improved;
    res.stats.accepted += s.accepted;
    res.stats.untimed += s.untimed;
    res.stats.exact += s.exact;
    res.stats.exact_complete += s.exact_complete;
    res.stats.exact_better += s.exact_better;
    res.stats.exact_timed += s.exact_timed;
    res.stats.exact_nodes += s.exact_nodes;
    res.stats.restarts += s.restarts;
  }
  res.stats.threads = static_cast<int>(runs.size());
  res.met_bound = std::any_of(runs.begin(), runs.end(), [](const LnsResult& r) { return r.met_bound; });
  // Stopped: the caller's stop fired for the first worker, or for another
  // one and it holds now (the clock ran out while the first had settled).
  const bool others = std::any_of(runs.begin() + 1, runs.end(), [](const LnsResult& r) { return r.stopped; });
  res.stopped = runs[0].stopped || (others && !res.met_bound && stop.should_stop(0));
  return res;
}

}  // namespace

int lns_threads(const LnsOptions& o, const schedule::Termination& stop) {
  if (o.threads) return std::max(1, *o.threads);
  if (!stop.time_left()) return 1;
  return std::min(4, usable_cores());
}

LnsResult improve(const schedule::Problem& p, const schedule::Assignment& start, const LnsOptions& o,
                  const schedule::Termination& stop) {
  const int n = lns_threads(o, stop);
  if (n <= 1) return detail::improve_one(p, start, o, stop);
  // The other workers poll their own conditions (a Termination records its
  // polls, so one is not shared across threads): the same round budget and
  // deadline, and `halt`, set when the caller's stop fires for the first
  // worker (an interrupt, the clock).
  std::atomic<bool> halt{false};
  const std::optional<long long> nodes = stop.nodes_allowed();
  // Without a round budget a plan at the bound ends every search (under a
  // budget each runs on, so that the counts stay the same on every run).
  std::atomic<bool> met{false};
  std::atomic<bool>* at_bound = !nodes && o.iterations == std::numeric_limits<long long>::max() ? &met : nullptr;
  const std::optional<double> left = stop.time_left();
  const double spawned = stop.elapsed();  // the others' clocks start here
  std::vector<LnsResult> runs(static_cast<std::size_t>(n));
  std::vector<std::exception_ptr> failed(static_cast<std::size_t>(n));
  std::vector<std::thread> workers;
  for (int k = 1; k < n; ++k) {
    try {
      workers.emplace_back([&, k] {
        schedule::Termination theirs = schedule::Termination::flag(&halt);
        if (nodes) theirs = theirs | schedule::Termination::node_limit(*nodes);
        if (left) theirs = theirs | schedule::Termination::time_limit(*left);
        LnsOptions ok = o;
        ok.seed = worker_seed(o.seed, k);
        LnsResult& r = runs[static_cast<std::size_t>(k)];
        try {
          r = detail::improve_one(p, start, ok, theirs, at_bound);
        } catch (...) {
          // Out of memory, say: rethrown to the caller after the join, as
          // one search would have thrown it.
          failed[static_cast<std::size_t>(k)] = std::current_exception();
          return;
        }
        for (TrajectoryPoint& t : r.stats.trajectory) t.seconds += spawned;
      });
    } catch (const std::system_error&) {
      break;  // no thread to be had: fewer workers
    }
  }
  runs.resize(workers.size() + 1);
  try {
    runs[0] = detail::improve_one(p, start, o, stop, at_bound);
  } catch (...) {
    halt = true;
    for (std::thread& w : workers) w.join();
    throw;
  }
  // Under a round budget the others run theirs out (the result must not
  // depend on which thread ends first); otherwise the first's end is theirs.
  if (runs[0].stopped && stop.reason() != schedule::Status::NodeLimit) halt = true;
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);

  return best_of(runs, stop);
}

}  // namespace spaplan::lns
