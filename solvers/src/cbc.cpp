// The Cbc backend: the model goes in through OsiClp and CbcModel's branch
// and cut runs with a fixed set of cut generators and light heuristics.
#include <CbcEventHandler.hpp>
#include <ClpEventHandler.hpp>
#include <CbcModel.hpp>
#include <CbcHeuristic.hpp>
#include <CbcHeuristicDiveCoefficient.hpp>
#include <CglClique.hpp>
#include <CglFlowCover.hpp>
#include <CglGomory.hpp>
#include <CglKnapsackCover.hpp>
#include <CglMixedIntegerRounding2.hpp>
#include <CglProbing.hpp>
#include <CglTwomir.hpp>
#include <CoinMessageHandler.hpp>
#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include <chrono>
#include <cstdint>
#include <optional>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "child.hpp"
#include "result_pack.hpp"
#include "sigint_hold.hpp"
#include "spaplan/solvers/milp.hpp"

namespace spaplan::solvers {

namespace {

using Clock = std::chrono::steady_clock;

// Forwards every Cbc/Clp message, line by line, to the caller's sink.
class SinkHandler : public CoinMessageHandler {
 public:
  explicit SinkHandler(LogSink sink) : sink_(std::move(sink)) {}
  CoinMessageHandler* clone() const override { return new SinkHandler(*this); }
  int print() override {
    if (!sink_) return 0;
    std::string text = messageBuffer();
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    std::size_t from = 0;
    while (from <= text.size()) {
      std::size_t nl = text.find('\n', from);
      if (nl == std::string::npos) nl = text.size();
      sink_(text.substr(from, nl - from));
      from = nl + 1;
    }
    return 0;
  }

 private:
  LogSink sink_;
};

// One deadline and one stop flag for everything Cbc and Clp do: Cbc's
// events stop its search between nodes and cut passes, and Clp's events stop
// a long LP (the root's initialSolve took 20 s on a 30 000-row model)
// between two simplex iterations.
struct StopState {
  StopRequest stop_requested;
  const detail::SigintHold* sigint = nullptr;  // a SIGINT held back is a stop request too
  std::optional<Clock::time_point> deadline;
  bool interrupted = false;
  bool timed_out = false;
  // An LP was cut short: Cbc may have read the aborted LP as infeasible and
  // pruned, so neither its final bound nor its status are evidence. The
  // bound recorded at the last Cbc event before that is.
  bool lp_aborted = false;
  double bound_before_abort = -kInf;  // Cbc's internal objective (no offset)

  bool fired() {
    if (interrupted || timed_out) return true;
    if (deadline && Clock::now() >= *deadline) timed_out = true;
    else if ((stop_requested && stop_requested()) || (sigint && sigint->pending())) interrupted = true;
    return interrupted || timed_out;
  }
};

// In a child process (solve_isolated): what Cbc has found so far, streamed
// to the parent at Cbc's events, so that a killed child still leaves its
// last incumbent and its last proven bound behind.
enum Msg : std::uint8_t { kLog = 1, kIncumbent = 2, kBound = 3, kStart = 4, kFinal = 5 };

struct Progress {
  detail::Channel* channel = nullptr;
  int columns = 0;
  double offset = 0;
  double sent_objective = kInf;  // Cbc's internal objective of the incumbent sent last
  double sent_bound = -kInf;
  long long sent_nodes = -1;

  void report(CbcModel& m, bool bound_holds) {
    const double obj = m.getMinimizationObjValue();
    if (const double* x = m.bestSolution(); x && obj < sent_objective) {
      sent_objective = obj;
      channel->send(kIncumbent, detail::Packer().nums(std::vector<double>(x, x + columns)).bytes());
    }
    const double b = m.getBestPossibleObjValue();
    const long long nodes = m.getNodeCount();
    if (bound_holds && std::isfinite(b) && std::abs(b) < 1e30 && (b != sent_bound || nodes != sent_nodes)) {
      sent_bound = b;
      sent_nodes = nodes;
      channel->send(kBound, detail::Packer().num(b + offset).i64(nodes).bytes());
    }
  }
};

class StopHandler : public CbcEventHandler {
 public:
  StopHandler(StopState* state, Progress* progress) : state_(state), progress_(progress) {}
  CbcEventHandler* clone() const override { return new StopHandler(*this); }
  CbcAction event(CbcEvent which) override {
    if (!state_->fired()) {
      // Between nodes and cut passes the tree is consistent: this bound holds.
      if (model_ && !state_->lp_aborted) state_->bound_before_abort = model_->getBestPossibleObjValue();
      if (model_ && progress_) progress_->report(*model_, !state_->lp_aborted);
      return noAction;
    }
    // Every event checks, and the model is told as well: Cbc honours the
    // `stop` action only at some events, and once the tree search runs an
    // action returned elsewhere can be lost (a Ctrl-C was seen to be ignored
    // for minutes). The event flag and a spent time limit end its loops.
    if (model_) {
      model_->sayEventHappened();
      model_->setMaximumSeconds(0.0);
      model_->setMaximumNodes(0);
    }
    return (which == node || which == treeStatus || which == generatedCuts) ? stop : noAction;
  }

 private:
  StopState* state_;    // shared by the clones Cbc makes
  Progress* progress_;  // null: in the caller's process
};

// Stops Clp's simplex between iterations once the deadline has passed or
// the caller asks (Clp then reports status 5, "stopped by event").
class LpStopHandler : public ClpEventHandler {
 public:
  explicit LpStopHandler(StopState* state) : state_(state) {}
  ClpEventHandler* clone() const override { return new LpStopHandler(*this); }
  int event(Event which) override {
    if (which != endOfIteration) return -1;
    if (!state_->fired()) return -1;
    state_->lp_aborted = true;
    return 0;
  }

 private:
  StopState* state_;
};

double to_osi(double v, double inf) {
  if (v == kInf) return inf;
  if (v == -kInf) return -inf;
  return v;
}


// The model as Clp's row-ordered matrix, built in one piece (appending
// 30 000 rows one by one reallocates the matrix every time: 10 s).
std::unique_ptr<OsiClpSolverInterface> load(const MilpModel& model) {
  auto osi = std::make_unique<OsiClpSolverInterface>();
  const double inf = osi->getInfinity();
  const int n = model.variable_count();
  const int m = model.row_count();
  std::vector<CoinBigIndex> start(static_cast<std::size_t>(m) + 1, 0);
  std::vector<int> length(static_cast<std::size_t>(m));
  std::vector<int> index;
  std::vector<double> value;
  std::vector<double> row_lo(static_cast<std::size_t>(m)), row_hi(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    const Row& r = model.rows()[static_cast<std::size_t>(i)];
    for (const Term& t : r.terms) {
      index.push_back(t.var);
      value.push_back(t.coef);
    }
    length[static_cast<std::size_t>(i)] = static_cast<int>(r.terms.size());
    start[static_cast<std::size_t>(i) + 1] = static_cast<CoinBigIndex>(index.size());
    row_lo[static_cast<std::size_t>(i)] = to_osi(r.lower, inf);
    row_hi[static_cast<std::size_t>(i)] = to_osi(r.upper, inf);
  }
  CoinPackedMatrix matrix(false, n, m, static_cast<CoinBigIndex>(index.size()), value.data(), index.data(),
                          start.data(), length.data());
  const auto& vars = model.variables();
  std::vector<double> col_lo(static_cast<std::size_t>(n)), col_hi(static_cast<std::size_t>(n)),
      cost(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    col_lo[static_cast<std::size_t>(j)] = to_osi(vars[j].lower, inf);
    col_hi[static_cast<std::size_t>(j)] = to_osi(vars[j].upper, inf);
    cost[static_cast<std::size_t>(j)] = vars[j].cost;
  }
  osi->loadProblem(matrix, col_lo.data(), col_hi.data(), cost.data(), row_lo.data(), row_hi.data());
  for (int j = 0; j < n; ++j)
    if (vars[j].integer) osi->setInteger(j);
  return osi;
}

// Cuts and heuristics chosen by hand. Cbc's standalone driver would pick
// stronger defaults, but its sub-MIP heuristics (feasibility pump, MIP-start
// "reduced search") trip assertions and crashes of Cbc 2.10 on small models
// that presolve nearly empties. Cbc copies what it is given.
// `dive_seconds`: the diving heuristic's own (CPU) time budget, from the time
// limit: its resolves run on after a stop (each LP is stopped at once, but
// Clp's set-up of a resolve takes 0.1 s on 100 000 rows, and a dive makes
// many).
// Probing is left out on models of more than kMaxProbingIntegers integer
// variables: one probing pass at the root of a 30 000-binary model ran for
// seconds between two of Cbc's events (a size rule, so the same model is
// always searched the same way).
constexpr int kMaxProbingIntegers = 10000;

void add_cuts_and_heuristics(CbcModel& cbc, std::optional<double> dive_seconds, bool probe) {
  CglProbing probing;
  probing.setUsingObjective(1);
  probing.setMaxPass(1);
  probing.setMaxPassRoot(5);
  probing.setMaxProbe(10);
  probing.setMaxProbeRoot(50);
  probing.setMaxLook(10);
  probing.setMaxLookRoot(50);
  probing.setMaxElements(200);
  probing.setRowCuts(3);
  CglGomory gomory;
  gomory.setLimit(300);
  CglKnapsackCover knapsack;
  CglClique clique;
  clique.setStarCliqueReport(false);
  clique.setRowCliqueReport(false);
  CglMixedIntegerRounding2 mir;
  CglFlowCover flow;
  CglTwomir twomir;
  if (probe) cbc.addCutGenerator(&probing, -1, "Probing");
  cbc.addCutGenerator(&gomory, -1, "Gomory");
  cbc.addCutGenerator(&knapsack, -1, "Knapsack");
  cbc.addCutGenerator(&clique, -1, "Clique");
  cbc.addCutGenerator(&mir, -1, "MixedIntegerRounding2");
  cbc.addCutGenerator(&flow, -1, "FlowCover");
  cbc.addCutGenerator(&twomir, -1, "TwoMirCuts");
  CbcRounding rounding(cbc);
  cbc.addHeuristic(&rounding);
  CbcHeuristicDiveCoefficient dive(cbc);
  if (dive_seconds) dive.setMaxTime(std::max(0.01, *dive_seconds));
  cbc.addHeuristic(&dive);
}

bool finite_bound(double b) { return std::isfinite(b) && std::abs(b) < 1e30; }

class CbcSolverImpl : public MilpSolver {
 public:
  std::string name() const override { return "cbc"; }

  // With a time limit or a stop condition Cbc runs in a child process that
  // is ended if it outlives the limit or the stop (solve_isolated): Cbc
  // polls only between nodes and cut passes. Otherwise here.
  MilpResult solve(const MilpModel& model, const MilpOptions& o) override {
    if (!o.in_process && (o.time_limit || o.stop_requested)) return solve_isolated(model, o);
    return solve_here(model, o, nullptr);
  }

 private:
  static MilpResult solve_here(const MilpModel& model, const MilpOptions& o, Progress* progress) {
    const auto t0 = Clock::now();
    MilpResult res;
    std::vector<double> start = checked_start(model, o);
    res.start_valid = !start.empty();
    auto done = [&](MilpResult r) { return finish(model, o, start, std::move(r), t0); };

    // (Clp's initial solves, of the root and of some heuristics, would take
    // the caller's SIGINT: sigint_hold.hpp.)
    const detail::SigintHold hold;
    StopState stop;
    stop.stop_requested = o.stop_requested;
    stop.sigint = &hold;
    if (o.time_limit)
      stop.deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*o.time_limit));
    if ((o.time_limit && *o.time_limit <= 0) || stop.fired()) return done(stopped(stop, "before Cbc started"));

    try {
      // Clp's per-LP lines are too many even for --verbose: its own handler
      // stays silent, Cbc's goes to the sink.
      SinkHandler lp_handler(o.log);
      lp_handler.setLogLevel(0);
      SinkHandler handler(o.log);
      handler.setLogLevel(o.log ? 1 : 0);
      LpStopHandler lp_events(&stop);
      OsiSolverInterface* solver = nullptr;
      {
        std::unique_ptr<OsiClpSolverInterface> osi = load(model);
        osi->passInMessageHandler(&lp_handler);
        osi->getModelPtr()->passInEventHandler(&lp_events);
        if (stop.fired()) return done(stopped(stop, "while the model was loaded into Cbc"));
        // The root LP first, on its own: CbcModel::initialSolve re-solves an
        // LP that did not finish (a refactorization of 30 000 rows after
        // the deadline), and this one our handler can stop for good.
        // Dual simplex from the slack basis, no presolve: every step of it
        // polls our handler (Clp's default here, presolve and a primal
        // crash, ran 0.5 s on 120 000 rows before its first event).
        osi->setHintParam(OsiDoPresolveInInitial, false, OsiHintDo);
        osi->setHintParam(OsiDoDualInInitial, true, OsiHintDo);
        osi->initialSolve();
        if (stop.lp_aborted || stop.fired()) return done(stopped(stop, "in the LP relaxation at the root"));
        if (osi->isProvenOptimal()) stop.bound_before_abort = osi->getObjValue();
        solver = osi.release();
      }
      CbcModel cbc;
      cbc.assignSolver(solver, true);  // no copy of a large model
      cbc.passInMessageHandler(&handler);
      cbc.solver()->passInMessageHandler(&lp_handler);
      cbc.setLogLevel(o.log ? 1 : 0);
      cbc.setNumberThreads(0);
      cbc.setAllowableGap(o.absolute_gap);
      cbc.setAllowableFractionGap(o.relative_gap);
      cbc.setCutoffIncrement(o.absolute_gap);
      cbc.setUseElapsedTime(true);
      std::optional<double> left;
      if (o.time_limit) {
        // Our handlers hold the deadline itself; Cbc's own clock, read only
        // between cut passes and nodes, is a second line with a margin of
        // 15% of the time left, at most 1 s.
        left = *o.time_limit - std::chrono::duration<double>(Clock::now() - t0).count();
        cbc.setMaximumSeconds(std::max(0.01, *left - std::min(0.15 * *left, 1.0)));
      }
      if (o.node_limit) cbc.setMaximumNodes(static_cast<int>(std::clamp<long long>(*o.node_limit, 0, 2000000000)));
      int integers = 0;
      for (const Variable& v : model.variables()) integers += v.integer;
      add_cuts_and_heuristics(cbc, left ? std::optional<double>(0.5 * *left) : std::nullopt,
                              integers <= kMaxProbingIntegers);
      StopHandler events(&stop, progress);
      cbc.passInEventHandler(&events);
      if (!start.empty()) hand_over(cbc, model, start, res);
      if (progress) {
        progress->channel->send(
            kStart, detail::Packer().i64(res.start_accepted).num(res.cbc_start_objective).bytes());
        progress->sent_objective = cbc.getMinimizationObjValue();  // the start: the parent has it
      }

      const auto t_resolve = Clock::now();
      cbc.initialSolve();  // from the optimal basis: no iterations, one set-up of Clp
      const double resolve_seconds = std::chrono::duration<double>(Clock::now() - t_resolve).count();
      // After a stop Cbc still sets up several LPs (heuristics, its final
      // check of the incumbent), none of which can be cut short: with less
      // time left than a few of those its search is skipped.
      const bool too_late =
          stop.deadline && std::chrono::duration<double>(*stop.deadline - Clock::now()).count() < 6 * resolve_seconds;
      if (too_late && !stop.fired()) stop.timed_out = true;
      if (stop.lp_aborted || stop.fired()) {
        MilpResult r = stopped(stop, too_late ? "before Cbc's search (too little time left for it)"
                                              : "in the LP relaxation at the root");
        if (!stop.lp_aborted && finite_bound(stop.bound_before_abort))
          r.bound = stop.bound_before_abort + model.objective_offset();  // the root LP finished
        r.start_accepted = res.start_accepted;
        r.cbc_start_objective = res.cbc_start_objective;
        return done(r);
      }
      if (cbc.solver()->isProvenPrimalInfeasible()) {
        res.ok = true;
        res.status = start.empty() ? SolveStatus::Infeasible : SolveStatus::Error;
        res.bound = kInf;
        res.message = start.empty() ? "the MILP is infeasible (its LP relaxation is)"
                                    : "the LP relaxation is infeasible although a start was given";
        return done(res);
      }
      cbc.branchAndBound();
      read_outcome(cbc, model, o, stop, start, res);
    } catch (const CoinError& e) {
      res.ok = false;
      res.status = SolveStatus::Error;
      res.message = "Cbc failed: " + e.message() + " (in " + e.className() + "::" + e.methodName() + ")";
    }
    return done(res);
  }

  // Cbc in a child process. Past the time limit Cbc still sets up LPs
  // that no event can cut short (0.7 s on 100 000 rows was measured), so
  // the parent kills the child a little after the limit and answers from
  // what the child streamed: its last incumbent and its last bound taken
  // at a consistent state of the tree. On a stop request the child is told
  // first and given a moment to answer by itself. Without a time limit
  // only a stop ends it early.
  static MilpResult solve_isolated(const MilpModel& model, const MilpOptions& o) {
    const auto t0 = Clock::now();
    const double limit = o.time_limit ? std::max(0.0, *o.time_limit) : 0.0;
    const auto after = std::chrono::duration<double>(std::min(0.05 + 0.02 * limit, 0.2));
    const auto hard = o.time_limit ? t0 + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(limit) + after)
                                   : Clock::time_point::max();
    const auto grace = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(0.05));
    std::optional<MilpResult> final;
    std::vector<double> incumbent;
    double bound = -kInf;
    long long nodes = 0;
    MilpResult start_info;
    auto work = [&](detail::Channel& ch) {
      MilpOptions co = o;
      if (o.log) co.log = [&ch](const std::string& line) { ch.send(kLog, line); };
      co.stop_requested = [&ch, asked = o.stop_requested] { return ch.stop_asked() || (asked && asked()); };
      Progress pr;
      pr.channel = &ch;
      pr.columns = model.variable_count();
      pr.offset = model.objective_offset();
      ch.send(kFinal, detail::pack_result(solve_here(model, co, &pr)));
    };
    auto on_message = [&](const detail::Message& m) {
      detail::Unpacker u(m.bytes);
      switch (m.type) {
        case kLog:
          if (o.log) o.log(m.bytes);
          break;
        case kIncumbent:
          incumbent = u.nums();
          break;
        case kBound:
          bound = u.num();
          nodes = u.i64();
          break;
        case kStart:
          start_info.start_accepted = u.i64() != 0;
          start_info.cbc_start_objective = u.num();
          break;
        case kFinal:
          final = detail::unpack_result(m.bytes);
          break;
        default:
          break;
      }
    };
    // Past the limit the child stops by itself (or is killed): a stop
    // request then is the limit itself (a Termination's own clock), not an
    // interruption.
    const auto soft = o.time_limit
                          ? t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit))
                          : Clock::time_point::max();
    auto interrupt = [&] { return o.stop_requested && Clock::now() < soft && o.stop_requested(); };
    const detail::ChildRun run = detail::run_in_child(work, on_message, hard, interrupt, grace);
    if (!run.started) {
      if (o.log) o.log("spaplan: Cbc runs in this process (" + run.error + ")");
      return solve_here(model, o, nullptr);
    }
    // A stop the child saw through its copy of the caller's condition (its
    // clock, say) is asked here too, so that the caller's own state, which
    // may record why it stopped, says so as well.
    if (o.stop_requested) (void)o.stop_requested();
    if (final) return *final;
    const std::vector<double> start = checked_start(model, o);
    MilpResult r = start_info;
    r.nodes = nodes;
    if (run.killed) {
      r.ok = true;
      r.status = run.stop_seen ? SolveStatus::Interrupted : SolveStatus::TimeLimit;
      r.message = run.stop_seen ? "interrupted; Cbc did not stop at once and its process was ended"
                                : "the time limit was reached; Cbc had not returned and its process was ended";
      if (!incumbent.empty() && static_cast<int>(incumbent.size()) == model.variable_count() &&
          model.max_violation(incumbent) <= 1e-6) {
        r.solution = std::move(incumbent);
        r.objective = model.objective_value(r.solution);
      }
      r.bound = bound;
    } else {
      r.ok = false;
      r.status = SolveStatus::Error;
      r.message = "Cbc's process ended without a result" +
                  (run.signal ? " (signal " + std::to_string(run.signal) + ")" : std::string());
    }
    return finish(model, o, start, std::move(r), t0);
  }

  // The start if it satisfies the model (integers made exactly integral, so
  // that Cbc's own check cannot reject rounding noise); empty otherwise.
  static std::vector<double> checked_start(const MilpModel& model, const MilpOptions& o) {
    if (!model.initial_solution()) return {};
    std::vector<double> x = *model.initial_solution();
    if (model.max_violation(x) > 1e-6) {
      if (o.log) o.log("spaplan: the initial solution is ignored: " + model.describe_violation(x, 1e-6));
      return {};
    }
    for (int j = 0; j < model.variable_count(); ++j)
      if (model.variables()[j].integer) x[j] = std::round(x[j]);
    return x;
  }

  // The start becomes Cbc's incumbent (as Cbc's own driver does with a MIP
  // start): its solution, its objective, one solution counted; Cbc then
  // cuts off everything not better by the cutoff increment. What Cbc holds
  // afterwards is read back from Cbc, not assumed.
  static void hand_over(CbcModel& cbc, const MilpModel& model, const std::vector<double>& start, MilpResult& res) {
    const double u = model.objective_value(start) - model.objective_offset();
    cbc.setBestSolution(start.data(), model.variable_count(), u, false);
    cbc.setSolutionCount(1);
    const double held = cbc.getMinimizationObjValue();
    const bool same = cbc.bestSolution() != nullptr && std::abs(held - u) <= 1e-9 * std::max(1.0, std::abs(u));
    res.cbc_start_objective = finite_bound(held) ? held + model.objective_offset() : kInf;
    res.start_accepted = same;
  }

  // Stopped before Cbc's search could say anything: nothing is claimed.
  static MilpResult stopped(const StopState& stop, const std::string& where) {
    MilpResult r;
    r.ok = true;
    r.status = stop.interrupted ? SolveStatus::Interrupted : SolveStatus::TimeLimit;
    r.message = std::string(stop.interrupted ? "interrupted " : "the time limit was reached ") + where;
    return r;
  }

  static void read_outcome(CbcModel& cbc, const MilpModel& model, const MilpOptions& o, const StopState& stop,
                           const std::vector<double>& start, MilpResult& res) {
    const int n = model.variable_count();
    res.ok = true;
    res.nodes = cbc.getNodeCount();
    if (const double* best = cbc.bestSolution()) {
      std::vector<double> x(best, best + n);
      const double viol = model.max_violation(x);
      if (viol > 1e-6 && o.log) o.log("spaplan: Cbc's solution violates " + model.describe_violation(x, 1e-6));
      // After a stopped LP Cbc's last check of its incumbent may have run
      // into it: only a solution that satisfies the model is kept then.
      if (viol <= 1e-6 || !stop.lp_aborted) {
        res.solution = std::move(x);
        res.objective = model.objective_value(res.solution);
      }
    }
    const double offset = model.objective_offset();
    if (stop.lp_aborted) {
      // Cbc's status and bound may rest on a stopped LP read as infeasible.
      res.status = stop.interrupted ? SolveStatus::Interrupted : SolveStatus::TimeLimit;
      if (finite_bound(stop.bound_before_abort)) res.bound = stop.bound_before_abort + offset;
      res.message = "an LP was stopped midway; the bound is Cbc's from before that";
      return;
    }
    const double bound = cbc.getBestPossibleObjValue();
    if (cbc.isProvenOptimal() && !res.solution.empty()) {
      res.status = SolveStatus::Optimal;
      res.bound = res.objective;
      // Within the gap the bound Cbc reports may be below the objective.
      if (finite_bound(bound)) res.bound = std::min(res.objective, bound + offset);
    } else if (cbc.isProvenInfeasible() && start.empty() && res.solution.empty()) {
      res.status = SolveStatus::Infeasible;
      res.bound = kInf;
      res.message = "the MILP is infeasible";
    } else if (cbc.isProvenInfeasible()) {
      // Cbc dropped the start but searched below its cutoff (the start's
      // objective less the increment) and found nothing: the start is optimal.
      res.status = SolveStatus::Optimal;
      res.bound = model.objective_value(start);
    } else {
      if (finite_bound(bound)) res.bound = bound + offset;
      if (stop.interrupted) {
        res.status = SolveStatus::Interrupted;
      } else if (stop.timed_out || cbc.isSecondsLimitReached() || cbc.secondaryStatus() == 4) {
        res.status = SolveStatus::TimeLimit;
      } else if (cbc.isNodeLimitReached() || cbc.secondaryStatus() == 3) {
        res.status = SolveStatus::NodeLimit;
      } else if (!res.solution.empty()) {
        res.status = SolveStatus::Feasible;
      } else {
        res.status = SolveStatus::Error;
        res.message = "Cbc stopped without a solution (status " + std::to_string(cbc.status()) + ", secondary " +
                      std::to_string(cbc.secondaryStatus()) + ")";
      }
    }
  }

  // A valid start is the fallback answer whatever Cbc did with it; a bound
  // that meets the objective within the gap proves it.
  static MilpResult finish(const MilpModel& model, const MilpOptions& o, const std::vector<double>& start, MilpResult r,
                           Clock::time_point t0) {
    r.start_valid = !start.empty();
    if (!start.empty()) {
      const double start_obj = model.objective_value(start);
      const double tol = 1e-9 * std::max(1.0, std::abs(start_obj));
      r.start_improved = !r.solution.empty() && r.objective < start_obj - tol;
      if (r.solution.empty() || start_obj < r.objective - tol) {
        r.solution = start;
        r.objective = start_obj;
        if (r.status == SolveStatus::Error || r.status == SolveStatus::Infeasible) r.status = SolveStatus::Feasible;
      }
    }
    if (!r.solution.empty() && r.bound > r.objective) r.bound = r.objective;
    if (!r.solution.empty() && r.status != SolveStatus::Optimal &&
        r.bound >= r.objective - std::max(o.absolute_gap, o.relative_gap * std::abs(r.objective)))
      r.status = SolveStatus::Optimal;
    r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }
};

}  // namespace

std::unique_ptr<MilpSolver> make_cbc_solver() { return std::make_unique<CbcSolverImpl>(); }

}  // namespace spaplan::solvers
