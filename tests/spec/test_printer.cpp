// Printer tests: canonical infix form, minimal parentheses, tree view, and
// the round-trip property parse(print(t)) == t.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <string>

#include "spaplan/testing/terms.hpp"
#include "spaplan/spec/parser.hpp"

using namespace spaplan::spec;
using spaplan::testing::atom;
using spaplan::testing::node;
using spaplan::testing::numbered;
using spaplan::testing::windowed;

namespace {
std::string reprint(const std::string& s, Syntax syntax = Syntax::Auto) { return print(parse(s, syntax)); }
}  // namespace

TEST_CASE("paper examples print canonically", "[printer]") {
  const char* ex32 = "((A@v1 + A@v2) || B@v3) . (C@v1 + C@v2 + C@v3)";
  CHECK(reprint(ex32) == ex32);
  CHECK(reprint("((A@v1+A@v2)||B@v3).(C@v1+C@v2+C@v3)") == ex32);
  const char* exs = "((A@v1 + A@v2) || B@v3) S (C@v1 || C@v2 || C@v3)";
  CHECK(reprint(exs) == exs);
}

TEST_CASE("minimal parentheses", "[printer]") {
  CHECK(reprint("a + b") == "a + b");
  CHECK(reprint("(a) . ((b))") == "a . b");
  CHECK(reprint("a . (b . c)") == "a . b . c");
  CHECK(reprint("(a || b) || c") == "a || b || c");
  CHECK(reprint("a + (b || c)") == "a + b || c");
  CHECK(reprint("(a + b) || c") == "(a + b) || c");
  CHECK(reprint("a . (b + c) . d") == "a . (b + c) . d");
  CHECK(reprint("(a S b) + c") == "(a S b) + c");
  CHECK(reprint("a S (b + c)") == "a S (b + c)");
  CHECK(reprint("a S b + c") == "a S (b + c)");
  CHECK(reprint("(a S b) . c S d _[0,1]") == "((a S b) . c) S d _[0,1]");
  CHECK(reprint("a S[5] b S[0.25] c S d") == "a S[5] b S[0.25] c S d");
  CHECK(reprint("a S[0] b") == "a S b");
  CHECK(reprint("a S[1e20] b S[1e-07] c") == "a S[1e+20] b S[1e-07] c");
  // . and ~ share a precedence level but are kept apart by parentheses.
  CHECK(reprint("a . b ~ c") == "(a . b) ~ c");
  CHECK(reprint("a ~ b . c") == "(a ~ b) . c");
  CHECK(reprint("a . (b ~ c)") == "a . (b ~ c)");
  CHECK(reprint("a ~ b ~ c") == "a ~ b ~ c");
  CHECK(reprint("a ~ (b ~ c)") == "a ~ (b ~ c)");
}

TEST_CASE("windows print after their term", "[printer]") {
  CHECK(reprint("A@v1 _[0,300]") == "A@v1 _[0,300]");
  CHECK(reprint("A@v1_[0,300] . B") == "A@v1 _[0,300] . B");
  CHECK(reprint("(a . b) _[0,300]") == "(a . b) _[0,300]");
  CHECK(reprint("(a . b)-[5,10.5] || c") == "(a . b) -[5,10.5] || c");
  CHECK(reprint("a . (b . c) _[1,2]") == "a . (b . c) _[1,2]");
  CHECK(reprint("A within(300)") == "A _[0,300]");
  CHECK(reprint("A _[0,9] -[1,5]") == "A _[0,9] -[1,5]");
  CHECK(reprint("((a + b) _[0,9]) -[1,5] . c") == "(a + b) _[0,9] -[1,5] . c");
}

TEST_CASE("UxAS terms print in infix", "[printer][uxas]") {
  CHECK(reprint(".(p1009 p1010 p1011 p1012 p1013 p1014 p1015 p1016)S.(p1005 p1006 p1007 p1008)") ==
        "(1009 . 1010 . 1011 . 1012 . 1013 . 1014 . 1015 . 1016) S (1005 . 1006 . 1007 . 1008)");
  CHECK(reprint("|(p1 |(p2 p3)_[400000,4500000])") == "1 || (2 || 3) _[400,4500]");
  CHECK(reprint("|(.(p1 +(p3 p5)) .(p2 p4 p6))") == "1 . (3 + 5) || 2 . 4 . 6");
  CHECK(reprint("~(p1 ~(p2 p3))") == "1 ~ (2 ~ 3)");
  CHECK(reprint("p1_[1500,2500]") == "1 _[1.5,2.5]");
  for (const char* s : {".(p1009 p1010)S.(p1005 p1006)", "|(p1 |(p2 p3)_[400000,4500000])", "|(.(p1 +(p3 p5)) .(p2 p4 p6))",
                        "|(p1 p3 p2)", ".(.(p1 p3) p2)", "~(p1 ~(p2 p3))", ".(p1000 p5010)S.(p1001 p1003)"}) {
    Term t = parse(s);
    CHECK(parse(print(t)) == t);
  }
}

TEST_CASE("infix terms that look like UxAS are parenthesised", "[printer]") {
  Term t = parse_infix("p1 S p2");
  CHECK(print(t) == "(p1 S p2)");
  CHECK(parse(print(t)) == t);
  Term u = parse_infix("p7 _[0,5]");
  CHECK(print(u) == "(p7 _[0,5])");
  CHECK(parse(print(u)) == u);
  CHECK(print(parse_infix("p1 . p2")) == "p1 . p2");
}

TEST_CASE("print_tree", "[printer]") {
  CHECK(print_tree(parse("((A@v1 + A@v2) || B@v3) . (C@v1 + C@v2 + C@v3)")) ==
        "Seq\n"
        "  Par\n"
        "    Alt\n"
        "      Atom A@v1 #0\n"
        "      Atom A@v2 #1\n"
        "    Atom B@v3 #2\n"
        "  Alt\n"
        "    Atom C@v1 #3\n"
        "    Atom C@v2 #4\n"
        "    Atom C@v3 #5\n");
  CHECK(print_tree(parse("(a S[5] b) _[0,300] ~ c -[1,2]")) ==
        "StartAfter\n"
        "  Sync delays [5] _[0,300]\n"
        "    Atom a #0\n"
        "    Atom b #1\n"
        "  Atom c #2 -[1,2]\n");
  Term p = parse("a S b");
  p.kids[1].pending_sync = true;
  CHECK(print_tree(p) == "Sync delays [0]\n  Atom a #0\n  Atom b #1 pending\n");
}

TEST_CASE("printing hand-built terms", "[printer]") {
  Term t = numbered(node(Op::Sync, {node(Op::Par, {atom("A", "v1"), windowed(atom("B"), false, 0, 1.5)}), atom("C")},
                         {2.5}));
  CHECK(print(t) == "(A@v1 || B _[0,1.5]) S[2.5] C");
  CHECK(parse(print(t)) == t);
}

TEST_CASE("round trip: parse(print(t)) == t for random terms", "[printer][property]") {
  rc::prop("random canonical terms", [] {
    Term t = spaplan::testing::random_canonical(*rc::gen::inRange(1, 25));
    std::string s = print(t);
    RC_LOG() << s << "\n";
    Term back = parse(s);
    RC_ASSERT(back == t);
    RC_ASSERT(print(back) == s);  // printing is canonical
  });
  rc::prop("random UxAS-named terms", [] {
    spaplan::testing::GenOptions o;
    o.uxas_names = true;
    Term t = spaplan::testing::random_canonical(*rc::gen::inRange(1, 12), o);
    Term back = parse(print(t));
    RC_ASSERT(back == t);
  });
  rc::prop("printed then re-parsed text is whitespace-insensitive", [] {
    Term t = spaplan::testing::random_canonical(*rc::gen::inRange(1, 12));
    std::string s = print(t);
    std::string spaced;
    for (char c : s) {
      if (c == ' ') {
        spaced += *rc::gen::element<std::string>(" ", "  ", "\n", "\t ");
      } else {
        spaced += c;
      }
    }
    RC_ASSERT(parse(spaced, Syntax::Infix) == parse(s, Syntax::Infix));
  });
}
