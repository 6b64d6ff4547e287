// The equivalent disturbance d(t): each component's value at known times, the bound D held over
// long dense sweeps (and approached by the random part), band-limitation through Bernstein's
// inequality, reproducibility from the seed, and validation messages.
#include "support/input_error.hpp"
#include "fsmc/core/disturbance.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

using test::input_error_of;

using ::testing::HasSubstr;

constexpr double pi = std::numbers::pi;

//! max |d(t)| over t = k dt, k = 0..n-1.
double sweep_max(const Disturbance& d, double dt, int n) {
  double m = 0.0;
  for (int k = 0; k < n; ++k) m = std::max(m, std::abs(d(k * dt)));
  return m;
}

TEST(Disturbance, DefaultIsZeroWithZeroBound) {
  const Disturbance d;
  EXPECT_EQ(d(0.0), 0.0);
  EXPECT_EQ(d(12.5), 0.0);
  EXPECT_EQ(d.bound(), 0.0);
  EXPECT_TRUE(d.components().empty());
}

TEST(Disturbance, ConstantIsItsValueAtEveryTime) {
  const Disturbance d({ConstantDisturbance{.value = -250.0}});
  for (double t : {-1.0, 0.0, 0.37, 1e4}) EXPECT_EQ(d(t), -250.0);
  EXPECT_EQ(d.bound(), 250.0);
}

TEST(Disturbance, StepIsZeroBeforeItsTimeAndItsAmplitudeFromThenOn) {
  const Disturbance d({StepDisturbance{.amplitude = 600.0, .time_s = 1.0}});
  EXPECT_EQ(d(0.0), 0.0);
  EXPECT_EQ(d(std::nextafter(1.0, 0.0)), 0.0);
  EXPECT_EQ(d(1.0), 600.0);
  EXPECT_EQ(d(50.0), 600.0);
  EXPECT_EQ(d.bound(), 600.0);
}

TEST(Disturbance, SinusoidTakesItsTextbookValuesOverAPeriod) {
  // f = 2 Hz, phase pi/6: d(t) = A sin(4 pi t + pi/6).
  const double a = 1000.0;
  const Disturbance d({SinusoidDisturbance{.amplitude = a, .frequency_hz = 2.0, .phase_rad = pi / 6.0}});
  EXPECT_NEAR(d(0.0), a * 0.5, 1e-12 * a);
  EXPECT_NEAR(d(1.0 / 12.0), a, 1e-12 * a);          // 4 pi t = pi/3: the crest
  EXPECT_NEAR(d(1.0 / 12.0 + 0.25), -a, 1e-12 * a);  // half a period later: the trough
  EXPECT_NEAR(d(5.0 / 24.0), 0.0, 1e-12 * a);        // 4 pi t + pi/6 = pi
  EXPECT_NEAR(d(0.5), a * 0.5, 1e-12 * a);           // one period on
  EXPECT_EQ(d.bound(), a);
}

TEST(Disturbance, ComponentsAddAndSoDoTheirBounds) {
  const ConstantDisturbance c{.value = -3.0};
  const StepDisturbance s{.amplitude = -2.0, .time_s = 0.5};
  const SinusoidDisturbance w{.amplitude = 5.0, .frequency_hz = 0.7, .phase_rad = 1.0};
  const BandLimitedRandomDisturbance r{.amplitude = 7.0, .max_frequency_hz = 3.0, .seed = 9, .components = 8};
  const Disturbance sum({c, s, w, r});
  const Disturbance dc({c}), ds({s}), dw({w}), dr({r});
  for (double t : {0.0, 0.25, 0.5, 1.75, 40.0})
    EXPECT_NEAR(sum(t), dc(t) + ds(t) + dw(t) + dr(t), 1e-12 * sum.bound()) << "t = " << t;
  EXPECT_DOUBLE_EQ(sum.bound(), 3.0 + 2.0 + 5.0 + 7.0);
  ASSERT_EQ(sum.components().size(), 4u);
  EXPECT_TRUE(std::holds_alternative<BandLimitedRandomDisturbance>(sum.components()[3]));
}

TEST(Disturbance, RandomSignalIsReproducibleFromTheDocumentedRecipe) {
  // Computed outside C++ (mt19937_64 from the seed; per term: f = fmax (1 - U), phase = 2 pi U,
  // weight = 0.5 + U, U = (draw >> 11) 2^-53; weights scaled to sum to the amplitude).
  const Disturbance d({BandLimitedRandomDisturbance{
      .amplitude = 250.0, .max_frequency_hz = 5.0, .seed = 1, .components = 4}});
  EXPECT_NEAR(d(0.0), 250.0 * 0.6463662066690393, 1e-12);
  EXPECT_NEAR(d(0.123), 250.0 * 0.08018142640329082, 1e-12);
  EXPECT_NEAR(d(7.5), 250.0 * -0.3678359701129501, 1e-12);
}

TEST(Disturbance, SameSeedGivesTheSameSignalAndAnotherSeedAnother) {
  const BandLimitedRandomDisturbance r{.amplitude = 100.0, .max_frequency_hz = 10.0, .seed = 42};
  BandLimitedRandomDisturbance other = r;
  other.seed = 43;
  const Disturbance a({r}), b({r}), c({other});
  double largest_difference = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 1e-3;
    EXPECT_EQ(a(t), b(t));
    largest_difference = std::max(largest_difference, std::abs(a(t) - c(t)));
  }
  EXPECT_GT(largest_difference, 0.1 * r.amplitude);
}

TEST(Disturbance, BoundHoldsOverALongDenseSweep) {
  const Disturbance cases[] = {
      Disturbance::paper_default(),
      Disturbance({BandLimitedRandomDisturbance{
          .amplitude = 50.0, .max_frequency_hz = 40.0, .seed = 3, .components = 64}}),
      Disturbance({SinusoidDisturbance{.amplitude = 10.0, .frequency_hz = 3.0},
                   StepDisturbance{.amplitude = -4.0, .time_s = 2.0}, ConstantDisturbance{.value = 1.0}}),
  };
  for (const Disturbance& d : cases) {
    const double m = sweep_max(d, 1e-3, 100000);  // 100 s
    EXPECT_LE(m, d.bound() * (1.0 + 1e-12));
    EXPECT_GT(m, 0.1 * d.bound());  // and the sweep saw a real signal
  }
}

TEST(Disturbance, RandomSignalApproachesItsBound) {
  // With few terms the phases line up within a long sweep (the bound is the supremum, attained in
  // the limit); 2000 s at 50 samples per period of the highest frequency.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    for (int n : {1, 3, 4}) {
      const Disturbance d({BandLimitedRandomDisturbance{
          .amplitude = 10.0, .max_frequency_hz = 2.0, .seed = seed, .components = n}});
      const double m = sweep_max(d, 0.01, 200000);
      EXPECT_LE(m, 10.0 * (1.0 + 1e-12));
      EXPECT_GT(m, (n == 1 ? 0.9999 : 0.98) * 10.0) << "seed " << seed << ", " << n << " components";
    }
  }
}

TEST(Disturbance, RandomSignalIsBandLimitedBernsteinsInequalityHolds) {
  // A sum of sinusoids of frequencies <= fmax with amplitudes summing to A has
  // |d'(t)| <= 2 pi fmax A; a term above fmax would break it near its crests.
  const double amplitude = 30.0, fmax = 8.0, delta = 1e-7;
  const Disturbance d({BandLimitedRandomDisturbance{
      .amplitude = amplitude, .max_frequency_hz = fmax, .seed = 5, .components = 2}});
  double steepest = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double t = k * 1e-3;
    steepest = std::max(steepest, std::abs(d(t + delta) - d(t - delta)) / (2.0 * delta));
  }
  EXPECT_LE(steepest, 2.0 * pi * fmax * amplitude * (1.0 + 1e-6));
  EXPECT_GT(steepest, 0.1 * 2.0 * pi * fmax * amplitude);
}

TEST(Disturbance, PaperDefaultIsComparableToTheControlEffort) {
  // 1 V of u is worth b0 ~ 3007 rad/s^3 of y''' on the paper's servo.
  const Disturbance d = Disturbance::paper_default();
  EXPECT_GE(d.bound(), 1500.0);
  EXPECT_LE(d.bound(), 3000.0);
  EXPECT_EQ(d.components().size(), 3u);
  ASSERT_TRUE(std::holds_alternative<StepDisturbance>(d.components()[1]));
  const StepDisturbance load = std::get<StepDisturbance>(d.components()[1]);
  const Disturbance without_load({d.components()[0], d.components()[2]});
  const double after = load.time_s + 0.5;
  EXPECT_NEAR(d(after) - without_load(after), load.amplitude, 1e-9 * d.bound());
  EXPECT_EQ(d(0.0), without_load(0.0));
  EXPECT_NE(d(0.3), d(0.7));  // it varies
}

TEST(Disturbance, EvaluationAllocatesNothing) {
  const Disturbance d = Disturbance::paper_default();
  double sum = 0.0;
  test::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) sum += d(k * 1e-3);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

// sample_continuous against continuous(), value by value: the header's drift bound, written
// with what a caller knows of the signal (n sinusoids, frequencies <= w, phases <= p, D).
struct SignalSize {
  double w;  // largest angular frequency, rad/s
  double p;  // largest |phase|, rad
  double n;  // sinusoids
};

double drift_bound(const Disturbance& d, const SignalSize& size, double step, double t) {
  constexpr double u = 0x1.0p-53;
  constexpr double k = Disturbance::sample_anchor_period;
  constexpr double l = Disturbance::sample_lanes;
  return u * d.bound() *
         (7.0 * size.w * std::abs(t) + 2.0 * size.p + 3.0 * size.w * k * std::abs(step) + 4.0 * k / l + 8.0 +
          2.1 * size.n);
}

//! Largest |sampled - continuous| / bound over the run; also checks the anchors bit for bit.
double worst_drift(const Disturbance& d, const SignalSize& size, double step, std::size_t count) {
  std::vector<double> values(count);
  d.sample_continuous(step, values);
  double worst = 0.0;
  for (std::size_t j = 0; j < count; ++j) {
    const double t = static_cast<double>(j) * step;
    const double direct = d.continuous(t);
    if (j % Disturbance::sample_anchor_period == 0) {
      EXPECT_EQ(values[j], direct) << "anchor j = " << j;
    }
    worst = std::max(worst, std::abs(values[j] - direct) / drift_bound(d, size, step, t));
  }
  return worst;
}

TEST(Disturbance, SampledContinuousPartStaysWithinItsDriftBoundOverA600SecondRun) {
  // The paper's signal at the loop's half sample (0.5 ms) for 600 s: 1.2 million values, the
  // 1 Hz sinusoid and 32 random terms up to 10 Hz with phases in [0, 2 pi).
  const Disturbance d = Disturbance::paper_default();
  const double step = 0.5e-3;
  const SignalSize size{.w = 2.0 * pi * 10.0, .p = 2.0 * pi, .n = 33};
  EXPECT_LE(worst_drift(d, size, step, 1'200'001), 1.0);
  // The bound says something: at 600 s it is ~3e-11 of D, the rounding of omega t itself.
  EXPECT_LT(drift_bound(d, size, step, 600.0), 1e-10 * d.bound());
}

TEST(Disturbance, SampledContinuousPartHoldsForFastTermsLongStepsAndAnyLength) {
  // 512 terms up to 400 Hz sampled at 1 ms (up to 2.5 rad per step), an offset and a step that
  // the continuous part leaves out, a phase far from [0, 2 pi), a length that ends mid-lane.
  const Disturbance d({ConstantDisturbance{.value = -40.0}, StepDisturbance{.amplitude = 300.0, .time_s = 0.2},
                       SinusoidDisturbance{.amplitude = 70.0, .frequency_hz = 3.0, .phase_rad = -25.0},
                       BandLimitedRandomDisturbance{
                           .amplitude = 900.0, .max_frequency_hz = 400.0, .seed = 7, .components = 512}});
  const SignalSize size{.w = 2.0 * pi * 400.0, .p = 25.0, .n = 513};
  EXPECT_LE(worst_drift(d, size, 1e-3, 20'003), 1.0);
  EXPECT_LE(worst_drift(d, size, -1e-3, 2'005), 1.0);  // backwards in time: t_j = -j ms
  EXPECT_LE(worst_drift(d, size, 0.0, 17), 1.0);       // every value is continuous(0)
}

TEST(Disturbance, SampledContinuousPartOfNothingButAnOffsetIsTheOffset) {
  const Disturbance d({ConstantDisturbance{.value = 2.5}});
  std::vector<double> values(1000, 0.0);
  d.sample_continuous(1e-3, values);
  for (const double v : values) ASSERT_EQ(v, 2.5);
  d.sample_continuous(1e-3, std::span<double>());  // nothing to fill
}

TEST(Disturbance, SampledContinuousPartAllocatesNothingAndRefusesANonFiniteStep) {
  const Disturbance d = Disturbance::paper_default();
  std::vector<double> values(5000);
  {
    test::AllocationCounter counter;
    d.sample_continuous(1e-3, values);
    EXPECT_EQ(counter.allocations(), 0u);
  }
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    EXPECT_THAT(input_error_of([&] { d.sample_continuous(bad, values); }), HasSubstr("step_s"));
}

TEST(Disturbance, ValidationNamesTheComponentAndTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(input_error_of([&] {
                Disturbance d({ConstantDisturbance{.value = 1.0},
                               SinusoidDisturbance{.amplitude = 1.0, .frequency_hz = -2.0}});
              }),
              HasSubstr("disturbance.components[1].frequency_hz"));
  EXPECT_THAT(input_error_of([&] { Disturbance d({ConstantDisturbance{.value = nan}}); }),
              HasSubstr("disturbance.components[0].value"));
  EXPECT_THAT(input_error_of([&] { Disturbance d({StepDisturbance{.amplitude = 1.0, .time_s = inf}}); }),
              HasSubstr("disturbance.components[0].time_s"));
  EXPECT_THAT(
      input_error_of([&] { Disturbance d({SinusoidDisturbance{.amplitude = 1.0, .phase_rad = nan}}); }),
      HasSubstr("disturbance.components[0].phase_rad"));
  EXPECT_THAT(input_error_of([&] { Disturbance d({SinusoidDisturbance{.amplitude = -1.0}}); }),
              HasSubstr("disturbance.components[0].amplitude"));
  EXPECT_THAT(input_error_of([&] {
                Disturbance d({ConstantDisturbance{}, ConstantDisturbance{},
                               BandLimitedRandomDisturbance{.amplitude = 1.0, .max_frequency_hz = 0.0}});
              }),
              HasSubstr("disturbance.components[2].max_frequency_hz"));
  EXPECT_THAT(input_error_of([&] {
                Disturbance d({BandLimitedRandomDisturbance{
                    .amplitude = 1.0, .max_frequency_hz = 1.0, .components = 0}});
              }),
              HasSubstr("disturbance.components[0].components"));
  EXPECT_THAT(
      input_error_of([&] { Disturbance d({ConstantDisturbance{.value = inf}}, "legs[2].disturbance"); }),
      HasSubstr("legs[2].disturbance.components[0].value"));
}

}  // namespace
}  // namespace fsmc
