#include "fsmc/core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fsmc {

ErrorMetrics error_metrics(std::span<const double> error, double sample_time_s) {
  ErrorMetrics m;
  const std::size_t n = error.size();
  if (n == 0) return m;
  const double h = sample_time_s;
  for (std::size_t k = 0; k < n; ++k) m.max_abs_error = std::max(m.max_abs_error, std::abs(error[k]));
  if (n < 2) return m;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double t0 = static_cast<double>(k) * h;
    const double t1 = t0 + h;
    const double e0 = error[k];
    const double e1 = error[k + 1];
    m.iae += 0.5 * h * (std::abs(e0) + std::abs(e1));
    m.ise += 0.5 * h * (e0 * e0 + e1 * e1);
    m.itae += 0.5 * h * (t0 * std::abs(e0) + t1 * std::abs(e1));
  }
  const double duration = static_cast<double>(n - 1) * h;
  m.rms = std::sqrt(m.ise / duration);
  return m;
}

LegMetrics leg_metrics(const LegTrace& trace, double sample_time_s, double u_max_v) {
  LegMetrics m;
  m.error = error_metrics(trace.error, sample_time_s);
  const std::size_t n = trace.u.size();
  if (n < 2) return m;
  // Samples 0..n-2 are the commands actually held over an interval.
  const std::size_t applied = n - 1;
  const double duration = static_cast<double>(applied) * sample_time_s;
  std::size_t saturated = 0;
  for (std::size_t k = 0; k < applied; ++k) {
    const double u = trace.u[k];
    if (k > 0) m.chattering += std::abs(u - trace.u[k - 1]);
    m.energy += u * u * sample_time_s;
    m.peak_u = std::max(m.peak_u, std::abs(u));
    if (std::isfinite(u_max_v) && std::abs(u) >= u_max_v) ++saturated;
  }
  m.chattering /= duration;
  m.saturated_fraction = static_cast<double>(saturated) / static_cast<double>(applied);
  return m;
}

Metrics compute_metrics(const Trace& trace, double u_max_v) {
  Metrics m;
  for (int leg = 0; leg < 3; ++leg) m.legs[leg] = leg_metrics(trace.legs[leg], trace.sample_time_s, u_max_v);
  std::vector<double> task_error_mm(trace.size());
  for (std::size_t k = 0; k < trace.size(); ++k)
    task_error_mm[k] = 1e3 * (trace.task_actual_m[k] - trace.task_desired_m[k]).norm();
  m.task_mm = error_metrics(task_error_mm, trace.sample_time_s);
  for (double r : trace.leg_mismatch_m) m.max_leg_mismatch_mm = std::max(m.max_leg_mismatch_mm, 1e3 * r);
  m.unconverged_end_points = trace.unconverged_end_points;
  if (!trace.internal_torque_nm.empty()) {
    double square_sum = 0.0;
    for (double tau : trace.internal_torque_nm) square_sum += tau * tau;
    m.internal_torque_rms_nm = std::sqrt(square_sum / static_cast<double>(trace.internal_torque_nm.size()));
    // The rectangle rule over the held samples, as for the command's energy.
    for (std::size_t k = 0; k + 1 < trace.internal_joule_power_w.size(); ++k)
      m.internal_joule_j += trace.internal_joule_power_w[k] * trace.sample_time_s;
  }
  return m;
}

}  // namespace fsmc
