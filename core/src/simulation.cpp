#include "fsmc/core/simulation.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

void validate(const SimulationOptions& options, const std::string& field) {
  detail::require_positive(options.sample_time_s, field + ".sample_time_s");
  detail::require_positive_or_infinite(options.u_max_v, field + ".u_max_v");
  detail::require_positive(options.divergence_limit_rad, field + ".divergence_limit_rad");
  for (int i = 0; i < 3; ++i) detail::require_finite(options.initial_error[i], field + ".initial_error");
  if (options.sensing) validate(*options.sensing, field + ".sensing");
}

namespace {

[[noreturn]] void report_divergence(int leg_number, double t, const Eigen::Vector3d& x, double error,
                                    double limit) {
  std::ostringstream message;
  message << (leg_number > 0 ? "leg " + std::to_string(leg_number) : std::string("the leg"))
          << " diverged at t = " << t << " s: ";
  if (!x.allFinite())
    message << "the state is no longer finite";
  else
    message << "|e| = " << std::abs(error) << " rad exceeds simulation.divergence_limit_rad = " << limit;
  throw SimulationDiverged(message.str(), t, leg_number);
}

void resize(LegTrace& trace, std::size_t n) {
  for (auto* series : {&trace.reference, &trace.position, &trace.velocity, &trace.error, &trace.surface, &trace.u})
    series->resize(n);
}

}  // namespace

DisturbanceSamples sample_disturbance(const Disturbance& disturbance, double sample_time_s,
                                      std::size_t samples) {
  detail::require_positive(sample_time_s, "simulation.sample_time_s");
  DisturbanceSamples result{.sample_time_s = sample_time_s, .values = {}};
  const std::size_t count = samples == 0 ? 0 : 2 * (samples - 1) + 1;
  result.values.resize(count);
  for (std::size_t j = 0; j < count; ++j) result.values[j] = disturbance(0.5 * sample_time_s * static_cast<double>(j));
  return result;
}

void simulate_leg(const DiscretePlant& plant, const Disturbance& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace) {
  simulate_leg(plant, sample_disturbance(disturbance, plant.sample_time_s, reference.size()), controller,
               reference, options, leg_number, trace);
}

void simulate_leg(const DiscretePlant& plant, const DisturbanceSamples& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace) {
  validate(options);
  if (reference.empty()) throw InputError("simulation: the reference has no samples");
  const double h = plant.sample_time_s;
  if (disturbance.sample_time_s != h || disturbance.values.size() < 2 * (reference.size() - 1) + 1)
    throw InputError("simulation: the disturbance samples do not cover the reference at this sample time");
  const double* d = disturbance.values.data();
  resize(trace, reference.size());
  controller.reset();

  const Eigen::Vector3d start(reference[0].position, reference[0].velocity, reference[0].acceleration);
  Eigen::Vector3d x = start + options.initial_error;

  // Position-only sensing: the law sees the observer's estimate, which starts where the motion starts.
  std::optional<Encoder> encoder;
  std::optional<StateObserver> observer;
  if (options.sensing) {
    const PositionSensing& sensing = *options.sensing;
    encoder.emplace(sensing, sensing.seed + static_cast<std::uint64_t>(leg_number));
    observer.emplace(sensing.model.value_or(plant.continuous), h, sensing);
    observer->reset(start);
  }

  for (std::size_t k = 0; k < reference.size(); ++k) {
    const double t = static_cast<double>(k) * h;
    const JointReference& r = reference[k];
    const Eigen::Vector3d measured = observer ? observer->correct(encoder->measure(x[0])) : x;
    const ControlOutput out = controller.compute({.time_s = t, .state = measured, .reference = r});
    const double u = std::clamp(out.u, -options.u_max_v, options.u_max_v);
    const double e = x[0] - r.position;
    if (!std::isfinite(u) || !x.allFinite() || std::abs(e) > options.divergence_limit_rad)
      report_divergence(leg_number, t, x, e, options.divergence_limit_rad);

    trace.reference[k] = r.position;
    trace.position[k] = x[0];
    trace.velocity[k] = x[1];
    trace.error[k] = e;
    trace.surface[k] = out.surface;
    trace.u[k] = u;
    if (observer) observer->predict(u);
    if (k + 1 < reference.size())
      x = plant.step(x, u, d[2 * k], d[2 * k + 1], d[2 * k + 2]);
  }
}

Trace simulate_robot(const ParallelRobot& robot, const ReferenceTable& references,
                     const ThirdOrderPlant& plant, const Disturbance& disturbance,
                     const Controller& controller, const SimulationOptions& options) {
  validate(options);
  if (std::abs(references.sample_time_s - options.sample_time_s) > 1e-12 * options.sample_time_s)
    throw InputError("simulation: the references are sampled at a different period than sample_time_s");
  const DiscretePlant discrete = DiscretePlant::discretise(plant, options.sample_time_s);

  const DisturbanceSamples d = sample_disturbance(disturbance, options.sample_time_s, references.time_s.size());

  Trace trace;
  trace.sample_time_s = options.sample_time_s;
  trace.time_s = references.time_s;
  for (int leg = 0; leg < 3; ++leg) {
    const auto own = controller.clone();
    simulate_leg(discrete, d, *own, references.legs[leg], options, leg + 1, trace.legs[leg]);
  }

  const std::size_t n = trace.size();
  trace.task_desired_m = references.task_position_m;
  trace.task_desired_velocity_m_s = references.task_velocity_m_s;
  trace.task_actual_m.resize(n);
  trace.task_actual_velocity_m_s.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d theta(trace.legs[0].position[k], trace.legs[1].position[k],
                                trace.legs[2].position[k]);
    // The desired point is within micrometres of the actual one: the best starting guess.
    Vec2 c;
    Eigen::Matrix<double, 3, 2> j;
    try {
      c = robot.forward(theta, trace.task_desired_m[k]).point_m;
      j = robot.joint_jacobian(c);
    } catch (const InputError& error) {
      // Legs that no longer meet at a reachable end point are a run gone wrong, not bad input.
      std::ostringstream message;
      message << "at t = " << trace.time_s[k] << " s the legs' angles have no common end point (" << error.what()
              << "): the run diverged";
      throw SimulationDiverged(message.str(), trace.time_s[k], 0);
    }
    trace.task_actual_m[k] = c;
    const Eigen::Vector3d theta_dot(trace.legs[0].velocity[k], trace.legs[1].velocity[k],
                                    trace.legs[2].velocity[k]);
    trace.task_actual_velocity_m_s[k] = (j.transpose() * j).inverse() * (j.transpose() * theta_dot);
  }
  return trace;
}

}  // namespace fsmc
