#include "fsmc/core/motion.hpp"

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

namespace {

void require_axis_values(const std::vector<double>& values, std::size_t axes, const std::string& field) {
  if (values.size() != axes)
    throw InputError(field + ": " + std::to_string(values.size()) + " values for " + std::to_string(axes) +
                     " axes (one per axis)");
  for (std::size_t i = 0; i < values.size(); ++i) require_finite(values[i], field + "[" + std::to_string(i) + "]");
}

//! References of `axes` axes at t_k = k h, k = 0..n, from series(t, out): every axis's Taylor<3>.
template <class Series>
ReferenceTable sample_joint_series(std::size_t axes, double total_s, double h, Series&& series) {
  const std::size_t n = reference_sample_count(total_s, h);
  ReferenceTable table = reserved_reference_table(axes, n + 1, h, false);
  std::vector<Taylor<3>> y(axes);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h;  // k h, not a running sum: no drift over long runs
    series(t, std::span<Taylor<3>>(y));
    table.time_s.push_back(t);
    for (std::size_t i = 0; i < axes; ++i)
      table.legs[i].push_back({.position = y[i].c[0], .velocity = y[i].c[1], .acceleration = 2.0 * y[i].c[2], .jerk = 6.0 * y[i].c[3]});
  }
  return table;
}

}  // namespace

double WaypointMotion::segment_start_s(std::size_t i) const {
  double t = rest_before_s;
  for (std::size_t j = 0; j < i; ++j) t += durations_s[j] + dwell_s;
  return t;
}

double WaypointMotion::total_time_s() const {
  return segment_start_s(durations_s.size() - 1) + durations_s.back() + rest_after_s;
}

std::size_t WaypointMotion::segment_at(double t) const {
  std::size_t i = 0;
  for (double start = rest_before_s + durations_s[0] + dwell_s; i + 1 < durations_s.size() && t >= start;
       start += durations_s[i] + dwell_s)
    ++i;
  return i;
}

void WaypointMotion::series(double t, std::span<Taylor<3>> out) const {
  const std::size_t i = segment_at(t);
  struct Segment {
    double duration_s, rest_before_s;
    TimeScaling time_scaling;
  };
  const Taylor<3> s = scaling_series<3>(Segment{durations_s[i], segment_start_s(i), time_scaling}, t);
  const Taylor<3> one_minus_s = 1.0 - s;  // exact at both ends, as in sample_joint_motion
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = one_minus_s * points[i][c] + s * points[i + 1][c];
}

void validate(const WaypointMotion& motion, std::size_t coordinates) {
  if (motion.points.size() < 2)
    throw InputError("motion.waypoints: " + std::to_string(motion.points.size()) + " points; a motion needs two or more",
                     "motion.waypoints");
  for (std::size_t i = 0; i < motion.points.size(); ++i)
    require_axis_values(motion.points[i], coordinates, "motion.waypoints[" + std::to_string(i) + "]");
  if (motion.durations_s.size() != motion.points.size() - 1)
    throw InputError("motion.durations_s: " + std::to_string(motion.durations_s.size()) + " durations for " +
                         std::to_string(motion.points.size() - 1) + " segments (one per segment)",
                     "motion.durations_s");
  for (std::size_t i = 0; i < motion.durations_s.size(); ++i)
    require_positive(motion.durations_s[i], "motion.durations_s[" + std::to_string(i) + "]");
  require_non_negative(motion.dwell_s, "motion.dwell_s");
  require_non_negative(motion.rest_before_s, "motion.rest_before_s");
  require_non_negative(motion.rest_after_s, "motion.rest_after_s");
}

void validate(const RecordedMotion& motion, std::size_t columns) {
  if (!motion.curve) throw InputError("motion: the recorded reference was not read");
  if (motion.curve->dimension() != columns)
    throw InputError("motion: " + motion.source + " gives " + std::to_string(motion.curve->dimension()) +
                     " columns besides t for " + std::to_string(columns) +
                     (motion.task_space ? " coordinates of the end point (x and y)" : " axes (one per axis)"));
}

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
  } else if (const auto* recorded = std::get_if<RecordedMotion>(&motion)) {
    validate(*recorded, recorded->task_space ? 2 : axes);
  } else if (const auto* waypoints = std::get_if<WaypointMotion>(&motion)) {
    validate(*waypoints, waypoints->task_space ? 2 : axes);
  } else {
    validate(std::get<PointToPointMotion>(motion));
  }
}

ReferenceTable sample_joint_motion(const JointMotion& motion, double sample_time_s) {
  validate(motion, motion.start.size());
  return sample_joint_series(motion.start.size(), motion.total_time_s(), sample_time_s,
                             [&](double t, std::span<Taylor<3>> y) {
                               const Taylor<3> s = scaling_series<3>(motion, t);
                               // (1 - s) start + s end is exact at both ends, unlike start + s (end - start).
                               const Taylor<3> one_minus_s = 1.0 - s;
                               for (std::size_t i = 0; i < y.size(); ++i) y[i] = one_minus_s * motion.start[i] + s * motion.end[i];
                             });
}

ReferenceTable sample_joint_motion(const WaypointMotion& motion, double sample_time_s) {
  if (motion.task_space) throw std::logic_error("sample_joint_motion: the waypoints are the end point's");
  validate(motion, motion.points.empty() ? 0 : motion.points.front().size());
  return sample_joint_series(motion.points.front().size(), motion.total_time_s(), sample_time_s,
                             [&](double t, std::span<Taylor<3>> y) { motion.series(t, y); });
}

ReferenceTable sample_joint_motion(const RecordedMotion& motion, double sample_time_s) {
  if (motion.task_space) throw std::logic_error("sample_joint_motion: " + motion.source + " is a path of the end point");
  validate(motion, motion.curve ? motion.curve->dimension() : 0);
  return sample_joint_series(motion.curve->dimension(), motion.total_time_s(), sample_time_s,
                             [&](double t, std::span<Taylor<3>> y) { motion.curve->series(t, y); });
}

}  // namespace fsmc
