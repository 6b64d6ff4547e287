#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fsmc/core/pid.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "leg_fixture.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;

//! Random but reproducible control inputs around a moving reference.
std::vector<ControlInput> random_inputs(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<ControlInput> inputs;
  for (int i = 0; i < count; ++i) {
    ControlInput in;
    in.time_s = 0.01 * i;
    in.reference = {.position = n(rng), .velocity = n(rng), .acceleration = 10 * n(rng), .jerk = 100 * n(rng)};
    in.state = Eigen::Vector3d(in.reference.position + 1e-3 * n(rng), in.reference.velocity + 1e-2 * n(rng),
                               in.reference.acceleration + 0.1 * n(rng));
    inputs.push_back(in);
  }
  return inputs;
}

//! y''' of the plant for state x and command u, without disturbance (eq. 2).
double third_derivative(const ThirdOrderPlant& p, const Eigen::Vector3d& x, double u) {
  return p.b0 * u - p.a2 * x[2] - p.a1 * x[1] - p.a0 * x[0];
}

TEST(SlidingSurface, IsTheWeightedSumOfTheErrorAndItsDerivatives) {
  const SlidingSurface surface{.c0 = 25.0, .c1 = 10.0};
  EXPECT_DOUBLE_EQ(surface({.position = 2.0, .velocity = -3.0, .acceleration = 7.0}), 7.0 - 30.0 + 50.0);
}

TEST(SlidingSurface, ValidationRequiresAHurwitzSurface) {
  EXPECT_NO_THROW(validate(SlidingSurface{.c0 = 1.0, .c1 = 1.0}));
  try {
    validate(SlidingSurface{.c0 = 0.0, .c1 = 1.0}, "controllers.classic.surface");
    FAIL() << "c0 = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("controllers.classic.surface.c0"));
  }
  EXPECT_THROW(validate(SlidingSurface{.c0 = 1.0, .c1 = -2.0}), InputError);
  EXPECT_THROW(validate(SlidingSurface{.c0 = NAN, .c1 = 1.0}), InputError);
}

TEST(EquivalentControl, HoldsTheSlidingVariableConstantOnTheModelPlant) {
  // S' = e''' + c1 e'' + c0 e' must vanish under u = u_eq when the model is the plant.
  const ThirdOrderPlant plant = test::paper_plant();
  const SlidingSurface surface{.c0 = 400.0, .c1 = 40.0};
  for (const ControlInput& in : random_inputs(50, 1)) {
    const double u = equivalent_control(plant, surface, in);
    const TrackingError e = tracking_error(in);
    const double e3 = third_derivative(plant, in.state, u) - in.reference.jerk;
    EXPECT_NEAR(e3 + surface.c1 * e.acceleration + surface.c0 * e.velocity, 0.0, 1e-9 * std::abs(in.reference.jerk) + 1e-9);
  }
}

TEST(ClassicSmc, ReachingPartIsLinearPlusSignedSwitchingOfEquationFour) {
  const ThirdOrderPlant plant = test::paper_plant();
  const ClassicSmcGains gains{.surface = {.c0 = 400, .c1 = 40}, .k = 0.3, .epsilon = 0.2, .disturbance_bound = 1500};
  ClassicSmc law(plant, gains);
  for (const ControlInput& in : random_inputs(50, 2)) {
    const ControlOutput out = law.compute(in);
    const double s = gains.surface(tracking_error(in));
    EXPECT_DOUBLE_EQ(out.surface, s);
    const double expected = -gains.k * s - (gains.epsilon + gains.disturbance_bound / plant.b0) * sign(s);
    EXPECT_NEAR(out.u - equivalent_control(plant, gains.surface, in), expected, 1e-12 * (1 + std::abs(out.u)));
  }
}

TEST(ClassicSmc, ReachingConditionHoldsForEveryDisturbanceBelowTheBound) {
  // eq. (3): with the exact model, S S' < 0 for all |d| < D whenever S != 0.
  const ThirdOrderPlant plant = test::paper_plant();
  const ClassicSmcGains gains{.surface = {.c0 = 400, .c1 = 40}, .k = 0.0, .epsilon = 0.0, .disturbance_bound = 1000};
  ClassicSmc law(plant, gains);
  for (const ControlInput& in : random_inputs(50, 3)) {
    const ControlOutput out = law.compute(in);
    const TrackingError e = tracking_error(in);
    for (double d : {-999.0, -500.0, 0.0, 500.0, 999.0}) {
      const double e3 = third_derivative(plant, in.state, out.u) + d - in.reference.jerk;
      const double s_dot = e3 + gains.surface.c1 * e.acceleration + gains.surface.c0 * e.velocity;
      EXPECT_LT(out.surface * s_dot, 0.0);
    }
  }
}

TEST(BoundaryLayerSmc, MatchesTheClassicLawOutsideTheLayerAndIsLinearInside) {
  const ThirdOrderPlant plant = test::paper_plant();
  const BoundaryLayerSmcGains gains{.surface = {.c0 = 400, .c1 = 40}, .k = 0.1, .epsilon = 0.1, .disturbance_bound = 2000, .phi = 2.0};
  BoundaryLayerSmc layer(plant, gains);
  ClassicSmc classic(plant, {.surface = gains.surface, .k = gains.k, .epsilon = gains.epsilon, .disturbance_bound = gains.disturbance_bound});
  const double switching = gains.epsilon + gains.disturbance_bound / plant.b0;
  for (const ControlInput& in : random_inputs(200, 4)) {
    const ControlOutput out = layer.compute(in);
    const double reaching = out.u - equivalent_control(plant, gains.surface, in);
    if (std::abs(out.surface) >= gains.phi) {
      EXPECT_NEAR(out.u, classic.compute(in).u, 1e-12 * (1 + std::abs(out.u)));
    } else {
      EXPECT_NEAR(reaching, -(gains.k + switching / gains.phi) * out.surface, 1e-12 * (1 + std::abs(out.u)));
    }
  }
}

TEST(FuzzySmc, ReachingPartIsTheScaledDiagonalControllerOfEquationSix) {
  const ThirdOrderPlant plant = test::paper_plant();
  const FuzzySmcGains gains{.surface = {.c0 = 400, .c1 = 40}, .k = 0.05, .input_scale = 0.5, .output_scale = 0.4, .spread_alpha = 1.0};
  FuzzySmc law(plant, gains);
  const fuzzy::MamdaniRuleBase flc = fuzzy::diagonal_rule_base(1.0);
  for (const ControlInput& in : random_inputs(100, 5)) {
    const ControlOutput out = law.compute(in);
    const double expected = -gains.k * out.surface + gains.output_scale * flc.evaluate(gains.input_scale * out.surface);
    EXPECT_NEAR(out.u - equivalent_control(plant, gains.surface, in), expected, 1e-12 * (1 + std::abs(out.u)));
  }
}

TEST(FuzzySmc, FuzzyTermOpposesTheSurfaceIsOddAndSaturates) {
  FuzzySmc law(test::paper_plant(), {.input_scale = 0.5, .output_scale = 0.4});
  EXPECT_DOUBLE_EQ(law.fuzzy_term(0.0), 0.0);
  for (double s : {0.1, 1.0, 3.0, 5.9, 6.0, 50.0}) {
    EXPECT_LT(law.fuzzy_term(s), 0.0);
    EXPECT_NEAR(law.fuzzy_term(-s), -law.fuzzy_term(s), 1e-12);
  }
  // Beyond |input_scale S| = 3 only SPB fires: the output is UMB's centroid, -(3 - 1/3).
  EXPECT_NEAR(law.fuzzy_term(6.0), -0.4 * (3.0 - 1.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(law.fuzzy_term(60.0), law.fuzzy_term(6.0));
}

TEST(SlidingModeLaws, ComputeAllocatesNothing) {
  const ThirdOrderPlant plant = test::paper_plant();
  ClassicSmc classic(plant, {});
  BoundaryLayerSmc layer(plant, {});
  FuzzySmc fuzzy_law(plant, {});
  const auto inputs = random_inputs(100, 6);
  test::AllocationCounter counter;
  double sum = 0.0;
  for (const ControlInput& in : inputs) sum += classic.compute(in).u + layer.compute(in).u + fuzzy_law.compute(in).u;
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(SlidingModeLaws, RejectInvalidGainsNamingTheField) {
  const ThirdOrderPlant plant = test::paper_plant();
  try {
    ClassicSmc law(plant, {.k = -1.0});
    FAIL() << "negative K accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("classic.k"));
  }
  EXPECT_THROW(BoundaryLayerSmc(plant, {.phi = 0.0}), InputError);
  EXPECT_THROW(FuzzySmc(plant, {.input_scale = 0.0}), InputError);
  EXPECT_THROW(FuzzySmc(plant, {.spread_alpha = -1.0}), InputError);
  EXPECT_THROW(ClassicSmc(ThirdOrderPlant{.b0 = 0.0}, {}), InputError);
}

TEST(Pid, IsProportionalIntegralDerivativeOnTheError) {
  const double h = 1e-3;
  Pid pid({.kp = 10.0, .ki = 100.0, .kd = 0.5}, h);
  ControlInput in;
  in.state = Eigen::Vector3d(0.02, 0.3, 0.0);  // e = 0.02, e' = 0.3 against a zero reference
  double integral = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double u = pid.compute(in).u;
    EXPECT_NEAR(u, -(10.0 * 0.02 + 100.0 * integral + 0.5 * 0.3), 1e-12);
    integral += 0.02 * h;
  }
  pid.reset();
  EXPECT_NEAR(pid.compute(in).u, -(10.0 * 0.02 + 0.5 * 0.3), 1e-12);
}

TEST(Pid, FreezesTheIntegralWhileSaturatedInTheDirectionItPushes) {
  const double h = 1e-3;
  Pid pid({.kp = 1000.0, .ki = 100.0, .kd = 0.0}, h, 1.0);
  ControlInput in;
  in.state = Eigen::Vector3d(0.01, 0.0, 0.0);  // u = -10 V: beyond the 1 V limit
  for (int k = 0; k < 100; ++k) (void)pid.compute(in);
  in.state[0] = 0.0;
  EXPECT_DOUBLE_EQ(pid.compute(in).u, 0.0) << "the integral wound up while saturated";
}

TEST(Pid, ClonesCarryTheirOwnIntegral) {
  Pid pid({.kp = 0.0, .ki = 1.0, .kd = 0.0}, 1.0);
  ControlInput in;
  in.state = Eigen::Vector3d(1.0, 0.0, 0.0);
  (void)pid.compute(in);
  auto copy = pid.clone();
  (void)copy->compute(in);
  (void)copy->compute(in);
  EXPECT_DOUBLE_EQ(pid.compute(in).u, -1.0);
  EXPECT_DOUBLE_EQ(copy->compute(in).u, -3.0);
}

}  // namespace
}  // namespace fsmc
