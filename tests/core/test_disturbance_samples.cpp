// sample_disturbance takes the continuous part from Disturbance::sample_continuous (rotating
// phasors) instead of a sine per term per value. Checked here against the definition, evaluated
// independently of the fast path: the direct sine sum continuous(t) at every half sample and the
// steps counted from d(t) itself, over whole runs of the paper's disturbance. (sample_continuous
// itself, value by value against continuous(), is tested in test_disturbance.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "fsmc/core/disturbance_samples.hpp"

namespace fsmc {
namespace {

//! Every sample's input against the direct evaluation. `tolerance` is relative to D = bound().
void expect_direct(const Disturbance& d, double h, std::size_t samples, double tolerance) {
  const DisturbanceSamples s = sample_disturbance(d, h, samples);
  ASSERT_EQ(s.intervals(), samples - 1);
  const double limit = tolerance * d.bound();
  double worst = 0.0;
  for (std::size_t k = 0; k < s.intervals(); ++k) {
    const double t = h * static_cast<double>(k);
    const SampleInput in = s.input(k, 0.0);
    // The level is the steps acting at t_k (none of the paper's falls inside a sample): d(t_k)
    // minus its continuous part, as d(t) itself counts them.
    const double level = d(t) - d.continuous(t);
    ASSERT_FALSE(in.has_inner_step());
    const double start = d.continuous(t) + level;
    const double mid = d.continuous(0.5 * h * static_cast<double>(2 * k + 1)) + level;
    const double end = d.continuous(h * static_cast<double>(k + 1)) + level;
    worst = std::max({worst, std::abs(in.d_start - start), std::abs(in.d_mid - mid), std::abs(in.d_end - end)});
    // At an anchor (every 1024th half-sample value), before any step, the fast path is the
    // direct sum to the bit.
    if ((2 * k) % Disturbance::sample_anchor_period == 0 && level == 0.0) {
      ASSERT_EQ(in.d_start, start) << "k = " << k;
    }
  }
  EXPECT_LE(worst, limit + 1e-12 * d.bound()) << "largest difference " << worst << " over " << s.intervals()
                                              << " samples";
}

TEST(DisturbanceSamples, FastPathEqualsTheSineSumOverThePapersRun) {
  // The paper's run: 11.5 s at 1 kHz, 11 501 samples, 23 001 half-sample values, 33 sines.
  expect_direct(Disturbance::paper_default(), 1e-3, 11'501, 1e-12);
}

TEST(DisturbanceSamples, FastPathEqualsTheSineSumOverALongFineRun) {
  // Ten times the paper's duration (115 s) at 0.5 ms: 230 001 samples, 460 001 values, the drift
  // re-anchored every 1024.
  expect_direct(Disturbance::paper_default(), 0.5e-3, 230'001, 1e-12);
}

TEST(DisturbanceSamples, EmptyAndSingleSampleRuns) {
  const Disturbance d = Disturbance::paper_default();
  EXPECT_EQ(sample_disturbance(d, 1e-3, 0).intervals(), 0u);
  EXPECT_EQ(sample_disturbance(d, 1e-3, 1).intervals(), 0u);  // one sample: no interval to hold u over
  const DisturbanceSamples two = sample_disturbance(d, 1e-3, 2);
  ASSERT_EQ(two.intervals(), 1u);
  EXPECT_EQ(two.samples[0].start, d(0.0));  // an anchor: the direct sum to the bit

}

}  // namespace
}  // namespace fsmc
