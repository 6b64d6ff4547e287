#include "fsmc/core/motion.hpp"

#include <cmath>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"
#include "prefault.hpp"

namespace fsmc {

namespace {

void require_axis_values(const std::vector<double>& values, std::size_t axes, const std::string& field) {
  if (values.size() != axes)
    throw InputError(field + ": " + std::to_string(values.size()) + " values for " + std::to_string(axes) +
                     " axes (one per axis)");
  for (std::size_t i = 0; i < values.size(); ++i) require_finite(values[i], field + "[" + std::to_string(i) + "]");
}

}  // namespace

void validate(const JointMotion& motion, std::size_t axes) {
  require_axis_values(motion.start, axes, "motion.start");
  require_axis_values(motion.end, axes, "motion.end");
  require_positive(motion.duration_s, "motion.duration_s");
  require_non_negative(motion.rest_before_s, "motion.rest_before_s");
  require_non_negative(motion.rest_after_s, "motion.rest_after_s");
}

double total_time_s(const Motion& motion) {
  return std::visit([](const auto& m) { return m.total_time_s(); }, motion);
}

void validate(const Motion& motion, std::size_t axes) {
  if (const auto* joint = std::get_if<JointMotion>(&motion)) {
    validate(*joint, axes);
  } else {
    validate(std::get<PointToPointMotion>(motion));
  }
}

ReferenceTable sample_joint_motion(const JointMotion& motion, double sample_time_s) {
  validate(motion, motion.start.size());
  const double h = sample_time_s;
  const std::size_t n = reference_sample_count(motion.total_time_s(), h);
  const std::size_t axes = motion.start.size();
  ReferenceTable table;
  table.sample_time_s = h;
  detail::reserve_mapped(table.time_s, n + 1);
  table.legs.resize(axes);
  for (auto& leg : table.legs) detail::reserve_mapped(leg, n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h;  // k h, not a running sum: no drift over long runs
    const Taylor<3> s = scaling_series<3>(motion, t);
    const Taylor<3> one_minus_s = 1.0 - s;
    table.time_s.push_back(t);
    for (std::size_t i = 0; i < axes; ++i) {
      // (1 - s) start + s end is exact at both ends, unlike start + s (end - start).
      const Taylor<3> y = one_minus_s * motion.start[i] + s * motion.end[i];
      table.legs[i].push_back({.position = y.c[0], .velocity = y.c[1], .acceleration = 2.0 * y.c[2], .jerk = 6.0 * y.c[3]});
    }
  }
  return table;
}

}  // namespace fsmc
