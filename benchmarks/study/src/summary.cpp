#include "fsmc/study/summary.hpp"

#include <algorithm>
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
  s.task_iae = m.task_mm.iae;
  s.task_rms = m.task_mm.rms;
  s.task_max = m.task_mm.max_abs_error;
  return s;
}

}  // namespace fsmc::study
