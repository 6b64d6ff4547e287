// The scenarios one tuning run is judged on. A TuningCase is a named Scenario plus, optionally,
// measurement noise: white Gaussian noise added to the state (y, y', y'') that the controller
// reads, never to the plant's true state (core's leg loop takes it as an argument). It is the
// cheaper of core's two sensor models: the other, a scenario's simulation.sensing (PositionSensing:
// the encoder's quantised, noisy angle and an observer for y', y''), is part of the Scenario's
// simulation options; the study judges its position_only case with it.
//
// robust_cases() builds a robust set from a nominal scenario:
//   nominal          the scenario as given
//   model_high       the controller's model off by +20 %: a0, a1, a2 x 1.2 and b0 x 0.8
//   model_low        the model off by -20 %: a0, a1, a2 x 0.8 and b0 x 1.2
//   disturbance_x2   every disturbance component twice as large (the gains' D stays as designed)
//   noise            the nominal plant read through noisy sensors
// The model is perturbed in opposite directions for the denominator and for b0 because scaling
// all four coefficients alike would leave the cancellation a2 y'' + a1 y' + a0 y of eq. (4) exact
// (the ratios a_i / b0 are what u_eq uses); the opposite corners are the hardest ones at ±20 %.
// Units: noise in rad, rad/s, rad/s^2 (standard deviations).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/scenario.hpp"

namespace fsmc::tuning {

//! Standard deviations of the noise on the measured y, y', y''; all 0: exact measurements.
struct MeasurementNoise {
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
  double acceleration_rad_s2 = 0.0;
  //! The noise of leg i is drawn from its own generator seeded from (seed, i), so it is the same
  //! in every evaluation (common random numbers: gains are compared on the same noise).
  std::uint64_t seed = 1;

  [[nodiscard]] bool active() const noexcept {
    return position_rad != 0.0 || velocity_rad_s != 0.0 || acceleration_rad_s2 != 0.0;
  }
};

//! MeasurementNoise described once (core/option_fields.hpp).
inline constexpr std::array<OptionField<MeasurementNoise>, 4> measurement_noise_fields{{
    {"position_rad", "", "rad", OptionRule::non_negative, "standard deviation of the noise on y",
     &MeasurementNoise::position_rad},
    {"velocity_rad_s", "", "rad/s", OptionRule::non_negative, "standard deviation of the noise on y'",
     &MeasurementNoise::velocity_rad_s},
    {"acceleration_rad_s2", "", "rad/s^2", OptionRule::non_negative, "standard deviation of the noise on y''",
     &MeasurementNoise::acceleration_rad_s2},
    {"seed", "", "", OptionRule::any, "the noise's generator, one stream per leg", &MeasurementNoise::seed},
}};

//! Throws InputError naming `field`.<member> unless every deviation is finite and >= 0.
void validate(const MeasurementNoise& noise, const std::string& field = "noise");

struct TuningCase {
  std::string name = "nominal";
  Scenario scenario;
  MeasurementNoise noise;
};

struct RobustSetOptions {
  //! Relative error of the controller's model, 0 <= model_error < 1; 0.2 is ±20 %.
  double model_error = 0.2;
  //! Factor on every disturbance component of the larger-disturbance case, >= 1.
  double disturbance_factor = 2.0;
  //! The sensors of the noisy case: ~ a 22-bit-per-turn encoder on y (1.5e-6 rad per count) and
  //! filtered estimates of y', y''. Chosen so that on the paper case the noise raises the
  //! chattering noticeably and leaves the iae alone: much more, and the noise, not the gains,
  //! would set the chattering of every controller.
  MeasurementNoise noise{.position_rad = 1e-6, .velocity_rad_s = 1e-5, .acceleration_rad_s2 = 5e-3, .seed = 7};
};

//! RobustSetOptions' own numbers described once (core/option_fields.hpp); the noise has its own
//! table. The rules say the sign; validate() adds the ends (model_error < 1, factor >= 1).
inline constexpr std::array<OptionField<RobustSetOptions>, 2> robust_set_option_fields{{
    {"model_error", "", "", OptionRule::non_negative, "relative error of the controller's model, < 1 (0.2 is +-20 %)",
     &RobustSetOptions::model_error},
    {"disturbance_factor", "", "", OptionRule::positive, "factor on the disturbance of the larger-disturbance case, >= 1",
     &RobustSetOptions::disturbance_factor},
}};

//! Throws InputError naming `field`.<member> unless the options are in range (see above).
void validate(const RobustSetOptions& options, const std::string& field = "robust");

//! The robust set in words, from the options: "nominal, model +-20 %, disturbance x2, sensor noise".
[[nodiscard]] std::string robust_set_text(const RobustSetOptions& options = {});

//! `model` off by `error` (|error| < 1): a0, a1, a2 x (1 + error) and b0 x (1 - error), the
//! opposite directions that spoil the cancellation in u_eq (see above). Throws InputError otherwise.
[[nodiscard]] ThirdOrderPlant perturbed_model(const ThirdOrderPlant& model, double error);

//! The scenario's disturbance with every component scaled by `factor` (value, amplitude).
[[nodiscard]] Disturbance scaled_disturbance(const Disturbance& disturbance, double factor);

//! The cases of robust_cases(), in its order: a case's index in the set is its value.
enum class RobustCase : std::size_t { nominal, model_high, model_low, disturbance, noise };
inline constexpr std::array all_robust_cases = {RobustCase::nominal, RobustCase::model_high, RobustCase::model_low,
                                                RobustCase::disturbance, RobustCase::noise};
[[nodiscard]] constexpr std::size_t index_of(RobustCase c) noexcept { return static_cast<std::size_t>(c); }

//! The five cases above, one per RobustCase in its order, from `nominal` (its own controller_model, if any, is the
//! nominal model the ±20 % are applied to).
[[nodiscard]] std::vector<TuningCase> robust_cases(const Scenario& nominal, const RobustSetOptions& options = {});

}  // namespace fsmc::tuning
