// What drives one leg's servo over one control sample [t_k, t_k + h): the amplifier's input,
// in volts, as the truths integrate it.
//
// The controller's command u is held over the sample (zero-order hold). The disturbance d(t) of
// eq. (2) is the equivalent disturbance in rad/s^3; a truth with physical motors feels it as the
// voltage d / b0_ref at the amplifier's input (b0_ref: the high-frequency gain of the scenario's
// nominal servo), which is exactly eq. (2) for the reduced plant and keeps the same signal in
// volts when a robustness case changes the truth's motor. Within the sample d is the quadratic
// through its continuous part's values at tau = 0, h/2, h, plus at most one step inside the sample
// at tau = step_offset_s: a truth splits the sample there and integrates each part exactly, so a
// load step at t = 1 s is felt from t = 1 s on, not one sample early.
#pragma once

#include <limits>

namespace fsmc {

struct SampleInput {
  double u = 0.0;        //!< the held command, V (after the actuator limit)
  double d_start = 0.0;  //!< continuous part of the disturbance at tau = 0, in the truth's units
  double d_mid = 0.0;    //!< ... at tau = h / 2
  double d_end = 0.0;    //!< ... at tau = h (the left limit: a step at t_k + h belongs to the next sample)
  //! A step of the disturbance strictly inside the sample, at tau = step_offset_s in (0, h);
  //! +infinity when there is none. Steps at tau = 0 are already in d_start, d_mid and d_end.
  double step_offset_s = std::numeric_limits<double>::infinity();
  double step_size = 0.0;  //!< its amplitude, in the same units as d_start

  //! The continuous part at tau in [0, h]: the quadratic through (0, d_start), (h/2, d_mid), (h, d_end).
  [[nodiscard]] constexpr double smooth_at(double tau, double h) const noexcept {
    const double s = tau / h;  // Lagrange basis on s = 0, 1/2, 1
    return d_start * (2.0 * s - 1.0) * (s - 1.0) + d_mid * 4.0 * s * (1.0 - s) + d_end * s * (2.0 * s - 1.0);
  }
  //! The whole disturbance at tau (the step counted from step_offset_s on).
  [[nodiscard]] constexpr double disturbance_at(double tau, double h) const noexcept {
    return smooth_at(tau, h) + (tau >= step_offset_s ? step_size : 0.0);
  }
  [[nodiscard]] constexpr bool has_inner_step() const noexcept {
    return step_offset_s < std::numeric_limits<double>::infinity();
  }
};

}  // namespace fsmc
