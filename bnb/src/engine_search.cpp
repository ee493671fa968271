// The driver: leaves, limits, dominance, the depth-first search with its
// greedy first dive, and the result.
#include <fmt/format.h>

#include "engine.hpp"

namespace spaplan::bnb::detail {

// ---------------------------------------------------------------- driver

double Engine::leaf_cost() const {
  double c = 0;
  for (int v = 0; v < V_; ++v) c = minmax_ ? std::max(c, completion(v)) : c + completion(v);
  return c;
}

void Engine::leaf() {
  double c = leaf_cost();
  if (have_ && !(c < best_)) return;
  if (p_.timed) {
    // Windows and `~`: the search's times ignore them (a relaxation, so c
    // is a lower bound); the leaf's assignment is timed exactly.
    schedule::Assignment a;
    a.sequences.resize(V_);
    for (int v = 0; v < V_; ++v)
      for (int i = 0; i < seqlen_[v]; ++i) a.sequences[v].push_back({objs_[seq_[v][i]].atom, objs_[seq_[v][i]].option});
    schedule::Timing t = schedule::earliest_timing(p_, a, timing_start_ ? &*timing_start_ : nullptr);
    if (t.truncated) {
      ++st_.truncated_leaves;
      trunc_lb_ = std::min(trunc_lb_, c);
    }
    if (!t.feasible) {
      ++st_.infeasible_leaves;
      if (dead_end_.empty()) dead_end_ = "no trace of the spec admits a timing; the first one tried: " + t.reason;
      return;
    }
    c = t.cost;
    if (have_ && !(c < best_)) return;
    have_ = true;
    best_ = c;
    prune_ = std::min(prune_, c);
    for (int v = 0; v < V_; ++v) best_seq_[v].assign(seq_[v].begin(), seq_[v].begin() + seqlen_[v]);
    for (int x : term_atoms_) best_start_[x] = t.start[x];
  } else {
    have_ = true;
    best_ = c;
    prune_ = std::min(prune_, c);
    for (int v = 0; v < V_; ++v) best_seq_[v].assign(seq_[v].begin(), seq_[v].begin() + seqlen_[v]);
    for (int a : term_atoms_) best_start_[a] = astart_[a];
  }
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  if (st_.incumbents == 0) st_.seconds_to_first = now;
  st_.seconds_to_best = now;
  ++st_.incumbents;
  if (stop_at_first_) {
    stopped_ = true;
    stop_status_ = Status::Feasible;
  }
  // The incumbent meets the proven floor: nothing is better (tree_search()
  // reports it optimal).
  if (o_.floor && !stopped_ && best_ <= *o_.floor + tol(*o_.floor)) {
    stopped_ = true;
    stop_status_ = Status::Feasible;
  }
}

// Termination: the node limit only once there is an incumbent (node limit 0
// = the first incumbent); time, interrupt and memory every 1024 nodes.
bool Engine::limits() {
  if (have_ && bnb_phase_) {
    if (auto lim = stop_.nodes_allowed(); lim && st_.nodes > *lim) {
      stopped_ = true;
      stop_status_ = Status::NodeLimit;
      return true;
    }
  }
  if ((st_.nodes & poll_mask_) == 0) {
    std::size_t bytes = (itrail_.capacity() * sizeof(itrail_[0])) + (dtrail_.capacity() * sizeof(dtrail_[0])) +
                        (memo_ ? memo_->bytes() : 0);
    if (stop_.should_stop(std::numeric_limits<long long>::min(), bytes)) {
      stopped_ = true;
      stop_status_ = stop_.reason();
      return true;
    }
  }
  return false;
}

bool Engine::dominated() {
  if (!memo_) return false;
  std::fill(key_.begin(), key_.end(), 0);
  for (std::size_t i = 0; i < term_atoms_.size(); ++i)
    if (placed_[term_atoms_[i]]) key_[0] |= std::uint64_t{1} << i;
  for (int v = 0; v < V_; ++v) {
    const std::uint64_t last = vcount_[v] > 0 ? static_cast<std::uint64_t>(vloc_[v] + 1) : 0;
    key_[1 + v / 4] |= last << (16 * (v % 4));
  }
  std::size_t f = 0;
  for (int v = 0; v < V_; ++v) frontier_[f++] = vready_[v];
  for (int n : serial_nodes_) {
    const bool live = !done_[n] && (active_[n] >= 1 || cur_end_[n] > -kInf);
    frontier_[f++] = live && active_[n] >= 1 ? prev_end_[n] : -kInf;
    frontier_[f++] = live ? cur_end_[n] : -kInf;
  }
  frontier_[f++] = last_start_;
  frontier_[f++] = prefix_sum_;
  if (memo_->check_insert(key_.data(), frontier_.data())) return true;
  if (memo_->wants_growth() && memo_->can_grow() &&
      !stop_.should_stop(std::numeric_limits<long long>::min(), memo_->bytes() * 3))
    memo_->grow();
  return false;
}

// Visits the node at `depth` (the current state): counts it, checks the
// limits, evaluates a leaf, cuts by bound or dominance, or generates its
// sorted children into buf_[depth]. Returns -1 to stop, 0 when there is
// nothing to expand, 1 when it has children.
int Engine::enter(int depth, bool fixed) {
  ++st_.nodes;
  st_.max_depth = std::max(st_.max_depth, depth);
  if (limits()) {
    // This node is open: its bound covers its whole subtree (a leaf that was
    // not evaluated: its cost, which the search's times bound from below).
    if (!failed_) stop_lb_ = std::min(stop_lb_, node_bound());
    return -1;
  }
  if (done_[root_]) {
    leaf();
    return stopped_ ? -1 : 0;
  }
  const double known = pending_lb_;
  pending_lb_ = kNaN;
  const double lb = std::isnan(known) ? node_bound() : known;
  if (lb >= prune_ - tol(prune_)) {
    ++st_.pruned;
    return 0;
  }
  // Mid-joint states are not complete partial schedules: no dominance.
  if (jsync_ < 0 && dominated()) {
    ++st_.pruned;
    ++st_.dominated;
    return 0;
  }
  if (fixed) {  // every completion costs at least the upper bound
    ++st_.pruned;
    return 0;
  }
  lbs_[depth] = lb;
  if (!generate(depth, true)) {
    stopped_ = true;
    failed_ = true;
    return -1;
  }
  order_children(depth);
  return buf_[depth].empty() ? 0 : 1;
}

// When it is cheap (few children times the cost of one bound), each child's
// own bound is computed and the children are explored by that bound plus
// their resulting cost; enter() then reuses the bound. Otherwise by
// resulting cost.
void Engine::order_children(int depth) {
  auto& kids = buf_[depth];
  if (kids.size() > 1 && static_cast<double>(kids.size()) * node_cost_ <= 2e6) {
    for (Child& c : kids) {
      // Its resulting cost is a lower bound already; past the incumbent the
      // child is cut on entry whatever its bound.
      if (c.key1 >= prune_ - tol(prune_)) {
        c.lb = c.key1;
        c.rank = kInf;
        continue;
      }
      const Mark mk = mark();
      apply(c, depth);
      c.lb = node_bound();
      // The bound alone prefers children that postpone work; adding the
      // resulting cost found optima earlier on the layered missions
      // (docs/results.md). The rank leaves out the synchronized-chain bound
      // (it still cuts): ranked by it the search found its first better
      // plans later on the sync layers (docs/results.md).
      c.rank = plain_lb_ + c.key1;
      undo(mk);
    }
    pending_lb_ = kNaN;
  }
  std::sort(kids.begin(), kids.end(), child_less);
}

bool Engine::regenerate(int depth) {
  if (!generate(depth, true)) {
    stopped_ = true;
    failed_ = true;
    return false;
  }
  order_children(depth);
  return true;
}

// Depth-first branch and bound with an explicit stack (the depth is the
// number of moves, which a large spec makes deep). Returns false if stopped.
bool Engine::search() {
  const std::size_t D = buf_.size();
  std::vector<std::size_t> next(D, 0);
  std::vector<Mark> marks(D, Mark{0, 0});
  // Levels with very many children give up their buffer while the search is
  // below them and regenerate it (the same sorted list: same state) on the
  // way back, so the stored children stay bounded on huge instances.
  std::vector<char> freed(D, 0);
  int r = enter(0);
  if (r <= 0) return r == 0;
  int depth = 0;
  while (depth >= 0) {
    if (freed[depth]) {
      freed[depth] = 0;
      if (!regenerate(depth)) return false;
    }
    auto& kids = buf_[depth];
    if (next[depth] >= kids.size()) {
      if (depth == 0) break;
      --depth;
      undo(marks[depth]);
      continue;
    }
    const std::size_t i = next[depth]++;
    marks[depth] = mark();
    const bool fixed = kids[i].fixed;
    apply(kids[i], depth);
    r = enter(depth + 1, fixed);
    if (r == 1) {
      if (kids.size() > kWideLevel) {
        std::vector<Child>().swap(buf_[depth]);
        std::vector<int>().swap(pool_[depth]);
        freed[depth] = 1;
      }
      ++depth;
      next[depth] = 0;
      continue;
    }
    if (r == 0) {
      undo(marks[depth]);
      continue;
    }
    // Stopped: the deepest node accounted for itself; every node on the
    // stack still has its unexplored children open.
    // Each child's own bound is tighter than its parent's, but on a wide,
    // deep stack computing them all would take long after the limit; past a
    // budget a node's bound covers its remaining children.
    long long budget = std::max<long long>(64, poll_mask_ + 1);
    for (int d = depth; d >= 0; --d) {
      undo(marks[d]);
      if (failed_) continue;
      if (stop_at_first_) {
        // Greedy mode does not bound the open siblings: only the root's
        // bound covers them (issue 10).
        stop_lb_ = std::min(stop_lb_, lbs_[0]);
        continue;
      }
      const std::size_t left = freed[d] ? kWideLevel + 1 : buf_[d].size() - std::min(buf_[d].size(), next[d]);
      if (left == 0) continue;
      if (static_cast<long long>(left) > budget) {
        stop_lb_ = std::min(stop_lb_, lbs_[d]);
        continue;
      }
      budget -= static_cast<long long>(left);
      for (std::size_t q = next[d]; q < buf_[d].size(); ++q) {
        const Mark m2 = mark();
        apply(buf_[d][q], d);
        stop_lb_ = std::min(stop_lb_, node_bound());
        undo(m2);
      }
    }
    return false;
  }
  return true;
}

// The first incumbent: at each step the child with the cheapest resulting
// cost (ties: earliest end), no backtracking; a dead end leaves it to the
// branch and bound.
void Engine::greedy_descent() {
  const Mark root = mark();
  diving_ = true;
  int depth = 0;
  while (true) {
    ++st_.nodes;
    if ((st_.nodes & poll_mask_) == 0 && stop_.should_stop(std::numeric_limits<long long>::min())) {
      stopped_ = true;
      stop_status_ = stop_.reason();
      break;
    }
    if (done_[root_]) {
      const bool saved = stop_at_first_;
      stop_at_first_ = false;
      leaf();
      stop_at_first_ = saved;
      break;
    }
    // No backtracking: one child buffer serves every step.
    if (!generate(0, false)) {
      stopped_ = true;
      failed_ = true;
      break;
    }
    const auto& kids = buf_[0];
    if (kids.empty()) break;
    // (A fixed-out step leads to no plan below the upper bound.)
    const Child* best = nullptr;
    for (const Child& c : kids)
      if (!c.fixed && (!best || c.key1 < best->key1 || (c.key1 == best->key1 && c.key2 < best->key2))) best = &c;
    if (!best) break;
    apply(*best, 0);
    ++depth;
    st_.max_depth = std::max(st_.max_depth, depth);
  }
  diving_ = false;
  undo(root);
}

bool Engine::setup(std::string& err) {
  t0_ = std::chrono::steady_clock::now();
  if (!compile(err)) return false;
  const std::size_t N = nodes_.size();
  placed_.assign(A_, 0);
  dead_.assign(A_, 0);
  aobj_.assign(A_, -1);
  astart_.assign(A_, kNaN);
  done_.assign(N, 0);
  donecnt_.assign(N, 0);
  active_.assign(N, 0);
  chosen_.assign(N, -1);
  jdone_.assign(N, 0);
  prev_end_.assign(N, -kInf);
  cur_end_.assign(N, -kInf);
  vloc_.assign(V_, -1);
  vcount_.assign(V_, 0);
  seqlen_.assign(V_, 0);
  vready_ = start_ready_;
  jpick_.assign(term_atoms_.size() + 1, -1);
  held_.assign(A_, 0);
  jvn_.assign(V_, 0);
  jvpos_.assign(V_, 0);
  jvt_.assign(V_, 0.0);
  jvdur_.assign(V_, 0.0);
  seq_.assign(V_, std::vector<int>(term_atoms_.size() + 1, -1));
  best_seq_.assign(V_, {});
  best_start_.assign(A_, kNaN);
  if (p_.timed && (!o_.starts.empty() || o_.release || o_.synchronized_start || o_.window_origin)) {
    schedule::TimingStart ts;
    ts.position = start_pos_;
    ts.ready = start_ready_;
    for (int v = 0; v < V_; ++v) ts.has_flown.push_back(has_flown_[v] != 0);
    ts.release = o_.release;
    ts.synchronized_start = o_.synchronized_start;
    ts.window_origin = o_.window_origin;
    timing_start_ = std::move(ts);
  }
  if (o_.synchronized_start) {
    done_[1] = 1;
    active_[0] = 1;
    prev_end_[0] = release_;
  }
  // How each block after an `S` starts (nothing inside a pending block is
  // chosen yet, so its count of joint choices is fixed).
  choices_.assign(N, 0.0);
  for (std::size_t n = 0; n < N; ++n)
    if (nodes_[n].op == Op::Sync)
      for (std::size_t k = 1; k < nodes_[n].kids.size(); ++k) choices_[nodes_[n].kids[k]] = joint_count(nodes_[n].kids[k]);
  // Every level places or holds (a joint start's pick) at least one atom.
  const std::size_t depth_max = term_atoms_.size() + 2;
  buf_.resize(depth_max);
  pool_.resize(depth_max);
  lbs_.assign(depth_max, kInf);
  itrail_.reserve(4096);
  dtrail_.reserve(4096);
  set_poll_interval();

  return true;
}

// Poll the termination about every few million operations: every 1024
// nodes on small instances, every node on huge ones (a node costs about one
// bound evaluation, which the bound's tables make cheaper).
void Engine::set_poll_interval() {
  std::size_t widest = 0;
  for (const auto& vo : veh_objs_) widest = std::max(widest, vo.size());
  const double per_obj = !pred_off_.empty() ? 8.0 : !static_in_.empty() ? 2.0 : static_cast<double>(widest);
  const double units = mst_ok_ ? static_cast<double>(unit_members_.size()) : 0.0;
  const double node_cost = static_cast<double>(objs_.size()) * per_obj + units * units + static_cast<double>(nodes_.size());
  node_cost_ = node_cost;
  long long interval = 1024;
  while (interval > 1 && static_cast<double>(interval) * node_cost > 4e6) interval /= 2;
  poll_mask_ = interval - 1;
}

double Engine::root_bound_only() {
  std::string err;
  if (!setup(err) || !bound_tables()) return 0.0;
  return bound();
}

// What the search left unexplored (trunc_lb_ bounds it).
std::string Engine::cut_reason() const {
  std::string r;
  if (st_.truncated_leaves > 0)
    r = fmt::format("{} leaves were timed only up to the timing's budget", st_.truncated_leaves);
  if (cut_orders_ > 0)
    r += fmt::format("{}{} joint starts had more same-instant orders on one vehicle than the {} tried",
                     r.empty() ? "" : ", and ", cut_orders_, kMaxOrders);
  return r;
}

// Why no plan exists: the timing module's explanation of the first
// conflicting partial plan when it finds one (so the wording matches
// `verify` and enumerate), else the search's own.
std::string Engine::infeasible_reason() {
  if (!dead_end_.empty() && !o_.synchronized_start && o_.starts.empty()) {
    schedule::Timing t = schedule::earliest_timing(p_, dead_assign_);
    if (!t.feasible && !t.reason.empty()) return t.reason;
  }
  return dead_end_.empty() ? "no trace of the spec admits a schedule" : dead_end_;
}

SearchResult Engine::run() {
  SearchResult res;
  std::string err;
  if (!setup(err)) {
    // Stopped while setting up: nothing searched, nothing claimed.
    if (stopped_)
      res.status = stop_status_;
    else
      res.call = schedule::CallStatus::Error;
    res.message = stopped_ ? "the search stopped while it set up its tables, before it found a plan" : err;
    return res;
  }
  const bool ub_given = o_.upper_bound.has_value() && std::isfinite(*o_.upper_bound);
  if (ub_given) prune_ = *o_.upper_bound;
  // The root's bound without the bound's tables first (a proven bound all
  // the same); the full one once they are built, after the dive.
  double root_lb = bound();
  st_.root_bound = root_lb;

  // Dominance pays off (and keys stay exact) on small instances only.
  // Not with windows or `~`: exact leaf timing can move earlier objectives
  // (deadlines pull them), so partial schedules no longer compare.
  if (o_.dominance && !p_.timed && !o_.first_incumbent_only && term_atoms_.size() <= 64 && V_ <= 64) {
    key_words_ = 1 + (V_ + 3) / 4;
    key_.assign(key_words_, 0);
    frontier_.assign(V_ + 2 * serial_nodes_.size() + 2, 0.0);
    memo_.emplace(key_words_, static_cast<int>(frontier_.size()), o_.dominance_bytes);
  }

  greedy_descent();
  // A dive stopped by the clock or an interrupt leaves the whole tree open:
  // only the root bound is proven (with an upper bound given, prune_ alone
  // would claim that nothing below it exists).
  if (stopped_ && stop_status_ != Status::Feasible) stop_lb_ = std::min(stop_lb_, root_lb);
  if (o_.after_dive) o_.after_dive();
  if (!stopped_ && !o_.first_incumbent_only) {
    if (bound_tables()) {
      root_lb = bound();
      st_.root_bound = root_lb;
    } else {
      stop_lb_ = std::min(stop_lb_, root_lb);  // stopped while building them
    }
  }
  if (!stopped_ && !(o_.first_incumbent_only && have_)) {
    bnb_phase_ = true;
    stop_at_first_ = o_.first_incumbent_only;
    // Node limit 0 and an incumbent already: nothing to search.
    auto lim = stop_.nodes_allowed();
    if (have_ && lim && st_.nodes > *lim && root_lb < prune_ - tol(prune_)) {
      stopped_ = true;
      stop_status_ = Status::NodeLimit;
      stop_lb_ = root_lb;
    } else {
      --st_.nodes;  // the root was counted by the dive
      search();
    }
  }
  st_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  res.stats = st_;

  if (!error_.empty() || failed_) {
    res.call = schedule::CallStatus::Error;
    res.message = error_;
    return res;
  }
  if (have_) {
    schedule::Assignment a;
    a.sequences.resize(V_);
    schedule::Timing t;
    t.feasible = true;
    t.start.assign(A_, kNaN);
    t.arrive.assign(A_, kNaN);
    t.completion.assign(V_, 0.0);
    for (int v = 0; v < V_; ++v) {
      double ready = start_ready_[v];
      mission::Point pos = start_pos_[v];
      for (int j : best_seq_[v]) {
        const Obj& ob = objs_[j];
        a.sequences[v].push_back({ob.atom, ob.option});
        t.start[ob.atom] = best_start_[ob.atom];
        t.arrive[ob.atom] = ready + m_.travel_time(v, pos, ob.entry);
        ready = best_start_[ob.atom] + ob.dur;
        pos = ob.exit;
      }
      t.completion[v] = best_seq_[v].empty() && !has_flown_[v] ? 0.0 : ready;
    }
    t.cost = schedule::cost_of(p_.cost, t.completion);
    res.best = std::move(a);
    res.timing = std::move(t);
  }
  if (stopped_ && stop_status_ != Status::Feasible) {
    res.status = stop_status_;
    res.lower_bound = std::min({have_ ? best_ : kInf, stop_lb_, prune_, trunc_lb_});
    if (!std::isfinite(res.lower_bound)) res.lower_bound = root_lb;
    res.lower_bound = std::max(res.lower_bound, std::min(root_lb, have_ ? best_ : kInf));
    if (!have_) res.message = "the search stopped before it found a plan";
    return res;
  }
  // (With an upper bound given, "nothing below it" is what Infeasible says.)
  if (!have_ && std::isfinite(trunc_lb_) && (!std::isfinite(prune_) || trunc_lb_ < prune_ - tol(prune_))) {
    res.status = Status::Unknown;
    res.lower_bound = trunc_lb_;
    res.message = fmt::format("no plan found, but {}, so infeasibility is not proven", cut_reason());
    return res;
  }
  if (o_.first_incumbent_only) {
    if (!have_) {
      res.status = Status::Infeasible;
      res.message = infeasible_reason();
      return res;
    }
    res.status = Status::Feasible;
    res.lower_bound = std::min(root_lb, best_);
    return res;
  }
  if (!have_) {
    res.status = Status::Infeasible;
    res.message = infeasible_reason();
    return res;
  }
  if (trunc_lb_ < std::min(best_, prune_) - tol(best_)) {
    // A leaf below the plan found was not timed to the end.
    res.status = Status::Feasible;
    res.lower_bound = trunc_lb_;
    res.message = fmt::format("{}: the optimum is not proven", cut_reason());
    return res;
  }
  if (ub_given && best_ > *o_.upper_bound + tol(*o_.upper_bound)) {
    // Everything below the given bound was searched: the optimum is at least
    // that bound (or the plan found).
    res.status = Status::Feasible;
    res.lower_bound = std::min(best_, *o_.upper_bound);
    return res;
  }
  res.status = Status::Optimal;
  res.lower_bound = best_;
  return res;
}

}  // namespace spaplan::bnb::detail
