#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/metrics.hpp"
#include "fsmc/core/simulation.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "fsmc/core/super_twisting.hpp"
#include "leg_fixture.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

ControlInput input_with_error(double e) {
  ControlInput in;
  in.state = Eigen::Vector3d(e, 0.0, 0.0);
  return in;
}

TEST(SuperTwistingSmc, IsTheSquareRootTermPlusTheIntegralOfTheSign) {
  const ThirdOrderPlant plant = test::paper_plant();
  const SuperTwistingSmcGains gains{.surface = {.c0 = 100, .c1 = 20}, .k1 = 0.5, .k2 = 4.0};
  const double h = 1e-3;
  SuperTwistingSmc law(plant, gains, h);
  const ControlInput in = input_with_error(0.04);  // S = c0 e = 4
  double v = 0.0;
  for (int k = 0; k < 5; ++k) {
    const ControlOutput out = law.compute(in);
    EXPECT_DOUBLE_EQ(out.surface, 4.0);
    EXPECT_NEAR(out.u - equivalent_control(plant, gains.surface, in), -0.5 * 2.0 + v, 1e-12);
    v -= 4.0 * h;
  }
  law.reset();
  EXPECT_NEAR(law.compute(in).u - equivalent_control(plant, gains.surface, in), -1.0, 1e-12);
  EXPECT_THROW(SuperTwistingSmc(plant, {.k1 = -1.0}, h), InputError);
  EXPECT_THROW(SuperTwistingSmc(plant, {}, 0.0), InputError);
}

TEST(SuperTwistingSmc, KeepsItsIntegralWithinTheActuatorLimit) {
  // k1 = 0: u - u_eq is v alone, which -k2 sgn(S) h = -0.5 V a step would wind up without the clamp.
  SuperTwistingSmc law(test::paper_plant(), {.k1 = 0.0, .k2 = 500.0}, 1e-3, 2.0);
  const ControlInput in = input_with_error(1.0);
  const double eq = equivalent_control(test::paper_plant(), SlidingSurface{}, in);
  std::vector<double> v;
  for (int k = 0; k < 8; ++k) v.push_back(law.compute(in).u - eq);
  EXPECT_NEAR(v[0], 0.0, 1e-12);
  EXPECT_NEAR(v[1], -0.5, 1e-12);
  EXPECT_NEAR(v[4], -2.0, 1e-12);
  EXPECT_NEAR(v[7], -2.0, 1e-12);  // held at the limit, not -3.5
  // So the sign change acts at once: one step of +0.5 V from the limit.
  EXPECT_NEAR(law.compute(input_with_error(-1.0)).u - equivalent_control(test::paper_plant(), SlidingSurface{},
                                                                           input_with_error(-1.0)),
              -2.0, 1e-12);
  EXPECT_NEAR(law.compute(input_with_error(-1.0)).u - equivalent_control(test::paper_plant(), SlidingSurface{},
                                                                           input_with_error(-1.0)),
              -1.5, 1e-12);
  EXPECT_THROW(SuperTwistingSmc(test::paper_plant(), {}, 1e-3, 0.0), InputError);
}

TEST(SuperTwistingSmc, ClonesCarryTheirOwnIntegral) {
  SuperTwistingSmc law(test::paper_plant(), {.k1 = 0.0, .k2 = 1.0}, 1.0);
  const ControlInput in = input_with_error(1.0);
  (void)law.compute(in);
  auto copy = law.clone();
  (void)copy->compute(in);
  const double eq = equivalent_control(test::paper_plant(), SlidingSurface{}, in);
  EXPECT_NEAR(law.compute(in).u - eq, -1.0, 1e-9);
  EXPECT_NEAR(copy->compute(in).u - eq, -2.0, 1e-9);
}

//! max |S| over the second half of a disturbed run at sample time h.
double band(double h) {
  const ThirdOrderPlant plant = test::paper_plant();
  SuperTwistingSmc law(plant, {.surface = {.c0 = 400, .c1 = 40}, .k1 = 0.3, .k2 = 20.0}, h);
  const Disturbance d({SinusoidDisturbance{.amplitude = 1000.0, .frequency_hz = 1.0}});
  const auto reference = test::sinusoid_reference(0.1, 2.0, 2.0, h);
  SimulationOptions o;
  o.sample_time_s = h;
  o.u_max_v = std::numeric_limits<double>::infinity();
  o.initial_error = Eigen::Vector3d(1e-3, 0, 0);
  LegTrace trace;
  simulate_leg(DiscretePlant::discretise(plant, h), d, law, reference, o, 0, trace);
  double m = 0.0;
  for (std::size_t k = trace.surface.size() / 2; k < trace.surface.size(); ++k) m = std::max(m, std::abs(trace.surface[k]));
  return m;
}

TEST(SuperTwistingSmcClosedLoop, KeepsTheSurfaceInABandOfSecondOrderInTheSampleTime) {
  // The classic law's band is O(h); super-twisting's is O(h^2): halving h must divide it by ~4.
  const double b1 = band(1e-3);
  const double b2 = band(5e-4);
  const double b3 = band(2.5e-4);
  EXPECT_GT(std::log2(b1 / b2), 1.6);
  EXPECT_GT(std::log2(b2 / b3), 1.6);
}

TEST(SuperTwistingSmcClosedLoop, ChatteringStaysBoundedAsTheSampleTimeShrinksUnlikeTheClassicLaw) {
  // The classic law flips its full switching amplitude every sample: its variation per second grows
  // like 1/h. Super-twisting's command is continuous (its jumps are k1 sqrt(O(h^2)) + k2 h = O(h)),
  // so its variation per second tends to that of the smooth equivalent control.
  const ThirdOrderPlant plant = test::paper_plant();
  const Disturbance d({SinusoidDisturbance{.amplitude = 1000.0, .frequency_hz = 1.0}});
  auto chattering = [&](auto make, double h) {
    auto law = make(h);
    const auto reference = test::sinusoid_reference(0.1, 2.0, 2.0, h);
    SimulationOptions o;
    o.sample_time_s = h;
    o.u_max_v = std::numeric_limits<double>::infinity();
    LegTrace trace;
    simulate_leg(DiscretePlant::discretise(plant, h), d, law, reference, o, 0, trace);
    return leg_metrics(trace, h, o.u_max_v).chattering;
  };
  auto twisting = [&](double h) {
    return SuperTwistingSmc(plant, {.surface = {.c0 = 400, .c1 = 40}, .k1 = 0.3, .k2 = 20.0}, h);
  };
  auto classic = [&](double h) {
    (void)h;
    return ClassicSmc(plant, {.surface = {.c0 = 400, .c1 = 40}, .k = 0.1, .epsilon = 0.05, .disturbance_bound = 1000});
  };
  EXPECT_GT(chattering(classic, 2.5e-4) / chattering(classic, 1e-3), 3.0);
  EXPECT_LT(chattering(twisting, 2.5e-4) / chattering(twisting, 1e-3), 1.5);
}

TEST(SuperTwistingSmc, ComputeAllocatesNothing) {
  SuperTwistingSmc law(test::paper_plant(), {}, 1e-3);
  test::AllocationCounter counter;
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) sum += law.compute(input_with_error(1e-4 * k)).u;
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace fsmc
