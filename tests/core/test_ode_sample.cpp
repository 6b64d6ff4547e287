// The one-sample integrator of the nonlinear truths against closed-form solutions: a first-order
// lag forced by the sample's quadratic disturbance and its step (solved by hand below), a harmonic
// oscillator over a thousand samples, and integrators of three inputs whose steps split the sample
// at different instants (dopri5 integrates a quadratic exactly, so only the split can be wrong).
#include "fsmc/core/ode_sample.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/allocation_counter.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

using State1 = std::array<double, 1>;

//! x' = -x + d(tau): the lag the tests solve by hand.
struct Lag {
  SampleInput input;
  double h = 0.0;
  void operator()(const State1& x, State1& dx, double tau, double piece_start) const {
    dx[0] = -x[0] + disturbance_on_piece(input, tau, h, piece_start);
  }
};

//! Solution of x' = -x + q(tau), q = alpha + beta tau + gamma tau^2, from x(0) = x0, plus a step S
//! from tau_s on: x_p = (alpha - beta + 2 gamma) + (beta - 2 gamma) tau + gamma tau^2 solves the
//! forced equation (substitute: x_p' + x_p = q), the rest decays as e^-tau, and the step adds
//! S (1 - e^-(tau - tau_s)).
double lag_solution(double alpha, double beta, double gamma, double x0, double step, double tau_s, double tau) {
  const auto particular = [&](double t) { return (alpha - beta + 2.0 * gamma) + (beta - 2.0 * gamma) * t + gamma * t * t; };
  double x = particular(tau) + (x0 - particular(0.0)) * std::exp(-tau);
  if (tau >= tau_s) x += step * (1.0 - std::exp(-(tau - tau_s)));
  return x;
}

//! The quadratic's coefficients from its three samples at 0, h/2, h (the Lagrange form expanded).
std::array<double, 3> quadratic_coefficients(const SampleInput& in, double h) {
  const double c1 = (-3.0 * in.d_start + 4.0 * in.d_mid - in.d_end) / h;
  const double c2 = (2.0 * in.d_start - 4.0 * in.d_mid + 2.0 * in.d_end) / (h * h);
  return {in.d_start, c1, c2};
}

TEST(OdeSample, LagForcedByTheQuadraticMatchesItsClosedForm) {
  const double h = 0.8;  // a long sample: the controller takes many steps
  Lag lag{.input = {.d_start = 0.3, .d_mid = -0.2, .d_end = 0.9}, .h = h};
  State1 x{1.5};
  const std::size_t steps = integrate_sample(lag, x, lag.input, h);
  const auto [a, b, g] = quadratic_coefficients(lag.input, h);
  const double expected = lag_solution(a, b, g, 1.5, 0.0, h, h);
  EXPECT_NEAR(x[0], expected, 1e-9 * std::abs(expected));
  EXPECT_GT(steps, 1u);
}

TEST(OdeSample, AStepInsideTheSampleIsIntegratedFromItsInstantOn) {
  const double h = 0.8;
  const double tau_s = 0.3137;
  Lag lag{.input = {.d_start = 0.3, .d_mid = -0.2, .d_end = 0.9, .step_offset_s = tau_s, .step_size = 2.0},
          .h = h};
  State1 x{1.5};
  integrate_sample(lag, x, lag.input, h);
  const auto [a, b, g] = quadratic_coefficients(lag.input, h);
  const double expected = lag_solution(a, b, g, 1.5, 2.0, tau_s, h);
  EXPECT_NEAR(x[0], expected, 1e-9 * std::abs(expected));
  // Far above the tolerance: the same step felt from tau = 0 would end 0.33 higher.
  EXPECT_GT(std::abs(expected - lag_solution(a, b, g, 1.5, 2.0, 0.0, h)), 0.3);
}

TEST(OdeSample, HarmonicOscillatorOverAThousandSamplesKeepsPhaseAndAmplitude) {
  // x'' = -omega^2 x from (1, 0): x = cos(omega t). 50 Hz at 1 kHz, 1 s: 50 periods.
  const double omega = 2.0 * std::numbers::pi * 50.0;
  const double h = 1e-3;
  auto oscillator = [omega](const std::array<double, 2>& x, std::array<double, 2>& dx, double, double) {
    dx = {x[1], -omega * omega * x[0]};
  };
  std::array<double, 2> x{1.0, 0.0};
  const int samples = 1000;
  for (int k = 0; k < samples; ++k) integrate_sample(oscillator, x, SampleInput{}, h);
  const double t = samples * h;
  EXPECT_NEAR(x[0], std::cos(omega * t), 1e-7);
  EXPECT_NEAR(x[1] / omega, -std::sin(omega * t), 1e-7);
}

TEST(OdeSample, ThreeInputsSplitTheSampleAtEachOfTheirSteps) {
  // x_j' = d_j(tau), integrators: x_j(h) = h (d_start + 4 d_mid + d_end) / 6 (Simpson is exact on
  // a quadratic) + S_j (h - tau_j). dopri5 is exact on polynomials of degree <= 4, so the error
  // is rounding unless a piece straddles a step.
  const double h = 1e-3;
  const std::array<SampleInput, 3> inputs{
      SampleInput{.d_start = 1.0, .d_mid = 2.0, .d_end = 0.5, .step_offset_s = 0.4e-3, .step_size = 3.0},
      SampleInput{.d_start = -1.0, .d_mid = 0.0, .d_end = 1.0, .step_offset_s = 0.4e-3, .step_size = -2.0},
      SampleInput{.d_start = 0.2, .d_mid = 0.1, .d_end = 0.4, .step_offset_s = 0.9e-3, .step_size = 5.0}};
  auto integrators = [&](const std::array<double, 3>&, std::array<double, 3>& dx, double tau, double start) {
    for (std::size_t j = 0; j < 3; ++j) dx[j] = disturbance_on_piece(inputs[j], tau, h, start);
  };
  std::array<double, 3> x{0.0, 0.0, 0.0};
  integrate_sample(integrators, x, inputs, h);
  for (std::size_t j = 0; j < 3; ++j) {
    const SampleInput& in = inputs[j];
    const double expected =
        h * (in.d_start + 4.0 * in.d_mid + in.d_end) / 6.0 + in.step_size * (h - in.step_offset_s);
    EXPECT_NEAR(x[j], expected, 1e-16) << "input " << j;
  }
}

TEST(OdeSample, StepsAtOrOutsideTheSampleBoundsDoNotSplitIt) {
  // A step at tau = 0 is already in d_start and one at tau >= h belongs to the next sample: the
  // contract's two edge cases add nothing here.
  const double h = 1e-3;
  for (const double offset : {0.0, h, 2.0 * h}) {
    const SampleInput in{.d_start = 1.0, .d_mid = 1.0, .d_end = 1.0, .step_offset_s = offset, .step_size = 7.0};
    auto integrator = [&](const State1&, State1& dx, double tau, double start) {
      dx[0] = disturbance_on_piece(in, tau, h, start);
    };
    State1 x{0.0};
    integrate_sample(integrator, x, in, h);
    EXPECT_NEAR(x[0], h, 1e-18) << "offset " << offset;
  }
}

TEST(OdeSample, IntegratingASampleAllocatesNothing) {
  Lag lag{.input = {.d_start = 0.3, .d_mid = -0.2, .d_end = 0.9, .step_offset_s = 2e-4, .step_size = 1.0},
          .h = 1e-3};
  State1 x{0.5};
  test::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) integrate_sample(lag, x, lag.input, lag.h);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(x[0]));
}

TEST(OdeSample, ValidationNamesTheField) {
  using ::testing::HasSubstr;
  EXPECT_THAT(test::input_error_of([] { validate(OdeSampleOptions{.absolute_tolerance = 0.0}); }),
              HasSubstr("integration.absolute_tolerance"));
  EXPECT_THAT(test::input_error_of([] { validate(OdeSampleOptions{.relative_tolerance = -1.0}, "truth"); }),
              HasSubstr("truth.relative_tolerance"));
  EXPECT_THAT(test::input_error_of([] { validate(OdeSampleOptions{.first_step_fraction = 1.5}); }),
              HasSubstr("integration.first_step_fraction"));
  EXPECT_NO_THROW(validate(OdeSampleOptions{}));
}

}  // namespace
}  // namespace fsmc
