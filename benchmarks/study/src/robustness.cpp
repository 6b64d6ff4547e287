#include "fsmc/study/robustness.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

#include "fsmc/tuning/cases.hpp"
#include "fsmc/core/uniform_draws.hpp"
#include "printed.hpp"

namespace fsmc::study {

namespace {

using detail::printed;

//! Uniform in [lo, hi), from uniform_01: specified bit for bit, unlike std distributions.
double uniform(std::mt19937_64& generator, double lo, double hi) { return lo + (hi - lo) * uniform_01(generator); }

void scale_friction(Scenario& s, double factor) {
  for (MotorExtras& e : s.truth.extras) {
    e.viscous_friction *= factor;
    e.coulomb_friction *= factor;
  }
}

void scale_masses(MechanismParameters& m, double factor) {
  for (double& mass : m.proximal_mass_kg) mass *= factor;
  for (double& mass : m.distal_mass_kg) mass *= factor;
  m.end_effector_mass_kg *= factor;
}

StudyCase judging_case(JudgingCase id, CaseFamily family, const Scenario& base, std::string description) {
  return {.name = std::string(to_string(id)),
          .description = std::move(description),
          .family = family,
          .scenario = base,
          .judging = id};
}

StudyCase plant_case(JudgingCase id, const Scenario& base, std::string description) {
  return judging_case(id, CaseFamily::plant, base, std::move(description));
}

constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < all_judging_cases.size(); ++i)
    if (index_of(all_judging_cases[i]) != i) return false;
  return index_of(JudgingCase::model_down) + 1 == all_judging_cases.size();
}
static_assert(in_enum_order(), "all_judging_cases lists every JudgingCase once, in its order");

}  // namespace

Disturbance another_realisation(const Disturbance& d, std::uint64_t seed, double step_time_s, double phase_rad) {
  std::vector<DisturbanceComponent> components = d.components();
  for (DisturbanceComponent& c : components) {
    if (auto* r = std::get_if<BandLimitedRandomDisturbance>(&c)) r->seed = seed;
    if (auto* step = std::get_if<StepDisturbance>(&c)) step->time_s = step_time_s;
    if (auto* sine = std::get_if<SinusoidDisturbance>(&c)) sine->phase_rad += phase_rad;
  }
  return Disturbance(std::move(components));
}

void scale_inertia(Scenario& scenario, double factor) {
  std::vector<ServoMotorParameters> motors = scenario.truth_motors();
  for (ServoMotorParameters& m : motors) {
    m.j_motor *= factor;
    m.j_load *= factor;
  }
  scenario.truth.motors = motors;
  scale_masses(scenario.truth.mechanism, factor);
}

void validate(const RobustnessOptions& options) { validate_options(options, robustness_option_fields); }

std::vector<StudyCase> robustness_cases(const Scenario& nominal, const ThirdOrderPlant& model,
                                        const RobustnessOptions& options) {
  validate(options);
  Scenario base = nominal;
  base.controller_model = model;
  std::vector<StudyCase> cases;
  cases.push_back(judging_case(JudgingCase::nominal, CaseFamily::nominal, base,
                               "the " + std::string(to_string(base.truth.kind)) +
                                   " truth as the scenario gives it; the controllers on the identified model"));
  for (const auto& [id, factor] : {std::pair{JudgingCase::inertia_half, 0.5}, std::pair{JudgingCase::inertia_double, 2.0}}) {
    StudyCase c = plant_case(id, base, "every moving inertia (rotors, loads, links, payload) x " + printed(factor, "%g"));
    scale_inertia(c.scenario, factor);
    cases.push_back(std::move(c));
  }
  {
    StudyCase c = plant_case(JudgingCase::friction_x3, base, "viscous and Coulomb friction x 3");
    scale_friction(c.scenario, 3.0);
    cases.push_back(std::move(c));
  }
  for (const auto& [id, change] : {std::pair{JudgingCase::amplifier_up, 0.2}, std::pair{JudgingCase::amplifier_down, -0.2}}) {
    StudyCase c = plant_case(id, base, "the power amplifier's gain Ka x " + printed(1.0 + change, "%g"));
    std::vector<ServoMotorParameters> motors = c.scenario.truth_motors();
    for (ServoMotorParameters& m : motors) m.k_a *= 1.0 + change;
    c.scenario.truth.motors = motors;
    cases.push_back(std::move(c));
  }
  {
    StudyCase c = plant_case(JudgingCase::delay_1, base, "one more sample between computing a command and applying it");
    c.scenario.simulation.delay_samples += 1;
    cases.push_back(std::move(c));
  }
  {
    StudyCase c = plant_case(JudgingCase::voltage_limit, base,
                             "the amplifier's output limited to " + printed(options.voltage_limit_v, "%g") + " V");
    for (MotorExtras& e : c.scenario.truth.extras) e.voltage_limit_v = options.voltage_limit_v;
    cases.push_back(std::move(c));
  }
  {
    StudyCase c = plant_case(JudgingCase::actuator_limit, base, "|u| <= " + printed(options.actuator_limit_v, "%g") + " V");
    c.scenario.simulation.u_max_v = options.actuator_limit_v;
    cases.push_back(std::move(c));
  }
  {
    StudyCase c = plant_case(JudgingCase::period_2ms, base, "control period 2 ms");
    c.scenario.simulation.sample_time_s = 2.0 * base.simulation.sample_time_s;
    c.description = "control period " + printed(1e3 * c.scenario.simulation.sample_time_s, "%g") + " ms";
    cases.push_back(std::move(c));
  }
  {
    StudyCase c = plant_case(JudgingCase::position_only, base,
                             "the encoder's angle only (" + printed(base.encoder_quantum_rad(), "%.2g") +
                                 " rad quantum, " + printed(base.truth.encoder_noise_rad, "%.2g") +
                                 " rad noise); an observer on the controllers' model estimates y', y''");
    c.scenario.simulation.sensing = PositionSensing{.quantisation_rad = base.encoder_quantum_rad(),
                                                    .noise_rad = base.truth.encoder_noise_rad,
                                                    .seed = options.sensing_seed};
    cases.push_back(std::move(c));
  }
  {
    StudyCase c = plant_case(JudgingCase::disturbance_x2, base, "every disturbance component doubled");
    c.scenario.disturbance = tuning::scaled_disturbance(base.disturbance, 2.0);
    cases.push_back(std::move(c));
  }
  for (const auto& [id, error] : {std::pair{JudgingCase::model_up, 0.2}, std::pair{JudgingCase::model_down, -0.2}}) {
    StudyCase c = judging_case(id, CaseFamily::model, base,
                               "the truth unchanged, the controllers' model off: a_i x " + printed(1.0 + error, "%g") +
                                   ", b0 x " + printed(1.0 - error, "%g"));
    c.scenario.controller_model = tuning::perturbed_model(model, error);
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<StudyCase> monte_carlo_cases(const Scenario& nominal, const ThirdOrderPlant& model, std::size_t count,
                                         std::uint64_t seed, const MonteCarloRanges& ranges) {
  std::vector<StudyCase> cases;
  std::mt19937_64 generator(seed ^ 0xC0FFEE5EEDULL);
  const std::vector<ServoMotorParameters> nominal_motors = nominal.truth_motors();
  for (std::size_t i = 0; i < count; ++i) {
    Scenario s = nominal;
    s.controller_model = model;
    std::vector<ServoMotorParameters> motors = nominal_motors;
    for (std::size_t leg = 0; leg < 3; ++leg) {
      ServoMotorParameters& m = motors[leg];
      const double inertia = uniform(generator, ranges.inertia_low, ranges.inertia_high);
      m.j_motor *= inertia;
      m.j_load *= inertia;
      const double torque = uniform(generator, ranges.torque_constant_low, ranges.torque_constant_high);
      m.k_tp *= torque;
      m.k_e *= torque;
      m.k_a *= uniform(generator, ranges.amplifier_low, ranges.amplifier_high);
      m.r_p *= uniform(generator, ranges.resistance_low, ranges.resistance_high);
      const double friction = uniform(generator, ranges.friction_low, ranges.friction_high);
      s.truth.extras[leg].viscous_friction *= friction;
      s.truth.extras[leg].coulomb_friction *= friction;
    }
    s.truth.motors = motors;
    s.disturbance = another_realisation(nominal.disturbance, generator(),
                                        uniform(generator, ranges.step_time_low_s, ranges.step_time_high_s),
                                        uniform(generator, 0.0, 2.0 * std::numbers::pi));
    char name[32];
    std::snprintf(name, sizeof name, "mc_%03zu", i + 1);
    cases.push_back({.name = name, .description = "a drawn truth", .family = CaseFamily::monte_carlo, .scenario = std::move(s)});
  }
  return cases;
}

}  // namespace fsmc::study
