#include "fsmc/core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "metrics_accumulator.hpp"

namespace fsmc {

ErrorMetrics error_metrics(std::span<const double> error, double sample_time_s) {
  detail::ErrorAccumulator m(sample_time_s);
  for (std::size_t k = 0; k < error.size(); ++k) m.add(k, error[k]);
  return m.finish(error.size());
}

LegMetrics leg_metrics(const LegTrace& trace, double sample_time_s, double u_max_v) {
  detail::LegMetricsAccumulator m(trace.u.size(), sample_time_s, u_max_v);
  for (std::size_t k = 0; k < trace.u.size(); ++k) m.add(k, trace.error[k], trace.u[k]);
  return m.finish();
}

Metrics compute_metrics(const Trace& trace, double u_max_v) {
  Metrics m;
  for (const LegTrace& leg : trace.legs) m.legs.push_back(leg_metrics(leg, trace.sample_time_s, u_max_v));
  // The task error is fed to the accumulator as it is computed (error_metrics' operations in its
  // order), not stored first; a trace without end points (independent axes) has none.
  if (!trace.task_actual_m.empty()) {
    const std::vector<Vec2>& desired = trace.task_desired_m();
    detail::ErrorAccumulator task(trace.sample_time_s);
    for (std::size_t k = 0; k < trace.size(); ++k) task.add(k, 1e3 * (trace.task_actual_m[k] - desired[k]).norm());
    m.task_mm = task.finish(trace.size());
  }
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
