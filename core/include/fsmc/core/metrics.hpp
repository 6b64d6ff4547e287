// What a run is judged by. Error integrals use the trapezoidal rule over the samples (exact for an
// error that is linear between samples); command integrals use the rectangle rule, exact for the
// zero-order-held u. T = n h is the run's duration.
//   iae = \int |e| dt, ise = \int e^2 dt, itae = \int t |e| dt, rms = sqrt(ise / T), max |e|
//   chattering = sum_k |u_k - u_{k-1}| / T   (total variation of u per second, V/s)
//   energy = \int u^2 dt (V^2 s), peak_u = max |u| (V), saturated_fraction = share of samples at the limit
// Joint errors are in rad; task-space errors (|C - C_d|) in mm, as engineers read them.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "fsmc/core/simulation.hpp"

namespace fsmc {

struct ErrorMetrics {
  double iae = 0.0;
  double ise = 0.0;
  double itae = 0.0;
  double rms = 0.0;
  double max_abs_error = 0.0;
};

struct LegMetrics {
  ErrorMetrics error;  //!< rad
  double chattering = 0.0;
  double energy = 0.0;
  double peak_u = 0.0;
  double saturated_fraction = 0.0;
};

struct Metrics {
  std::vector<LegMetrics> legs;  //!< one per axis
  //! Of |C - C_d| in mm; empty for a mechanism without an end point (independent axes).
  std::optional<ErrorMetrics> task_mm;
  //! How well the three actual angles meet at one end point: the largest forward-kinematics
  //! residual, mm, and the samples where it did not converge (0 and 0 for one rigid mechanism).
  double max_leg_mismatch_mm = 0.0;
  std::size_t unconverged_end_points = 0;
  //! A mechanism truth's antagonistic torque, rms over the run (N m, joint side), and the copper
  //! loss its currents cost over the run (J); 0 for independent legs.
  double internal_torque_rms_nm = 0.0;
  double internal_joule_j = 0.0;
};

//! Error metrics of samples e_k at t_k = k h, k = 0..n.
[[nodiscard]] ErrorMetrics error_metrics(std::span<const double> error, double sample_time_s);

//! Metrics of one leg; u_max_v is the actuator limit (infinity: never saturated).
[[nodiscard]] LegMetrics leg_metrics(const LegTrace& trace, double sample_time_s, double u_max_v);

[[nodiscard]] Metrics compute_metrics(const Trace& trace, double u_max_v);

}  // namespace fsmc
