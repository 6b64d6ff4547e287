// What a run follows: a motion, in the end point's space (the planar robot's point-to-point move
// of C, trajectory.hpp) or in joint space (each axis from its start to its end with the same time
// scalings), or a reference recorded elsewhere (a CSV of t and one column per axis or per
// coordinate of the end point) made smooth to y''' (reference_spline.hpp). A mechanism turns a
// motion into every axis's references (mechanism.hpp); which motions a kind accepts, it says.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "fsmc/core/reference_spline.hpp"
#include "fsmc/core/trajectory.hpp"

namespace fsmc {

//! Every axis from `start` to `end` (its own unit: rad for a rotary axis, m for a linear one), all
//! on one time scaling: y_d,i(t) = (1 - s(tau)) start_i + s(tau) end_i, tau = (t - rest_before) / T.
struct JointMotion {
  std::vector<double> start{0.0};
  std::vector<double> end{1.0};
  double duration_s = 1.0;     //!< T, time of the move itself
  double rest_before_s = 0.5;  //!< the move starts at t = rest_before_s
  double rest_after_s = 1.0;   //!< hold at `end` after the move
  TimeScaling time_scaling = TimeScaling::minimum_jerk;

  //! rest_before_s + duration_s + rest_after_s.
  [[nodiscard]] double total_time_s() const { return rest_before_s + duration_s + rest_after_s; }
  [[nodiscard]] bool operator==(const JointMotion&) const = default;
};

//! Throws InputError naming motion.<member> unless start and end are `axes` finite values each and
//! the times are as for PointToPointMotion (T > 0, rests >= 0, all finite).
void validate(const JointMotion& motion, std::size_t axes);

//! Through waypoints p_0 .. p_m, stopping at each: segment i moves from p_i to p_i+1 in
//! durations_s[i] on the time scaling (so that speed and acceleration are zero at every waypoint),
//! then dwells there for dwell_s (not after the last, where rest_after_s holds). In joint space
//! every point has one value per axis; in task space (task_space) it is the end point's (x, y) in
//! m, each segment the straight line between its points. Point-to-point is the case m = 1.
struct WaypointMotion {
  std::vector<std::vector<double>> points{{0.0}, {1.0}};
  std::vector<double> durations_s{1.0};  //!< one per segment: points.size() - 1
  double dwell_s = 0.0;
  double rest_before_s = 0.5;
  double rest_after_s = 1.0;
  TimeScaling time_scaling = TimeScaling::minimum_jerk;
  bool task_space = false;

  [[nodiscard]] double total_time_s() const;
  //! Segment i's start time: rest_before_s + sum_{j<i} (durations_s[j] + dwell_s).
  [[nodiscard]] double segment_start_s(std::size_t i) const;
  //! The segment that moves, or holds, at t: the first before the motion, the last after it.
  [[nodiscard]] std::size_t segment_at(double t) const;
  //! Every coordinate's Taylor<3> at t (points[0].size() of them), into out.
  void series(double t, std::span<Taylor<3>> out) const;
  [[nodiscard]] bool operator==(const WaypointMotion&) const = default;
};

//! Throws InputError naming motion.<member>: at least two points, each of `coordinates` finite
//! values, one duration > 0 per segment, dwell and rests >= 0.
void validate(const WaypointMotion& motion, std::size_t coordinates);

//! A reference recorded elsewhere, followed from its first sample (t = 0 of the run) to its last:
//! one column per axis (joint space) or the end point's x and y in m (task space). The curve is
//! fitted once, when the record is read, and shared by every copy of the scenario.
struct RecordedMotion {
  std::shared_ptr<const ReferenceSpline> curve;
  bool task_space = false;  //!< the columns are the end point's x and y, not the axes
  std::string source;       //!< the record's file, as messages and reports name it

  [[nodiscard]] double total_time_s() const { return curve->duration_s(); }
  //! The same record and fit (the curve shared, not two equal fits).
  [[nodiscard]] bool operator==(const RecordedMotion&) const = default;
};

//! Throws InputError naming motion unless the curve exists and has `columns` columns.
void validate(const RecordedMotion& motion, std::size_t columns);

using Motion = std::variant<PointToPointMotion, JointMotion, WaypointMotion, RecordedMotion>;

[[nodiscard]] double total_time_s(const Motion& motion);

//! Throws InputError naming motion.<member> for a motion that breaks its own rules (the
//! mechanism checks what it can follow: Mechanism::validate_motion).
void validate(const Motion& motion, std::size_t axes);

//! The joint references of `motion` at t_k = k h, k = 0..n (n = round(total / h)), one table per
//! axis; no end point (task_position_m and task_velocity_m_s stay empty).
[[nodiscard]] ReferenceTable sample_joint_motion(const JointMotion& motion, double sample_time_s);
//! The same through joint-space waypoints.
[[nodiscard]] ReferenceTable sample_joint_motion(const WaypointMotion& motion, double sample_time_s);
//! The same for a record in joint space: every axis's f, f', f'', f''' of its column.
[[nodiscard]] ReferenceTable sample_joint_motion(const RecordedMotion& motion, double sample_time_s);

}  // namespace fsmc
