// Point-to-point task-space motion of the end point and the joint references it implies.
//
// The paper moves C from (0.25, 0.25) m to (0.30, 0.30) m (in 10 minutes; 10 s is our default so
// that a run is short). The path is the straight segment, timed by a smooth scaling s(tau):
//   C(t) = (1 - s) start + s end,  tau = (t - rest_before_s) / duration_s clamped to [0, 1],
//   minimum_jerk: s = 10 tau^3 - 15 tau^4 + 6 tau^5        (s, s', s'' zero at both ends)
//   minimum_snap: s = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7  (s''' zero at both ends too)
// The robot rests at `start` for rest_before_s and at `end` for rest_after_s.
// The controller (paper eq. 4 and 6) needs theta_d, theta_d', theta_d'', theta_d''' per leg: they
// come exactly from the inverse kinematics evaluated on Taylor<3> series of C(t), never from
// finite differences.
//
// Units: m, m/s, m/s^2, m/s^3 in task space; rad, rad/s, rad/s^2, rad/s^3 for the joints; s.
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <vector>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/taylor.hpp"

namespace fsmc {

enum class TimeScaling {
  minimum_jerk,  //!< quintic 10 s^3 - 15 s^4 + 6 s^5; jerk jumps to 60/T^3 at the ends
  minimum_snap,  //!< septic 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7; jerk zero at the ends
};
template <>
struct EnumNames<TimeScaling> {
  static constexpr std::array<EnumWord<TimeScaling>, 2> words{
      {{TimeScaling::minimum_jerk, "minimum_jerk"}, {TimeScaling::minimum_snap, "minimum_snap"}}};
};

//! s(tau) of the scaling on a series tau (Horner), for tau in [0, 1]: s(0) = 0, s(1) = 1.
template <int N>
[[nodiscard]] Taylor<N> time_scaling(TimeScaling scaling, const Taylor<N>& tau);

struct PointToPointMotion {
  Vec2 start_m{0.25, 0.25};
  Vec2 end_m{0.30, 0.30};
  double duration_s = 10.0;    //!< T, time of the move itself
  double rest_before_s = 0.5;  //!< the move starts at t = rest_before_s
  double rest_after_s = 1.0;   //!< hold at end_m after the move
  TimeScaling time_scaling = TimeScaling::minimum_jerk;

  //! rest_before_s + duration_s + rest_after_s.
  [[nodiscard]] double total_time_s() const { return rest_before_s + duration_s + rest_after_s; }
};

//! Throws InputError naming the field, e.g. "motion.duration_s must be > 0 (got -1)".
void validate(const PointToPointMotion& motion);

struct TaskSample {
  Vec2 position_m{0.0, 0.0};
  Vec2 velocity_m_s{0.0, 0.0};
  Vec2 acceleration_m_s2{0.0, 0.0};
  Vec2 jerk_m_s3{0.0, 0.0};
};

//! C(t) as Taylor<N> series in t (x and y): the move on [rest_before_s, rest_before_s + T],
//! constant series (all derivatives 0) before and after. Assumes a valid motion and finite t.
//! s(t) of a motion's time scaling as a series in t (the k-th coefficient scaled by T^-k): 0
//! before the move, 1 after it. Any motion with duration_s, rest_before_s and time_scaling.
template <int N, class Timed>
[[nodiscard]] Taylor<N> scaling_series(const Timed& motion, double t);

template <int N>
[[nodiscard]] std::array<Taylor<N>, 2> task_series(const PointToPointMotion& motion, double t);

//! C and its first three derivatives at t; holds start before the move and end after it.
[[nodiscard]] TaskSample task_sample(const PointToPointMotion& motion, double t);

struct JointReference {
  double position = 0.0;      //!< rad
  double velocity = 0.0;      //!< rad/s
  double acceleration = 0.0;  //!< rad/s^2
  double jerk = 0.0;          //!< rad/s^3
};

//! theta_d and its first three derivatives of each leg at t, exact via Taylor<3>. Throws
//! InputError when C(t) is unreachable for a leg. Allocation-free.
[[nodiscard]] std::array<JointReference, 3> joint_references(const ParallelRobot& robot,
                                                             const PointToPointMotion& motion,
                                                             double t);

//! References of every leg sampled at t_k = k h, k = 0..n with n = round(total_time / h): the last
//! sample is at total time when h divides it (otherwise within h/2 of it).
struct ReferenceTable {
  double sample_time_s = 0.0;
  std::vector<double> time_s;
  std::vector<std::vector<JointReference>> legs;  //!< one per axis, each k = 0..n
  std::vector<Vec2> task_position_m;
  std::vector<Vec2> task_velocity_m_s;
};

//! Throws InputError unless every leg reaches every point of the motion's segment without coming
//! near a singularity. Exact, not sampled: |A_i C| is convex along the segment and each limit is
//! monotone or unimodal in it, so the farthest and the closest point decide. The message names
//! the leg, the time and the distance of the worst point, e.g.
//! "leg 1 at t = 5.500 s: point (30.0, 250.0) mm is 30.0 mm from A1, inside its minimum reach ...".
void validate_path(const ParallelRobot& robot, const PointToPointMotion& motion);

//! n for a motion of `total_s` sampled at h (samples k = 0..n): InputError unless h is finite,
//! > 0, at most the motion's length and gives at most the samples a run may have.
[[nodiscard]] std::size_t reference_sample_count(double total_s, double sample_time_s);

//! Every leg's reference at t from the series of C(t) (inverse kinematics on Taylor<3>);
//! InputError "leg i at t = ... s: ..." where a leg cannot reach C. Allocation-free.
[[nodiscard]] std::array<JointReference, 3> joint_references_at(const ParallelRobot& robot, const Taylor<3>& x,
                                                                const Taylor<3>& y, double t);

//! InputError "leg i at t = ... s: ..." unless every leg reaches c away from its singularities.
void validate_point(const ParallelRobot& robot, const Vec2& c, double t);

//! C(t) as series in t (m): a path of the end point known only pointwise (a record's spline).
using TaskPath = std::function<std::array<Taylor<3>, 2>(double)>;

//! The references of `path` at t_k = k h, k = 0..round(total / h), C's and every leg's; every
//! sample checked with validate_point (a general path has no closed form for its worst point).
[[nodiscard]] ReferenceTable sample_task_path(const ParallelRobot& robot, double total_s, double sample_time_s,
                                              const TaskPath& path);

//! An empty table for `samples` samples of `axes` axes at h (and of the end point's position and
//! velocity), its storage reserved and its pages touched, so that filling it moves nothing.
[[nodiscard]] ReferenceTable reserved_reference_table(std::size_t axes, std::size_t samples, double h, bool end_point);

//! Validates the motion, h (0 < h <= total time) and the path (validate_path), then samples.
[[nodiscard]] ReferenceTable sample_references(const ParallelRobot& robot,
                                               const PointToPointMotion& motion,
                                               double sample_time_s);

// ---- templates ----------------------------------------------------------------------------------

template <int N>
Taylor<N> time_scaling(TimeScaling scaling, const Taylor<N>& tau) {
  // Coefficients of tau^0 .. tau^7; Horner keeps s(1) = 1 exact (all partial sums are integers).
  static constexpr std::array<double, 8> quintic{0, 0, 0, 10, -15, 6, 0, 0};
  static constexpr std::array<double, 8> septic{0, 0, 0, 0, 35, -84, 70, -20};
  const std::array<double, 8>& a = scaling == TimeScaling::minimum_snap ? septic : quintic;
  Taylor<N> s = Taylor<N>::constant(a[7]);
  for (std::size_t k = 7; k-- > 0;) s = s * tau + a[k];
  return s;
}

template <int N, class Timed>
Taylor<N> scaling_series(const Timed& motion, double t) {
  const double t0 = motion.rest_before_s;
  const double t1 = motion.rest_before_s + motion.duration_s;
  if (t < t0) return Taylor<N>::constant(0.0);
  if (t > t1) return Taylor<N>::constant(1.0);
  // Expand in tau = (t - t0) / T (clamped against rounding), then d^k/dt^k = T^-k d^k/dtau^k.
  // Expanding in tau keeps every coefficient at tau = 0 and 1 an exact integer, so the
  // boundary conditions hold exactly, not to rounding.
  const double tau = std::clamp((t - t0) / motion.duration_s, 0.0, 1.0);
  Taylor<N> s = time_scaling(motion.time_scaling, Taylor<N>::variable(tau));
  double scale = 1.0;
  for (double& sk : s.c) {
    sk *= scale;
    scale /= motion.duration_s;
  }
  return s;
}

template <int N>
std::array<Taylor<N>, 2> task_series(const PointToPointMotion& motion, double t) {
  const Taylor<N> s = scaling_series<N>(motion, t);
  // (1 - s) start + s end is exact at both ends, unlike start + s (end - start).
  const Taylor<N> one_minus_s = 1.0 - s;
  return {one_minus_s * motion.start_m.x() + s * motion.end_m.x(),
          one_minus_s * motion.start_m.y() + s * motion.end_m.y()};
}

}  // namespace fsmc
