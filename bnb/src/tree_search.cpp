// The tree search's entry points; the engine is in engine_*.cpp
// (engine.hpp says which part is where).
#include "spaplan/bnb/tree_search.hpp"

#include <algorithm>
#include <cmath>

#include "engine.hpp"

namespace spaplan::bnb {

using detail::Engine;
using schedule::Problem;
using schedule::Status;
SearchResult tree_search(const Problem& p, const SearchOptions& o, const schedule::Termination& stop) {
  if (p.mission == nullptr) {
    SearchResult r;
    r.call = schedule::CallStatus::Error;
    r.message = "the problem has no mission";
    return r;
  }
  Engine e(p, o, stop);
  SearchResult r = e.run();
  if (!o.floor || !std::isfinite(*o.floor) || r.call != schedule::CallStatus::Ok) return r;
  // The floor is a proven bound on the optimum: a plan meeting it is
  // optimal, and a stopped search is bounded by it (and by its plan).
  const double f = *o.floor;
  if (r.timing && r.timing->cost <= f + 1e-9 * std::max(1.0, std::abs(f))) {
    r.status = Status::Optimal;
    r.lower_bound = r.timing->cost;
  } else if (r.status != Status::Optimal && r.status != Status::Infeasible) {
    r.lower_bound = std::max(r.lower_bound, r.timing ? std::min(f, r.timing->cost) : f);
  }
  return r;
}

namespace testing {
std::optional<std::vector<std::vector<int>>> offered_moves(const Problem& p,
                                                           const std::vector<std::vector<int>>& prefix,
                                                           const SearchOptions& o) {
  if (p.mission == nullptr) return std::nullopt;
  schedule::Termination none;
  Engine e(p, o, none);
  return e.offered(prefix);
}
}  // namespace testing

double root_lower_bound(const Problem& p, const SearchOptions& o, const schedule::Termination& stop) {
  if (p.mission == nullptr) return 0.0;
  SearchOptions ro = o;
  ro.first_incumbent_only = false;  // with the MST and predecessor tables
  Engine e(p, ro, stop);
  return e.root_bound_only();
}

}  // namespace spaplan::bnb
