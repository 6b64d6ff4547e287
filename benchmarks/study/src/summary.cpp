#include "fsmc/study/summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fsmc::study {

RunSummary summarise(const Metrics& m) {
  RunSummary s;
  const double legs = static_cast<double>(m.legs.size());
  double mean_square = 0.0;
  for (const LegMetrics& leg : m.legs) {
    s.joint_iae += leg.error.iae / legs;
    mean_square += leg.error.rms * leg.error.rms / legs;
    s.joint_max = std::max(s.joint_max, leg.error.max_abs_error);
    s.chattering += leg.chattering / legs;
    s.energy += leg.energy / legs;
    s.peak_u = std::max(s.peak_u, leg.peak_u);
    s.saturated_fraction += leg.saturated_fraction / legs;
  }
  s.joint_rms = std::sqrt(mean_square);
  if (m.task_mm) {  // a mechanism with an end point
    s.task_iae = m.task_mm->iae;
    s.task_rms = m.task_mm->rms;
    s.task_max = m.task_mm->max_abs_error;
  }
  s.leg_mismatch = m.max_leg_mismatch_mm;
  s.internal_torque = m.internal_torque_rms_nm;
  s.internal_joule = m.internal_joule_j;
  return s;
}

std::optional<RunSummary> summarise(const ControllerRun& run) {
  if (run.failure) return std::nullopt;
  return summarise(run.metrics);
}

namespace {
constexpr std::array<SummaryField, 13> fields{{
    {"joint_iae_rad_s", "iae (rad s)", &RunSummary::joint_iae},
    {"joint_rms_rad", "rms (rad)", &RunSummary::joint_rms},
    {"joint_max_abs_error_rad", "max abs e (rad)", &RunSummary::joint_max},
    {"task_iae_mm_s", "task iae (mm s)", &RunSummary::task_iae},
    {"task_rms_mm", "task rms (mm)", &RunSummary::task_rms},
    {"task_max_abs_error_mm", "task max (mm)", &RunSummary::task_max},
    {"chattering_v_s", "chattering (V/s)", &RunSummary::chattering},
    {"energy_v2_s", "energy (V^2 s)", &RunSummary::energy},
    {"peak_u_v", "peak abs u (V)", &RunSummary::peak_u},
    {"saturated_fraction", "saturated (fraction)", &RunSummary::saturated_fraction},
    {"leg_mismatch_mm", "legs apart (mm)", &RunSummary::leg_mismatch},
    {"internal_torque_rms_n_m", "internal torque (N m)", &RunSummary::internal_torque},
    {"internal_joule_j", "its copper loss (J)", &RunSummary::internal_joule},
}};
}  // namespace

std::span<const SummaryField> summary_fields() noexcept { return fields; }

}  // namespace fsmc::study
