#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fsmc/core/errors.hpp"
#include "fsmc/tuning/cases.hpp"
#include "support/input_error.hpp"
#include "support/option_table_checks.hpp"

namespace fsmc::tuning {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> names(const std::vector<TuningCase>& cases) {
  std::vector<std::string> n;
  for (const TuningCase& c : cases) n.push_back(c.name);
  return n;
}

TEST(RobustCases, AreTheNominalTheTwoModelCornersTheLargerDisturbanceAndTheNoise) {
  const Scenario nominal = Scenario::paper();
  const auto cases = robust_cases(nominal);
  EXPECT_THAT(names(cases), ElementsAre("nominal", "model_high", "model_low", "disturbance_x2", "noise"));
  // RobustCase indexes the set: what a caller finds at index_of(c) is case c.
  ASSERT_EQ(cases.size(), all_robust_cases.size());
  EXPECT_TRUE(cases[index_of(RobustCase::noise)].noise.active());
  EXPECT_EQ(cases[index_of(RobustCase::disturbance)].scenario.disturbance.bound(), 2.0 * nominal.disturbance.bound());
  EXPECT_EQ(cases[index_of(RobustCase::model_low)].scenario.model().b0, nominal.plant.b0 * 1.2);
  for (const TuningCase& c : cases) {
    // Only what the case is about differs: the simulated plant and the gains stay nominal.
    EXPECT_EQ(c.scenario.plant.b0, nominal.plant.b0) << c.name;
    EXPECT_EQ(c.scenario.gains.fuzzy.output_scale, nominal.gains.fuzzy.output_scale) << c.name;
  }
  EXPECT_FALSE(cases[0].scenario.controller_model);
  EXPECT_FALSE(cases[0].noise.active());
  const ThirdOrderPlant& p = nominal.plant;
  const ThirdOrderPlant high = cases[1].scenario.model();
  EXPECT_EQ(high.a1, p.a1 * 1.2);
  EXPECT_EQ(high.a2, p.a2 * 1.2);
  EXPECT_EQ(high.b0, p.b0 * 0.8);
  const ThirdOrderPlant low = cases[2].scenario.model();
  EXPECT_EQ(low.a1, p.a1 * 0.8);
  EXPECT_EQ(low.b0, p.b0 * 1.2);
  EXPECT_EQ(cases[3].scenario.disturbance.bound(), 2.0 * nominal.disturbance.bound());
  EXPECT_TRUE(cases[4].noise.active());
  EXPECT_EQ(cases[4].noise.position_rad, RobustSetOptions{}.noise.position_rad);
}

TEST(RobustCases, PerturbTheNominalModelWhenTheScenarioHasOne) {
  Scenario nominal = Scenario::paper();
  nominal.controller_model = ThirdOrderPlant{.a0 = 1.0, .a1 = 1e5, .a2 = 400.0, .b0 = 3000.0};
  const auto cases = robust_cases(nominal, {.model_error = 0.1, .disturbance_factor = 3.0});
  EXPECT_EQ(cases[1].scenario.model().a0, 1.0 * 1.1);
  EXPECT_EQ(cases[1].scenario.model().b0, 3000.0 * 0.9);
  EXPECT_EQ(cases[2].scenario.model().a2, 400.0 * 0.9);
  EXPECT_EQ(cases[3].name, "disturbance_x3");
}

TEST(PerturbedModel, ScalesTheDenominatorAndTheGainInOppositeDirections) {
  const ThirdOrderPlant p{.a0 = 1.0, .a1 = 100.0, .a2 = 10.0, .b0 = 50.0};
  const ThirdOrderPlant q = perturbed_model(p, 0.2);
  EXPECT_DOUBLE_EQ(q.a0, 1.2);
  EXPECT_DOUBLE_EQ(q.a1, 120.0);
  EXPECT_DOUBLE_EQ(q.a2, 12.0);
  EXPECT_DOUBLE_EQ(q.b0, 40.0);
  const ThirdOrderPlant r = perturbed_model(p, -0.4);
  EXPECT_DOUBLE_EQ(r.a1, 60.0);
  EXPECT_DOUBLE_EQ(r.b0, 70.0);
  EXPECT_THAT(test::input_error_of([&] { (void)perturbed_model(p, 1.0); }), HasSubstr("within (-1, 1)"));
  EXPECT_THAT(test::input_error_of([&] { (void)perturbed_model(p, NAN); }), HasSubstr("within (-1, 1)"));
}

TEST(ScaledDisturbance, IsExactlyTheFactorTimesTheSignalAtEveryTime) {
  const Disturbance d = Disturbance::paper_default();
  const Disturbance twice = scaled_disturbance(d, 2.0);
  // Doubling is exact in binary floating point, term by term and sum by sum.
  for (double t = 0.0; t < 12.0; t += 0.0137) EXPECT_EQ(twice(t), 2.0 * d(t)) << t;
  const Disturbance constant = scaled_disturbance(Disturbance({ConstantDisturbance{.value = -3.0}}), 1.5);
  EXPECT_EQ(constant(0.7), -4.5);
  EXPECT_EQ(constant.bound(), 4.5);
}

TEST(RobustCases, RejectOptionsOutOfRange) {
  const Scenario s = Scenario::paper();
  EXPECT_THAT(test::input_error_of([&] { (void)robust_cases(s, {.model_error = 1.0}); }),
              HasSubstr("robust.model_error must be < 1"));
  EXPECT_THAT(test::input_error_of([&] { (void)robust_cases(s, {.model_error = -0.1}); }),
              HasSubstr("robust.model_error"));
  EXPECT_THAT(test::input_error_of([&] { (void)robust_cases(s, {.disturbance_factor = 0.5}); }),
              HasSubstr("robust.disturbance_factor must be finite and >= 1"));
  RobustSetOptions o;
  o.noise.velocity_rad_s = std::nan("");
  EXPECT_THAT(test::input_error_of([&] { (void)robust_cases(s, o); }), HasSubstr("robust.noise.velocity_rad_s"));
}

// The tables of the robust set and its noise against their validate(): each field by its rule.
TEST(RobustCases, EveryOptionFieldIsCheckedByItsRule) {
  EXPECT_EQ(test::expect_each_field_refused_by_name(
                robust_set_option_fields, [](const RobustSetOptions& o) { validate(o); }, "robust"),
            2);
  EXPECT_EQ(test::expect_each_field_refused_by_name(
                measurement_noise_fields, [](const MeasurementNoise& n) { validate(n); }, "noise"),
            3);
  RobustSetOptions small;
  small.disturbance_factor = 0.5;  // keeps "> 0", not the set's ">= 1"
  EXPECT_EQ(test::input_error_of([&] { validate(small); }), "robust.disturbance_factor must be finite and >= 1, got 0.5");
  // The set in words follows the options: tune's --robust help says what it tunes on.
  EXPECT_EQ(robust_set_text(), "nominal, model +-20 %, disturbance x2, sensor noise");
  EXPECT_EQ(robust_set_text({.model_error = 0.1, .disturbance_factor = 3.0}),
            "nominal, model +-10 %, disturbance x3, sensor noise");
}

}  // namespace
}  // namespace fsmc::tuning
