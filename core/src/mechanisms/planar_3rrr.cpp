#include "fsmc/core/mechanisms/planar_3rrr.hpp"

#include <string>

#include <Eigen/LU>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/mechanism_truth.hpp"
#include "fsmc/core/printf_string.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/core/simulation.hpp"
#include "../prefault.hpp"

namespace fsmc {

std::shared_ptr<const Mechanism> Planar3rrrSpec::make() const { return std::make_shared<const Planar3rrr>(geometry); }

namespace {

//! The recorded path of C as series in t.
TaskPath path_of(const RecordedMotion& recorded) {
  return [curve = recorded.curve](double t) {
    std::array<Taylor<3>, 2> c;
    curve->series(t, c);
    return c;
  };
}

//! C through its waypoints as series in t.
TaskPath path_of(const WaypointMotion& waypoints) {
  return [&waypoints](double t) {
    std::array<Taylor<3>, 2> c;
    waypoints.series(t, c);
    return c;
  };
}

//! Segment i of the waypoints as the point-to-point move validate_path checks exactly: the robot
//! waits at its start until the segment starts, so the times it reports are the motion's.
PointToPointMotion segment(const WaypointMotion& waypoints, std::size_t i) {
  const auto& a = waypoints.points[i];
  const auto& b = waypoints.points[i + 1];
  return {.start_m = {a[0], a[1]}, .end_m = {b[0], b[1]}, .duration_s = waypoints.durations_s[i],
          .rest_before_s = waypoints.segment_start_s(i), .rest_after_s = 0.0, .time_scaling = waypoints.time_scaling};
}

}  // namespace

namespace {

//! InputError unless the motion is the end point's: three legs on two coordinates must agree.
void require_task_space(const Motion& motion) {
  const auto* recorded = std::get_if<RecordedMotion>(&motion);
  const auto* waypoints = std::get_if<WaypointMotion>(&motion);
  if (std::holds_alternative<JointMotion>(motion) || (recorded && !recorded->task_space) ||
      (waypoints && !waypoints->task_space))
    throw InputError("motion: the planar_3rrr mechanism's three legs drive two coordinates, so its joint "
                     "references must meet at one end point, which a motion given per leg does not; give the "
                     "end point's move (start_mm, end_mm), its waypoints (waypoints_mm) or a record of its x and y");
}

}  // namespace

void Planar3rrr::validate_motion(const Motion& motion) const {
  require_task_space(motion);
  const auto* recorded = std::get_if<RecordedMotion>(&motion);
  const auto* waypoints = std::get_if<WaypointMotion>(&motion);
  // An unreachable or singular point anywhere on the path makes the scenario invalid, not the run.
  try {
    if (recorded) {
      validate(*recorded, 2);
      // At the record's own samples; references() checks every sample of the run instead.
      const TaskPath path = path_of(*recorded);
      const std::vector<double>& times = recorded->curve->time_s();
      for (const double t : times) {
        const auto [x, y] = path(t - times.front());
        validate_point(robot_, {x.c[0], y.c[0]}, t - times.front());
      }
    } else if (waypoints) {
      validate(*waypoints, 2);
      for (std::size_t i = 0; i < waypoints->durations_s.size(); ++i) validate_path(robot_, segment(*waypoints, i));
    } else {
      validate_path(robot_, std::get<PointToPointMotion>(motion));
    }
  } catch (const InputError& error) {
    const std::string what = error.what();
    throw InputError(what.rfind("motion", 0) == 0 ? what : "motion: " + what);
  }
}

ReferenceTable Planar3rrr::references(const Motion& motion, double sample_time_s) const {
  if (const auto* recorded = std::get_if<RecordedMotion>(&motion)) {
    require_task_space(motion);
    validate(*recorded, 2);
    // Every sample of the run is checked as it is sampled: the record's own samples need no scan.
    return sample_task_path(robot_, recorded->total_time_s(), sample_time_s, path_of(*recorded));
  }
  validate_motion(motion);
  if (const auto* waypoints = std::get_if<WaypointMotion>(&motion))
    return sample_task_path(robot_, waypoints->total_time_s(), sample_time_s, path_of(*waypoints));
  return sample_references(robot_, std::get<PointToPointMotion>(motion), sample_time_s);
}

namespace {

[[noreturn]] void no_common_end_point(double t, const std::string& why) {
  // Legs that no longer meet at a reachable end point are a run gone wrong, not bad input.
  throw SimulationDiverged("at t = " + printf_string("%g", t) + " s the legs' angles have no common end point (" + why +
                               "): the run diverged",
                           t, 0);
}

}  // namespace

// C from the three joint angles, and how well the legs meet. The end point comes in closed form
// from the elbows (no guess, no iteration from afar); the Jacobian from the same sines and cosines
// says whether C' exists (no leg's links aligned), which end_point_velocity relies on.
void Planar3rrr::recover_end_points(Trace& trace) const {
  const std::size_t n = trace.size();
  detail::reserve_mapped(trace.task_actual_m, n);
  detail::reserve_mapped(trace.leg_mismatch_m, n);
  trace.unconverged_end_points = 0;
  const std::vector<double>& time = trace.time_s();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d theta(trace.legs[0].position[k], trace.legs[1].position[k], trace.legs[2].position[k]);
    if (!theta.allFinite()) no_common_end_point(time[k], "an angle is not finite");
    const ElbowPoints elbows = robot_.elbows(theta);
    const ForwardSolution c = robot_.end_point(elbows);
    if (!c.point_m.allFinite()) no_common_end_point(time[k], "the three elbows are collinear");
    Eigen::Matrix<double, 3, 2> j;
    const int aligned = robot_.joint_jacobian(elbows, c.point_m, j);
    if (aligned >= 0) {
      no_common_end_point(time[k], "leg " + std::to_string(aligned + 1) + ": its links are aligned at (" +
                                       printf_string("%.1f", 1e3 * c.point_m.x()) + ", " +
                                       printf_string("%.1f", 1e3 * c.point_m.y()) + ") mm");
    }
    trace.task_actual_m.push_back(c.point_m);
    trace.leg_mismatch_m.push_back(c.residual_m);
    if (!c.converged) ++trace.unconverged_end_points;
  }
}

Vec2 Planar3rrr::end_point_of(std::span<const double> positions) const {
  const Eigen::Vector3d theta(positions[0], positions[1], positions[2]);
  return robot_.end_point(robot_.elbows(theta)).point_m;
}

// C' from the three joint speeds, least squares through the joint Jacobian at the actual angles
// (theta' = J C'); the run checked that every leg has its row there (no links aligned).
std::vector<Vec2> Planar3rrr::end_point_velocity(const Trace& trace) const {
  std::vector<Vec2> velocity;
  velocity.reserve(trace.task_actual_m.size());
  const auto& legs = trace.legs;
  for (std::size_t k = 0; k < trace.task_actual_m.size(); ++k) {
    const Eigen::Vector3d theta(legs[0].position[k], legs[1].position[k], legs[2].position[k]);
    Eigen::Matrix<double, 3, 2> j;
    (void)robot_.joint_jacobian(robot_.elbows(theta), trace.task_actual_m[k], j);
    const Eigen::Vector3d theta_dot(legs[0].velocity[k], legs[1].velocity[k], legs[2].velocity[k]);
    velocity.push_back((j.transpose() * j).inverse() * (j.transpose() * theta_dot));
  }
  return velocity;
}

std::unique_ptr<Truth> Planar3rrr::coupled_truth(const Scenario& scenario) const {
  return std::make_unique<MechanismTruth>(robot_, scenario.truth_motors(), scenario.truth.extras,
                                          scenario.truth.mechanism, scenario.nominal_b0(),
                                          scenario.simulation.sample_time_s);
}

}  // namespace fsmc
