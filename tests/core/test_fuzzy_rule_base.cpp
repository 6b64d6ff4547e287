#include "support/input_error.hpp"
#include "fsmc/core/fuzzy_rule_base.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc::fuzzy {
namespace {

using test::input_error_of;

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

LinguisticVariable variable(std::string name, Universe universe, std::vector<Trapezoid> terms) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < terms.size(); ++i) names.push_back(name + std::to_string(i));
  return {.name = std::move(name),
          .universe = universe,
          .term_names = std::move(names),
          .terms = std::move(terms)};
}

// Closed form of the centroid of a finite trapezoid (a, b, c, d) clipped at level w, by
// decomposing it into a rising triangle, a rectangle and a falling triangle (each centroid known).
double clipped_trapezoid_centroid(const Trapezoid& t, double w) {
  const double p = t.a + w * (t.b - t.a);  // where the rising edge reaches w
  const double q = t.d - w * (t.d - t.c);  // where the falling edge leaves w
  const double rise = 0.5 * w * (p - t.a);
  const double flat = w * (q - p);
  const double fall = 0.5 * w * (t.d - q);
  const double moment =
      rise * (t.a + 2.0 * (p - t.a) / 3.0) + flat * 0.5 * (p + q) + fall * (q + (t.d - q) / 3.0);
  return moment / (rise + flat + fall);
}

// One rule X0 -> Y0 with a triangular input on [-1, 1], so that input x fires it at 1 - |x|.
MamdaniRuleBase single_rule(Trapezoid output_term, Universe output_universe) {
  return MamdaniRuleBase(variable("X", {.min = -1.0, .max = 1.0}, {triangle(-1.0, 0.0, 1.0)}),
                         variable("Y", output_universe, {output_term}), {{0, 0}});
}

TEST(MamdaniRuleBase, CentroidOfOneClippedTriangleIsItsClosedForm) {
  const Trapezoid t = triangle(0.0, 1.0, 3.0);
  const MamdaniRuleBase rb = single_rule(t, {.min = -1.0, .max = 4.0});
  // w = 1/2 by hand: rise 1/8 about 1/3, plateau 3/4 about 5/4, fall 1/4 about 7/3 -> 25/18.
  EXPECT_NEAR(rb.evaluate(0.5), 25.0 / 18.0, 1e-15);
  for (const double x : {0.0, 0.1, -0.3, 0.5, 0.77, -0.999, 0.999999}) {
    const double w = rb.input().terms[0](x);
    EXPECT_NEAR(rb.evaluate(x), clipped_trapezoid_centroid(t, w), 1e-14) << "x = " << x;
  }
  EXPECT_NEAR(rb.evaluate(0.0), 4.0 / 3.0, 1e-15);  // the unclipped triangle: (0 + 1 + 3) / 3
}

TEST(MamdaniRuleBase, CentroidOfOneClippedTrapezoidWithAVerticalEdgeIsItsClosedForm) {
  const Trapezoid t{.a = -0.5, .b = -0.5, .c = 0.25, .d = 2.0};
  const MamdaniRuleBase rb = single_rule(t, {.min = -1.0, .max = 3.0});
  for (const double x : {0.0, 0.2, -0.6, 0.9}) {
    const double w = rb.input().terms[0](x);
    EXPECT_NEAR(rb.evaluate(x), clipped_trapezoid_centroid(t, w), 1e-14) << "x = " << x;
  }
}

TEST(MamdaniRuleBase, OutputSetIsCutAtItsUniverse) {
  // Triangle (-1, 1, 3) seen on [0, 3]: area 3/4 + 1, moment 5/12 + 5/3 -> 25/21.
  EXPECT_NEAR(single_rule(triangle(-1.0, 1.0, 3.0), {.min = 0.0, .max = 3.0}).evaluate(0.0),
              25.0 / 21.0, 1e-15);
  // A right shoulder zero at 2, one from 6, on [0, 4]: the triangle (2,0) (4,0) (4,1/2) -> 10/3;
  // clipped at 1/4 it is a ramp to 3 and a plateau to 4: area 3/8, moment 29/24 -> 29/9.
  const MamdaniRuleBase shoulder = single_rule(right_shoulder(2.0, 6.0), {.min = 0.0, .max = 4.0});
  EXPECT_NEAR(shoulder.evaluate(0.0), 10.0 / 3.0, 1e-15);
  EXPECT_NEAR(shoulder.evaluate(0.75), 29.0 / 9.0, 1e-15);
}

// Two rules whose clipped sets overlap: full triangle (0, 1, 2) and triangle (1, 2, 3) clipped at
// w2. Their edges 2 - y and y - 1 cross at y = 3/2, inside a breakpoint interval when w2 > 1/2.
MamdaniRuleBase two_overlapping_rules(double input_peak_of_second) {
  return MamdaniRuleBase(
      variable("X", {.min = -3.0, .max = 3.0},
               {triangle(-2.0, 0.0, 2.0), triangle(-3.0, input_peak_of_second, 5.0)}),
      variable("Y", {.min = 0.0, .max = 3.0}, {triangle(0.0, 1.0, 2.0), triangle(1.0, 2.0, 3.0)}),
      {{0, 0}, {1, 1}});
}

TEST(MamdaniRuleBase, CentroidOfTwoOverlappingClippedSetsIsTheHandComputedValue) {
  // At x = 0 the second rule fires at 3/4 (input triangle (-3, 1, 5)). Pieces of the envelope:
  // [0,1] y; [1,3/2] 2-y; [3/2,7/4] y-1; [7/4,9/4] 3/4; [9/4,3] 3-y.
  // Area 1/2 + 3/8 + 5/32 + 3/8 + 9/32 = 27/16; moment 1/3 + 11/24 + 49/192 + 3/4 + 45/64 = 5/2.
  const MamdaniRuleBase rb = two_overlapping_rules(1.0);
  ASSERT_EQ(rb.input().terms[1](0.0), 0.75);
  EXPECT_NEAR(rb.evaluate(0.0), 40.0 / 27.0, 1e-15);
  // With the second rule at 1/2 (input triangle (-3, 3, 5)) the crossing is a breakpoint:
  // Area 1/2 + 3/8 + 1/2 + 1/8 = 3/2; moment 1/3 + 11/24 + 1 + 1/3 = 17/8 -> 17/12.
  const MamdaniRuleBase at_half = two_overlapping_rules(3.0);
  ASSERT_EQ(at_half.input().terms[1](0.0), 0.5);
  EXPECT_NEAR(at_half.evaluate(0.0), 17.0 / 12.0, 1e-15);
}

TEST(MamdaniRuleBase, RulesSharingAConsequentAggregateByMax) {
  // Two rules into Y0 firing at 1/2 and 3/4 behave as one rule firing at 3/4.
  const auto output = variable("Y", {.min = 0.0, .max = 4.0}, {triangle(0.0, 1.0, 4.0)});
  const MamdaniRuleBase both(variable("X", {.min = -3.0, .max = 3.0},
                                      {triangle(-3.0, 3.0, 5.0), triangle(-3.0, 1.0, 5.0)}),
                             output, {{0, 0}, {1, 0}});
  const MamdaniRuleBase strongest(
      variable("X", {.min = -3.0, .max = 3.0}, {triangle(-3.0, 1.0, 5.0)}), output, {{0, 0}});
  EXPECT_EQ(both.evaluate(0.0), strongest.evaluate(0.0));
  EXPECT_NEAR(both.evaluate(0.0), clipped_trapezoid_centroid(triangle(0.0, 1.0, 4.0), 0.75), 1e-15);
}

TEST(MamdaniRuleBase, ReturnsTheDefaultOutputWhenNoRuleFires) {
  // A gap (-1, 1) between the two input terms.
  const MamdaniRuleBase rb(variable("X", {.min = -3.0, .max = 3.0},
                                    {triangle(-3.0, -2.0, -1.0), triangle(1.0, 2.0, 3.0)}),
                           variable("Y", {.min = -3.0, .max = 3.0},
                                    {triangle(-3.0, -2.0, -1.0), triangle(1.0, 2.0, 3.0)}),
                           {{0, 1}, {1, 0}}, 0.25);
  EXPECT_EQ(rb.default_output(), 0.25);
  for (const double x : {-1.0, -0.5, 0.0, 0.999, 1.0}) {
    EXPECT_EQ(rb.evaluate(x), 0.25) << "x = " << x;
    EXPECT_EQ(rb.evaluate_sampled(x, 1000), 0.25) << "x = " << x;
    EXPECT_EQ(rb.aggregated_membership(x, 2.0), 0.0);
  }
  EXPECT_EQ(rb.evaluate(nan), 0.25);
  EXPECT_EQ(rb.evaluate_sampled(nan, 10), 0.25);
  EXPECT_NEAR(rb.evaluate(-2.0), 2.0, 1e-15);  // outside the gap the rules work
}

TEST(MamdaniRuleBase, ClampsTheInputToItsUniverse) {
  const MamdaniRuleBase rb = two_overlapping_rules(1.0);
  EXPECT_EQ(rb.evaluate(3.0 + 1e-9), rb.evaluate(3.0));
  EXPECT_EQ(rb.evaluate(50.0), rb.evaluate(3.0));
  EXPECT_EQ(rb.evaluate(std::numeric_limits<double>::infinity()), rb.evaluate(3.0));
  EXPECT_EQ(rb.evaluate(-1e9), rb.evaluate(-3.0));
  EXPECT_EQ(rb.aggregated_membership(-1e9, 1.7), rb.aggregated_membership(-3.0, 1.7));
}

TEST(MamdaniRuleBase, AggregatedMembershipIsTheMaxOfTheClippedConsequents) {
  const MamdaniRuleBase rb = two_overlapping_rules(1.0);  // at x = 0: w = (1, 3/4)
  EXPECT_EQ(rb.aggregated_membership(0.0, 0.5), 0.5);
  EXPECT_EQ(rb.aggregated_membership(0.0, 1.0), 1.0);
  EXPECT_EQ(rb.aggregated_membership(0.0, 1.5), 0.5);   // the two edges cross
  EXPECT_EQ(rb.aggregated_membership(0.0, 2.0), 0.75);  // the second set, clipped
  EXPECT_EQ(rb.aggregated_membership(0.0, 2.75), 0.25);
  EXPECT_EQ(rb.aggregated_membership(0.0, -0.1), 0.0);  // outside the output universe
  EXPECT_EQ(rb.aggregated_membership(0.0, 3.1), 0.0);
}

// A random rule base on [-2, 2]: continuous terms (triangles, trapezoids, shoulders, some
// reaching past the universe) and wide input terms, so that many rules fire at once.
MamdaniRuleBase random_rule_base(std::mt19937& rng, std::size_t n_in, std::size_t n_out,
                                 bool vertical_edges) {
  std::uniform_real_distribution<double> centre(-2.5, 2.5);
  std::uniform_real_distribution<double> width(0.05, 1.5);
  std::uniform_int_distribution<int> kind(0, 3);
  const auto random_term = [&](double widen) {
    const double m = centre(rng);
    const double b = m - widen * width(rng);
    const double c = m + widen * width(rng) * (kind(rng) == 0 ? 0.0 : 1.0);
    const double a = vertical_edges && kind(rng) == 0 ? b : b - widen * width(rng);
    const double d = vertical_edges && kind(rng) == 0 ? c : c + widen * width(rng);
    switch (kind(rng)) {
      case 0:
        return left_shoulder(c, d);
      case 1:
        return right_shoulder(a, b);
      default:
        return Trapezoid{.a = a, .b = b, .c = c, .d = d};
    }
  };
  const auto random_variable = [&](const char* name, std::size_t n, double widen) {
    std::vector<Trapezoid> terms;
    while (terms.size() < n) {
      const Trapezoid t = random_term(widen);
      if (std::max(t.a, -2.0) < std::min(t.d, 2.0)) terms.push_back(t);  // overlaps [-2, 2]
    }
    return variable(name, {.min = -2.0, .max = 2.0}, std::move(terms));
  };
  auto in = random_variable("X", n_in, 3.0);
  auto out = random_variable("Y", n_out, 1.0);
  std::uniform_int_distribution<std::size_t> pick_in(0, n_in - 1);
  std::uniform_int_distribution<std::size_t> pick_out(0, n_out - 1);
  std::vector<Rule> rules;
  for (std::size_t i = 0; i < std::max(n_in, n_out); ++i)
    rules.push_back({pick_in(rng), pick_out(rng)});
  return MamdaniRuleBase(std::move(in), std::move(out), std::move(rules), -7.0);
}

TEST(MamdaniRuleBase, ExactCentroidMatchesAFineSampledCentroidOnRandomRuleBases) {
  // Continuous sets: the midpoint rule errs by O(h^2), h = 4 / 200000 = 2e-5, so far below 1e-8.
  std::mt19937 rng(7);
  int fired = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const std::size_t n_out = 2 + static_cast<std::size_t>(trial);
    const MamdaniRuleBase rb =
        random_rule_base(rng, 3 + static_cast<std::size_t>(trial) % 5, n_out, false);
    for (const double x : {-2.0, -1.3, -0.4, 0.0, 0.6, 1.5, 2.0}) {
      const double exact = rb.evaluate(x);
      if (exact == -7.0) continue;  // nothing fired
      ++fired;
      EXPECT_NEAR(exact, rb.evaluate_sampled(x, 200'000), 1e-8)
          << "trial " << trial << ", x = " << x;
      EXPECT_GE(exact, -2.0);
      EXPECT_LE(exact, 2.0);
    }
  }
  EXPECT_GT(fired, 60);  // the sweep did exercise the integrator
}

TEST(MamdaniRuleBase, ExactCentroidMatchesTheSampledOneWithVerticalEdgesToFirstOrder) {
  // A jump inside the universe costs the midpoint rule O(h), h = 2e-5 here.
  std::mt19937 rng(11);
  int fired = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const MamdaniRuleBase rb = random_rule_base(rng, 4, 6, true);
    for (const double x : {-1.5, -0.5, 0.25, 1.25}) {
      const double exact = rb.evaluate(x);
      if (exact == -7.0) continue;
      ++fired;
      EXPECT_NEAR(exact, rb.evaluate_sampled(x, 200'000), 1e-5)
          << "trial " << trial << ", x = " << x;
    }
  }
  EXPECT_GT(fired, 20);
}

TEST(MamdaniRuleBase, SampledCentroidConvergesQuadraticallyForContinuousSets) {
  // Midpoints integrate lines exactly; only the few cells holding a kink err, by O(h^2) each, so
  // the worst error over a sweep of inputs falls about a hundredfold per tenfold resolution.
  std::mt19937 rng(3);
  const MamdaniRuleBase rb = random_rule_base(rng, 5, 7, false);
  std::vector<double> worst;
  for (const int n : {100, 1000, 10000}) {
    double e = 0.0;
    for (int i = 0; i <= 40; ++i) {
      const double x = -2.0 + 0.1 * i;
      e = std::max(e, std::abs(rb.evaluate_sampled(x, n) - rb.evaluate(x)));
    }
    const double h = 4.0 / n;
    EXPECT_LT(e, 1.0 * h * h) << "N = " << n;
    worst.push_back(e);
  }
  for (std::size_t i = 0; i + 1 < worst.size(); ++i) {
    const double order = std::log10(worst[i] / worst[i + 1]);
    EXPECT_GT(order, 1.75);
    EXPECT_LT(order, 2.25);
  }
}

TEST(MamdaniRuleBase, ResultDoesNotDependOnTheOrderOfTheRules) {
  std::mt19937 rng(5);
  const MamdaniRuleBase rb = random_rule_base(rng, 6, 9, false);
  std::vector<Rule> reversed(rb.rules().rbegin(), rb.rules().rend());
  const MamdaniRuleBase other(rb.input(), rb.output(), reversed, rb.default_output());
  for (int i = 0; i <= 80; ++i) {
    const double x = -2.0 + 0.05 * i;
    EXPECT_NEAR(rb.evaluate(x), other.evaluate(x), 1e-13) << "x = " << x;
  }
}

TEST(MamdaniRuleBase, EvaluateAllocatesNothingEvenWithEveryTermFiring) {
  std::mt19937 rng(9);
  const MamdaniRuleBase rb =
      random_rule_base(rng, MamdaniRuleBase::max_terms, MamdaniRuleBase::max_terms, true);
  double sum = 0.0;
  const test::AllocationCounter counter;
  for (int i = 0; i <= 1000; ++i) sum += rb.evaluate(-2.5 + 0.005 * i);
  sum += rb.aggregated_membership(0.3, 0.1);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

std::string construction_error(const LinguisticVariable& in, const LinguisticVariable& out,
                               std::vector<Rule> rules, double default_output = 0.0) {
  return input_error_of([&] { (void)MamdaniRuleBase(in, out, std::move(rules), default_output); });
}

TEST(MamdaniRuleBase, ConstructorRejectsBadRulesAndNamesThem) {
  const auto in = variable("X", {.min = -1.0, .max = 1.0}, {triangle(-1.0, 0.0, 1.0)});
  const auto out = variable("Y", {.min = -1.0, .max = 1.0},
                            {triangle(-1.0, -0.5, 0.0), triangle(0.0, 0.5, 1.0)});
  EXPECT_THAT(construction_error(in, out, {}), HasSubstr("at least one rule"));
  EXPECT_THAT(construction_error(in, out, {{0, 0}, {1, 0}}),
              AllOf(HasSubstr("rule 1"), HasSubstr("input_term 1"), HasSubstr("'X'")));
  EXPECT_THAT(construction_error(in, out, {{0, 2}}),
              AllOf(HasSubstr("rule 0"), HasSubstr("output_term 2"), HasSubstr("< 2")));
  EXPECT_THAT(construction_error(in, out, {{0, 0}}, nan),
              AllOf(HasSubstr("default_output"), HasSubstr("nan")));
  EXPECT_NO_THROW((void)MamdaniRuleBase(in, out, {{0, 0}, {0, 1}}));
}

TEST(MamdaniRuleBase, ConstructorValidatesBothVariablesAndTheirCapacity) {
  const auto in = variable("X", {.min = -1.0, .max = 1.0}, {triangle(-1.0, 0.0, 1.0)});
  auto out = variable("Y", {.min = -1.0, .max = 1.0}, {triangle(-1.0, 0.0, 1.0)});
  out.terms[0] = {.a = 1.0, .b = 0.0, .c = 0.0, .d = 2.0};
  EXPECT_THAT(construction_error(in, out, {{0, 0}}),
              AllOf(HasSubstr("'Y'"), HasSubstr("term 'Y0'")));
  const std::vector<Trapezoid> many(MamdaniRuleBase::max_terms + 1, triangle(-1.0, 0.0, 1.0));
  EXPECT_THAT(construction_error(variable("X", {.min = -1.0, .max = 1.0}, many), in, {{0, 0}}),
              AllOf(HasSubstr("'X'"), HasSubstr("at most 16 terms, got 17")));
  const std::vector<Trapezoid> full(MamdaniRuleBase::max_terms, triangle(-1.0, 0.0, 1.0));
  EXPECT_NO_THROW((void)MamdaniRuleBase(variable("X", {.min = -1.0, .max = 1.0}, full), in,
                                        {{MamdaniRuleBase::max_terms - 1, 0}}));
}

TEST(MamdaniRuleBase, SampledEvaluationRejectsAResolutionBelowOne) {
  const MamdaniRuleBase rb = two_overlapping_rules(1.0);
  EXPECT_THAT(input_error_of([&] { (void)rb.evaluate_sampled(0.0, 0); }),
              AllOf(HasSubstr("resolution"), HasSubstr("got 0")));
  EXPECT_NEAR(rb.evaluate_sampled(0.0, 1), 1.5, 1e-15);  // one midpoint: the universe's centre
}

}  // namespace
}  // namespace fsmc::fuzzy
