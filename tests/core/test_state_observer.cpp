#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/simulation.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "fsmc/core/state_observer.hpp"
#include "leg_fixture.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

TEST(Encoder, RoundsToTheQuantumAndIsReproducible) {
  Encoder exact({.quantisation_rad = 0.01}, 1);
  EXPECT_DOUBLE_EQ(exact.measure(0.123), 0.12);
  EXPECT_DOUBLE_EQ(exact.measure(-0.126), -0.13);
  Encoder a({.noise_rad = 1e-3}, 7), b({.noise_rad = 1e-3}, 7), c({.noise_rad = 1e-3}, 8);
  double mean = 0.0, square = 0.0, differs = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = a.measure(0.0);
    EXPECT_EQ(x, b.measure(0.0));
    differs += std::abs(x - c.measure(0.0));
    mean += x / n;
    square += x * x / n;
  }
  EXPECT_NEAR(mean, 0.0, 4 * 1e-3 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(square), 1e-3, 0.03e-3);  // the noise has the standard deviation asked for
  EXPECT_GT(differs, 0.0);
}

//! Runs the observer beside its own model plant under a constant disturbance for 3 s; returns the
//! last estimate (y, y', y'', d) and the true (y, y', y'', d).
std::pair<Eigen::Vector4d, Eigen::Vector4d> observe(const PositionSensing& sensing) {
  const ThirdOrderPlant plant = test::paper_plant();
  const double h = 1e-3;
  StateObserver observer(plant, h, sensing);
  Encoder encoder(sensing, 3);
  const DiscretePlant discrete = DiscretePlant::discretise(plant, h);
  Eigen::Vector3d x(0.2, 0.05, 0.0);
  observer.reset(Eigen::Vector3d(0.2, 0.0, 0.0));  // wrong speed, unknown d
  const double d = 800.0;
  Eigen::Vector3d estimate;
  for (int k = 0; k < 3000; ++k) {
    estimate = observer.correct(encoder.measure(x[0]));
    const double u = 0.1 * std::sin(0.01 * k);
    observer.predict(u);
    if (k + 1 < 3000) x = discrete.step(x, u, d, d, d);
  }
  return {Eigen::Vector4d(estimate[0], estimate[1], estimate[2], observer.disturbance_estimate()),
          Eigen::Vector4d(x[0], x[1], x[2], d)};
}

TEST(StateObserver, RecoversTheStateAndTheDisturbanceFromAnExactAngle) {
  const auto [estimate, truth] = observe({});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(estimate[i], truth[i], 1e-6 * (1.0 + std::abs(truth[i]))) << i;
}

TEST(StateObserver, WhiteNoiseOnTheAngleLeavesASmallSpeedError) {
  const auto [estimate, truth] = observe({.noise_rad = 1e-6});
  EXPECT_NEAR(estimate[0], truth[0], 5e-6);
  EXPECT_NEAR(estimate[1], truth[1], 2e-3);
  EXPECT_NEAR(estimate[3], truth[3], 0.25 * truth[3]);
}

TEST(StateObserver, APositionOnlyLoopStillTracksToAFewEncoderQuanta) {
  const ThirdOrderPlant plant = test::paper_plant();
  const double h = 1e-3;
  const auto reference = test::sinusoid_reference(0.1, 2.0, 2.0, h);
  const Disturbance d({SinusoidDisturbance{.amplitude = 500.0, .frequency_hz = 1.0}});
  BoundaryLayerSmc law(plant, {.surface = {.c0 = 400, .c1 = 40}, .k = 0.05, .epsilon = 0.05,
                               .disturbance_bound = 500, .phi = 5.0});
  SimulationOptions o;
  o.u_max_v = std::numeric_limits<double>::infinity();
  LegTrace exact, sensed;
  simulate_leg(DiscretePlant::discretise(plant, h), d, law, reference, o, 1, exact);
  o.sensing = PositionSensing{.quantisation_rad = 4.79e-5, .noise_rad = 1e-5};
  simulate_leg(DiscretePlant::discretise(plant, h), d, law, reference, o, 1, sensed);
  double max_exact = 0.0, max_sensed = 0.0;
  for (std::size_t k = 0; k < exact.error.size(); ++k) {
    max_exact = std::max(max_exact, std::abs(exact.error[k]));
    max_sensed = std::max(max_sensed, std::abs(sensed.error[k]));
  }
  // Measurement costs accuracy, but the loop still tracks to a few encoder quanta.
  EXPECT_LT(std::abs(max_sensed - max_exact), 10 * 4.79e-5);
  EXPECT_NE(sensed.u, exact.u);
}

TEST(StateObserver, CorrectAndPredictAllocateNothing) {
  StateObserver observer(test::paper_plant(), 1e-3, {.noise_rad = 1e-5});
  Encoder encoder({.noise_rad = 1e-5}, 1);
  test::AllocationCounter counter;
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) {
    sum += observer.correct(encoder.measure(0.01 * k))[1];
    observer.predict(0.1);
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(PositionSensing, ValidationNamesTheField) {
  EXPECT_THAT([] { validate(PositionSensing{.noise_rad = -1.0}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("sensing.noise_rad")));
}

}  // namespace
}  // namespace fsmc
