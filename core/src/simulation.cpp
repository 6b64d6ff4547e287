#include "fsmc/core/simulation.hpp"

#include <Eigen/LU>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/leg_metrics_run.hpp"
#include "fsmc/core/printf_string.hpp"
#include "fsmc/core/reduced_truth.hpp"
#include "fsmc/core/validation.hpp"
#include "leg_loop.hpp"
#include "prefault.hpp"

namespace fsmc {

void validate(const SimulationOptions& options, const std::string& field) {
  validate_options(options, simulation_option_fields, FieldNames::member, field);
  if (options.delay_samples > max_delay_samples)
    reject(field + ".delay_samples", "<= " + std::to_string(max_delay_samples), options.delay_samples);
  for (int i = 0; i < 3; ++i) require_finite(options.initial_error[i], field + ".initial_error");
  if (options.sensing) validate(*options.sensing, field + ".sensing");
}

namespace {

const std::vector<double> no_times;
const std::vector<Vec2> no_points;

}  // namespace

const std::vector<double>& Trace::time_s() const noexcept { return references ? references->time_s : no_times; }
const std::vector<Vec2>& Trace::task_desired_m() const noexcept {
  return references ? references->task_position_m : no_points;
}
const std::vector<Vec2>& Trace::task_desired_velocity_m_s() const noexcept {
  return references ? references->task_velocity_m_s : no_points;
}

namespace {

[[noreturn]] void no_common_end_point(double t, const std::string& why) {
  // Legs that no longer meet at a reachable end point are a run gone wrong, not bad input.
  std::ostringstream message;
  message << "at t = " << t << " s the legs' angles have no common end point (" << why << "): the run diverged";
  throw SimulationDiverged(message.str(), t, 0);
}

//! C from the three joint angles, and how well the legs meet. The end point comes in closed form
//! from the elbows (no guess, no iteration from afar); the Jacobian from the same sines and cosines
//! says whether C' exists (no leg's links aligned), which Trace::task_actual_velocity_m_s relies on.
void recover_end_points(const ParallelRobot& robot, Trace& trace) {
  const std::size_t n = trace.size();
  detail::reserve_mapped(trace.task_actual_m, n);
  detail::reserve_mapped(trace.leg_mismatch_m, n);
  trace.unconverged_end_points = 0;
  const std::vector<double>& time = trace.time_s();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d theta(trace.legs[0].position[k], trace.legs[1].position[k], trace.legs[2].position[k]);
    if (!theta.allFinite()) no_common_end_point(time[k], "an angle is not finite");
    const ElbowPoints elbows = robot.elbows(theta);
    const ForwardSolution c = robot.end_point(elbows);
    if (!c.point_m.allFinite()) no_common_end_point(time[k], "the three elbows are collinear");
    Eigen::Matrix<double, 3, 2> j;
    const int aligned = robot.joint_jacobian(elbows, c.point_m, j);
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

}  // namespace

std::vector<Vec2> Trace::task_actual_velocity_m_s() const {
  std::vector<Vec2> velocity;
  if (!robot) return velocity;
  velocity.reserve(task_actual_m.size());
  for (std::size_t k = 0; k < task_actual_m.size(); ++k) {
    const Eigen::Vector3d theta(legs[0].position[k], legs[1].position[k], legs[2].position[k]);
    Eigen::Matrix<double, 3, 2> j;
    // The run checked that every leg has its row here (no links aligned).
    (void)robot->joint_jacobian(robot->elbows(theta), task_actual_m[k], j);
    const Eigen::Vector3d theta_dot(legs[0].velocity[k], legs[1].velocity[k], legs[2].velocity[k]);
    velocity.push_back((j.transpose() * j).inverse() * (j.transpose() * theta_dot));
  }
  return velocity;
}

namespace {

//! The leg-alone loop over the whole reference, for a concrete law and record.
template <class Law, class Record>
void run_leg(const DiscretePlant& plant, const DisturbanceSamples& disturbance,
             std::span<const JointReference> reference, const SimulationOptions& options,
             detail::LegLoop<Law, Record>& leg) {
  const double h = plant.sample_time_s;
  const Eigen::Vector3d start(reference[0].position, reference[0].velocity, reference[0].acceleration);
  leg.start(start);
  Eigen::Vector3d x = start + options.initial_error;
  const std::size_t n = reference.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double u = leg.sample(k, static_cast<double>(k) * h, x, reference[k]);
    if (k + 1 < n) x = reduced_step(plant, x, disturbance.input(k, u));
  }
}

}  // namespace

void simulate_leg(const DiscretePlant& plant, const Disturbance& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace) {
  simulate_leg(plant, sample_disturbance(disturbance, plant.sample_time_s, reference.size()), controller,
               reference, options, leg_number, trace);
}

void simulate_leg(const DiscretePlant& plant, const DisturbanceSamples& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace) {
  simulate_leg(plant, disturbance, controller, reference, options, leg_number, trace, {});
}

void simulate_leg(const DiscretePlant& plant, const DisturbanceSamples& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace, std::span<const Eigen::Vector3d> noise) {
  detail::check_leg_inputs(plant, disturbance, reference, options);
  detail::with_law(controller, [&]<class Law>(Law& law) {
    detail::LegLoop<Law, detail::TraceRecord> leg(law, options, plant.continuous, plant.sample_time_s, leg_number,
                                                  detail::TraceRecord(trace, reference.size()), noise);
    run_leg(plant, disturbance, reference, options, leg);
  });
}

LegMetrics simulate_leg_metrics(const DiscretePlant& plant, const DisturbanceSamples& disturbance,
                                Controller& controller, std::span<const JointReference> reference,
                                const SimulationOptions& options, int leg_number,
                                std::span<const Eigen::Vector3d> noise) {
  detail::check_leg_inputs(plant, disturbance, reference, options);
  return detail::with_law(controller, [&]<class Law>(Law& law) {
    detail::LegLoop<Law, detail::MetricsRecord> leg(
        law, options, plant.continuous, plant.sample_time_s, leg_number,
        detail::MetricsRecord(reference.size(), plant.sample_time_s, options.u_max_v), noise);
    run_leg(plant, disturbance, reference, options, leg);
    return leg.record().finish();
  });
}

namespace {

//! The robot's loop for a concrete law: every axis's own copy is a `Law` (clones of one law).
//! Its buffers are sized before the first sample; the samples allocate nothing.
template <class Law>
void run_robot(const ReferenceTable& references, Truth& truth, const DisturbanceSamples& d,
               const std::vector<std::unique_ptr<Controller>>& own, const SimulationOptions& options,
               Trace& trace) {
  const double h = options.sample_time_s;
  const std::size_t n = references.time_s.size();
  const std::size_t axes = truth.axes();
  const double scale = truth.disturbance_scale();
  const bool coupled = truth.kind() == TruthKind::mechanism;
  using Loop = detail::LegLoop<Law, detail::TraceRecord>;
  std::vector<Loop> legs;
  legs.reserve(axes);
  JointStates start(axes);
  for (std::size_t leg = 0; leg < axes; ++leg) {
    legs.emplace_back(dynamic_cast<Law&>(*own[leg]), options,
                      options.sensing ? *options.sensing->model : ThirdOrderPlant{}, h, static_cast<int>(leg) + 1,
                      detail::TraceRecord(trace.legs[leg], n));
    const JointReference& r = references.legs[leg][0];
    start[leg] = Eigen::Vector3d(r.position, r.velocity, r.acceleration);
    legs[leg].start(start[leg]);
    start[leg] += options.initial_error;
  }
  truth.reset(start, references.task_position_m.front());

  std::vector<SampleInput> inputs(axes);
  JointStates x(axes);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    truth.read_joint_states(x);
    if (coupled) {
      trace.internal_torque_nm.push_back(truth.internal_torque_nm());
      trace.internal_joule_power_w.push_back(truth.internal_joule_power_w());
    }
    for (std::size_t leg = 0; leg < axes; ++leg) {
      const double u = legs[leg].sample(k, t, x[leg], references.legs[leg][k]);
      if (k + 1 < n) inputs[leg] = d.input(k, u, scale);
    }
    if (k + 1 < n) truth.advance(inputs);
  }
}

}  // namespace

Trace simulate_robot(const ParallelRobot& robot, std::shared_ptr<const ReferenceTable> shared, Truth& truth,
                     const Disturbance& disturbance, const Controller& controller, const SimulationOptions& options) {
  validate(options);
  if (!shared) throw InputError("simulation: no references");
  const ReferenceTable& references = *shared;
  const double h = options.sample_time_s;
  if (std::abs(references.sample_time_s - h) > 1e-12 * h || std::abs(truth.sample_time_s() - h) > 1e-12 * h)
    throw InputError("simulation: the references or the truth are sampled at a different period than sample_time_s");
  const std::size_t n = references.time_s.size();
  if (n == 0) throw InputError("simulation: the reference has no samples");
  if (options.sensing && !options.sensing->model)
    throw InputError("simulation.sensing.model: the observer needs the controllers' model of the plant");
  const DisturbanceSamples d = sample_disturbance(disturbance, h, n);

  Trace trace;
  trace.sample_time_s = h;
  trace.references = std::move(shared);
  trace.robot = robot;
  trace.truth = truth.kind();
  if (truth.kind() == TruthKind::mechanism) {
    detail::reserve_mapped(trace.internal_torque_nm, n);
    detail::reserve_mapped(trace.internal_joule_power_w, n);
  }
  if (references.legs.size() != truth.axes())
    throw InputError("simulation: " + std::to_string(references.legs.size()) + " references for a truth of " +
                     std::to_string(truth.axes()) + " axes");
  trace.legs.resize(truth.axes());
  std::vector<std::unique_ptr<Controller>> own(truth.axes());
  for (auto& copy : own) copy = controller.clone();
  // The law's kind is found once; the copies are clones of one law, so of one class.
  detail::with_law(*own[0], [&]<class Law>(Law&) { run_robot<Law>(references, truth, d, own, options, trace); });

  recover_end_points(robot, trace);
  return trace;
}

Trace simulate_robot(const ParallelRobot& robot, std::shared_ptr<const ReferenceTable> references,
                     const ThirdOrderPlant& plant, const Disturbance& disturbance, const Controller& controller,
                     const SimulationOptions& options) {
  ReducedTruth truth(plant, options.sample_time_s, references ? references->legs.size() : 0);
  SimulationOptions own = options;
  // The observer of a reduced truth believes the truth itself unless told otherwise.
  if (own.sensing && !own.sensing->model) own.sensing->model = plant;
  return simulate_robot(robot, std::move(references), truth, disturbance, controller, own);
}

}  // namespace fsmc
