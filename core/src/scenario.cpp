#include "fsmc/core/scenario.hpp"

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/motor_truth.hpp"
#include "fsmc/core/reduced_truth.hpp"
#include "fsmc/core/validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <ostream>
#include <utility>

namespace fsmc {

std::ostream& operator<<(std::ostream& os, ControllerKind kind) { return os << to_string(kind); }


Scenario Scenario::paper() {
  Scenario s;
  // The switching terms assume exactly the bound of the disturbance that acts.
  s.gains.classic.disturbance_bound = s.disturbance.bound();
  s.gains.boundary.disturbance_bound = s.disturbance.bound();
  return s;
}

void validate(const Scenario& scenario) {
  const std::shared_ptr<const Mechanism> mechanism = make_mechanism(scenario.mechanism);  // checks its parameters
  validate(scenario.motion, mechanism->axes());
  validate(scenario.plant, "plant");
  if (scenario.controller_model) validate(*scenario.controller_model, "controller_model");
  validate(scenario.simulation);
  // A move shorter than one sample is a jump of the reference between two samples, with
  // derivatives (up to d / T^3) that no sampled controller follows and that overflow for a tiny T.
  // (A record has no move time: its spline's derivatives are what they are, checked against the
  // actuator before a run, reference_checks.hpp.)
  const double move_s = std::visit(
      [](const auto& m) {
        if constexpr (requires { m.duration_s; }) return m.duration_s;
        else if constexpr (requires { m.durations_s; }) return *std::min_element(m.durations_s.begin(), m.durations_s.end());
        else return std::numeric_limits<double>::infinity();
      },
      scenario.motion);
  if (move_s < scenario.simulation.sample_time_s)
    throw InputError("motion.duration_s: " + format_number(move_s) +
                     " s is shorter than one sample (simulation.sample_time_s = " +
                     format_number(scenario.simulation.sample_time_s) + " s)");
  const std::size_t axes = scenario.axes();
  const auto one_per_axis = [&](std::size_t size, const char* field) {
    if (size != axes)
      throw InputError(std::string(field) + ": " + std::to_string(size) + " entries for " + std::to_string(axes) +
                       " axes (one per axis)");
  };
  if (scenario.truth.motors) {
    one_per_axis(scenario.truth.motors->size(), "truth.motors");
    for (std::size_t leg = 0; leg < axes; ++leg)
      validate((*scenario.truth.motors)[leg], "truth.motors[" + std::to_string(leg) + "]");
  }
  one_per_axis(scenario.truth.extras.size(), "truth.extras");
  for (std::size_t leg = 0; leg < axes; ++leg)
    validate(scenario.truth.extras[leg], "truth.extras[" + std::to_string(leg) + "]");
  validate(scenario.truth.mechanism, "truth.mechanism");
  validate(scenario.truth.plant_input, "truth");
  if (!scenario.motor && !scenario.truth.motors && scenario.truth.kind != TruthKind::reduced)
    throw InputError("truth.kind: " + std::string(to_string(scenario.truth.kind)) +
                         ": this truth is built from the servo's parameters (motor:), which the scenario does not give; "
                         "with its plant alone the truth is reduced (the plant plus what truth: states)",
                     "truth.kind");
  require_positive(scenario.truth.encoder_counts_per_rev, "truth.encoder_counts_per_rev");
  require_non_negative(scenario.truth.encoder_noise_rad, "truth.encoder_noise_rad");
  if (scenario.truth.kind == TruthKind::mechanism && !mechanism->has_coupled_truth())
    throw InputError("truth.kind: mechanism: the " + std::string(to_string(kind_of(scenario.mechanism))) +
                     " mechanism's axes move no common body, so it has no coupled truth; use reduced or motor");
  if (scenario.truth.kind == TruthKind::mechanism && !scenario.simulation.initial_error.isZero())
    throw InputError("simulation.initial_error: must be zero with the mechanism truth (its three legs cannot be "
                     "displaced independently)");
  validate(scenario.gains);
  mechanism->validate_motion(scenario.motion);
}

const RobotGeometry& Scenario::geometry() const {
  if (const auto* planar = std::get_if<Planar3rrrSpec>(&mechanism)) return planar->geometry;
  throw InputError("mechanism: this needs the planar_3rrr robot's geometry; the scenario's mechanism is " +
                   std::string(to_string(kind_of(mechanism))));
}

RobotGeometry& Scenario::geometry() { return const_cast<RobotGeometry&>(std::as_const(*this).geometry()); }

const PointToPointMotion& Scenario::task_motion() const {
  if (const auto* move = std::get_if<PointToPointMotion>(&motion)) return *move;
  throw InputError("motion: this needs a point-to-point move of the end point (start_mm, end_mm); the scenario's "
                   "motion is in joint space");
}

PointToPointMotion& Scenario::task_motion() { return const_cast<PointToPointMotion&>(std::as_const(*this).task_motion()); }

std::unique_ptr<Controller> make_controller(ControllerKind kind, const Scenario& scenario) {
  return visit_law(kind, [&]<ControllerKind K>(LawTag<K>) { return Law<K>::make(scenario, gains_of<K>(scenario.gains)); });
}

const ServoMotorParameters& Scenario::servo() const {
  if (motor) return *motor;
  throw InputError("motor: this needs the servo's parameters (a motor: section); the scenario gives only its plant", "motor");
}

std::vector<ServoMotorParameters> Scenario::truth_motors() const {
  if (truth.motors) return *truth.motors;
  return std::vector<ServoMotorParameters>(axes(), servo());
}

double Scenario::encoder_quantum_rad() const {
  return 2.0 * std::numbers::pi / (truth.encoder_counts_per_rev * servo().gear_ratio);
}

std::unique_ptr<Truth> make_truth(const Scenario& scenario) {
  const double h = scenario.simulation.sample_time_s;
  switch (scenario.truth.kind) {
    case TruthKind::reduced:
      return std::make_unique<ReducedTruth>(scenario.plant, h, scenario.axes(), scenario.truth.plant_input);
    case TruthKind::motor:
      return std::make_unique<MotorTruth>(scenario.truth_motors(), scenario.truth.extras,
                                          scenario.nominal_b0(), h);
    case TruthKind::mechanism: return make_mechanism(scenario.mechanism)->coupled_truth(scenario);
  }
  throw InputError("truth.kind: " + std::string(to_string(scenario.truth.kind)) + " is not available");
}

RunResult run(const Scenario& scenario, ControllerKind kind) {
  validate(scenario);
  return run(scenario, kind,
             std::make_shared<const ReferenceTable>(
                 make_mechanism(scenario.mechanism)->references(scenario.motion, scenario.simulation.sample_time_s)));
}

RunResult run(const Scenario& scenario, ControllerKind kind, std::shared_ptr<const ReferenceTable> references) {
  validate(scenario);
  if (!references) throw InputError("run: no references");
  if (std::abs(references->sample_time_s - scenario.simulation.sample_time_s) > 1e-12 * references->sample_time_s)
    throw InputError("run: the references are sampled at another period than simulation.sample_time_s");
  const std::shared_ptr<const Mechanism> mechanism = make_mechanism(scenario.mechanism);
  const auto controller = make_controller(kind, scenario);
  SimulationOptions options = scenario.simulation;
  // The observer knows what the controllers know.
  if (options.sensing && !options.sensing->model) options.sensing->model = scenario.model();
  RunResult result;
  const std::unique_ptr<Truth> truth = make_truth(scenario);
  result.trace = simulate_robot(mechanism, std::move(references), *truth, scenario.disturbance, *controller, options);
  result.metrics = compute_metrics(result.trace, scenario.simulation.u_max_v);
  return result;
}

}  // namespace fsmc
