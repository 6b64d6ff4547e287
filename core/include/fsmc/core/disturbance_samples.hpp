// d(t) sampled once per run for the sampled loop: what every leg's servo feels over each control
// sample [t_k, t_k + h), k = 0..n-2, of a run of n samples.
//
// d(t) does not depend on the state, so it is sampled once and shared by the legs and by repeated
// runs (a band-limited random disturbance costs tens of sines per value). Its continuous part is
// kept at every half sample (the quadratic the truths integrate through t_k, t_k + h/2, t_k + h);
// its steps are kept exactly: a step at or before t_k is a constant level over the whole sample,
// a step strictly inside a sample is its SampleInput's inner step, at its own offset. So a load
// step at t = 1 s with h = 1 ms is felt from t = 1 s on, not spread over the sample before it.
//
// One record per sample, so that a leg reads its disturbance as one stream: the batched legs of
// several cases then read a few streams rather than four arrays each, which as separate large
// allocations can all start at one offset within a page and compete for the same cache sets.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "fsmc/core/disturbance.hpp"
#include "fsmc/core/sample_input.hpp"

namespace fsmc {

//! d over one control sample [t_k, t_k + h), unscaled: the continuous part at t_k, t_k + h/2 and
//! t_k + h, each plus the level of the steps at or before t_k, and a step strictly inside.
struct DisturbanceSample {
  double start = 0.0;
  double mid = 0.0;
  double end = 0.0;
  double inner_offset_s = std::numeric_limits<double>::infinity();  //!< in (0, h); +inf: none
  double inner_size = 0.0;                                          //!< that step's amplitude
};

struct DisturbanceSamples {
  double sample_time_s = 0.0;
  std::vector<DisturbanceSample> samples;  //!< k = 0..n-2 for a run of n samples

  //! Control samples covered (n - 1 for a run of n samples).
  [[nodiscard]] std::size_t intervals() const noexcept { return samples.size(); }

  //! What drives a servo over sample k under the held command u, the disturbance multiplied by
  //! `scale` (1 for rad/s^3; 1 / b0_ref for the volts a motor's amplifier sees). Allocation-free.
  [[nodiscard, gnu::always_inline]] SampleInput input(std::size_t k, double u, double scale = 1.0) const noexcept {
    const DisturbanceSample& s = samples[k];
    return {.u = u,
            .d_start = scale * s.start,
            .d_mid = scale * s.mid,
            .d_end = scale * s.end,
            .step_offset_s = s.inner_offset_s,
            .step_size = scale * s.inner_size};
  }
};

//! Samples `disturbance` for a run of `samples` samples of period sample_time_s (> 0). A step
//! within 1e-9 h of a sample instant counts as at that instant. Throws InputError when two steps
//! fall strictly inside the same sample (their times name them): shorten the sample time.
[[nodiscard]] DisturbanceSamples sample_disturbance(const Disturbance& disturbance, double sample_time_s,
                                                    std::size_t samples);

}  // namespace fsmc
