// The recorded reference made smooth to y''' (reference_spline.hpp), against closed forms: a
// quintic polynomial, which the not-a-knot quintic spline reproduces exactly, a sine, whose
// interpolation error falls as h^3 in y''', and a quantised sine, whose smoothing must leave no
// more y''' noise than the fit states.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/reference_spline.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

constexpr double pi = 3.14159265358979323846;

//! A closed-form signal: value and first three derivatives at t.
struct Exact {
  virtual ~Exact() = default;
  [[nodiscard]] virtual std::array<double, 4> at(double t) const = 0;
};

//! p(t) = sum a_k t^k, k = 0..5, and its derivatives by the power rule; by default a move of
//! 0.8 rad in 1 s with the minimum-jerk profile, 0.2 + 0.8 (10 t^3 - 15 t^4 + 6 t^5).
struct Quintic final : Exact {
  std::array<double, 6> a{0.2, 0.0, 0.0, 8.0, -12.0, 4.8};
  [[nodiscard]] std::array<double, 4> at(double t) const override {
    std::array<double, 4> d{};
    for (int order = 0; order < 4; ++order)
      for (int k = order; k < 6; ++k) {
        double falling = 1.0;  // k (k - 1) ... (k - order + 1)
        for (int j = 0; j < order; ++j) falling *= k - j;
        d[static_cast<std::size_t>(order)] += a[static_cast<std::size_t>(k)] * falling * std::pow(t, k - order);
      }
    return d;
  }
};

//! A sin(w t) + b t: a turntable sweeping while it oscillates.
struct Sine final : Exact {
  double amplitude = 0.3, omega = 2.0 * pi * 1.5, slope = 0.8;
  [[nodiscard]] std::array<double, 4> at(double t) const override {
    const double s = std::sin(omega * t), c = std::cos(omega * t);
    return {amplitude * s + slope * t, amplitude * omega * c + slope, -amplitude * omega * omega * s,
            -amplitude * omega * omega * omega * c};
  }
};

std::vector<double> times(double duration, double h) {
  std::vector<double> t;
  for (std::size_t k = 0; static_cast<double>(k) * h <= duration + 1e-12; ++k) t.push_back(static_cast<double>(k) * h);
  return t;
}

std::vector<double> values(const Exact& exact, const std::vector<double>& t) {
  std::vector<double> y;
  for (const double tk : t) y.push_back(exact.at(tk)[0]);
  return y;
}

//! The largest error of each derivative over [from, to] (sampled between the knots too), each
//! divided by that derivative's largest |value| there.
std::array<double, 4> relative_errors(const ReferenceSpline& spline, const Exact& exact, double from, double to) {
  std::array<double, 4> error{}, peak{};
  for (double t = from; t <= to; t += 0.37e-3) {
    std::array<Taylor<3>, 1> s;
    spline.series(t, s);
    const std::array<double, 4> truth = exact.at(t);
    for (int k = 0; k < 4; ++k) {
      const auto i = static_cast<std::size_t>(k);
      error[i] = std::max(error[i], std::abs(s[0].derivative(k) - truth[i]));
      peak[i] = std::max(peak[i], std::abs(truth[i]));
    }
  }
  for (std::size_t k = 0; k < 4; ++k) error[k] /= peak[k];
  return error;
}

TEST(ReferenceSpline, AQuinticSampledAtOneKilohertzComesBackToEachDerivativesRounding) {
  // Rounding sets the floor: the samples' own rounding (1e-16) reaches y''' amplified by about
  // 15 / h^3, 1e-7 of this move's largest jerk (48 rad/s^3).
  const Quintic quintic;
  const std::vector<double> t = times(1.0, 1e-3);
  const ReferenceSpline spline(t, {values(quintic, t)}, ReferenceSmoothing{}, "quintic.csv");
  const std::array<double, 4> error = relative_errors(spline, quintic, 0.0, 1.0);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(error[k], 1e-6) << "derivative " << k;
  EXPECT_LT(spline.fits()[0].max_residual, 1e-12);
  EXPECT_EQ(spline.fits()[0].jerk_noise_rms, 0.0);
}

TEST(ReferenceSpline, ReproducesAQuinticOnUnevenSampleTimesToo) {
  // Not-a-knot reproduces every polynomial of degree <= 5 whatever the knots: a logger's jitter
  // of up to 0.2 ms. Rounding's floor rises as the closest samples' spacing falls (0.6 ms: 5x).
  const Quintic quintic;
  std::vector<double> t = times(1.0, 1e-3);
  for (std::size_t k = 1; k + 1 < t.size(); ++k) t[k] += 0.2e-3 * std::sin(17.0 * static_cast<double>(k));
  const ReferenceSpline spline(t, {values(quintic, t)}, ReferenceSmoothing{}, "jitter.csv");
  const std::array<double, 4> error = relative_errors(spline, quintic, 0.0, 1.0);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(error[k], 5e-6) << "derivative " << k;
}

TEST(ReferenceSpline, InterpolatesASineWithAJerkErrorThatFallsAsTheCubeOfTheStep) {
  const Sine sine;
  // At 125 and 250 Hz, where the truncation error is far above rounding's (which grows as h^-3).
  std::array<double, 3> jerk_error{};
  const std::array<double, 3> steps{8e-3, 4e-3, 1e-3};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<double> t = times(2.0, steps[i]);
    const ReferenceSpline spline(t, {values(sine, t)}, ReferenceSmoothing{}, "sine.csv");
    // Away from the ends, where not-a-knot's one-sided pieces are coarser.
    jerk_error[i] = relative_errors(spline, sine, 0.2, 1.8)[3];
  }
  // h^3: halving h divides the error by 8 (within a margin for the constant's variation).
  EXPECT_GT(jerk_error[0] / jerk_error[1], 6.0);
  EXPECT_LT(jerk_error[0] / jerk_error[1], 10.0);
  EXPECT_LT(jerk_error[2], 1e-6);  // at 1 kHz
}

TEST(ReferenceSpline, SmoothsAQuantisedRecordToItsQuantumAndStatesTheJerkNoiseItLeaves) {
  // A 12-bit encoder (4096 counts per revolution) read at 1 kHz: q = 1.53 mrad, q / h^3 = 1.5e6.
  const Sine sine;
  const double q = 2.0 * pi / 4096.0;
  const std::vector<double> t = times(4.0, 1e-3);
  std::vector<double> y = values(sine, t);
  for (double& v : y) v = q * std::round(v / q);

  const ReferenceSpline smooth(t, {y}, ReferenceSmoothing{.quantum = q}, "encoder.csv");
  const ReferenceColumnFit& fit = smooth.fits()[0];
  EXPECT_DOUBLE_EQ(fit.tolerance, q / std::sqrt(12.0));
  EXPECT_NEAR(fit.rms_residual, q / std::sqrt(12.0), 1e-3 * q);  // the discrepancy principle
  EXPECT_TRUE(fit.at_tolerance);
  EXPECT_LE(fit.max_residual, 2.0 * q);

  // The y''' error against the closed form, away from the ends: never beyond the stated bound.
  double squares = 0.0, largest = 0.0;
  std::size_t count = 0;
  for (double tk = 0.5; tk <= 3.5; tk += 0.37e-3) {
    std::array<Taylor<3>, 1> s;
    smooth.series(tk, s);
    const double error = s[0].derivative(3) - sine.at(tk)[3];
    squares += error * error;
    largest = std::max(largest, std::abs(error));
    ++count;
  }
  const double jerk_rms_error = std::sqrt(squares / static_cast<double>(count));
  EXPECT_GT(fit.jerk_quantum_bound, 0.0);
  EXPECT_LT(largest, fit.jerk_quantum_bound);
  EXPECT_LT(largest, 0.1 * 0.3 * std::pow(sine.omega, 3));  // 10 % of the peak jerk, for scale

  // Interpolating the counts instead turns q into y''' noise of the order of q / h^3.
  const ReferenceSpline raw(t, {y}, ReferenceSmoothing{}, "encoder.csv");
  squares = 0.0;
  for (double tk = 0.5; tk <= 3.5; tk += 0.37e-3) {
    std::array<Taylor<3>, 1> s;
    raw.series(tk, s);
    squares += std::pow(s[0].derivative(3) - sine.at(tk)[3], 2);
  }
  EXPECT_GT(std::sqrt(squares / static_cast<double>(count)), 0.1 * q / 1e-9);
  EXPECT_GT(std::sqrt(squares / static_cast<double>(count)), 100.0 * jerk_rms_error);
}

TEST(ReferenceSpline, StatesTheJerkNoiseThatWhiteNoiseOnTheSamplesLeaves) {
  // Gaussian noise (Box-Muller on a fixed LCG) of 0.5 mrad rms on the sine at 1 kHz: the y'''
  // error realised away from the ends is the rms the fit states, within the estimate's spread.
  const Sine sine;
  const double noise = 0.5e-3;
  const std::vector<double> t = times(4.0, 1e-3);
  std::vector<double> y = values(sine, t);
  std::uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) + 0.5) / 9007199254740992.0;
  };
  for (double& v : y) v += noise * std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * pi * uniform());
  const ReferenceSpline spline(t, {y}, ReferenceSmoothing{.noise_rms = noise}, "noisy.csv");
  EXPECT_EQ(spline.fits()[0].jerk_quantum_bound, 0.0);
  double squares = 0.0;
  std::size_t count = 0;
  for (double tk = 0.5; tk <= 3.5; tk += 0.37e-3, ++count) {
    std::array<Taylor<3>, 1> s;
    spline.series(tk, s);
    squares += std::pow(s[0].derivative(3) - sine.at(tk)[3], 2);
  }
  const double realised = std::sqrt(squares / static_cast<double>(count));
  EXPECT_GT(realised, 0.7 * spline.fits()[0].jerk_noise_rms);
  EXPECT_LT(realised, 1.15 * spline.fits()[0].jerk_noise_rms);
}

TEST(ReferenceSpline, NoiseAsSmallAsAParabolaAllowsIsSaidToBeBeyondTheTolerance) {
  // A parabola is the smoothing's limit (f''' = 0): within any tolerance, the fit says so.
  std::vector<double> t = times(1.0, 1e-2), y;
  for (const double tk : t) y.push_back(1.0 + 0.5 * tk * tk);
  const ReferenceSpline spline(t, {y}, ReferenceSmoothing{.noise_rms = 1e-3}, "parabola.csv");
  EXPECT_FALSE(spline.fits()[0].at_tolerance);
  EXPECT_LT(spline.fits()[0].rms_residual, 1e-3);
  std::array<Taylor<3>, 1> s;
  spline.series(0.5, s);
  EXPECT_NEAR(s[0].derivative(2), 1.0, 1e-6);
}

TEST(ReferenceSpline, EveryColumnIsItsOwnCurveOnTheSameTimes) {
  const Quintic quintic;
  const Sine sine;
  const std::vector<double> t = times(1.0, 1e-3);
  const ReferenceSpline spline(t, {values(quintic, t), values(sine, t)}, ReferenceSmoothing{}, "two.csv");
  ASSERT_EQ(spline.dimension(), 2U);
  std::array<Taylor<3>, 2> s;
  spline.series(0.5, s);
  EXPECT_NEAR(s[0].value(), quintic.at(0.5)[0], 1e-12);
  EXPECT_NEAR(s[1].value(), sine.at(0.5)[0], 1e-12);
}

TEST(ReferenceSpline, TimeRunsFromTheFirstSample) {
  const Quintic quintic;
  std::vector<double> t = times(1.0, 1e-3);
  const std::vector<double> y = values(quintic, t);
  for (double& tk : t) tk += 100.0;  // a logger's clock, not the run's
  const ReferenceSpline spline(t, {y}, ReferenceSmoothing{}, "clock.csv");
  EXPECT_NEAR(spline.duration_s(), 1.0, 1e-12);
  std::array<Taylor<3>, 1> s;
  spline.series(0.25, s);
  EXPECT_NEAR(s[0].value(), quintic.at(0.25)[0], 1e-9);
}

TEST(ReferenceSpline, RefusesWhatItCannotFitNamingTheSample) {
  const std::vector<double> five{0.0, 1.0, 2.0, 3.0, 4.0};
  EXPECT_THAT(test::input_error_of([&] { (void)ReferenceSpline(five, {five}, ReferenceSmoothing{}, "r.csv"); }), ::testing::HasSubstr("r.csv: 5 samples"));
  const std::vector<double> t{0.0, 0.1, 0.2, 0.2, 0.4, 0.5, 0.6};
  EXPECT_THAT(test::input_error_of([&] { (void)ReferenceSpline(t, {t}, ReferenceSmoothing{}, "r.csv"); }), ::testing::HasSubstr("r.csv: sample 4 (t = 0.2 s): t does not increase"));
  std::vector<double> y(7, 0.0);
  y[2] = std::nan("");
  const std::vector<double> t7{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  EXPECT_THAT(test::input_error_of([&] { (void)ReferenceSpline(t7, {y}, ReferenceSmoothing{}, "r.csv"); }), ::testing::HasSubstr("r.csv: sample 3 (t = 0.2 s): column 1 is not finite"));
  EXPECT_THAT(test::input_error_of([&] { (void)ReferenceSpline(t7, {t7}, ReferenceSmoothing{.quantum = -1.0}, "r.csv"); }), ::testing::HasSubstr("r.csv: the quantum and the noise"));
}

}  // namespace
}  // namespace fsmc
