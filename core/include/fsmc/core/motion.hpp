// What a run follows: a motion, in the end point's space (the planar robot's point-to-point move
// of C, trajectory.hpp) or in joint space (each axis from its start to its end with the same time
// scalings). A mechanism turns a motion into every axis's references (mechanism.hpp); which
// motions a kind accepts, it says.
#pragma once

#include <cstddef>
#include <variant>
#include <vector>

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
};

//! Throws InputError naming motion.<member> unless start and end are `axes` finite values each and
//! the times are as for PointToPointMotion (T > 0, rests >= 0, all finite).
void validate(const JointMotion& motion, std::size_t axes);

using Motion = std::variant<PointToPointMotion, JointMotion>;

[[nodiscard]] double total_time_s(const Motion& motion);

//! Throws InputError naming motion.<member> for a motion that breaks its own rules (the
//! mechanism checks what it can follow: Mechanism::validate_motion).
void validate(const Motion& motion, std::size_t axes);

//! The joint references of `motion` at t_k = k h, k = 0..n (n = round(total / h)), one table per
//! axis; no end point (task_position_m and task_velocity_m_s stay empty).
[[nodiscard]] ReferenceTable sample_joint_motion(const JointMotion& motion, double sample_time_s);

}  // namespace fsmc
