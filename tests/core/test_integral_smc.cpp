// The integral sliding mode (integral_smc.hpp) against what its derivation says: with ci = 0 it
// is the boundary-layer law to the bit; a constant disturbance leaves the boundary law the error
// d / (b0 (k + (epsilon + D/b0)/phi) c0) for good, which the integral removes; its integral is the
// rectangle rule, and stops while the command is beyond the limit in the direction e pushes it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "fsmc/core/integral_smc.hpp"
#include "fsmc/core/simulation.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "leg_fixture.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kH = 1e-3;

IntegralSmcGains gains_with(double ci) {
  IntegralSmcGains g;
  g.ci = ci;
  return g;
}

ControlInput random_input(std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ControlInput in;
  in.reference = {.position = unit(random), .velocity = unit(random), .acceleration = 10 * unit(random),
                  .jerk = 100 * unit(random)};
  in.state = Eigen::Vector3d(in.reference.position + 1e-3 * unit(random), in.reference.velocity + 0.05 * unit(random),
                             in.reference.acceleration + 2.0 * unit(random));
  return in;
}

TEST(IntegralSmc, WithoutItsIntegralItIsTheBoundaryLawToTheBit) {
  const ThirdOrderPlant model = test::paper_plant();
  const IntegralSmcGains g = gains_with(0.0);
  IntegralSmc integral(model, g, kH);
  BoundaryLayerSmc boundary(model, {.surface = g.surface, .k = g.k, .epsilon = g.epsilon,
                                    .disturbance_bound = g.disturbance_bound, .phi = g.phi});
  std::mt19937_64 random(7);
  for (int i = 0; i < 1000; ++i) {
    const ControlInput in = random_input(random);
    const ControlOutput a = integral.compute(in), b = boundary.compute(in);
    ASSERT_EQ(a.u, b.u) << i;
    ASSERT_EQ(a.surface, b.surface) << i;
  }
}

TEST(IntegralSmc, ItsIntegralIsTheRectangleRuleOfTheError) {
  // S_I = S + ci I with I summed after each command: a constant input moves S_I by ci e h a step.
  const double ci = 2e5;
  IntegralSmc law(test::paper_plant(), gains_with(ci), kH);
  ControlInput in;
  in.state = Eigen::Vector3d(2e-4, 0.0, 0.0);
  const double s0 = law.compute(in).surface;
  EXPECT_DOUBLE_EQ(s0, law.gains().surface.c0 * 2e-4);
  for (int k = 1; k <= 5; ++k) EXPECT_NEAR(law.compute(in).surface, s0 + k * ci * 2e-4 * kH, 1e-12 * s0);
  law.reset();
  EXPECT_DOUBLE_EQ(law.compute(in).surface, s0);
}

TEST(IntegralSmc, ItsIntegralStopsWhileTheCommandIsBeyondTheLimitInTheDirectionTheErrorPushes) {
  // An error e > 0 drives u down: beyond -10 V it is not summed; e < 0 beyond +10 V neither.
  IntegralSmc law(test::paper_plant(), gains_with(2e5), kH, 10.0);
  ControlInput in;
  in.state = Eigen::Vector3d(0.05, 0.0, 0.0);
  const ControlOutput low = law.compute(in);
  ASSERT_LT(low.u, -10.0);
  EXPECT_EQ(law.compute(in).surface, low.surface);
  in.state = Eigen::Vector3d(-0.05, 0.0, 0.0);
  const ControlOutput high = law.compute(in);
  ASSERT_GT(high.u, 10.0);
  EXPECT_EQ(law.compute(in).surface, high.surface);
  // Beyond -10 V with e < 0 (the rate's share of S pushes u down), summing e pulls u back in.
  law.reset();
  in.state = Eigen::Vector3d::Zero();
  in.reference = {.position = 1e-4, .velocity = -0.5};  // e = -1e-4 rad, e' = 0.5 rad/s
  const ControlOutput pulled = law.compute(in);
  ASSERT_LT(pulled.u, -10.0);
  EXPECT_NEAR(law.compute(in).surface, pulled.surface + 2e5 * -1e-4 * kH, 1e-12 * std::abs(pulled.surface));
}

//! The leg at rest at y = 0 under a constant disturbance from t = 0: the error at the end.
double final_error(Controller& law, double d0) {
  const std::vector<JointReference> hold(2001);  // 2 s of y_d = 0
  SimulationOptions options;
  options.sample_time_s = kH;
  options.u_max_v = kInf;
  LegTrace trace;
  simulate_leg(DiscretePlant::discretise(test::paper_plant(), kH), Disturbance({StepDisturbance{.amplitude = d0}}),
               law, hold, options, 0, trace);
  return trace.error.back();
}

TEST(IntegralSmc, RemovesTheErrorAConstantDisturbanceLeavesTheBoundaryLaw) {
  const ThirdOrderPlant model = test::paper_plant();
  const IntegralSmcGains g = gains_with(2e5);
  const double d0 = 500.0;  // rad/s^3, inside the layer's reach
  BoundaryLayerSmc boundary(model, {.surface = g.surface, .k = g.k, .epsilon = g.epsilon,
                                    .disturbance_bound = g.disturbance_bound, .phi = g.phi});
  IntegralSmc integral(model, g, kH);
  // Inside the layer S' = -b0 (k + switching / phi) S + d, so S settles at d / (b0 kappa), and
  // with e' = e'' = 0 the error at S / c0.
  const double kappa = g.k + (g.epsilon + g.disturbance_bound / model.b0) / g.phi;
  const double boundary_error = d0 / (model.b0 * kappa * g.surface.c0);
  EXPECT_NEAR(final_error(boundary, d0), boundary_error, 0.02 * boundary_error);
  EXPECT_LT(std::abs(final_error(integral, d0)), 1e-3 * boundary_error);
}

TEST(IntegralSmc, RejectsGainsOutsideTheirRulesByName) {
  IntegralSmcGains g;
  g.ci = -1.0;
  EXPECT_THAT(test::input_error_of([&] { validate(g); }), HasSubstr("integral.ci"));
  g = {};
  g.phi = 0.0;
  EXPECT_THAT(test::input_error_of([&] { validate(g, "controllers.integral"); }), HasSubstr("controllers.integral.phi"));
  EXPECT_THAT(test::input_error_of([&] { IntegralSmc(test::paper_plant(), {}, 0.0); }),
              HasSubstr("integral.sample_time_s"));
}

}  // namespace
}  // namespace fsmc
