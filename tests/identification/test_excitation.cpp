// The experiment inputs and the measurement noise: levels, switching, spectra-free invariants
// (balance, zero mean, unit variance) checked with fixed seeds, and reproducibility.
#include "support/enum_table_checks.hpp"
#include "fsmc/identification/excitation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "support/input_error.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;

TEST(Excitation, StepIsTheAmplitudeEverywhere) {
  const auto u = make_input({.kind = InputKind::step, .amplitude = 2.5}, 100, 1e-3);
  ASSERT_EQ(u.size(), 100u);
  EXPECT_TRUE(std::all_of(u.begin(), u.end(), [](double v) { return v == 2.5; }));
}

TEST(Excitation, PrbsHoldsEachLevelForWholeClockPeriodsAndIsBalanced) {
  const InputSignal s{.kind = InputKind::prbs, .amplitude = 0.5, .clock_period_s = 5e-3, .seed = 7};
  const auto u = make_input(s, 20000, 1e-3);
  std::size_t switches = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    ASSERT_EQ(std::abs(u[k]), 0.5);
    if (k > 0 && u[k] != u[k - 1]) {
      ++switches;
      EXPECT_EQ(k % 5, 0u) << "a switch between two clock ticks at sample " << k;
    }
  }
  // 4000 clock ticks of a maximal-length sequence: about half switch, the levels are balanced.
  EXPECT_NEAR(static_cast<double>(switches), 2000.0, 3.0 * std::sqrt(1000.0));
  const double mean = std::accumulate(u.begin(), u.end(), 0.0) / static_cast<double>(u.size());
  EXPECT_NEAR(mean, 0.0, 3.0 * 0.5 / std::sqrt(4000.0));
}

TEST(Excitation, PrbsIsReproducibleAndDependsOnTheSeed) {
  InputSignal s{.kind = InputKind::prbs, .clock_period_s = 2e-3, .seed = 1};
  const auto a = make_input(s, 500, 1e-3);
  EXPECT_EQ(a, make_input(s, 500, 1e-3));
  s.seed = 2;
  EXPECT_NE(a, make_input(s, 500, 1e-3));
}

TEST(Excitation, ChirpSweepsExponentiallyFromItsStartToItsEndFrequency) {
  // Successive zero crossings of sin(phase) are half a period apart: 1 / (2 dt) is the frequency at
  // their midpoint, which must follow f(t) = f0 (f1/f0)^(t/T) all along the sweep.
  const double h = 1e-4, duration = 2.0, f0 = 2.0, f1 = 50.0;
  const InputSignal s{.kind = InputKind::chirp, .amplitude = 1.0, .chirp_start_hz = f0, .chirp_end_hz = f1};
  const auto u = make_input(s, static_cast<std::size_t>(duration / h), h);
  std::vector<double> crossings;
  for (std::size_t k = 1; k < u.size(); ++k)
    if ((u[k - 1] < 0.0) != (u[k] < 0.0)) crossings.push_back(static_cast<double>(k) * h);
  ASSERT_GT(crossings.size(), 50u);
  for (std::size_t i = 1; i < crossings.size(); ++i) {
    const double middle = 0.5 * (crossings[i] + crossings[i - 1]);
    const double expected = f0 * std::pow(f1 / f0, middle / duration);
    EXPECT_NEAR(1.0 / (2.0 * (crossings[i] - crossings[i - 1])), expected, 0.03 * expected) << "at t = " << middle;
  }
  EXPECT_LE(*std::max_element(u.begin(), u.end()), 1.0);
  EXPECT_EQ(u[0], 0.0);
}

TEST(Excitation, ConstantFrequencyChirpIsASine) {
  const InputSignal s{.kind = InputKind::chirp, .amplitude = 3.0, .chirp_start_hz = 5.0, .chirp_end_hz = 5.0};
  const auto u = make_input(s, 1000, 1e-3);
  for (std::size_t k = 0; k < u.size(); k += 37)
    EXPECT_NEAR(u[k], 3.0 * std::sin(2.0 * std::numbers::pi * 5.0 * static_cast<double>(k) * 1e-3), 1e-12);
}

TEST(Excitation, GaussianNoiseHasTheAskedMomentsAndIsReproducible) {
  std::vector<double> y(40000, 0.0);
  add_noise(y, 2.0, 11);
  const double n = static_cast<double>(y.size());
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double var = 0.0, within_one = 0.0;
  for (double v : y) {
    var += (v - mean) * (v - mean) / (n - 1.0);
    within_one += std::abs(v) < 2.0 ? 1.0 : 0.0;
  }
  EXPECT_NEAR(mean, 0.0, 4.0 * 2.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(var), 2.0, 4.0 * 2.0 / std::sqrt(2.0 * n));
  EXPECT_NEAR(within_one / n, 0.6827, 4.0 * std::sqrt(0.6827 * 0.3173 / n));  // Gaussian, not uniform
  std::vector<double> again(40000, 0.0);
  add_noise(again, 2.0, 11);
  EXPECT_EQ(y, again);
}

TEST(Excitation, RmsOfAConstantIsItsMagnitude) {
  EXPECT_DOUBLE_EQ(rms({-3.0, 3.0, -3.0}), 3.0);
  EXPECT_EQ(rms({}), 0.0);
}

TEST(Excitation, NamesRoundTripAndBadSignalsAreRefused) {
  test::check_enum_table<InputKind>();
  EXPECT_THAT(input_error_of([] { (void)parse_enum<InputKind>("sine", "--input"); }), HasSubstr("--input"));
  EXPECT_THAT(input_error_of([] { (void)make_input({.amplitude = 0.0}, 10, 1e-3); }), HasSubstr("input.amplitude"));
  EXPECT_THAT(input_error_of([] { (void)make_input({.clock_period_s = -1.0}, 10, 1e-3); }),
              HasSubstr("input.clock_period_s"));
  EXPECT_THAT(input_error_of([] { (void)make_input({.chirp_start_hz = 10, .chirp_end_hz = 5}, 10, 1e-3); }),
              HasSubstr("input.chirp_end_hz"));
  EXPECT_THAT(input_error_of([] { (void)make_input({}, 10, 0.0); }), HasSubstr("sample_time_s"));
  std::vector<double> y(3);
  EXPECT_THAT(input_error_of([&] { add_noise(y, -1.0, 1); }), HasSubstr("sigma"));
}

}  // namespace
}  // namespace fsmc::identification
