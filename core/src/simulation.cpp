#include "fsmc/core/simulation.hpp"

#include <Eigen/LU>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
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

std::vector<Vec2> Trace::task_actual_velocity_m_s() const {
  return mechanism ? mechanism->end_point_velocity(*this) : std::vector<Vec2>{};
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
               std::string_view axis_name, Trace& trace) {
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
    legs[leg].set_axis_name(axis_name);
    const JointReference& r = references.legs[leg][0];
    start[leg] = Eigen::Vector3d(r.position, r.velocity, r.acceleration);
    legs[leg].start(start[leg]);
    start[leg] += options.initial_error;
  }
  // The end point a coupled truth starts at (a mechanism without one has no such point).
  const Vec2 start_point = references.task_position_m.empty() ? Vec2::Zero() : references.task_position_m.front();
  truth.reset(start, start_point);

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

Trace simulate_robot(std::shared_ptr<const Mechanism> mechanism, std::shared_ptr<const ReferenceTable> shared,
                     Truth& truth, const Disturbance& disturbance, const Controller& controller,
                     const SimulationOptions& options) {
  if (!mechanism) throw std::logic_error("simulate_robot: no mechanism");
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
  trace.mechanism = mechanism;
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
  detail::with_law(*own[0], [&]<class Law>(Law&) { run_robot<Law>(references, truth, d, own, options, mechanism->axis_name(), trace);
  });

  mechanism->recover_end_points(trace);
  return trace;
}

Trace simulate_robot(std::shared_ptr<const Mechanism> mechanism, std::shared_ptr<const ReferenceTable> references,
                     const ThirdOrderPlant& plant, const Disturbance& disturbance, const Controller& controller,
                     const SimulationOptions& options) {
  ReducedTruth truth(plant, options.sample_time_s, references ? references->legs.size() : 0);
  SimulationOptions own = options;
  // The observer of a reduced truth believes the truth itself unless told otherwise.
  if (own.sensing && !own.sensing->model) own.sensing->model = plant;
  return simulate_robot(std::move(mechanism), std::move(references), truth, disturbance, controller, own);
}

}  // namespace fsmc
