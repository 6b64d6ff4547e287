// sample_disturbance takes the continuous part from Disturbance::sample_continuous (rotating
// phasors) instead of a sine per term per value. Checked here against the definition, evaluated
// independently of the fast path: the direct sine sum continuous(t) at every half sample and the
// steps counted from d(t) itself, over whole runs of the paper's disturbance.
#include <gtest/gtest.h>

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
  for (std::size_t j = 0; j < s.continuous.size(); ++j) {
    const double direct = d.continuous(0.5 * h * static_cast<double>(j));
    worst = std::max(worst, std::abs(s.continuous[j] - direct));
    // At the anchors (every 1024th value) the fast path is the direct sum to the bit.
    if (j % Disturbance::sample_anchor_period == 0) {
      ASSERT_EQ(s.continuous[j], direct) << "j = " << j;
    }
  }
  EXPECT_LE(worst, limit) << "largest difference " << worst << " over " << s.continuous.size() << " values";
  for (std::size_t k = 0; k < s.intervals(); ++k) {
    const double t = h * static_cast<double>(k);
    const SampleInput in = s.input(k, 0.0);
    // The level is the steps acting at t_k (none of the paper's falls inside a sample): d(t_k)
    // minus its continuous part, as d(t) itself counts them.
    ASSERT_FALSE(in.has_inner_step());
    EXPECT_NEAR(in.d_start, d(t), limit + 1e-12 * std::abs(d(t))) << "k = " << k;
    EXPECT_NEAR(in.d_mid, d.continuous(0.5 * h * static_cast<double>(2 * k + 1)) + (d(t) - d.continuous(t)),
                limit + 1e-12 * d.bound())
        << "k = " << k;
  }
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
  EXPECT_TRUE(sample_disturbance(d, 1e-3, 0).continuous.empty());
  const DisturbanceSamples one = sample_disturbance(d, 1e-3, 1);
  ASSERT_EQ(one.continuous.size(), 1u);
  EXPECT_EQ(one.continuous[0], d.continuous(0.0));
  EXPECT_EQ(one.intervals(), 0u);
}

}  // namespace
}  // namespace fsmc
