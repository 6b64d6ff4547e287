// RuleBaseSmc, the fuzzy law with a rule base from a file, and scaled_diagonal_rule_base, the
// diagonal one with its scalings folded in (what `export --format fll|fis` writes). References:
// FuzzySmc's closed form of the centroid (fuzzy_diagonal.cpp), which shares no code with the
// generic exact centroid of MamdaniRuleBase.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "fsmc/core/rule_base_smc.hpp"
#include "support/allocation_counter.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

const ThirdOrderPlant model{.a0 = 0.0, .a1 = 121076.0, .a2 = 476.674, .b0 = 3007.48};

TEST(ScaledDiagonalRuleBase, IsFuzzySmcsSwitchingTerm) {
  for (const FuzzySmcGains& g : {FuzzySmcGains{}, FuzzySmcGains{.k = 0.0, .input_scale = 0.37, .output_scale = 0.52, .spread_alpha = 1.3},
                                 FuzzySmcGains{.k = 0.0, .input_scale = 40.0, .output_scale = 7.0, .spread_alpha = 0.5}}) {
    const FuzzySmc law(model, g);
    const fuzzy::MamdaniRuleBase rb = scaled_diagonal_rule_base(g);
    EXPECT_DOUBLE_EQ(rb.input().universe.max, 3.0 / g.input_scale);
    EXPECT_DOUBLE_EQ(rb.output().universe.max, 3.0 * g.output_scale);
    double worst = 0.0;
    const double reach = 4.0 / g.input_scale;
    for (int i = 0; i <= 20000; ++i) {
      const double s = -reach + 2.0 * reach * i / 20000;
      worst = std::max(worst, std::abs(rb.evaluate(s) - law.fuzzy_term(s)));
    }
    // Two exact centroids, one generic and one closed form, on vertices rounded once each.
    EXPECT_LE(worst, 2e-15 * 3.0 * g.output_scale) << "alpha " << g.spread_alpha;
  }
}

TEST(ScaledDiagonalRuleBase, RefusesAZeroOutputScale) {
  EXPECT_THAT(test::input_error_of([] { (void)scaled_diagonal_rule_base({.output_scale = 0.0}); }),
              ::testing::HasSubstr("fuzzy.output_scale must be finite and > 0"));
}

TEST(RuleBaseSmc, IsTheEquivalentControlMinusKsPlusTheRuleBaseAndAllocatesNothing) {
  const FuzzySmcGains g{.surface = {.c0 = 12345.678, .c1 = 201.5}, .k = 0.05, .input_scale = 0.37,
                        .output_scale = 0.52, .spread_alpha = 1.3};
  auto rb = std::make_shared<const fuzzy::MamdaniRuleBase>(scaled_diagonal_rule_base(g));
  RuleBaseSmc law(model, g, rb);
  ControlInput in;
  in.reference = {.position = 0.1, .velocity = 0.2, .acceleration = 1.5, .jerk = 30.0};
  in.state = Eigen::Vector3d(0.1001, 0.19, 1.7);
  const double s = g.surface(tracking_error(in));
  const test::AllocationCounter counter;
  const ControlOutput out = law.compute(in);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(out.surface, s);
  EXPECT_DOUBLE_EQ(out.u, equivalent_control(model, g.surface, in) - g.k * s + rb->evaluate(s));
  const auto copy = law.clone();
  EXPECT_EQ(copy->compute(in).u, out.u);
  EXPECT_EQ(copy->name(), "fuzzy");
}

}  // namespace
}  // namespace fsmc
