// The column-generation loop: master LP, pricing per vehicle, the
// Lagrangian bound of every completed round; for minmax, then a bisection
// over caps T on the route costs (docs/algorithms.md, "Column-generation
// bound").
#include <algorithm>
#include <cmath>

#include "colgen.hpp"

namespace spaplan::colgen {

using namespace detail;

namespace {

// Labels per vehicle of the quick pricing pass.
constexpr long long kQuickLabels = 20000;
// The phase with heads: labels, as a multiple of the plain phase's.
constexpr long long kHeadsLabels = 4;

// Routes of a given assignment, as columns (steps the graphs do not hold
// are skipped: the column is then just another route).
void initial_columns(const schedule::Assignment& a, const std::vector<VehicleGraph>& g, MasterLp& lp) {
  for (std::size_t v = 0; v < a.sequences.size() && v < g.size(); ++v) {
    Column c;
    c.vehicle = static_cast<int>(v);
    for (const auto& s : a.sequences[v])
      for (int j = 0; j < g[v].n(); ++j)
        if (g[v].nodes[j].atom == s.atom && g[v].nodes[j].option == s.option) {
          c.nodes.push_back(j);
          break;
        }
    c.cost = route_cost(g[v], c.nodes);
    lp.add(std::move(c));
  }
}

// One round: the master, then every vehicle's pricing, at the master's
// duals or (stabilized) at a smoothed point, repeated nearer the LP's duals
// on a mispricing.
struct Round {
  bool done = false;  // the master was solved and a pricing at the LP's duals or an improving one completed
  double L = -kInf;   // the best Lagrangian bound of the round's pricings, margin taken off
  std::vector<double> bounds;  // every completed pricing's (valid even when the round was cut short later)
  int mispricings = 0;
  double lp = 0;
  bool exact = true;
  std::vector<Column> fresh;
  std::vector<double> lambda;  // the master's solution, by column
  std::string status, message;
};

// Wentges smoothing (docs/algorithms.md, "Dual stabilization"): the
// stability centre is the multiplier with the best Lagrangian bound of this
// master so far (one per phase and cap: the bound is the problem's there).
struct Stab {
  std::vector<double> centre;  // MasterSolve::row_pi; empty: none yet
  double centre_L = -kInf;
  double alpha = -1;  // automatic smoothing: the current alpha (< 0: the option's)
};

struct Context {
  const std::vector<VehicleGraph>& g;
  const NgSets& ng;
  const RouteBoundOptions& o;
  const schedule::Termination& stop;
  MasterLp& lp;
  RouteBoundResult& r;
  long long label_cap;  // labels over the whole run past which no round starts
  FixingBasis basis = {};  // run(): the best round so far (graphs and ng set by keep_basis)
};

// Past the options' soft deadline a run goes on only while its bound is
// within soft_gap of the known cost: there a proof may be near.
bool soft_stop(const Context& c, double bound) {
  if (!c.o.soft || !c.o.soft->should_stop(-1)) return false;
  const std::optional<double>& U = c.o.upper_bound;
  return !(U && std::isfinite(bound) && *U - bound <= c.o.soft_gap * std::max(1.0, std::abs(*U)));
}

// Every vehicle's pricing at `at`'s duals, and their Lagrangian bound.
struct Priced {
  bool stopped = false;  // the termination fired: no bound
  double L = -kInf;
  bool exact = true;
  std::vector<Column> fresh;
  std::vector<Column> best;  // per vehicle its best column found (vehicle -1: none below the threshold)
  std::vector<double> mins;  // per vehicle: the pricing's bound on its least reduced cost (summed into L)
};

Priced price_all(Context& c, const MasterSolve& at, std::optional<double> cap) {
  Priced out;
  // A quick pricing first (a small label budget: its bound is the walk
  // relaxation's where it is cut short); the full one only for the
  // vehicles cut short, and only when the quick one found no column at all.
  const int V = static_cast<int>(c.g.size());
  RouteBoundOptions quick = c.o;
  quick.max_labels = std::min(c.o.max_labels, kQuickLabels);
  std::vector<PricingOutcome> pos(V);
  bool any = false;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1 && any) break;
    for (int v = 0; v < V; ++v) {
      if (pass == 1 && pos[v].exact) continue;
      pos[v] = price(c.g[v], v, c.ng, at.duals, pass == 0 ? quick : c.o, c.stop, cap);
      c.r.labels += pos[v].labels;
      if (pos[v].stopped) {
        // A pricing cut short proves nothing.
        out.stopped = true;
        return out;
      }
      any = any || !pos[v].columns.empty();
    }
  }
  // L(pi) = fixed_part(pi) + the sum of the minima computed at this very pi.
  double L = at.fixed_part, mag = at.magnitude;
  out.best.resize(V);
  for (auto& po : pos) {
    if (!po.columns.empty()) out.best[&po - pos.data()] = po.columns.front();
    out.exact = out.exact && po.exact;
    out.mins.push_back(po.min_reduced);
    L += po.min_reduced;
    mag += std::abs(po.min_reduced);
    for (auto& col : po.columns) out.fresh.push_back(std::move(col));
  }
  // Floating point: the terms were summed in doubles.
  out.L = std::isfinite(L) ? L - (1e-10 * std::max(1.0, std::abs(L)) + 1e-12 * mag) : L;
  return out;
}

// alpha * centre + (1 - alpha) * lp, entry by entry.
std::vector<double> mix(const std::vector<double>& centre, const std::vector<double>& lp, double alpha) {
  std::vector<double> out(lp.size());
  for (std::size_t i = 0; i < lp.size(); ++i) out[i] = alpha * centre[i] + (1 - alpha) * lp[i];
  return out;
}

// Automatic alpha (Pessoa et al. 2018): a subgradient at the smoothed
// point that points towards the LP's duals (from the centre) says the step
// was too short: less smoothing; else more.
void steer(const Context& c, Stab& s, const MasterSolve& ms, const MasterSolve& at, const Priced& pr,
           const std::vector<int>& arg, std::optional<double> cap) {
  std::vector<const Column*> route(pr.best.size(), nullptr);
  for (std::size_t v = 0; v < route.size(); ++v)
    if (pr.best[v].vehicle >= 0)
      route[v] = &pr.best[v];
    else if (v < arg.size() && arg[v] >= 0)
      route[v] = &c.lp.column(static_cast<std::size_t>(arg[v]));
  const std::vector<double> g = c.lp.subgradient(at, cap, route);
  double dot = 0;
  for (std::size_t i = 0; i < g.size() && i < s.centre.size(); ++i) dot += g[i] * (ms.row_pi[i] - s.centre[i]);
  s.alpha = dot > 0 ? std::max(0.0, s.alpha - 0.1) : std::min(0.99, s.alpha + 0.1 * (1 - s.alpha));
}

Round round(Context& c, std::optional<double> cap, Stab& s) {
  Round out;
  auto halted = [&] {
    if (c.stop.should_stop(-1)) {
      out.status = schedule::to_string(c.stop.reason());
      return true;
    }
    if (c.r.labels >= c.label_cap) {
      out.status = "label_budget";
      out.message = "the pricing used its label budget";
      return true;
    }
    return false;
  };
  if (halted()) return out;
  const MasterSolve ms = c.lp.solve(c.stop, cap);
  if (!ms.ok) {
    out.status = c.stop.should_stop(-1) ? schedule::to_string(c.stop.reason()) : "lp_failed";
    out.message = ms.message;
    return out;
  }
  out.lp = ms.objective;
  out.lambda = ms.lambda;
  const double smooth = std::clamp(cap ? c.o.cap_smoothing : c.o.smoothing, 0.0, 0.99);
  // Cuts added since: the centre is of another master.
  if (smooth <= 0 || s.centre.size() != ms.row_pi.size()) s = Stab{};
  // As the pricing's: the LP's dual feasibility tolerance.
  const double eps = 1e-7 + 1e-10 * std::abs(ms.objective);
  if (s.alpha < 0) s.alpha = smooth;
  const double a1 = c.o.smoothing_auto ? s.alpha : smooth;
  double a = s.centre.empty() ? 0.0 : a1;
  for (int k = 1;; ++k) {
    if (k > 1 && halted()) return out;
    // At a smoothed point the convexity entries are the least reduced cost
    // of v's columns in the master there: the pricing then keeps routes
    // better than the master's (and its bound is as tight as at the LP's
    // duals, where sigma is that least value too).
    MasterSolve at = a > 0 ? c.lp.evaluate(mix(s.centre, ms.row_pi, a), cap, ms.objective) : ms;
    if (!at.ok) at = ms, a = 0;
    std::vector<int> arg;
    if (a > 0) at.duals.sigma = c.lp.master_minima(at.duals, cap, &arg);
    Priced pr = price_all(c, at, cap);
    if (pr.stopped) {
      out.status = schedule::to_string(c.stop.reason());
      return out;
    }
    if (c.o.smoothing_auto && a > 0 && k == 1) steer(c, s, ms, at, pr, arg, cap);
    out.bounds.push_back(pr.L);
    out.L = std::max(out.L, pr.L);
    // Reduced-cost fixing's basis: the best pricing of the uncapped master
    // (a cap's phase-1 bound is about another problem), with its own
    // multipliers and minima.
    if (!cap && pr.L > c.basis.L) {
      c.basis.L = pr.L;
      c.basis.duals = at.duals;
      c.basis.mins = pr.mins;
    }
    if (smooth > 0 && (s.centre.empty() || pr.L > s.centre_L)) {
      s.centre = at.row_pi;
      s.centre_L = pr.L;
    }
    // Only columns that improve the LP (negative reduced cost at its duals).
    if (a > 0)
      std::erase_if(pr.fresh, [&](const Column& col) {
        return !(c.lp.reduced(col, ms.duals) < ms.duals.sigma[col.vehicle] - eps);
      });
    if (!pr.fresh.empty() || a <= 0) {
      // Automatic: after mispricings the next round starts from the alpha
      // that found a column (else one run of them costs up to 1 / (1 - alpha)
      // pricings, every round).
      if (c.o.smoothing_auto && k > 1) s.alpha = a;
      out.fresh = std::move(pr.fresh);
      out.exact = pr.exact;
      out.done = true;
      return out;
    }
    // A mispricing: nearer the LP's duals (Pessoa et al. 2018: the k-th
    // pricing of the round at alpha_k = max(0, 1 - k (1 - alpha)); 0, plain
    // pricing, after finitely many).
    ++out.mispricings;
    a = std::max(0.0, 1 - (k + 1.0) * (1 - a1));
    if (a < 1e-9) a = 0;
  }
}

// Adds the round's columns; false (with the status set) when the run ends.
bool advance(Context& c, Round& rd) {
  if (rd.fresh.empty()) {
    rd.status = rd.exact ? "converged" : "pricing_truncated";
    if (!rd.exact) rd.message = "pricing passed its label budget and found no column; the bound is a walk relaxation's";
    return false;
  }
  const long long before = c.lp.columns();
  for (auto& col : rd.fresh) c.lp.add(std::move(col));
  if (c.lp.columns() == before) {
    rd.status = "stalled";
    rd.message = "pricing returned only columns already in the master";
    return false;
  }
  return true;
}

// An integral cover in a cap's master: one route per vehicle covering
// every atom row once, so a plan's assignment (its legality and cost are
// the timing's to judge).
std::optional<schedule::Assignment> integral_cover(const Context& c, const Round& rd, double& worst) {
  if (!(rd.lp <= 1e-9)) return std::nullopt;  // artificials in use
  schedule::Assignment a;
  a.sequences.resize(c.g.size());
  worst = -kInf;
  int chosen = 0;
  for (std::size_t j = 0; j < rd.lambda.size(); ++j) {
    const double x = rd.lambda[j];
    if (x <= 1e-9) continue;
    if (x < 1 - 1e-9) return std::nullopt;
    const Column& col = c.lp.column(j);
    for (int node : col.nodes)
      a.sequences[col.vehicle].push_back({c.g[col.vehicle].nodes[node].atom, c.g[col.vehicle].nodes[node].option});
    worst = std::max(worst, col.cost);
    ++chosen;
  }
  if (chosen != static_cast<int>(c.g.size())) return std::nullopt;
  return a;
}

enum class Cap { Proven, Covered, Stopped };

// Decides one cap T: Proven when a round's Lagrangian bound of the phase-1
// master is > 0 (no plan has every route within T), Covered when its LP
// reaches 0 after convergence and the cuts (some fractional cover exists);
// an integral cover found on the way is kept in c.r.plan.
Cap decide(Context& c, double T, bool cuts, std::string& note, Stab& s) {
  // The centre of the cap before: a valid multiplier here too (the same
  // rows; only the routes priced differ), its bound this cap's to find.
  s.centre_L = -kInf;
  for (int it = 0; it < c.o.max_iterations; ++it) {
    Round rd = round(c, T, s);
    c.r.cap_rounds += static_cast<long long>(rd.bounds.size());
    c.r.mispricings += rd.mispricings;
    // (Any completed pricing's bound proves, even in a round cut short.)
    if (rd.L > 0) return Cap::Proven;
    if (!rd.done) {
      note = rd.status;
      return Cap::Stopped;
    }
    if (advance(c, rd)) continue;
    if (rd.status != "converged" && rd.status != "stalled") {
      note = rd.status;
      return Cap::Stopped;
    }
    double worst = kInf;
    if (auto a = integral_cover(c, rd, worst); a && (!c.r.plan || worst < c.r.plan_cost)) {
      c.r.plan = std::move(a);
      c.r.plan_cost = worst;
    }
    // A fractional cover: subset-row cuts it violates, if any, and the
    // same cap again; else T is too high to prove here.
    if (cuts && rd.status == "converged" && c.lp.cuts() < c.o.max_cuts &&
        c.lp.separate(rd.lambda, std::min(c.o.cuts_per_round, c.o.max_cuts - c.lp.cuts())) > 0) {
      c.r.cuts = c.lp.cuts();
      continue;
    }
    return Cap::Covered;
  }
  note = "iteration_limit";
  return Cap::Stopped;
}

// Minmax: the largest cap T in (lo, hi) at which no cover by routes of
// cost <= T exists is a bound (every plan's routes cost at most its
// completions). Bisection over [lo, hi], `steps` caps: an integral cover
// at a cap lowers hi to its costliest route (`known`, a plan's cost);
// `covered` is the least cap with a cover.
struct Bisection {
  double lo, hi, known;
  double covered = kInf;
  double proven = -kInf;
  Stab stab;  // carried from cap to cap (reset when cuts change the rows)
};

// The bound is usually near lo (the Z-LP's), and a cap far above it costs
// many rounds to cover: the caps gallop up from lo (steps of 1/64 of the
// interval, doubling while proven) until the first cover, then halve.
bool bisect_steps(Context& c, Bisection& b, int steps, bool cuts, std::string& note) {
  double stride = (b.hi - b.lo) / 64;
  for (int s = 0; s < steps && b.hi - b.lo > 1e-4 * std::max(1.0, b.hi); ++s) {
    if (soft_stop(c, b.lo)) {
      note = "time_limit";
      return false;
    }
    const double T = stride > 0 ? std::min(b.lo + stride, 0.5 * (b.lo + b.hi)) : 0.5 * (b.lo + b.hi);
    const Cap d = decide(c, T, cuts, note, b.stab);
    if (d == Cap::Stopped) return false;
    if (d == Cap::Proven) {
      b.proven = b.lo = T;
      stride *= 2;
      continue;
    }
    stride = 0;
    b.hi = T;
    b.covered = std::min(b.covered, T);
    if (c.r.plan && c.r.plan_cost < b.known) {
      b.known = c.r.plan_cost;
      b.hi = std::min(b.hi, b.known);
    }
  }
  return true;
}

// First without cuts (fast pricing); then the cap just under the cheapest
// known plan cost U (hi's start or an integral cover's; meeting U within
// exact's 1e-9 tolerance), when no cover was found below it: proven, no
// plan costs less than U to within it. Then, with subset-row cuts, the
// bisection again below the least cover, and the cap under U once more
// when an integral cover lowered U.
double bisect(Context& c, double lo, double hi, int steps, std::string& note) {
  Bisection b{lo, hi, hi, kInf, -kInf, {}};
  if (!bisect_steps(c, b, steps, false, note)) return b.proven;
  double tried = kInf;  // the last cap tried under U
  auto under_known = [&](bool cuts) {
    const double T = b.known - 0.5e-9 * std::max(1.0, std::abs(b.known));
    // (A cover at a lower cap would cover at T too: more routes fit.)
    if (!(b.covered > T && T > b.lo && std::isfinite(T) && T < tried)) return Cap::Stopped;
    if (soft_stop(c, b.lo)) {
      c.r.cap_final = "stopped";
      note = "time_limit";
      return Cap::Stopped;
    }
    tried = T;
    const Cap d = decide(c, T, cuts, note, b.stab);
    c.r.cap_final = d == Cap::Proven ? "proven" : d == Cap::Covered ? "covered" : "stopped";
    if (d == Cap::Proven) b.proven = T;
    if (d == Cap::Covered) b.hi = b.covered = T;
    return d;
  };
  const bool cuts = c.o.max_cuts > 0;
  if (under_known(cuts) == Cap::Proven || !cuts || c.r.cap_final == "stopped") return b.proven;
  // The plain LP's covers say nothing about the cut one's: from U again
  // (or from the cap under it, covered with the cuts).
  if (c.r.cap_final != "covered") {
    b.hi = b.known;
    b.covered = kInf;
  }
  if (!bisect_steps(c, b, steps, true, note)) return b.proven;
  under_known(true);
  return b.proven;
}

// The phase's best round, with the graphs it was priced on, for
// reduced-cost fixing (fixing.cpp): the better of the phases' is kept.
void keep_basis(Context& c, RouteBoundResult& r) {
  if (!c.o.fixing_basis || !std::isfinite(c.basis.L) || (r.basis && !(c.basis.L > r.basis->L))) return;
  auto b = std::make_shared<FixingBasis>(c.basis);
  b->g = c.g;
  b->ng = c.ng;
  b->options = c.o;
  r.basis = std::move(b);
}

// Rounds until convergence or a limit; raises `best`.
void run(Context& c, double& best) {
  RouteBoundResult& r = c.r;
  r.status = "iteration_limit";
  r.converged = false;
  Stab s;  // this phase's master: its own centre
  for (int it = 0; it < c.o.max_iterations; ++it) {
    if (soft_stop(c, best)) {
      r.status = "time_limit";
      r.message = "stopped at the soft deadline, the bound not within soft_gap of the known cost";
      break;
    }
    Round rd = round(c, std::nullopt, s);
    r.lp_value = rd.lp;
    // Every completed pricing's bound counts, even in a round cut short.
    for (double b : rd.bounds) {
      ++r.iterations;
      r.iteration_bounds.push_back(b);
      best = std::max(best, b);
    }
    r.mispricings += rd.mispricings;
    if (!rd.done) {
      r.status = rd.status;
      r.message = rd.message;
      break;
    }
    ++r.master_rounds;
    if (!advance(c, rd)) {
      r.status = rd.status;
      r.message = rd.message;
      r.converged = rd.status == "converged";
      break;
    }
  }
}

}  // namespace

RouteBoundResult route_bound(const schedule::Problem& p, const RouteBoundOptions& o,
                             const schedule::Termination& stop) {
  RouteBoundResult r;
  r.status = "not_run";
  if (p.mission == nullptr) {
    r.message = "the problem has no mission";
    return r;
  }
  if (!o.starts.empty() && static_cast<int>(o.starts.size()) != p.m().vehicle_count()) {
    r.status = "error";
    r.message = "one start state per vehicle is needed";
    return r;
  }
  std::vector<VehicleGraph> g;
  if (!build_graphs(p, o, stop, g)) {
    const bool stopped = stop.should_stop(-1);
    r.status = stopped ? schedule::to_string(stop.reason()) : "too_large";
    r.message = stopped ? "stopped while the leg tables were built"
                        : "the leg tables would pass 16M entries; no bound is attempted";
    return r;
  }
  const NgSets ng = ng_sets(p, g, o.ng_size);
  MasterLp lp(p, g, o.upper_bound);
  const int V = static_cast<int>(g.size());
  for (int v = 0; v < V; ++v) {
    lp.add({v, {}, g[v].empty_cost});
    for (int j = 0; j < g[v].n(); ++j) lp.add({v, {j}, route_cost(g[v], {j})});
  }
  if (o.initial) initial_columns(*o.initial, g, lp);
  Context c{g, ng, o, stop, lp, r, o.max_total_labels};

  // First the plain relaxation (fast labelling: no waits), then, when
  // heads or tails change any route's cost, the same master recosted with
  // them; every round's Lagrangian bound is valid for the problem, so the
  // best over both phases is reported. The second phase's labelling is
  // slower (weaker dominance): it gets kHeadsLabels times the first
  // phase's labels (and under a time limit half the time left); when it
  // does not converge within them the graphs go back to the plain costs
  // for the cap bisection.
  double best = -kInf;
  run(c, best);
  keep_basis(c, r);
  const bool more = r.converged || r.status == "stalled" || r.status == "iteration_limit";
  if (o.heads && more && set_heads(p, p.cost == mission::CostKind::Minmax, g)) {
    const std::string plain_status = r.status, plain_message = r.message;
    const bool plain_converged = r.converged;
    lp.recost();
    r.heads = true;
    r.plain_bound = best;
    // Under a time limit, also at most half of the time left (the rest is
    // the bisection's); without one only the label budget (deterministic).
    const std::optional<double> left = stop.time_left();
    const schedule::Termination share =
        left ? stop | schedule::Termination::time_limit(stop.elapsed() + 0.5 * *left) : stop;
    Context ch{g, ng, o, share, lp, r,
               std::min(o.max_total_labels, r.labels + kHeadsLabels * std::max(r.labels, 100000LL))};
    run(ch, best);
    r.heads_status = r.status;
    keep_basis(ch, r);  // with the graphs its duals were priced on
    if (!(r.converged || r.status == "stalled")) {
      clear_heads(g);
      lp.recost();
      r.status = plain_status;
      r.message = plain_message;
      r.converged = plain_converged;
    }
  }
  if (p.cost == mission::CostKind::Minmax && o.upper_bound && o.cap_steps > 0 && std::isfinite(best) &&
      (r.converged || r.status == "stalled")) {
    double zlo = -kInf;
    for (const auto& vg : g) zlo = std::max(zlo, vg.empty_cost);
    std::string note;
    const double T = bisect(c, std::max(best, zlo), *o.upper_bound, o.cap_steps, note);
    if (T > best) {
      best = T;
      r.cap_bound = T;
    }
    r.cap_status = note.empty() ? "done" : note;
  }
  r.columns = lp.columns();
  if (std::isfinite(best)) {
    r.valid = true;
    r.bound = best;
  }
  return r;
}

void write_stats(const RouteBoundResult& r, double seconds, nlohmann::json& stats) {
  stats["cg_bound"] = r.valid ? nlohmann::json(r.bound) : nlohmann::json(nullptr);
  stats["cg_status"] = r.status;
  stats["cg_iterations"] = r.iterations;
  stats["cg_master_rounds"] = r.master_rounds;
  stats["cg_mispricings"] = r.mispricings;
  stats["cg_labels"] = r.labels;
  stats["cg_columns"] = r.columns;
  stats["cg_cap_rounds"] = r.cap_rounds;
  stats["cg_cuts"] = r.cuts;
  stats["cg_cap_status"] = r.cap_status.empty() ? "none" : r.cap_status;
  stats["cg_cap_final"] = r.cap_final.empty() ? "none" : r.cap_final;
  stats["cg_cap_bound"] = r.cap_bound ? nlohmann::json(*r.cap_bound) : nlohmann::json(nullptr);
  stats["cg_heads"] = r.heads ? r.heads_status : "none";
  stats["cg_plain_bound"] = r.heads ? nlohmann::json(r.plain_bound) : nlohmann::json(nullptr);
  stats["cg_seconds"] = seconds;
}

std::vector<schedule::StatSpec> stat_specs() {
  using schedule::StatKind;
  return {{"cg_bound", StatKind::Number, "the column-generation bound (null: no round completed)"},
          {"cg_status", StatKind::Text, "how column generation ended: converged, time_limit, iteration_limit, ..."},
          {"cg_iterations", StatKind::Count, "completed column-generation pricings (each a Lagrangian bound)"},
          {"cg_master_rounds", StatKind::Count,
           "completed rounds before the bisection: a master LP, then pricing until a column improves it or none exists"},
          {"cg_mispricings", StatKind::Count,
           "stabilized pricings that found no column improving the LP (then priced again nearer its duals)"},
          {"cg_labels", StatKind::Count, "labels created by the pricing, over all rounds"},
          {"cg_columns", StatKind::Count, "route columns in the master at the end"},
          {"cg_cap_rounds", StatKind::Count, "minmax: rounds of the bisection over caps on route costs"},
          {"cg_cuts", StatKind::Count, "minmax: subset-row cuts added in the bisection over caps"},
          {"cg_cap_status", StatKind::Text,
           "minmax: how the bisection over caps ended (done, time_limit, ...; none: not run)"},
          {"cg_cap_final", StatKind::Text,
           "minmax: the cap just under the cheapest known cost: proven (no cheaper plan), covered, stopped, "
           "none (not tried)"},
          {"cg_cap_bound", StatKind::Number, "minmax: the largest cap proven infeasible, when it raised the bound"},
          {"cg_heads", StatKind::Text,
           "the phase with heads and tails: none (they change no route), or how it ended (converged, label_budget, ...)"},
          {"cg_plain_bound", StatKind::Number, "the bound of the plain phase, when a phase with heads followed"},
          {"cg_seconds", StatKind::Seconds, "time in column generation"}};
}

}  // namespace spaplan::colgen
