// Parser tests: infix and UxAS syntax, AST shape, locations, errors, limits.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>

#include "spaplan/testing/terms.hpp"
#include "spaplan/spec/parser.hpp"

using namespace spaplan::spec;
using spaplan::testing::atom;
using spaplan::testing::node;
using spaplan::testing::numbered;
using spaplan::testing::shape;
using spaplan::testing::windowed;

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SPEC_TEST_ASAN 1
#endif
#endif
#ifndef SPEC_TEST_ASAN
#define SPEC_TEST_ASAN 0
#endif

namespace {

// The full what() of the ParseError raised by parsing `text`.
std::string error_of(const std::string& text, Syntax syntax = Syntax::Auto) {
  try {
    parse(text, syntax);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "<no error>";
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

ParseError error_object(const std::string& text, Syntax syntax = Syntax::Auto) {
  try {
    parse(text, syntax);
  } catch (const ParseError& e) {
    return e;
  }
  FAIL("expected a ParseError for: " << text);
  throw;  // unreachable
}

}  // namespace

TEST_CASE("paper Example 3.2: structure and atom numbering", "[parser]") {
  Term t = parse("((A@v1 + A@v2) || B@v3) . (C@v1 + C@v2 + C@v3)");
  CHECK(shape(t) == "Seq(Par(Alt(A@v1#0,A@v2#1),B@v3#2),Alt(C@v1#3,C@v2#4,C@v3#5))");
  CHECK(atom_count(t) == 6);
  std::vector<const Term*> as = atoms(t);
  REQUIRE(as.size() == 6);
  for (int i = 0; i < 6; ++i) CHECK(as[i]->atom == i);
  CHECK(label(*as[2]) == "B@v3");
  CHECK(as[2]->task == "B");
  CHECK(as[2]->vehicle == "v3");

  Term expected = numbered(node(Op::Seq, {node(Op::Par, {node(Op::Alt, {atom("A", "v1"), atom("A", "v2")}), atom("B", "v3")}),
                                          node(Op::Alt, {atom("C", "v1"), atom("C", "v2"), atom("C", "v3")})}));
  CHECK(t == expected);
}

TEST_CASE("paper example with S", "[parser]") {
  Term t = parse("((A@v1 + A@v2) || B@v3) S (C@v1 || C@v2 || C@v3)");
  CHECK(shape(t) == "Sync[0](Par(Alt(A@v1#0,A@v2#1),B@v3#2),Par(C@v1#3,C@v2#4,C@v3#5))");
  CHECK(t.delays == std::vector<double>{0});
}

TEST_CASE("precedence and associativity", "[parser]") {
  CHECK(shape(parse("a S b + c || d . e")) == "Sync[0](a#0,Alt(b#1,Par(c#2,Seq(d#3,e#4))))");
  CHECK(shape(parse("a . b || c + d S e")) == "Sync[0](Alt(Par(Seq(a#0,b#1),c#2),d#3),e#4)");
  CHECK(shape(parse("a . b ~ c")) == "StartAfter(Seq(a#0,b#1),c#2)");
  CHECK(shape(parse("a ~ b . c")) == "Seq(StartAfter(a#0,b#1),c#2)");
  CHECK(shape(parse("(a S b) . c")) == "Seq(Sync[0](a#0,b#1),c#2)");
  CHECK(shape(parse("a || (b + c)")) == "Par(a#0,Alt(b#1,c#2))");
  CHECK(shape(parse("((a))")) == "a#0");
}

TEST_CASE("n-ary flattening", "[parser]") {
  Term flat = parse("a . b . c");
  CHECK(shape(flat) == "Seq(a#0,b#1,c#2)");
  CHECK(parse("(a . b) . c") == flat);
  CHECK(parse("a . (b . c)") == flat);
  CHECK(parse("((a) . ((b) . (c)))") == flat);
  CHECK(shape(parse("a + (b + c) + d")) == "Alt(a#0,b#1,c#2,d#3)");
  CHECK(shape(parse("(a || b) || (c || d)")) == "Par(a#0,b#1,c#2,d#3)");
  // Sync delays are concatenated in order.
  CHECK(shape(parse("(a S[1] b) S[2] (c S[3] d)")) == "Sync[1,2,3](a#0,b#1,c#2,d#3)");
  CHECK(shape(parse("a S[1] (b S c) S[2.5] d")) == "Sync[1,0,2.5](a#0,b#1,c#2,d#3)");
  // A windowed kid is never flattened.
  CHECK(shape(parse("(a . b) _[0,5] . c")) == "Seq(Seq(a#0,b#1){_0,5},c#2)");
  CHECK(shape(parse("a . (b . c) -[1,2]")) == "Seq(a#0,Seq(b#1,c#2){-1,2})");
  // StartAfter: only the left operand is spliced.
  CHECK(shape(parse("a ~ b ~ c")) == "StartAfter(a#0,b#1,c#2)");
  CHECK(shape(parse("(a ~ b) ~ c")) == "StartAfter(a#0,b#1,c#2)");
  CHECK(shape(parse("a ~ (b ~ c)")) == "StartAfter(a#0,StartAfter(b#1,c#2))");
  // Different operators at the same level do not mix.
  CHECK(shape(parse("a . b ~ c . d")) == "Seq(StartAfter(Seq(a#0,b#1),c#2),d#3)");
}

TEST_CASE("identifiers", "[parser]") {
  CHECK(shape(parse("1009 . p-1 . S1 . Sx . _x . a- . x_y@uav-3")) ==
        "Seq(1009#0,p-1#1,S1#2,Sx#3,_x#4,a-#5,x_y@uav-3#6)");
  CHECK(shape(parse("within . A@within")) == "Seq(within#0,A@within#1)");
}

TEST_CASE("whitespace is insignificant", "[parser]") {
  Term a = parse("(A@v1+A@v2)||B@v3.C@v1 S[5]D");
  Term b = parse(" ( A@v1 +\tA@v2 )\n||\r\n B@v3 .   C@v1\n S [ 5 ] D ");
  CHECK(a == b);
  CHECK(shape(a) == "Sync[5](Par(Alt(A@v1#0,A@v2#1),Seq(B@v3#2,C@v1#3)),D#4)");
}

TEST_CASE("windows", "[parser]") {
  CHECK(shape(parse("A@v1 _[0,300]")) == "A@v1#0{_0,300}");
  CHECK(shape(parse("A@v1_[0,300]")) == "A@v1#0{_0,300}");
  CHECK(shape(parse("A-[0,5]")) == "A#0{-0,5}");
  CHECK(shape(parse("p-1-[0.5,1e3] . b")) == "Seq(p-1#0{-0.5,1000},b#1)");
  CHECK(shape(parse("(a . b) _[ 10 , 20.25 ]")) == "Seq(a#0,b#1){_10,20.25}");
  CHECK(shape(parse("A _[3,3]")) == "A#0{_3,3}");
  // within(T) is _[0,T].
  CHECK(parse("A@v1 within(300)") == parse("A@v1 _[0,300]"));
  CHECK(parse("(a . b) within ( 7.5 ) || c") == parse("(a . b) _[0,7.5] || c"));
  // A second window wraps the term in a one-kid Seq.
  Term w2 = parse("A _[0,9] -[1,5]");
  CHECK(shape(w2) == "Seq(A#0{_0,9}){-1,5}");
  CHECK(parse("(A _[0,9]) -[1,5]") == w2);
  CHECK(shape(parse("(a . b) _[0,9] within(5) . c")) == "Seq(Seq(Seq(a#0,b#1){_0,9}){_0,5},c#2)");
}

TEST_CASE("source locations", "[parser]") {
  Term t = parse("(A@v1 + A@v2)\n  || B@v3 . C");
  CHECK(t.loc == SourceLoc{1, 2, 1});  // parentheses do not count
  REQUIRE(t.kids.size() == 2);
  CHECK(t.kids[0].loc == SourceLoc{1, 2, 1});
  CHECK(t.kids[0].kids[1].loc == SourceLoc{1, 9, 8});
  CHECK(t.kids[1].loc == SourceLoc{2, 6, 19});
  CHECK(t.kids[1].kids[1].loc == SourceLoc{2, 13, 26});
  Term u = parse_uxas("|(p1\n .(p2 p3))");
  CHECK(u.loc == SourceLoc{1, 1, 0});
  CHECK(u.kids[1].loc == SourceLoc{2, 2, 6});
  CHECK(u.kids[1].kids[1].loc == SourceLoc{2, 7, 11});
}

TEST_CASE("UxAS prefix syntax", "[parser][uxas]") {
  SECTION("firefight") {
    Term t = parse(".(p1009 p1010 p1011 p1012 p1013 p1014 p1015 p1016)S.(p1005 p1006 p1007 p1008)");
    CHECK(shape(t) ==
          "Sync[0](Seq(1009#0,1010#1,1011#2,1012#3,1013#4,1014#5,1015#6,1016#7),Seq(1005#8,1006#9,1007#10,1008#11))");
    CHECK(t.kids[0].kids[0].task == "1009");
    CHECK(!t.kids[0].kids[0].vehicle);
    CHECK(t == parse_uxas(".(p1009 p1010 p1011 p1012 p1013 p1014 p1015 p1016)S.(p1005 p1006 p1007 p1008)"));
  }
  CHECK(shape(parse("|(.(p1 +(p3 p5)) .(p2 p4 p6))")) == "Par(Seq(1#0,Alt(3#1,5#2)),Seq(2#3,4#4,6#5))");
  CHECK(shape(parse("|(p1 p3 p2)")) == "Par(1#0,3#1,2#2)");
  CHECK(shape(parse(".(.(p1 p3) p2)")) == "Seq(1#0,3#1,2#2)");
  CHECK(shape(parse("~(p1 ~(p2 p3))")) == "StartAfter(1#0,StartAfter(2#1,3#2))");
  CHECK(shape(parse("~(~(p1 p2) p3)")) == "StartAfter(1#0,2#1,3#2)");
  CHECK(shape(parse("|(p1 |(p2 p3)_[400000,4500000])")) == "Par(1#0,Par(2#1,3#2){_400,4500})");
  CHECK(shape(parse(".(p1000 p5010)S.(p1001 p1003)")) == "Sync[0](Seq(1000#0,5010#1),Seq(1001#2,1003#3))");
  // Single operands, S delays, windows in milliseconds, S inside operands.
  CHECK(shape(parse(".(p7)")) == "7#0");
  CHECK(shape(parse("+(p1)_[0,1500]")) == "1#0{_0,1.5}");
  CHECK(shape(parse("p1 S[2.5] p2 S p3")) == "Sync[2.5,0](1#0,2#1,3#2)");
  CHECK(shape(parse("p1-[1000,2000]")) == "1#0{-1,2}");
  CHECK(shape(parse("p1")) == "1#0");
  CHECK(shape(parse(".(p1 S p2 p3)")) == "Seq(Sync[0](1#0,2#1),3#2)");
  CHECK(shape(parse("  .( p1\n  p2 ) S |(p3 p4)  ")) == "Sync[0](Seq(1#0,2#1),Par(3#2,4#3))");
  CHECK(shape(parse(".(p1 p2)_[0,5000]S[3].(p3 p4)")) == "Sync[3](Seq(1#0,2#1){_0,5},Seq(3#2,4#3))");
}

TEST_CASE("Syntax::Auto", "[parser]") {
  CHECK(shape(parse("p1 . p2")) == "Seq(p1#0,p2#1)");        // infix
  CHECK(shape(parse("p1 S p2")) == "Sync[0](1#0,2#1)");      // only UxAS atoms and S
  CHECK(shape(parse("p1@v1 S p2")) == "Sync[0](p1@v1#0,p2#1)");
  CHECK(shape(parse("(p1 S p2)")) == "Sync[0](p1#0,p2#1)");  // plain parentheses are infix
  CHECK(shape(parse("p1 S p2", Syntax::Infix)) == "Sync[0](p1#0,p2#1)");
  CHECK(shape(parse("A . B", Syntax::Infix)) == "Seq(A#0,B#1)");
  CHECK_THROWS_AS(parse("A . B", Syntax::Uxas), ParseError);
  CHECK_THROWS_AS(parse(".(p1 p2)", Syntax::Infix), ParseError);
}

TEST_CASE("parse errors: messages and locations", "[parser][errors]") {
  CHECK(error_of("A@v1 + )") ==
        "spec:1:8: error: expected an objective or '(' but found ')'\n"
        "  A@v1 + )\n"
        "         ^");
  CHECK(error_of("") ==
        "spec:1:1: error: expected an objective or '(' but found end of input\n"
        "  \n"
        "  ^");
  CHECK(first_line(error_of("   \n  ")) == "spec:1:1: error: expected an objective or '(' but found end of input");
  CHECK(first_line(error_of("(A . B")) ==
        "spec:1:7: error: expected ')' to close the '(' at 1:1 but found end of input");
  CHECK(error_of("A . (B +\n  C\n") ==
        "spec:2:4: error: expected ')' to close the '(' at 1:5 but found end of input\n"
        "    C\n"
        "     ^");
  CHECK(first_line(error_of("A . B)")) ==
        "spec:1:6: error: expected an operator or end of input but found unmatched ')'");
  CHECK(first_line(error_of("(A B)")) == "spec:1:4: error: expected an operator or ')' but found 'B'");
  CHECK(first_line(error_of("A S")) == "spec:1:4: error: expected an objective or '(' but found end of input");
  CHECK(first_line(error_of("A S[2]")) == "spec:1:7: error: expected an objective or '(' but found end of input");
  CHECK(first_line(error_of("A B")) == "spec:1:3: error: expected an operator or end of input but found 'B'");
  CHECK(first_line(error_of("A . B C . D")) ==
        "spec:1:7: error: expected an operator or end of input but found 'C'");
  CHECK(first_line(error_of("A # B")) ==
        "spec:1:3: error: expected an operator or end of input but found invalid character '#'");
  CHECK(first_line(error_of("A | B")) ==
        "spec:1:3: error: expected an operator or end of input but found invalid character '|' (parallel "
        "composition is '||')");
  CHECK(first_line(error_of("A . \xC3\xA9")) ==
        "spec:1:5: error: expected an objective or '(' but found invalid byte 0xC3");
  CHECK(first_line(error_of("-A")) == "spec:1:1: error: expected an objective or '(' but found invalid character '-'");
  CHECK(first_line(error_of("A . S")) == "spec:1:5: error: expected an objective or '(' but found 'S'");
  CHECK(first_line(error_of("A@ . B")) == "spec:1:4: error: expected a vehicle after '@' but found '.'");
  CHECK(first_line(error_of("A@")) == "spec:1:3: error: expected a vehicle after '@' but found end of input");
  // Numbers.
  CHECK(first_line(error_of("A S[-1] B")) ==
        "spec:1:5: error: expected a non-negative finite delay but found '-1'");
  CHECK(first_line(error_of("A S[nan] B")) ==
        "spec:1:5: error: expected a non-negative finite delay but found 'nan'");
  CHECK(first_line(error_of("A S[inf] B")) ==
        "spec:1:5: error: expected a non-negative finite delay but found 'inf'");
  CHECK(first_line(error_of("A S[1e999] B")) ==
        "spec:1:5: error: expected a non-negative finite delay but found '1e999'");
  CHECK(first_line(error_of("A S[] B")) == "spec:1:5: error: expected a non-negative finite delay but found ']'");
  CHECK(first_line(error_of("A S[1x] B")) ==
        "spec:1:5: error: expected a non-negative finite delay but found '1x'");
  CHECK(first_line(error_of("A S[5 B")) == "spec:1:7: error: expected ']' but found 'B'");
  CHECK(first_line(error_of("A _[5,2]")) == "spec:1:3: error: window lower bound 5 is greater than upper bound 2");
  CHECK(first_line(error_of("A _[-5,2]")) ==
        "spec:1:5: error: expected a non-negative finite window bound but found '-5'");
  CHECK(first_line(error_of("A _[1,inf]")) ==
        "spec:1:7: error: expected a non-negative finite window bound but found 'inf'");
  CHECK(first_line(error_of("A _[1 2]")) == "spec:1:7: error: expected ',' but found '2'");
  CHECK(first_line(error_of("A _[1,2")) == "spec:1:8: error: expected ']' but found end of input");
  CHECK(first_line(error_of("A within 5")) == "spec:1:10: error: expected '(' after 'within' but found '5'");
  CHECK(first_line(error_of("A within(-5)")) ==
        "spec:1:10: error: expected a non-negative finite time but found '-5'");
  // UxAS.
  CHECK(first_line(error_of(".(p1 p2")) ==
        "spec:1:8: error: expected an operand or ')' to close the '.(' at 1:1 but found end of input");
  CHECK(first_line(error_of(".()")) ==
        "spec:1:3: error: expected a UxAS objective (p<digits>) or a prefix operator but found ')'");
  CHECK(first_line(error_of(".(p1 q2)")) ==
        "spec:1:6: error: expected a UxAS objective (p<digits>) or a prefix operator but found 'q2'");
  CHECK(first_line(error_of(".(p1 p2))")) == "spec:1:9: error: expected 'S' or end of input but found ')'");
  CHECK(first_line(error_of(".(p1 p2)S")) ==
        "spec:1:10: error: expected a UxAS objective (p<digits>) or a prefix operator but found end of input");
  CHECK(first_line(error_of(".(p1 p2)_[5000,2000]")) ==
        "spec:1:9: error: window lower bound 5000 is greater than upper bound 2000");

  ParseError e = error_object("A + )");
  CHECK(e.loc() == SourceLoc{1, 5, 4});
  CHECK(e.message() == "expected an objective or '(' but found ')'");
  CHECK(e.expected() == "an objective or '('");
}

TEST_CASE("error caret follows tabs and long lines are elided", "[parser][errors]") {
  CHECK(error_of("\tA +\t)") ==
        "spec:1:6: error: expected an objective or '(' but found ')'\n"
        "  \tA +\t)\n"
        "  \t   \t^");
  std::string long_spec;
  for (int i = 0; i < 100; ++i) long_spec += "A . ";
  long_spec += ")";
  std::string msg = error_of(long_spec);
  CHECK(first_line(msg) == "spec:1:401: error: expected an objective or '(' but found ')'");
  // The shown line is a slice around the column with the caret under ')'.
  std::string shown = msg.substr(msg.find('\n') + 1);
  std::string line = shown.substr(0, shown.find('\n'));
  std::string caret = shown.substr(shown.find('\n') + 1);
  CHECK(line.size() < 120);
  REQUIRE(caret.size() <= line.size());
  CHECK(line[caret.size() - 1] == ')');
}

TEST_CASE("nesting limit", "[parser][limits]") {
  SECTION("100000 open parentheses") {
    std::string s(100000, '(');
    ParseError e = error_object(s + "A");
    CHECK(e.message() == "nesting deeper than 1000 levels");
    CHECK(e.loc().column == 1001);
    CHECK(first_line(e.what()) == "spec:1:1001: error: nesting deeper than 1000 levels");
  }
  SECTION("balanced but too deep") {
    CHECK_THROWS_AS(parse(std::string(5000, '(') + "A" + std::string(5000, ')')), ParseError);
  }
  SECTION("exactly kMaxNesting parentheses are fine") {
    Term t = parse(std::string(kMaxNesting, '(') + "A" + std::string(kMaxNesting, ')'));
    CHECK(shape(t) == "A#0");
  }
  SECTION("deep right nesting") {
    std::string s;
    for (int i = 0; i < 100000; ++i) s += "A . (B + ";
    CHECK(error_object(s + "C").message() == "nesting deeper than 1000 levels");
    std::string ok;
    for (int i = 0; i < 400; ++i) ok += "A . (B + ";
    ok += "C" + std::string(400, ')');
    Term t = parse(ok);
    CHECK(atom_count(t) == 801);
    CHECK(parse(print(t)) == t);
  }
  SECTION("alternating . and ~ without parentheses") {
    std::string s = "A";
    for (int i = 0; i < 100000; ++i) s += (i % 2 ? " . A" : " ~ A");
    CHECK(error_object(s).message() == "nesting deeper than 1000 levels");
  }
  SECTION("stacked windows") {
    std::string s = "A";
    for (int i = 0; i < 100000; ++i) s += " _[0,1]";
    CHECK(error_object(s).message() == "nesting deeper than 1000 levels");
  }
  SECTION("UxAS") {
    std::string s;
    for (int i = 0; i < 100000; ++i) s += ".(p1 ";
    ParseError e = error_object(s);
    CHECK(e.message() == "nesting deeper than 1000 levels");
    CHECK(e.loc().column == 5 * 1000 + 1);
  }
}

TEST_CASE("a 10 MB spec parses and prints", "[parser][limits]") {
  const std::size_t target = 10u << 20;
  std::string s;
  s.reserve(target + 8);
  while (s.size() < target) s += "A . ";
  s += "A";
  auto t0 = std::chrono::steady_clock::now();
  Term t = parse(s);
  auto t1 = std::chrono::steady_clock::now();
  std::string printed = print(t);
  auto t2 = std::chrono::steady_clock::now();
  REQUIRE(t.op == Op::Seq);
  CHECK(t.kids.size() == target / 4 + 1);
  CHECK(t.kids.back().atom == static_cast<int>(target / 4));
  CHECK(printed == s);
  CHECK(t == t);
  double parse_s = std::chrono::duration<double>(t1 - t0).count();
  double print_s = std::chrono::duration<double>(t2 - t1).count();
  WARN("10 MB spec: parse " << parse_s << " s, print " << print_s << " s");
  // Speed is reported, not asserted: tests never assert on wall-clock time.

  std::string tilde;
  tilde.reserve(target / 4 + 8);
  while (tilde.size() < target / 4) tilde += "A~";
  tilde += "A";
  Term u = parse(tilde);
  CHECK(u.op == Op::StartAfter);
  CHECK(u.kids.size() == target / 8 + 1);
}

TEST_CASE("a syntax error deep into a 10 MB spec is reported", "[parser][limits]") {
  std::string s;
  while (s.size() < (10u << 20)) s += "A . ";
  s += "+";
  ParseError e = error_object(s);
  CHECK(e.loc().column == static_cast<int>(s.size()));
  CHECK(std::string(e.what()).size() < 400);
}
