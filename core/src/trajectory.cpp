#include "fsmc/core/trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/printf_string.hpp"
#include "prefault.hpp"

namespace fsmc {
namespace {

// More samples than this is a mistaken sample time, not a simulation (1e8 samples at 1 kHz is
// more than a day of motion), so refuse it before allocating gigabytes.
constexpr double max_samples = 1e8;

void require_finite(const Vec2& v, const char* field) {
  if (!v.allFinite()) {
    throw InputError(std::string("motion.") + field + " must be finite (got (" +
                     printf_string("%g", v.x()) + ", " + printf_string("%g", v.y()) + "))");
  }
}

void require(bool ok, const char* field, const char* expected, double value) {
  if (!ok) {
    throw InputError(std::string("motion.") + field + " must be " + expected + " (got " +
                     printf_string("%g", value) + ")");
  }
}

void require_finite_time(double t) {
  if (!std::isfinite(t)) throw InputError("t must be finite (got " + printf_string("%g", t) + ")");
}

//! tau in [0, 1] with s(tau) = sigma, by bisection (s is increasing on [0, 1]).
double scaling_inverse(TimeScaling scaling, double sigma) {
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (time_scaling(scaling, Taylor<0>::constant(mid)).c[0] < sigma ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

//! A point of the path and when the motion passes it.
struct Candidate {
  double t = 0.0;
  Vec2 c{0.0, 0.0};
};

[[noreturn]] void throw_unreachable(const ParallelRobot& robot, int leg, double t, const Vec2& c,
                                    const LegReach& reach) {
  throw InputError("leg " + std::to_string(leg + 1) + " at t = " + printf_string("%.3f", t) +
                   " s: " + robot.describe(leg, c, reach));
}

}  // namespace

void validate(const PointToPointMotion& motion) {
  require_finite(motion.start_m, "start_m");
  require_finite(motion.end_m, "end_m");
  require(std::isfinite(motion.duration_s) && motion.duration_s > 0.0, "duration_s", "> 0",
          motion.duration_s);
  require(std::isfinite(motion.rest_before_s) && motion.rest_before_s >= 0.0, "rest_before_s",
          ">= 0", motion.rest_before_s);
  require(std::isfinite(motion.rest_after_s) && motion.rest_after_s >= 0.0, "rest_after_s", ">= 0",
          motion.rest_after_s);
  if (motion.time_scaling != TimeScaling::minimum_jerk &&
      motion.time_scaling != TimeScaling::minimum_snap) {
    throw InputError("motion.time_scaling must be minimum_jerk or minimum_snap (got " +
                     std::to_string(static_cast<int>(motion.time_scaling)) + ")");
  }
}

TaskSample task_sample(const PointToPointMotion& motion, double t) {
  validate(motion);
  require_finite_time(t);
  const auto [x, y] = task_series<3>(motion, t);
  return {.position_m = {x.c[0], y.c[0]},
          .velocity_m_s = {x.c[1], y.c[1]},
          .acceleration_m_s2 = {2.0 * x.c[2], 2.0 * y.c[2]},
          .jerk_m_s3 = {6.0 * x.c[3], 6.0 * y.c[3]}};
}

std::array<JointReference, 3> joint_references(const ParallelRobot& robot,
                                               const PointToPointMotion& motion, double t) {
  validate(motion);
  require_finite_time(t);
  const auto [x, y] = task_series<3>(motion, t);
  std::array<JointReference, 3> references;
  for (int i = 0; i < 3; ++i) {
    const Taylor<3> theta = robot.inverse_leg(i, x, y);
    references[static_cast<std::size_t>(i)] = {.position = theta.c[0],
                                               .velocity = theta.c[1],
                                               .acceleration = 2.0 * theta.c[2],
                                               .jerk = 6.0 * theta.c[3]};
  }
  return references;
}

void validate_path(const ParallelRobot& robot, const PointToPointMotion& motion) {
  validate(motion);
  const Vec2& a = motion.start_m;
  const Vec2& b = motion.end_m;
  const double t_end = motion.rest_before_s + motion.duration_s;
  const double length2 = (b - a).squaredNorm();
  for (int leg = 0; leg < 3; ++leg) {
    const Vec2& base = robot.geometry().legs[static_cast<std::size_t>(leg)].base_m;
    // Closest point of the segment to A_i at (1 - sigma) a + sigma b.
    const double sigma =
        length2 > 0.0 ? std::clamp((base - a).dot(b - a) / length2, 0.0, 1.0) : 0.0;
    const Vec2 closest = (1.0 - sigma) * a + sigma * b;
    // The robot sits at the start from t = 0; an interior point is passed at t0 + T s^-1(sigma).
    const double t_closest =
        sigma == 0.0 ? 0.0
                     : motion.rest_before_s +
                           motion.duration_s * scaling_inverse(motion.time_scaling, sigma);
    // The farthest point of a segment from A_i is one of its ends.
    const Candidate farthest = (a - base).squaredNorm() >= (b - base).squaredNorm()
                                   ? Candidate{.t = 0.0, .c = a}
                                   : Candidate{.t = t_end, .c = b};
    const Candidate nearest{.t = t_closest, .c = closest};
    // In time order, so that of the two the earlier failure is the one reported.
    const std::array<Candidate, 2> candidates =
        farthest.t <= nearest.t ? std::array{farthest, nearest} : std::array{nearest, farthest};
    for (const Candidate& candidate : candidates) {
      const LegReach reach = robot.leg_reach(leg, candidate.c);
      if (reach.status != LegStatus::reachable) {
        throw_unreachable(robot, leg, candidate.t, candidate.c, reach);
      }
    }
  }
}

std::array<JointReference, 3> joint_references_at(const ParallelRobot& robot, const Taylor<3>& x, const Taylor<3>& y,
                                                  double t) {
  std::array<JointReference, 3> joints;
  for (int i = 0; i < 3; ++i) {
    Taylor<3> theta;
    try {
      theta = robot.inverse_leg(i, x, y);
    } catch (const InputError&) {
      const Vec2 c{x.c[0], y.c[0]};
      throw_unreachable(robot, i, t, c, robot.leg_reach(i, c));
    }
    joints[static_cast<std::size_t>(i)] = {
        .position = theta.c[0], .velocity = theta.c[1], .acceleration = 2.0 * theta.c[2], .jerk = 6.0 * theta.c[3]};
  }
  return joints;
}

void validate_point(const ParallelRobot& robot, const Vec2& c, double t) {
  for (int leg = 0; leg < 3; ++leg)
    if (const LegReach reach = robot.leg_reach(leg, c); reach.status != LegStatus::reachable)
      throw_unreachable(robot, leg, t, c, reach);
}

ReferenceTable sample_task_path(const ParallelRobot& robot, double total_s, double h, const TaskPath& path) {
  const std::size_t n = reference_sample_count(total_s, h);
  ReferenceTable table = reserved_reference_table(3, n + 1, h, true);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h;
    const auto [x, y] = path(t);
    const Vec2 c{x.c[0], y.c[0]};
    validate_point(robot, c, t);  // a general path has no closed-form worst point: every sample
    const std::array<JointReference, 3> joints = joint_references_at(robot, x, y, t);
    table.time_s.push_back(t);
    table.task_position_m.push_back(c);
    table.task_velocity_m_s.push_back({x.c[1], y.c[1]});
    for (std::size_t i = 0; i < 3; ++i) table.legs[i].push_back(joints[i]);
  }
  return table;
}

ReferenceTable reserved_reference_table(std::size_t axes, std::size_t samples, double h, bool end_point) {
  ReferenceTable table;
  table.sample_time_s = h;
  detail::reserve_mapped(table.time_s, samples);
  table.legs.resize(axes);
  for (auto& leg : table.legs) detail::reserve_mapped(leg, samples);
  if (end_point) {
    detail::reserve_mapped(table.task_position_m, samples);
    detail::reserve_mapped(table.task_velocity_m_s, samples);
  }
  return table;
}

std::size_t reference_sample_count(double total, double h) {
  if (!(std::isfinite(h) && h > 0.0)) {
    throw InputError("sample_time_s must be > 0 and finite (got " + printf_string("%g", h) + ")");
  }
  if (h > total) {
    throw InputError("sample_time_s must not exceed the motion's total time " +
                     printf_string("%g", total) + " s (got " + printf_string("%g", h) + ")");
  }
  if (total / h > max_samples) {
    throw InputError("sample_time_s " + printf_string("%g", h) + " s gives " + printf_string("%.3g", total / h) +
                     " samples over " + printf_string("%g", total) + " s, more than the " +
                     printf_string("%.0e", max_samples) + " allowed");
  }
  return static_cast<std::size_t>(std::llround(total / h));
}

ReferenceTable sample_references(const ParallelRobot& robot, const PointToPointMotion& motion,
                                 double sample_time_s) {
  validate(motion);
  const double h = sample_time_s;
  const std::size_t n = reference_sample_count(motion.total_time_s(), h);
  validate_path(robot, motion);

  ReferenceTable table = reserved_reference_table(3, n + 1, h, true);
  // A sample of the references at t, from the series of C(t).
  struct Sample {
    Vec2 position;
    Vec2 velocity;
    std::array<JointReference, 3> joints;
  };
  const auto sample_at = [&](double t) {
    const auto [x, y] = task_series<3>(motion, t);
    // validate_path covered the segment; joint_references_at guards the rounding at a limit.
    return Sample{.position = {x.c[0], y.c[0]}, .velocity = {x.c[1], y.c[1]}, .joints = joint_references_at(robot, x, y, t)};
  };
  // While the robot rests (before the move and after it) every sample is the same constant series,
  // so it is evaluated once per rest, not once per sample: the same values, bit for bit.
  const double move_start = motion.rest_before_s;
  const double move_end = motion.rest_before_s + motion.duration_s;
  std::optional<Sample> rest;
  bool resting_before = true;
  for (std::size_t k = 0; k <= n; ++k) {
    // k h, not a running sum, so that rounding does not accumulate over 600 000 samples.
    const double t = static_cast<double>(k) * h;
    const bool at_rest = t < move_start || t > move_end;
    if (at_rest && (!rest || resting_before != (t < move_start))) {
      rest = sample_at(t);
      resting_before = t < move_start;
    }
    const Sample moving = at_rest ? Sample{} : sample_at(t);
    const Sample& sample = at_rest ? *rest : moving;
    table.time_s.push_back(t);
    table.task_position_m.push_back(sample.position);
    table.task_velocity_m_s.push_back(sample.velocity);
    for (std::size_t i = 0; i < 3; ++i) table.legs[i].push_back(sample.joints[i]);
  }
  return table;
}

}  // namespace fsmc
