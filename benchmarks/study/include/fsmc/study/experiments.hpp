// Step 1 of the study: the experiments a user runs on the robot (the truth) to get the servo's
// model, and the fit the controllers are then designed on.
//
// On one leg (leg 1, A1B1C) of the truth at rest at the motion's start point: a step of 1 V, the
// PRBS that `identify --design` evaluates by default, and a second PRBS of another seed kept for
// validation. The other two legs' amplifiers are disabled (no current, their motors free): three
// legs on two degrees of freedom lock the mechanism if the other two hold position, so a leg of
// a parallel robot can be excited alone only with the others free. The angle is read through the
// scenario's encoder (its quantum at the joint, Gaussian noise). No disturbance acts (a bench
// experiment). Each record is fitted with the automatic start (not from the formula); the PRBS
// fit is what the controllers use, the step fit and the formula are set beside it, and the fit
// of each plant on the validation record says which one reproduces the robot.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/sampled_record.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/identification/identify.hpp"

namespace fsmc::study {

//! The experiments, in the order of PlantIdentification::records (fits: step and prbs).
enum class Experiment : std::size_t { step, prbs, validation };

}  // namespace fsmc::study

//! The keys results.json gives the records and fits.
template <>
struct fsmc::EnumNames<fsmc::study::Experiment> {
  using E = fsmc::study::Experiment;
  static constexpr std::array<EnumWord<E>, 3> words{{{E::step, "step"}, {E::prbs, "prbs"}, {E::validation, "validation"}}};
};

namespace fsmc::study {
[[nodiscard]] constexpr std::size_t index_of(Experiment experiment) noexcept {
  return static_cast<std::size_t>(experiment);
}

struct ExperimentRecord {
  Experiment experiment = Experiment::step;
  std::string input;  //!< "step of 1 V after 10 ms at rest", "PRBS +-1 V, 5 ms clock, seed 1"
  SampledRecord data;  //!< t (s), u (V), y (rad from the start angle, as the encoder reads it)
};

struct PlantFit {
  Experiment experiment = Experiment::step;  //!< the record fitted
  identification::IdentificationResult result;
  double validation_fit_percent = 0.0;  //!< the fitted plant on the validation record, from rest
};

struct PlantIdentification {
  std::string truth;           //!< the truth kind the records come from
  std::string legs_held;       //!< how the other legs were held, in words
  double encoder_quantum_rad = 0.0;
  double encoder_noise_rad = 0.0;
  std::vector<ExperimentRecord> records;  //!< step, prbs, validation: records[index_of(e)] is e's
  std::vector<PlantFit> fits;             //!< step, prbs, likewise (each converged, or said why not)
  ThirdOrderPlant formula;                //!< reduced_plant(scenario.motor)
  double formula_validation_fit_percent = 0.0;
  ThirdOrderPlant model;                  //!< what the controllers use
  std::string model_source;               //!< "PRBS fit", or why another plant was used
};

//! The records on `scenario`'s truth and their fits; `seed` draws the encoder noise.
[[nodiscard]] PlantIdentification identify_on_truth(const Scenario& scenario, std::uint64_t seed);

//! 100 (1 - |y - y_hat| / |y - mean y|): how well `plant`, driven from rest by the record's
//! input (zero-order hold, each interval exactly), reproduces the record's output.
[[nodiscard]] double fit_percent_on(const ThirdOrderPlant& plant, const SampledRecord& data);

}  // namespace fsmc::study
