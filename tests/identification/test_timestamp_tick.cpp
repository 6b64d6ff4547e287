// Event-stamped encoder logs (timestamp_tick.hpp): the clock's tick is found, the half-tick lag
// is named with what it does to each coefficient, and with that lag taken out (--delay-ms) the
// stated 95 % intervals cover the true coefficients of known motors. The records are made here by
// an RK4 integration of the DC motor's own equations at 1 us (not fuzzysmc's motor model), logged
// a row per count change and stamped at the next whole microsecond of a clock whose phase the seed
// draws, as docs/identify/motor.py logs its example.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "fsmc/identification/identify.hpp"
#include "timestamp_tick.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;

struct DcMotor {
  double r, l, k, j, b;  // Ohm, H, N m / A (= V s / rad), kg m^2, N m s / rad
  //! Its transfer function Kt / (L J) / (s (s^2 + (R/L + b/J) s + (R b + Kt Ke) / (L J))).
  [[nodiscard]] ThirdOrderPlant plant() const {
    return {.a0 = 0.0, .a1 = (r * b + k * k) / (l * j), .a2 = r / l + b / j, .b0 = k / (l * j)};
  }
};

//! A 12 V step from rest over 0.4 s, logged on every change of a 100-count encoder, each change
//! stamped at the next tick (1 us) of a clock whose phase against the motion is `clock_phase` ticks.
SampledRecord stamped_step(const DcMotor& m, double clock_phase) {
  constexpr double volts = 12.0, dt = 1e-6, tick = 1e-6, duration = 0.4;
  const double count = 2.0 * std::numbers::pi / 100.0;
  auto f = [&](const std::array<double, 3>& x) {
    return std::array<double, 3>{(volts - m.r * x[0] - m.k * x[1]) / m.l, (m.k * x[0] - m.b * x[1]) / m.j, x[1]};
  };
  auto plus = [](const std::array<double, 3>& x, double h, const std::array<double, 3>& d) {
    return std::array<double, 3>{x[0] + h * d[0], x[1] + h * d[1], x[2] + h * d[2]};
  };
  SampledRecord rec{.t = {0.0}, .u = {volts}, .y = {0.0}};
  std::array<double, 3> x{};
  double counted = 0.0;
  for (long step = 1; step * dt <= duration; ++step) {
    const double before = x[2];
    const auto k1 = f(x), k2 = f(plus(x, dt / 2, k1)), k3 = f(plus(x, dt / 2, k2)), k4 = f(plus(x, dt, k3));
    for (int i = 0; i < 3; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    const double now = std::floor(x[2] / count);
    if (now <= counted) continue;
    counted = now;
    // The change within the step (the angle is all but linear over 1 us), then the clock's next tick.
    const double event = (static_cast<double>(step - 1) + (now * count - before) / (x[2] - before)) * dt;
    const double stamp = (std::ceil(event / tick + clock_phase) - clock_phase) * tick;
    if (stamp <= rec.t.back()) continue;
    rec.t.push_back(stamp);
    rec.u.push_back(volts);
    rec.y.push_back(counted * count);
  }
  return rec;
}

const DcMotor motors[] = {{2.0, 2e-3, 0.05, 2e-5, 1e-5},   // docs/identify/motor.py's
                          {1.0, 1e-3, 0.03, 1e-5, 5e-6},
                          {4.0, 5e-3, 0.08, 5e-5, 2e-5},
                          {3.0, 1.5e-3, 0.04, 1.5e-5, 1e-5}};

TEST(TimestampTick, IsTheLargestPowerOfTenOfWhichEveryTimeIsAMultiple) {
  EXPECT_EQ(detail::timestamp_tick_s(std::vector<double>{0.0, 3775e-6, 5084e-6, 6001e-6}, 2e-3), 1e-6);
  EXPECT_EQ(detail::timestamp_tick_s(std::vector<double>{0.0, 0.010, 0.030, 0.060}, 0.02), 1e-2);
  EXPECT_EQ(detail::timestamp_tick_s(std::vector<double>{1.7e9, 1.7e9 + 0.25, 1.7e9 + 0.5}, 0.25), 1e-2);
  EXPECT_EQ(detail::timestamp_tick_s(std::vector<double>{0.0, 0.1 / 3.0, 0.2 / 3.0}, 0.1 / 3.0), 0.0) << "no tick";
  EXPECT_EQ(detail::timestamp_tick_s(std::vector<double>{0.0, 1.0, 2.0}, 1.0), 0.1) << "finer than the step only";
}

// Issue 20: the README's example fitted each coefficient 0.05 % low, 6.3-6.8 of its stated errors
// away, and nothing said why.
TEST(TimestampTick, TheHalfTickLagIsNamedWithWhatItDoesToEachCoefficient) {
  const IdentificationResult r = identify_third_order(stamped_step(motors[0], 0.0));
  ASSERT_TRUE(r.converged());
  std::string lag;
  for (const std::string& w : r.warnings)
    if (w.find("stamped to 1e-06 s") != std::string::npos) lag = w;
  EXPECT_THAT(lag, HasSubstr("lags it by half a tick on average"));
  EXPECT_THAT(lag, HasSubstr("moves a1 by +"));
  EXPECT_THAT(lag, HasSubstr("--delay-ms 0.0005 takes it out"));
  const IdentificationResult given = identify_third_order(stamped_step(motors[0], 0.0), {.delay_s = 0.5e-6});
  for (const std::string& w : given.warnings) EXPECT_THAT(w, ::testing::Not(HasSubstr("stamped to"))) << "a delay was given";
}

// Issue 20's done-when: on seeded, quantised, us-stamped step records of known motors, the
// stated 95 % intervals cover the true coefficients in about 95 % of them, once the half tick the
// warning names is taken out. (Without it every interval misses: the lag is 5-30 errors.)
TEST(TimestampTick, WithTheHalfTickTakenOutTheStated95PercentIntervalsCoverTheTruth) {
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  int intervals = 0, covered = 0, covered_without = 0;
  double worst = 0.0;
  for (const DcMotor& m : motors)
    for (int seed = 0; seed < 3; ++seed) {
      const SampledRecord rec = stamped_step(m, phase(random));
      const IdentificationResult lagged = identify_third_order(rec, {.delay_s = 0.5e-6});
      const IdentificationResult plain = identify_third_order(rec);
      ASSERT_TRUE(lagged.converged() && plain.converged());
      const ThirdOrderPlant truth = m.plant();
      const double true_values[] = {truth.a0, truth.a1, truth.a2, truth.b0};
      for (std::size_t i = 1; i < 4; ++i) {
        const double z = (lagged.coefficients[i].value - true_values[i]) / lagged.coefficients[i].standard_error;
        const double z_plain = (plain.coefficients[i].value - true_values[i]) / plain.coefficients[i].standard_error;
        ++intervals;
        covered += std::abs(z) <= 1.959964;
        covered_without += std::abs(z_plain) <= 1.959964;
        worst = std::max(worst, std::abs(z));
      }
    }
  const double coverage = static_cast<double>(covered) / intervals;
  std::cout << "coverage of the 95 % intervals: " << covered << " / " << intervals << " with the half tick taken out, "
            << covered_without << " / " << intervals << " without; worst |z| " << worst << "\n";
  EXPECT_GE(coverage, 0.83);  // 36 intervals: 95 % coverage gives 34.2 on average, 31 or fewer with p < 2 %
  EXPECT_LT(covered_without, intervals / 4) << "the lag is what the intervals missed";
}

}  // namespace
}  // namespace fsmc::identification
