// The planner contract's own parts: termination conditions that combine and
// keep every reason, typed options, typed stats.
#include <catch2/catch.hpp>

#include <atomic>

#include "spaplan/schedule/planner.hpp"

using namespace spaplan::schedule;

TEST_CASE("termination: combined conditions keep every reason") {
  std::atomic<bool> flag{false};
  const Termination t = Termination::time_limit(0) | Termination::node_limit(10) | Termination::flag(&flag);
  CHECK(t.reasons().empty());
  CHECK(t.should_stop(3));  // the clock only
  CHECK(t.reason() == Status::TimeLimit);
  CHECK(t.should_stop(10));  // nodes and clock: the budget names the stop
  CHECK(t.reason() == Status::NodeLimit);
  flag = true;
  CHECK(t.should_stop(0));
  CHECK(t.reason() == Status::Interrupted);
  CHECK(t.reasons() == std::vector<Status>{Status::TimeLimit, Status::NodeLimit, Status::Interrupted});
  // A copy shares them; a new combination starts afresh.
  const Termination copy = t;
  CHECK(copy.reasons().size() == 3);
  CHECK((t | Termination()).reasons().empty());
}

TEST_CASE("termination: every flag of a combination is polled") {
  std::atomic<bool> a{false}, b{false};
  const Termination t = Termination::flag(&a) | Termination::flag(&b);
  CHECK_FALSE(t.should_stop());
  b = true;
  CHECK(t.should_stop());
  CHECK(t.reason() == Status::Interrupted);
}

TEST_CASE("termination: the tighter limit of each kind") {
  const Termination t = Termination::node_limit(5) | Termination::node_limit(3);
  CHECK(t.nodes_allowed() == 3);
  CHECK_FALSE(t.should_stop(2));
  CHECK(t.should_stop(3));
  CHECK(Termination::memory_limit(100).should_stop(0, 101));
  CHECK(Termination::memory_limit(100).reason() == Status::Feasible);  // nothing fired on this one
}

TEST_CASE("options: typed values and their declarations") {
  OptionSpec w;
  w.name = "w";
  w.type = OptionType::Double;
  w.min = 0;
  w.max = 1;
  std::string why;
  CHECK(check_option(w, 0.5, &why));
  CHECK_FALSE(check_option(w, 2.0, &why));
  CHECK(why == "w: expected a finite number in [0, 1]");
  CHECK_FALSE(check_option(w, std::string("x"), &why));
  CHECK_FALSE(parse_option(w, "0.5x", &why));
  CHECK(why == "w: expected a finite number in [0, 1], got \"0.5x\"");
  OptionValues v;
  CHECK_FALSE(v.get_double("w"));
  CHECK(set_from_text(v, {w}, "w", "0.25").empty());
  CHECK(v.get_double("w") == 0.25);
  CHECK_FALSE(v.get_int("w"));  // another type reads as unset
  CHECK(set_from_text(v, {w}, "z", "1") == "z: not an option of this method");
}

TEST_CASE("stats: --deterministic drops the declared wall-clock figures only") {
  const std::vector<StatSpec> specs = {{"nodes", StatKind::Count, "n"}, {"build_seconds", StatKind::Seconds, "t"}};
  nlohmann::json s = {{"nodes", 3}, {"build_seconds", 0.1}, {"seconds", 0.2}, {"replan", nlohmann::json::object()}};
  drop_wall_clock(s, specs);
  CHECK(s == nlohmann::json{{"nodes", 3}, {"replan", nlohmann::json::object()}});
  CHECK(stat_matches(specs[0], 3));
  CHECK_FALSE(stat_matches(specs[0], 0.5));
  CHECK(find_stat(specs, "seconds"));  // a common one
  CHECK_FALSE(find_stat(specs, "nope"));
}

TEST_CASE("plan: optimal is the status") {
  Plan p;
  p.status = Status::NodeLimit;
  CHECK_FALSE(p.optimal());
  p.status = Status::Optimal;
  CHECK(p.optimal());
}
