#include "spaplan/schedule/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spaplan::schedule {

Termination Termination::time_limit(double seconds) {
  Termination t;
  t.seconds_ = seconds;
  return t;
}
Termination Termination::node_limit(long long nodes) {
  Termination t;
  t.nodes_ = nodes;
  return t;
}
Termination Termination::flag(const std::atomic<bool>* stop) {
  Termination t;
  if (stop) t.flags_.push_back(stop);
  return t;
}
Termination Termination::memory_limit(std::size_t bytes) {
  Termination t;
  t.bytes_ = bytes;
  return t;
}

Termination Termination::operator|(const Termination& o) const {
  Termination t = *this;
  t.start_ = std::min(start_, o.start_);
  if (o.seconds_) t.seconds_ = t.seconds_ ? std::min(*t.seconds_, *o.seconds_) : *o.seconds_;
  if (o.nodes_) t.nodes_ = t.nodes_ ? std::min(*t.nodes_, *o.nodes_) : *o.nodes_;
  if (o.bytes_) t.bytes_ = t.bytes_ ? std::min(*t.bytes_, *o.bytes_) : *o.bytes_;
  for (const auto* f : o.flags_)
    if (std::find(t.flags_.begin(), t.flags_.end(), f) == t.flags_.end()) t.flags_.push_back(f);
  t.reasons_ = std::make_shared<std::vector<Status>>();
  t.last_ = std::make_shared<Status>(Status::Feasible);
  return t;
}

double Termination::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::optional<double> Termination::time_left() const {
  if (!seconds_) return std::nullopt;
  return std::max(0.0, *seconds_ - elapsed());
}

std::optional<long long> Termination::nodes_allowed() const { return nodes_; }

void Termination::fired(Status s) const {
  if (std::find(reasons_->begin(), reasons_->end(), s) == reasons_->end()) reasons_->push_back(s);
}

bool Termination::should_stop(long long nodes, std::size_t bytes) const {
  // Every condition is asked and each one that holds is kept; the first in
  // this order (a request, then the budgets, then the clock) names the stop.
  std::optional<Status> first;
  auto check = [&](bool holds, Status s) {
    if (!holds) return;
    fired(s);
    if (!first) first = s;
  };
  check(std::any_of(flags_.begin(), flags_.end(), [](const auto* f) { return f->load(std::memory_order_relaxed); }),
        Status::Interrupted);
  check(nodes_ && nodes >= *nodes_, Status::NodeLimit);
  check(bytes_ && bytes > *bytes_, Status::MemoryLimit);
  check(seconds_ && elapsed() >= *seconds_, Status::TimeLimit);
  if (!first) return false;
  *last_ = *first;
  return true;
}

void finish_plan(const Problem& p, Plan& plan, Status status, double lower_bound, LoiterPattern loiter) {
  plan.status = status;
  // A proven bound never exceeds the cost recomputed from the schedule.
  plan.lower_bound = std::min(lower_bound, plan.cost);
  if (std::isnan(plan.lower_bound)) plan.lower_bound = -std::numeric_limits<double>::infinity();
  add_waypoints(p, plan, loiter);
}

SolveResult SolveResult::failure(std::string why) {
  SolveResult r;
  r.call = CallStatus::Error;
  r.message = std::move(why);
  return r;
}

SolveResult result_of(Plan plan, std::string message) {
  SolveResult r;
  r.status = plan.status;
  r.lower_bound = plan.lower_bound;
  r.message = std::move(message);
  r.plan = std::move(plan);
  return r;
}

SolveResult result_of_assignment(const Problem& p, const Assignment& a, const std::string& method, Status status,
                                 double lower_bound, nlohmann::json stats, LoiterPattern loiter, std::string message) {
  const Timing t = earliest_timing(p, a);
  // The searches only build schedules that satisfy the semantics; reaching
  // this is a bug, reported rather than printed as a plan.
  if (!t.feasible) return SolveResult::failure(method + ": internal error: the plan found has no timing: " + t.reason);
  // A re-timing that hit the timing's budget may be later than the search's
  // own: the plan stands, a proof of its optimality does not.
  if (t.truncated && status == Status::Optimal) status = Status::Feasible;
  Plan plan = make_plan(p, a, t);
  plan.method = method;
  plan.stats = std::move(stats);
  finish_plan(p, plan, status, status == Status::Optimal ? plan.cost : lower_bound, loiter);
  return result_of(std::move(plan), std::move(message));
}

}  // namespace spaplan::schedule
