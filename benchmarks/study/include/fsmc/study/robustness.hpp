// The study's judging cases: the truth changes, every controller keeps its design (the gains it
// was tuned to on the identified model, and that model). None of them is a case the tuner saw:
// the tuner ran on the identified model as a reduced plant, with its own disturbance realisation
// and magnitudes (study.cpp); these run on the scenario's truth.
//   nominal          the scenario's truth as it is
//   inertia_x0.5/x2  every inertia the motors move (rotors, slow-side load, links, payload) halved
//                    or doubled: another robot. A payload alone would not do: through the gear
//                    the rotors dominate (the report says by how much)
//   friction_x3      viscous and Coulomb friction three times the scenario's
//   amplifier_+20/-20  the power amplifier's gain Ka +-20 %
//   delay_1          one more sample between a command's computation and its application
//   voltage_limit    the amplifier's output limited to voltage_limit_v
//   actuator_limit   |u| <= 2 V, below what the fastest leg needs: saturation happens
//   period_2ms       the control period doubled
//   position_only    the laws read an observer's estimate from the scenario's encoder
//   disturbance_x2   every disturbance component doubled (the switching gains' D stays)
// and, labelled as what they are (the plant unchanged, the controllers' model wrong):
//   model_+20/-20    the controllers' model off: a0, a1, a2 x (1 +- e), b0 x (1 -+ e)
// Monte Carlo truths (monte_carlo_cases) draw every leg's parameters in stated ranges.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/scenario.hpp"

namespace fsmc::study {

enum class CaseFamily {
  nominal,      //!< the truth as the scenario gives it
  plant,        //!< the truth perturbed
  model,        //!< the truth as given, the controllers' model perturbed
  monte_carlo,  //!< a truth drawn at random
};

//! The judging cases above, in the order robustness_cases() returns them: a case's index in
//! that list (StudyResult::cases, every ControllerStudy::runs) is its value.
enum class JudgingCase : std::size_t {
  nominal,
  inertia_half,
  inertia_double,
  friction_x3,
  amplifier_up,
  amplifier_down,
  delay_1,
  voltage_limit,
  actuator_limit,
  period_2ms,
  position_only,
  disturbance_x2,
  model_up,
  model_down,
};

}  // namespace fsmc::study

template <>
struct fsmc::EnumNames<fsmc::study::CaseFamily> {
  using F = fsmc::study::CaseFamily;
  static constexpr std::array<EnumWord<F>, 4> words{
      {{F::nominal, "nominal"}, {F::plant, "plant"}, {F::model, "model"}, {F::monte_carlo, "monte_carlo"}}};
};

//! The case's name in the report and results.json.
template <>
struct fsmc::EnumNames<fsmc::study::JudgingCase> {
  using C = fsmc::study::JudgingCase;
  static constexpr std::array<EnumWord<C>, 14> words{{{C::nominal, "nominal"},
                                                      {C::inertia_half, "inertia_x0.5"},
                                                      {C::inertia_double, "inertia_x2"},
                                                      {C::friction_x3, "friction_x3"},
                                                      {C::amplifier_up, "amplifier_+20"},
                                                      {C::amplifier_down, "amplifier_-20"},
                                                      {C::delay_1, "delay_1"},
                                                      {C::voltage_limit, "voltage_limit"},
                                                      {C::actuator_limit, "actuator_limit"},
                                                      {C::period_2ms, "period_2ms"},
                                                      {C::position_only, "position_only"},
                                                      {C::disturbance_x2, "disturbance_x2"},
                                                      {C::model_up, "model_+20"},
                                                      {C::model_down, "model_-20"}}};
};

namespace fsmc::study {

inline constexpr auto all_judging_cases = enum_values<JudgingCase>();
[[nodiscard]] constexpr std::size_t index_of(JudgingCase c) noexcept { return static_cast<std::size_t>(c); }

struct StudyCase {
  std::string name;  //!< to_string(*judging) for a judging case, "mc_001" ... for a Monte Carlo truth
  std::string description;
  CaseFamily family = CaseFamily::plant;
  Scenario scenario;
  std::optional<JudgingCase> judging;  //!< which judging case it is; empty for a Monte Carlo truth
};

struct RobustnessOptions {
  double voltage_limit_v = 60.0;  //!< the voltage_limit case's amplifier limit, V
  double actuator_limit_v = 2.0;  //!< the actuator_limit case's |u| limit, V
  //! The position_only case's encoder noise (core's PositionSensing: leg n, 1-based, draws from
  //! seed + n). Fixed, not the study's seed: every study judges on the same sensor noise.
  std::uint64_t sensing_seed = 11;
};

//! RobustnessOptions field by field (core/option_fields.hpp), for its check and its JSON.
inline constexpr std::array<OptionField<RobustnessOptions>, 3> robustness_option_fields{{
    {"voltage_limit_v", "", "V", OptionRule::positive, "The voltage_limit case's amplifier limit",
     &RobustnessOptions::voltage_limit_v},
    {"actuator_limit_v", "", "V", OptionRule::positive, "The actuator_limit case's |u| limit",
     &RobustnessOptions::actuator_limit_v},
    {"sensing_seed", "", "", OptionRule::any, "The position_only case's encoder noise seed",
     &RobustnessOptions::sensing_seed},
}};

//! Every field by its rule (robustness_option_fields): InputError naming the member.
void validate(const RobustnessOptions& options);

//! The cases above, one per JudgingCase in its order; `model` is what the controllers use (the
//! identified plant).
[[nodiscard]] std::vector<StudyCase> robustness_cases(const Scenario& nominal, const ThirdOrderPlant& model,
                                                      const RobustnessOptions& options = {});

//! The ranges Monte Carlo truths are drawn from, each leg on its own, uniform: factors on the
//! scenario's values.
struct MonteCarloRanges {
  double inertia_low = 0.7, inertia_high = 1.5;        //!< every moving inertia of the leg
  double friction_low = 0.0, friction_high = 3.0;      //!< viscous and Coulomb friction
  double amplifier_low = 0.85, amplifier_high = 1.15;  //!< Ka
  double torque_constant_low = 0.9, torque_constant_high = 1.1;  //!< Ktp (and Ke with it)
  double resistance_low = 0.85, resistance_high = 1.3;           //!< Rp (a warm winding)
  //! The disturbance: its random part's seed drawn, its step's time uniform in
  //! [step_time_low_s, step_time_high_s], its sinusoid's phase uniform in [0, 2 pi).
  double step_time_low_s = 0.5, step_time_high_s = 5.0;
};

//! `count` truths drawn from `ranges` with `seed` (the same seed, the same truths on every
//! machine: no std distribution is used), named "mc_001" ...
[[nodiscard]] std::vector<StudyCase> monte_carlo_cases(const Scenario& nominal, const ThirdOrderPlant& model,
                                                       std::size_t count, std::uint64_t seed,
                                                       const MonteCarloRanges& ranges = {});

//! The disturbance with its random part reseeded, its steps moved to `step_time_s` and its
//! sinusoids shifted by `phase_rad`: another realisation of the same kind and size.
[[nodiscard]] Disturbance another_realisation(const Disturbance& d, std::uint64_t seed, double step_time_s,
                                              double phase_rad);

//! Every inertia the truth's motors move scaled by `factor`: rotors and slow-side loads of every
//! leg, and the mechanism's links and payload.
void scale_inertia(Scenario& scenario, double factor);

}  // namespace fsmc::study
