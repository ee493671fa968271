// bench/'s tables: the CSV (written and read back, for shards) and the
// markdown summary.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "spaplan/bench/runner.hpp"
#include "text.hpp"

namespace spaplan::bench {

using detail::split_on;
using detail::to_number;
using detail::trim;

// ---------------------------------------------------------------- CSV

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> cols{"instance", "family",      "vehicles", "tasks",  "seed",
                                             "objectives", "method",    "status",   "cost",   "lower_bound",
                                             "gap",        "seconds",   "nodes",    "message"};
  return cols;
}

std::string csv_header() { return fmt::format("{}\n", fmt::join(csv_columns(), ",")); }

namespace {

std::string quote(const std::string& s) {
  std::string flat = s;
  std::replace(flat.begin(), flat.end(), '\n', ' ');  // one row per line
  std::replace(flat.begin(), flat.end(), '\r', ' ');
  if (flat.find_first_of(",\"") == std::string::npos) return flat;
  std::string out = "\"";
  for (char c : flat) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Splits one CSV line (RFC 4180 quotes; no embedded newlines).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

namespace detail {

// exact: shortest round-trip digits (the pipe from a solve process);
// otherwise fixed digits (the published CSV).
std::string format_row(const Row& r, bool exact) {
  auto num = [exact](const std::optional<double>& v, int digits) {
    if (!v) return std::string();
    return exact ? fmt::format("{}", *v) : fmt::format("{:.{}f}", *v, digits);
  };
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", quote(r.instance), quote(r.family), r.vehicles,
                     r.tasks, r.seed, r.objectives, quote(r.method), quote(r.status), num(r.cost, 3),
                     num(r.lower_bound, 3), num(r.gap, 6), num(r.seconds, 4),
                     r.nodes ? std::to_string(*r.nodes) : std::string(), quote(r.message));
}

}  // namespace detail

std::string csv_row(const Row& r) { return detail::format_row(r, false); }

std::string write_csv(const std::vector<Row>& rows, bool header) {
  std::string out = header ? csv_header() : std::string();
  for (const auto& r : rows) out += csv_row(r);
  return out;
}

std::vector<Row> read_csv(const std::string& text, const std::string& source) {
  std::vector<Row> rows;
  const std::string header = csv_header().substr(0, csv_header().size() - 1);
  std::size_t line_no = 0;
  for (auto sv : split_on(text, '\n')) {
    ++line_no;
    std::string line(sv);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line == header) continue;  // concatenated shards repeat the header
    auto f = csv_fields(line);
    auto bad = [&](const std::string& why) {
      return std::invalid_argument(fmt::format("{}:{}: {}", source, line_no, why));
    };
    if (f.size() != csv_columns().size())
      throw bad(fmt::format("expected {} columns, found {}", csv_columns().size(), f.size()));
    auto num = [&](const std::string& s, const char* col) -> std::optional<double> {
      if (s.empty()) return std::nullopt;
      try {
        std::size_t used = 0;
        double v = std::stod(s, &used);
        if (used != s.size()) throw std::invalid_argument(s);
        return v;
      } catch (const std::exception&) {
        throw bad(fmt::format("column {}: \"{}\" is not a number", col, s));
      }
    };
    auto integer = [&](const std::string& s, const char* col) -> long long {
      auto v = to_number<long long>(s);
      if (!v) throw bad(fmt::format("column {}: \"{}\" is not an integer", col, s));
      return *v;
    };
    Row r;
    r.instance = f[0];
    r.family = f[1];
    r.vehicles = static_cast<int>(integer(f[2], "vehicles"));
    r.tasks = static_cast<int>(integer(f[3], "tasks"));
    auto seed = to_number<std::uint64_t>(f[4]);
    if (!seed) throw bad(fmt::format("column seed: \"{}\" is not an integer", f[4]));
    r.seed = *seed;
    r.objectives = static_cast<int>(integer(f[5], "objectives"));
    r.method = f[6];
    r.status = f[7];
    r.cost = num(f[8], "cost");
    r.lower_bound = num(f[9], "lower_bound");
    r.gap = num(f[10], "gap");
    r.seconds = num(f[11], "seconds").value_or(0);
    if (!f[12].empty()) r.nodes = integer(f[12], "nodes");
    r.message = f[13];
    rows.push_back(std::move(r));
  }
  return rows;
}

// ---------------------------------------------------------------- markdown

namespace {

std::string seconds_text(double s) {
  if (s < 0.001) return "<0.001 s";
  if (s < 10) return fmt::format("{:.3f} s", s);
  return fmt::format("{:.1f} s", s);
}

std::string percent(double gap) { return fmt::format("{:.2f}%", 100 * gap); }

std::string md_cell(std::string s) {
  // A '|' inside a cell would split it.
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// The rows of a run grouped for the tables: instances in order of first
// appearance, each with its rows by method.
struct Grouped {
  std::vector<std::string> methods;
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, const Row*>> by;

  const Row* any_row(const std::string& inst) const { return by.at(inst).begin()->second; }
  const Row* find(const std::string& inst, const std::string& m) const {
    const auto& ms = by.at(inst);
    auto it = ms.find(m);
    return it == ms.end() ? nullptr : it->second;
  }
  double best_lb(const std::string& inst) const {
    std::vector<Row> rs;
    for (const auto& [m, r] : by.at(inst)) rs.push_back(*r);
    return best_bound(rs);
  }
};

// The header of a table with a column per method: `head` names the first
// columns, `align` their separators, `cell` each method's separator.
void method_header(std::string& out, const Grouped& g, const std::string& head, const std::string& align,
                   const std::string& cell) {
  out += head;
  for (const auto& m : g.methods) out += md_cell(m) + " | ";
  out += "\n" + align;
  for (std::size_t i = 0; i < g.methods.size(); ++i) out += cell;
  out += "\n";
}

// A table's line for an instance after its first cells: each method's
// cell, blank where the method did not run on it.
template <class Cell>
void method_cells(std::string& out, const Grouped& g, const std::string& inst, Cell cell) {
  for (const auto& m : g.methods) {
    const Row* r = g.find(inst, m);
    out += r ? cell(*r) + " | " : std::string(" | ");
  }
  out += "\n";
}

void summary_table(std::string& out, const std::vector<Row>& rows, const Grouped& g) {
  out += "Per method. gap: (cost - best bound) / cost, the best bound being the largest lower bound any method "
         "proved on the instance; errors include crashes and plans that failed verification.\n\n";
  out += "| method | runs | plans | proven optimal | errors | mean gap | max gap | mean time | max time |\n";
  out += "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& m : g.methods) {
    int runs = 0, plans = 0, optimal = 0, errors = 0;
    double gsum = 0, gmax = 0, tsum = 0, tmax = 0;
    for (const auto& r : rows) {
      if (r.method != m) continue;
      ++runs;
      tsum += r.seconds;
      tmax = std::max(tmax, r.seconds);
      if (r.status == "error") ++errors;
      if (r.status == "optimal") ++optimal;
      if (r.cost) ++plans;
      if (r.gap) {
        gsum += *r.gap;
        gmax = std::max(gmax, *r.gap);
      }
    }
    if (!runs) continue;
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md_cell(m), runs, plans, optimal, errors,
                       plans ? percent(gsum / plans) : "—", plans ? percent(gmax) : "—", seconds_text(tsum / runs),
                       seconds_text(tmax));
  }
}

// One size's cell for a method: proven optimal / runs, mean gap, errors,
// mean time (max time); blank when the method ran on none of `insts`.
std::string size_cell(const Grouped& g, const std::vector<std::string>& insts, const std::string& m) {
  int opt_count = 0, plans = 0, errors = 0, ran = 0;
  double gsum = 0, tsum = 0, tmax = 0;
  for (const auto& inst : insts) {
    const Row* rp = g.find(inst, m);
    if (!rp) continue;
    const Row& r = *rp;
    ++ran;
    tsum += r.seconds;
    tmax = std::max(tmax, r.seconds);
    if (r.status == "optimal") ++opt_count;
    if (r.status == "error") ++errors;
    if (r.gap) {
      ++plans;
      gsum += *r.gap;
    }
  }
  if (!ran) return "";
  std::string cell = fmt::format("{}/{} opt", opt_count, ran);
  if (plans) cell += fmt::format(", gap {}", percent(gsum / plans));
  if (errors) cell += fmt::format(", {} err", errors);
  cell += fmt::format(", {} (max {})", seconds_text(tsum / ran), seconds_text(tmax));
  return cell;
}

// Per size: how many instances each method proves optimal, its mean gap
// and its longest run.
void size_table(std::string& out, const Grouped& g) {
  out += "\nPer size. Each cell: proven optimal / runs, mean gap, mean time (max time).\n\n";
  method_header(out, g, "| family | V | T | instances | objectives | ", "|---|---:|---:|---:|---:|", "---|");
  std::vector<std::tuple<std::string, int, int>> sizes;
  for (const auto& inst : g.order) {
    const Row* r = g.any_row(inst);
    auto key = std::make_tuple(r->family, r->vehicles, r->tasks);
    if (std::find(sizes.begin(), sizes.end(), key) == sizes.end()) sizes.push_back(key);
  }
  for (const auto& [fam, v, t] : sizes) {
    std::vector<std::string> insts;
    long long objs = 0;
    for (const auto& inst : g.order) {
      const Row* r = g.any_row(inst);
      if (r->family == fam && r->vehicles == v && r->tasks == t) {
        insts.push_back(inst);
        objs += r->objectives;
      }
    }
    const auto n = static_cast<long long>(insts.size());
    out += fmt::format("| {} | {} | {} | {} | {:.1f} | ", md_cell(fam.empty() ? "—" : fam), v, t, n,
                       static_cast<double>(objs) / static_cast<double>(n));
    for (const auto& m : g.methods) {
      const std::string cell = size_cell(g, insts, m);
      out += cell.empty() ? std::string(" | ") : cell + " | ";
    }
    out += "\n";
  }
}

// Per instance: cost and gap; then time, nodes and status.
void instance_tables(std::string& out, const Grouped& g) {
  out += "\nPer instance: cost (gap to the best bound); * marks a proven optimum.\n\n";
  method_header(out, g, "| instance | objectives | best bound | ", "|---|---:|---:|", "---:|");
  for (const auto& inst : g.order) {
    out += fmt::format("| {} | {} | {:.1f} | ", md_cell(inst), g.any_row(inst)->objectives, g.best_lb(inst));
    method_cells(out, g, inst, [](const Row& r) {
      if (r.cost)
        return fmt::format("{:.1f} ({}){}", *r.cost, percent(r.gap.value_or(0)), r.status == "optimal" ? " *" : "");
      return md_cell(r.status);
    });
  }

  out += "\nPer instance: time, nodes (enumerate: candidate schedules), status.\n\n";
  method_header(out, g, "| instance | ", "|---|", "---|");
  for (const auto& inst : g.order) {
    out += "| " + md_cell(inst) + " | ";
    method_cells(out, g, inst, [](const Row& r) {
      std::string cell = seconds_text(r.seconds);
      if (r.nodes) cell += fmt::format(", {} nodes", *r.nodes);
      cell += ", " + r.status;
      return md_cell(cell);
    });
  }
}

}  // namespace

std::string write_markdown(const std::vector<Row>& rows, std::vector<std::string> methods) {
  if (methods.empty())
    for (const auto& r : rows)
      if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
  Grouped g;
  g.methods = std::move(methods);
  for (const auto& r : rows) {
    if (!g.by.count(r.instance)) g.order.push_back(r.instance);
    g.by[r.instance][r.method] = &r;
  }
  std::string out;
  summary_table(out, rows, g);
  size_table(out, g);
  instance_tables(out, g);
  // The cells are written "x | "; drop the trailing blanks of each line.
  std::string tidy;
  for (auto line : split_on(out, '\n')) {
    while (!line.empty() && line.back() == ' ') line.remove_suffix(1);
    tidy += line;
    tidy += '\n';
  }
  tidy.pop_back();  // split_on yields an empty last piece after the final newline
  return tidy;
}

}  // namespace spaplan::bench
