// FLL and FIS, both ways: what we write reads back to the same law (the round trip is held
// against FuzzySmc, the closed-form diagonal controller, not against our own reader), and what
// fuzzysmc cannot run is refused with the line and the reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/rule_base_smc.hpp"
#include "fsmc/io/fuzzy_interchange.hpp"
#include "support/input_error.hpp"

namespace fsmc::io {
namespace {

const ThirdOrderPlant model{.a0 = 0.0, .a1 = 121076.0, .a2 = 476.674, .b0 = 3007.48};
const FuzzySmcGains tuned{.surface = {.c0 = 12345.678, .c1 = 201.5}, .k = 0.05, .input_scale = 0.37,
                          .output_scale = 0.52, .spread_alpha = 1.3};

//! max |u_FuzzySmc - u_RuleBaseSmc| over S from -2x to +2x the universe (both saturated ends
//! included), with the equivalent control in play, and the largest |u| seen.
struct Sweep {
  double max_difference = 0.0;
  double max_u = 0.0;
};

Sweep round_trip(const fuzzy::MamdaniRuleBase& read, const FuzzySmcGains& gains) {
  FuzzySmc direct(model, gains);
  RuleBaseSmc imported(model, gains, std::make_shared<const fuzzy::MamdaniRuleBase>(read));
  Sweep sweep;
  const double reach = 2.0 * 3.0 / gains.input_scale;
  constexpr int points = 100001;
  for (int i = 0; i < points; ++i) {
    const double s = -reach + 2.0 * reach * i / (points - 1);
    ControlInput in;
    in.reference = {.position = 0.1, .velocity = 0.2, .acceleration = 1.5, .jerk = 30.0};
    // S = e'' + c1 e' + c0 e with e' = e'' = 0: e = S / c0.
    in.state = Eigen::Vector3d(0.1 + s / gains.surface.c0, 0.2, 1.5);
    const double u = direct.compute(in).u;
    sweep.max_difference = std::max(sweep.max_difference, std::abs(u - imported.compute(in).u));
    sweep.max_u = std::max(sweep.max_u, std::abs(u));
  }
  return sweep;
}

TEST(FuzzyInterchange, FllRoundTripGivesFuzzySmcsCommand) {
  for (const FuzzySmcGains& g : {tuned, FuzzySmcGains{}}) {
    const std::string fll = rule_base_to_fll(scaled_diagonal_rule_base(g), {.name = "diagonal"});
    const Sweep s = round_trip(parse_fll(fll, "exported.fll"), g);
    std::printf("FLL round trip, alpha %g: max |du| = %.3g V (max |u| %.3g V)\n", g.spread_alpha, s.max_difference, s.max_u);
    EXPECT_LE(s.max_difference, 1e-15 * s.max_u);
  }
}

TEST(FuzzyInterchange, FisRoundTripGivesFuzzySmcsCommand) {
  for (const FuzzySmcGains& g : {tuned, FuzzySmcGains{}}) {
    const std::string fis = rule_base_to_fis(scaled_diagonal_rule_base(g), {.name = "diagonal"});
    const Sweep s = round_trip(parse_fis(fis, "exported.fis"), g);
    std::printf("FIS round trip, alpha %g: max |du| = %.3g V (max |u| %.3g V)\n", g.spread_alpha, s.max_difference, s.max_u);
    EXPECT_LE(s.max_difference, 1e-15 * s.max_u);
  }
}

TEST(FuzzyInterchange, ReadingAndWritingAgainGivesTheSameText) {
  const fuzzy::MamdaniRuleBase rb = scaled_diagonal_rule_base(tuned);
  const FuzzyFileText text{.name = "diagonal", .comment = "a comment\nover two lines"};
  const std::string fll = rule_base_to_fll(rb, text);
  EXPECT_EQ(rule_base_to_fll(parse_fll(fll, "a.fll"), text), fll);
  const std::string fis = rule_base_to_fis(rb, text);
  EXPECT_EQ(rule_base_to_fis(parse_fis(fis, "a.fis"), text), fis);
}

// A user's file in fuzzylite's own spelling (3 decimals, a description, a rule weight of 1,
// fuzzylite 5's `accumulation`), with every supported term: read as the terms it states.
TEST(FuzzyInterchange, ReadsAUsersFllWithEveryTerm) {
  const std::string fll =
      "Engine: user\n  description: hand-written\nInputVariable: s\n  enabled: true\n  range: -1.000 1.000\n"
      "  lock-range: false\n  term: neg Ramp 0.000 -1.000\n  term: zero Triangle -0.500 0.000 0.500 1.0\n"
      "  term: pos Trapezoid 0.000 0.500 1.000 inf\nOutputVariable: u\n  enabled: true\n  range: -2.000 2.000\n"
      "  lock-range: false\n  accumulation: Maximum\n  defuzzifier: Centroid 200\n  default: nan\n"
      "  lock-previous: false\n  term: up Triangle 0.000 1.000 2.000\n  term: none Triangle -1.000 0.000 1.000\n"
      "  term: down Trapezoid -2.000 -2.000 -1.500 0.000\nRuleBlock: \n  enabled: true\n  conjunction: none\n"
      "  implication: Minimum\n  activation: General\n  rule: if s is neg then u is up\n"
      "  rule: if s is zero then u is none with 1.0\n  rule: if s is pos then u is down\n";
  const fuzzy::MamdaniRuleBase rb = parse_fll(fll, "user.fll");
  ASSERT_EQ(rb.input().terms.size(), 3u);
  EXPECT_EQ(rb.input().terms[0].a, -INFINITY);
  EXPECT_EQ(rb.input().terms[0].c, -1.0);
  EXPECT_EQ(rb.input().terms[0].d, 0.0);
  EXPECT_EQ(rb.input().terms[2].d, INFINITY);
  EXPECT_EQ(rb.default_output(), 0.0);  // nan: a command must be a number
  // At S = -1 only `neg` fires, fully: the centroid of `up`, the triangle (0, 1, 2), is 1.
  EXPECT_NEAR(rb.evaluate(-1.0), 1.0, 1e-15);
  // At S = 1 only `pos` fires, fully: `down` is a rectangle on [-2, -1.5] (area 0.5, centre -1.75)
  // and a triangle on [-1.5, 0] (area 0.75, centre -1): centroid (-0.875 - 0.75) / 1.25 = -1.3.
  EXPECT_NEAR(rb.evaluate(1.0), -1.3, 1e-15);
}

struct Refusal {
  const char* what;
  std::string text;
  std::string line_and_reason;  //!< "file:line: ..." expected in the message
};

const std::string good_fll =
    "Engine: e\nInputVariable: s\n  range: -1 1\n  term: a Triangle -1 -1 1\n  term: b Triangle -1 1 1\n"
    "OutputVariable: u\n  range: -1 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n"
    "  term: x Triangle -1 -1 1\n  term: y Triangle -1 1 1\nRuleBlock: r\n  implication: Minimum\n"
    "  rule: if s is a then u is y\n  rule: if s is b then u is x\n";

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "'");
  return text.replace(at, from.size(), to);
}

// What the file says, read back term by term and rule by rule, and its outputs worked by hand.
TEST(FuzzyInterchange, TheGoodFllReadsAsItIsWritten) {
  const fuzzy::MamdaniRuleBase rb = parse_fll(good_fll, "f.fll");
  EXPECT_EQ(rb.input().name, "s");
  EXPECT_EQ(rb.input().universe.min, -1.0);
  EXPECT_EQ(rb.input().universe.max, 1.0);
  EXPECT_THAT(rb.input().term_names, ::testing::ElementsAre("a", "b"));
  EXPECT_THAT(rb.output().term_names, ::testing::ElementsAre("x", "y"));
  // Triangle -1 -1 1: the left shoulder's foot at -1 and its peak at -1, down to 0 at 1.
  EXPECT_EQ(rb.input().terms[0].a, -1.0);
  EXPECT_EQ(rb.input().terms[0].b, -1.0);
  EXPECT_EQ(rb.input().terms[0].c, -1.0);
  EXPECT_EQ(rb.input().terms[0].d, 1.0);
  ASSERT_EQ(rb.rules().size(), 2u);
  EXPECT_EQ(rb.rules()[0].input_term, 0u);  // if s is a
  EXPECT_EQ(rb.rules()[0].output_term, 1u);  // then u is y
  EXPECT_EQ(rb.rules()[1].input_term, 1u);
  EXPECT_EQ(rb.rules()[1].output_term, 0u);
  // S = -1: only a fires, fully: y, the triangle (-1, 0) (1, 1) (1, 0), has its centroid at
  // (-1 + 1 + 1) / 3 = 1/3. S = 1: x, its mirror, -1/3. S = 0: both at 0.5, a symmetric union: 0.
  EXPECT_NEAR(rb.evaluate(-1.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(rb.evaluate(1.0), -1.0 / 3.0, 1e-15);
  EXPECT_NEAR(rb.evaluate(0.0), 0.0, 1e-15);
}

TEST(FuzzyInterchange, RefusesWhatItCannotRunNamingTheLine) {
  const Refusal cases[] = {
      {"Sugeno", with(good_fll, "Centroid 100", "WeightedAverage TakagiSugeno"),
       "f.fll:9: defuzzifier: WeightedAverage (a Takagi-Sugeno system) is unsupported"},
      {"two inputs", with(good_fll, "OutputVariable: u", "InputVariable: t\nOutputVariable: u"),
       "f.fll:6: a second InputVariable is unsupported"},
      {"Gaussian", with(good_fll, "term: b Triangle -1 1 1", "term: b Gaussian 1 0.5"),
       "f.fll:5: term 'b' of type gaussian is unsupported"},
      {"product", with(good_fll, "implication: Minimum", "implication: AlgebraicProduct"),
       "f.fll:13: implication: AlgebraicProduct is unsupported"},
      {"sum", with(good_fll, "aggregation: Maximum", "aggregation: AlgebraicSum"),
       "f.fll:8: aggregation: AlgebraicSum is unsupported"},
      {"bisector", with(good_fll, "Centroid 100", "Bisector 100"), "f.fll:9: defuzzifier: Bisector is unsupported"},
      {"connective", with(good_fll, "if s is a then", "if s is a or s is b then"),
       "f.fll:14: a rule connective ('or') is unsupported"},
      {"hedge", with(good_fll, "if s is a then", "if s is very a then"), "f.fll:14: the hedge 'very' is unsupported"},
      {"weight", with(good_fll, "then u is x", "then u is x with 0.5"), "f.fll:15: a rule weight other than 1 is unsupported"},
      {"height", with(good_fll, "term: a Triangle -1 -1 1", "term: a Triangle -1 -1 1 0.5"),
       "f.fll:4: term 'a': a height of 0.5 (other than 1) is unsupported"},
      {"unknown term", with(good_fll, "then u is x", "then u is z"), "f.fll:15: rule: variable u has no term 'z'"},
      {"bad number", with(good_fll, "range: -1 1\n  term: a", "range: -1 one\n  term: a"),
       "f.fll:3: range: expected a number, got 'one'"},
  };
  for (const Refusal& c : cases) {
    try {
      (void)parse_fll(c.text, "f.fll");
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(c.line_and_reason)) << c.what;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << c.what << ": more than one line";
    }
  }
}

TEST(FuzzyInterchange, RefusesFisItCannotRunNamingTheLine) {
  const std::string fis = rule_base_to_fis(scaled_diagonal_rule_base(tuned), {.name = "d"});
  const Refusal cases[] = {
      {"Sugeno", with(fis, "Type='mamdani'", "Type='sugeno'"), "f.fis:3: Type='sugeno' (Takagi-Sugeno) is unsupported"},
      {"two inputs", with(fis, "NumInputs=1", "NumInputs=2"), "f.fis:5: NumInputs=2 is unsupported"},
      {"second input", with(fis, "[Output1]", "[Input2]"), "f.fis:26: a second input ([Input2]) is unsupported"},
      {"gaussmf", with(fis, "'SZ':'trimf',[-1.9438461981753088 0 1.9438461981753088]", "'SZ':'gaussmf',[1 0]"),
       "f.fis:21: term 'SZ' of type gaussmf is unsupported"},
      {"prod", with(fis, "ImpMethod='min'", "ImpMethod='prod'"), "f.fis:10: ImpMethod='prod' is unsupported"},
      {"mom", with(fis, "DefuzzMethod='centroid'", "DefuzzMethod='mom'"), "f.fis:12: DefuzzMethod='mom' is unsupported"},
      {"weight", with(fis, "1, 7 (1) : 1", "1, 7 (0.5) : 1"), "f.fis:39: a rule weight other than 1 is unsupported"},
      {"not", with(fis, "1, 7 (1) : 1", "-1, 7 (1) : 1"), "f.fis:39: a negated term (NOT) in a rule is unsupported"},
      {"two-input rule", with(fis, "1, 7 (1) : 1", "1 2, 7 (1) : 1"), "f.fis:39: a rule on 2 inputs is unsupported"},
  };
  for (const Refusal& c : cases) {
    try {
      (void)parse_fis(c.text, "f.fis");
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(c.line_and_reason)) << c.what;
    }
  }
}

}  // namespace
}  // namespace fsmc::io
