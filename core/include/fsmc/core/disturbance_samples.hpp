// d(t) sampled once per run for the sampled loop: what every leg's servo feels over each control
// sample [t_k, t_k + h), k = 0..n-2, of a run of n samples.
//
// d(t) does not depend on the state, so it is sampled once and shared by the legs and by repeated
// runs (a band-limited random disturbance costs tens of sines per value). Its continuous part is
// kept at every half sample (the quadratic the truths integrate through t_k, t_k + h/2, t_k + h);
// its steps are kept exactly: a step at or before t_k is a constant level over the whole sample,
// a step strictly inside a sample is its SampleInput's inner step, at its own offset. So a load
// step at t = 1 s with h = 1 ms is felt from t = 1 s on, not spread over the sample before it.
#pragma once

#include <cstddef>
#include <vector>

#include "fsmc/core/disturbance.hpp"
#include "fsmc/core/sample_input.hpp"

namespace fsmc {

struct DisturbanceSamples {
  double sample_time_s = 0.0;
  std::vector<double> continuous;    //!< continuous part at t_j = j h / 2, j = 0..2(n-1)
  std::vector<double> level;         //!< per sample k: the sum of the steps at t <= t_k
  std::vector<double> inner_offset;  //!< per sample: offset in (0, h) of a step inside it; +inf: none
  std::vector<double> inner_size;    //!< per sample: that step's amplitude

  //! Control samples covered (n - 1 for a run of n samples).
  [[nodiscard]] std::size_t intervals() const noexcept { return level.size(); }

  //! What drives a servo over sample k under the held command u, the disturbance multiplied by
  //! `scale` (1 for rad/s^3; 1 / b0_ref for the volts a motor's amplifier sees). Allocation-free.
  [[nodiscard, gnu::always_inline]] SampleInput input(std::size_t k, double u, double scale = 1.0) const noexcept {
    const double l = level[k];
    return {.u = u,
            .d_start = scale * (continuous[2 * k] + l),
            .d_mid = scale * (continuous[2 * k + 1] + l),
            .d_end = scale * (continuous[2 * k + 2] + l),
            .step_offset_s = inner_offset[k],
            .step_size = scale * inner_size[k]};
  }
};

//! Samples `disturbance` for a run of `samples` samples of period sample_time_s (> 0). A step
//! within 1e-9 h of a sample instant counts as at that instant. Throws InputError when two steps
//! fall strictly inside the same sample (their times name them): shorten the sample time.
[[nodiscard]] DisturbanceSamples sample_disturbance(const Disturbance& disturbance, double sample_time_s,
                                                    std::size_t samples);

}  // namespace fsmc
