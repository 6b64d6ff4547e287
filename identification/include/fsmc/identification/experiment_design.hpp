// What an experiment will tell, before anyone runs it: the expected standard errors of the
// coefficients from the Fisher information of the planned record.
//
// For output noise e_k ~ N(0, sigma^2) the Fisher information of the solver's parameters p (see
// model_structure.hpp) is I = J^T J / sigma^2, J = dy/dp of the noise-free nominal output, and
// no unbiased estimator does better than the Cramer-Rao bound cov(p) >= I^-1. The output-error fit
// is the maximum-likelihood estimator here, so for data like the plan its spread over noise seeds
// approaches that bound (tests/identification check both). Because p holds log a1, log a2,
// log |b0|, the bound on p_i is directly the relative standard error of that coefficient.
//
// A planned record: u = 0 for the first rest_s (so the record shows the input begin, and the
// plant at rest before it), then the input signal; n = round(duration / h) + 1 samples in all;
// noise either absolute (noise_std_rad) or a fraction of the peak |y| of the nominal output (the
// convention of "1 % output noise": 1 % of the largest excursion of y).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/excitation.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/model_structure.hpp"

namespace fsmc::identification {

struct ExperimentPlan {
  InputSignal input;
  //! s, the whole record, rest included.
  double duration_s = 1.0;
  double sample_time_s = 1e-3;
  //! s of u = 0 at the start of the record. At least one sample, so that a step is seen to begin.
  double rest_s = 0.01;
  //! Output noise as a fraction of the nominal output's peak |y|; ignored when noise_std_rad is set.
  double noise_fraction_of_peak = 0.01;
  std::optional<double> noise_std_rad;
  //! What the fit would estimate (as in IdentificationOptions).
  A0Mode a0 = A0Mode::zero;
  bool estimate_initial_state = false;
  double warn_relative_standard_error = 0.10;
};

//! Throws InputError naming `field`.<member> unless h > 0, the record is at least 50 samples long,
//! 0 <= rest < duration (a step needs one sample of rest), the noise level is >= 0 (design_experiment
//! needs it > 0), and the input is valid.
void validate(const ExperimentPlan& plan, const std::string& field = "plan");

//! The planned input, n = round(duration / h) + 1 samples.
[[nodiscard]] std::vector<double> planned_input(const ExperimentPlan& plan);

//! The planned record of `plant` (exact ZOH simulation from rest) with Gaussian noise of the plan's
//! level drawn from `noise_seed`: what an experiment like the plan would measure.
[[nodiscard]] SampledRecord simulate_experiment(const ThirdOrderPlant& plant, const ExperimentPlan& plan,
                                                std::uint64_t noise_seed);

//! The plan's noise standard deviation for this plant, rad.
[[nodiscard]] double planned_noise_std(const ThirdOrderPlant& plant, const ExperimentPlan& plan);

struct ExperimentDesign {
  ExperimentPlan plan;
  ThirdOrderPlant nominal;
  std::size_t samples = 0;
  double noise_std_rad = 0.0;
  double output_peak_rad = 0.0;  //!< max |y| of the nominal output
  //! value: the nominal coefficient; standard_error: its Cramer-Rao bound (inf when the Fisher
  //! information is singular: the experiment cannot separate the coefficients at all).
  std::array<CoefficientEstimate, 4> coefficients;
  std::vector<DerivedQuantity> combinations;
  std::vector<std::string> parameter_names;  //!< of the rows of correlation and fisher_information
  Eigen::MatrixXd correlation;
  //! In the solver's parameters p (log a1, log a2, log |b0|, a0 / a0_scale, scaled initial state).
  Eigen::MatrixXd fisher_information;
  std::vector<std::string> warnings;

  //! The plan, the expected standard errors and combinations, and the warnings.
  [[nodiscard]] std::string brief_report() const;
};

//! The expected standard errors of fitting `nominal` to a record made as `plan` says.
[[nodiscard]] ExperimentDesign design_experiment(const ThirdOrderPlant& nominal, const ExperimentPlan& plan);

}  // namespace fsmc::identification
