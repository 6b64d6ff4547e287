// From the data sheet to a plant one can trust: how good is the third-order reduction of a motor?
//
// reduced_plant() (core, servo_motor.hpp) turns the motor's physical parameters into a0..b0 by a
// formula that is exact only for the linear motor. identify_motor() runs the full-order model
// (FullOrderMotor: current loop, back-EMF, and optionally a voltage limit, viscous and Coulomb
// friction) through a step and a PRBS experiment, fits the third-order plant to each record
// (identify.hpp), and sets each fit beside the formula: the coefficients, and how well each plant
// reproduces the record (fit percentage). With every extra off the full-order model is linear and
// the fit recovers the formula (to the RK4 integration error, ~1e-9 relative with the default
// sub-steps); with friction or a saturating amplifier the fitted plant is the best linear
// stand-in for that experiment, and the gap in fit percentage says what the formula misses.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/sampled_record.hpp"
#include "fsmc/core/servo_motor.hpp"
#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"

namespace fsmc::identification {

struct MotorExperimentOptions {
  //! The two experiments (input, duration, sample time, rest, noise level); their a0,
  //! estimate_initial_state and warning threshold are ignored (identification's count).
  ExperimentPlan step{.input = {.kind = InputKind::step, .amplitude = 1.0}, .duration_s = 1.0, .noise_fraction_of_peak = 0.0};
  ExperimentPlan prbs{.input = {.kind = InputKind::prbs, .amplitude = 1.0, .clock_period_s = 5e-3, .seed = 1},
                      .duration_s = 2.0,
                      .noise_fraction_of_peak = 0.0};
  //! Seed of the measurement noise (when a plan's noise level is > 0).
  std::uint64_t noise_seed = 1;
  //! RK4 sub-steps per sample of the full-order model. Its fastest pole (the current loop) is near
  //! (Rp + Ka Ki)/Lp ~ 480 rad/s for the paper's motor: 50 sub-steps at 1 kHz keep RK4's error
  //! (~(480 h/50)^4 / 120 per step) far below what the fit resolves.
  int substeps = 50;
  //! Start each fit from the formula's plant (true), or from the automatic estimate (false).
  bool start_from_formula = true;
  IdentificationOptions identification;
};

//! MotorExperimentOptions' own values described once (core/option_fields.hpp); the plans and the
//! fit's options have their own checks.
inline constexpr std::array<OptionField<MotorExperimentOptions>, 3> motor_experiment_option_fields{{
    {"noise_seed", "", "", OptionRule::any, "seed of the measurement noise", &MotorExperimentOptions::noise_seed},
    {"substeps", "", "", OptionRule::at_least_one, "RK4 sub-steps per sample of the full-order model",
     &MotorExperimentOptions::substeps},
    {"start_from_formula", "", "", OptionRule::any, "start each fit from the formula's plant",
     &MotorExperimentOptions::start_from_formula},
}};

//! Throws InputError naming `field`.<member> (the plans as `field`.step and `field`.prbs, the fit's
//! options as `field`.identification) for the first value out of its rule.
void validate(const MotorExperimentOptions& options, const std::string& field = "motor_experiment");

//! The record of the full-order motor for a plan: u as planned_input(), y = the output-shaft angle
//! from rest, Gaussian noise of the plan's level (noise_fraction_of_peak of the noise-free peak |y|,
//! or noise_std_rad) from `noise_seed`.
[[nodiscard]] SampledRecord simulate_motor_experiment(const FullOrderMotor& motor, const ExperimentPlan& plan,
                                                      std::uint64_t noise_seed, int substeps = 50);

struct MotorExperimentFit {
  std::string experiment;           //!< "step" or "prbs"
  SampledRecord data;               //!< the record that was fitted
  IdentificationResult result;      //!< the fit
  double formula_fit_percent = 0.0; //!< how well reduced_plant() reproduces the same record
};

struct MotorIdentification {
  ServoMotorParameters parameters;
  MotorExtras extras;
  ThirdOrderPlant formula;  //!< reduced_plant(parameters)
  std::vector<MotorExperimentFit> fits;

  //! The formula and each fit side by side (coefficients, relative differences, fit percentages),
  //! then each fit's warnings.
  [[nodiscard]] std::string brief_report() const;
};

//! Validates the motor and the options (InputError), runs both experiments and both fits.
[[nodiscard]] MotorIdentification identify_motor(const ServoMotorParameters& parameters, const MotorExtras& extras = {},
                                                 const MotorExperimentOptions& options = {});

}  // namespace fsmc::identification
