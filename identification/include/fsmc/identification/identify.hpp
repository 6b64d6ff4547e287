// identify_third_order: the servo's plant y''' + a2 y'' + a1 y' + a0 y = b0 u fitted to a sampled
// record (t, u, y) by output error, with its uncertainty and what the data can and cannot tell;
// identify() does the same for any model of servo_model.hpp (first, second or third order, a
// fractional input delay, an input offset and dead zone, a speed output).
//
// Records as they come: the plant is at rest with u = 0 before the first sample unless the
// initial state is estimated, so a record whose u is constant from the first sample is a step at
// t_0; the sampling may be irregular (the zero-order hold is discretised exactly for every
// distinct interval, record_simulator.hpp).
//
// The candidate plant is simulated over the record with the exact zero-order-hold discretisation
// (output_sensitivity.hpp), so a record made by a sampled input is fitted exactly; Ceres'
// Levenberg-Marquardt minimises sum_k rho(r_k^2), r_k = (y_sim,k - y_k) / s_y (s_y the spread of
// y, so that the tolerances are relative), on the scaled parameters of model_structure.hpp, with
// exact derivatives. It starts from a given plant or from the state-variable-filter estimate
// (initial_estimate.hpp); when that fit fails (no convergence, or a fit below
// restart_below_fit_percent) it restarts from the other estimates (a finer ladder of filter
// bandwidths, ARX, and for the third order the integrator + first order fit lifted by a fast
// pole) and keeps the best.
//
// Standard errors that stay honest when the residuals are coloured (StandardErrors::coloured,
// the default): the sandwich (J^T J)^-1 J^T Sigma J (J^T J)^-1, Sigma the covariance of an AR(p)
// model of the residuals (Levinson-Durbin, p <= 10 chosen by BIC; J^T Sigma J = s^2 K^T K with K
// the Jacobian filtered backwards by the inverse AR filter, O(n p) per column). Chosen over
// Newey-West, whose Bartlett kernel at the usual bandwidth (~4 (N/100)^(2/9) lags) truncates the
// slowly decaying correlation of noise through a servo's dynamics and under-covers, and over a
// block bootstrap, which needs hundreds of refits (this needs none). For
// white residuals BIC picks p = 0 and this is sigma^2 (J^T J)^-1, the Cramer-Rao bound at the fit.
// (J^T J)^-1 comes from the exact Jacobian or from ceres::Covariance (CovarianceMethod); a
// direction J cannot see (reciprocal condition below 1e-14) gets an infinite standard error for
// whatever depends on it, while the combinations that do not keep theirs. The residuals are also
// tested for whiteness and for independence from past inputs (residual_tests.hpp).
// These are the essentials of MATLAB's tfest (initialisation without a guess, estimated initial
// conditions, fit percentage, covariance), on parameters and with derivatives made for this
// plant family.
//
// What the data can tell: a step of an integrating plant mostly shows a ramp, whose slope gives
// b0/a1 and whose lag a2/a1; b0, a1 and a2 apart need the few milliseconds of transient. So the
// result also reports those combinations with their standard errors, the correlation matrix, and
// a warning in plain words, with the experiment that would fix it, when a coefficient's relative
// standard error exceeds IdentificationOptions::warn_relative_standard_error.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/sampled_record.hpp"
#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/termination.hpp"
#include "fsmc/identification/feedback_test.hpp"
#include "fsmc/identification/model_structure.hpp"
#include "fsmc/identification/residual_tests.hpp"
#include "fsmc/identification/servo_model.hpp"

namespace fsmc::identification {

enum class RobustLoss {
  none,    //!< least squares: the maximum-likelihood fit for Gaussian noise
  huber,   //!< quadratic within the scale, linear beyond: outliers weigh like 1/|r|
  cauchy,  //!< log(1 + r^2/scale^2): gross outliers weigh almost nothing
};
}  // namespace fsmc::identification

template <>
struct fsmc::EnumNames<fsmc::identification::RobustLoss> {
  using L = fsmc::identification::RobustLoss;
  static constexpr std::array<EnumWord<L>, 3> words{{{L::none, "none"}, {L::huber, "huber"}, {L::cauchy, "cauchy"}}};
};

namespace fsmc::identification {

enum class CovarianceMethod {
  //! (J^T J)^-1 from the eigen-decomposition of J^T J, J the exact Jacobian at the fit.
  jacobian,
  //! ceres::Covariance (dense SVD): the same matrix (to ~1e-10), but it rebuilds the problem's
  //! Jacobian and workspaces, and costs more than the whole fit; kept as a cross-check.
  ceres,
};

enum class StandardErrors {
  coloured,  //!< the AR sandwich: honest for white and coloured residuals alike (the default)
  white,     //!< sigma^2 (J^T J)^-1: right only when the residuals are white
};

}  // namespace fsmc::identification

template <>
struct fsmc::EnumNames<fsmc::identification::CovarianceMethod> {
  using C = fsmc::identification::CovarianceMethod;
  static constexpr std::array<EnumWord<C>, 2> words{{{C::jacobian, "jacobian"}, {C::ceres, "ceres"}}};
};
template <>
struct fsmc::EnumNames<fsmc::identification::StandardErrors> {
  using S = fsmc::identification::StandardErrors;
  static constexpr std::array<EnumWord<S>, 2> words{{{S::coloured, "coloured"}, {S::white, "white"}}};
};

namespace fsmc::identification {

struct IdentificationOptions {
  //! zero (default): an integrating plant, y the shaft angle. free: a0 estimated as well.
  A0Mode a0 = A0Mode::zero;
  //! Estimate x(0) = (y, y', y'') at the first sample. Off: the plant is at rest at t_0 (as after
  //! a pause before the experiment), which is the stronger assumption and the better-conditioned
  //! fit; turn it on for a record cut out of a longer run.
  bool estimate_initial_state = false;
  //! A known input delay in samples: the plant sees u_{k - delay} (and 0 before the record).
  std::size_t delay_samples = 0;
  //! Estimate the delay instead (delay_samples is then ignored): whole numbers of samples from 0
  //! up, each fit started from the best so far, until two in a row fit worse than the best or
  //! max_delay_samples is reached. One fit per candidate.
  bool estimate_delay = false;
  std::size_t max_delay_samples = 10;
  //! Against outliers (a glitching encoder, a dropped sample). With a robust loss the fit is first
  //! made by least squares, then redone with the loss; its scale is loss_scale_rad when given,
  //! otherwise 1.345 (Huber) or 2.385 (Cauchy) times the residuals' robust spread 1.4826 MAD.
  RobustLoss loss = RobustLoss::none;
  std::optional<double> loss_scale_rad;
  //! Where the solver starts: a given plant (a1, a2 > 0, as from reduced_plant of the motor's data
  //! sheet), or by default the automatic state-variable-filter estimate.
  std::optional<ThirdOrderPlant> initial_plant;
  //! Levenberg-Marquardt iterations per fit; reaching it ends the fit as budget_reached.
  int max_iterations = 200;
  //! Ceres' convergence tests (see ceres::Solver::Options): stop when the relative decrease of the
  //! cost, the scaled gradient or the relative step falls below these. They are tight on purpose,
  //! so that a noise-free record is fitted to ~1e-9 relative; a cost too flat for them ends by
  //! the stall test as converged, not after max_iterations.
  double function_tolerance = 1e-13;
  double gradient_tolerance = 1e-16;
  double parameter_tolerance = 1e-11;
  //! How (J^T J)^-1 is computed for the standard errors (both scale it by the residual variance).
  CovarianceMethod covariance = CovarianceMethod::jacobian;
  //! A coefficient whose standard error exceeds this fraction of its value draws a warning.
  double warn_relative_standard_error = 0.10;

  // Records as they come, and other models (identify(); identify_third_order fits the third order).
  //! The model's order (servo_model.hpp).
  ModelOrder order = ModelOrder::third;
  //! What y is: the angle, or its derivative (then the model is the angle model's derivative).
  OutputKind output = OutputKind::angle;
  //! A known input delay in seconds, not only whole samples (overrides delay_samples).
  std::optional<double> delay_s;
  //! With estimate_delay: refine the best whole-sample delay to ~1 % of a sample (parabolic steps).
  bool fractional_delay = false;
  //! Estimate an input offset u0 (v = u - u0) and a dead zone w (v = sign(x) max(|x| - w, 0)).
  bool estimate_input_offset = false;
  bool estimate_dead_zone = false;
  StandardErrors standard_errors = StandardErrors::coloured;
  //! Restart from other estimates when the fit does not converge or fits below this percentage.
  bool restart = true;
  double restart_below_fit_percent = 80.0;
  //! A fit below this percentage draws a warning.
  double warn_fit_percent = 80.0;
  //! Lags of the residual tests (residual_tests.hpp).
  std::size_t residual_lags = 25;
  //! Where the solver starts, in the options' order (overrides initial_plant): what a sibling
  //! structure fitted (structure selection's warm starts). Its delay, offset and dead zone are
  //! ignored; the fit starts with no offset and no dead zone.
  std::optional<ServoModel> initial_model;
  //! Without estimate_initial_state: fit again with it (one more fit) to tell whether the record
  //! starts at rest, and warn when it does not (moving_start_warning).
  bool check_rest = true;

  //! The structure these options fit.
  [[nodiscard]] ModelStructure structure() const;
};

//! IdentificationOptions field by field (core/option_fields.hpp): the check of each value and
//! `identify`'s flags that bind one member as it is (their defaults the members' own). The flags
//! that mean more than one member (--robust alone is huber; --max-delay's range; --output's
//! default from the record's units; --delay-ms, --dead-zone, --offset with the record's reading)
//! are bound by the command; the starts (initial_plant, initial_model) are no values of a table.
using IdentificationOptionField =
    OptionField<IdentificationOptions, A0Mode, RobustLoss, CovarianceMethod, ModelOrder, OutputKind, StandardErrors>;
inline constexpr std::array<IdentificationOptionField, 25> identification_option_fields{{
    {"a0", "--a0", "", OptionRule::any, "The plant's a0: zero (an integrating plant, y the shaft angle) or free (estimated)",
     &IdentificationOptions::a0},
    {"estimate_initial_state", "--initial-state", "", OptionRule::any, "Estimate the state (y, y', y'') at the first sample",
     &IdentificationOptions::estimate_initial_state},
    {"delay_samples", "", "samples", OptionRule::non_negative, "A known input delay", &IdentificationOptions::delay_samples},
    {"estimate_delay", "--delay", "", OptionRule::any,
     "Estimate an input delay (whole samples from 0 to --max-delay, then --data refines it to a fraction of a sample)",
     &IdentificationOptions::estimate_delay},
    {"max_delay_samples", "", "samples", OptionRule::non_negative, "Largest delay tried by estimate_delay (at most 1000)",
     &IdentificationOptions::max_delay_samples},
    {"loss", "", "", OptionRule::any, "Loss against outliers", &IdentificationOptions::loss},
    {"loss_scale_rad", "", "rad", OptionRule::positive, "The robust loss's scale (default: from the residuals)",
     &IdentificationOptions::loss_scale_rad},
    {"max_iterations", "--max-iterations", "", OptionRule::at_least_one, "Levenberg-Marquardt iterations per fit",
     &IdentificationOptions::max_iterations},
    {"function_tolerance", "", "", OptionRule::non_negative, "Ceres' relative cost decrease to stop at",
     &IdentificationOptions::function_tolerance},
    {"gradient_tolerance", "", "", OptionRule::non_negative, "Ceres' scaled gradient to stop at",
     &IdentificationOptions::gradient_tolerance},
    {"parameter_tolerance", "", "", OptionRule::non_negative, "Ceres' relative step to stop at",
     &IdentificationOptions::parameter_tolerance},
    {"covariance", "--covariance", "", OptionRule::any,
     "How the standard errors' (J^T J)^-1 is computed (ceres: ceres::Covariance, the same result, slower)",
     &IdentificationOptions::covariance},
    {"warn_relative_standard_error", "", "", OptionRule::positive, "A coefficient's relative error that draws a warning",
     &IdentificationOptions::warn_relative_standard_error},
    {"order", "", "", OptionRule::any, "The model's order", &IdentificationOptions::order},
    {"output", "", "", OptionRule::any, "What y is", &IdentificationOptions::output},
    {"delay_s", "", "s", OptionRule::non_negative, "A known input delay (overrides delay_samples)",
     &IdentificationOptions::delay_s},
    {"fractional_delay", "", "", OptionRule::any, "Refine the estimated delay to a fraction of a sample",
     &IdentificationOptions::fractional_delay},
    {"estimate_input_offset", "", "", OptionRule::any, "Estimate an offset of the input",
     &IdentificationOptions::estimate_input_offset},
    {"estimate_dead_zone", "", "", OptionRule::any, "Estimate a symmetric dead zone of the input",
     &IdentificationOptions::estimate_dead_zone},
    {"standard_errors", "", "", OptionRule::any, "What the standard errors assume of the residuals",
     &IdentificationOptions::standard_errors},
    {"restart", "", "", OptionRule::any, "Restart from other estimates after a poor fit", &IdentificationOptions::restart},
    {"restart_below_fit_percent", "", "%", OptionRule::finite, "A fit below this restarts",
     &IdentificationOptions::restart_below_fit_percent},
    {"warn_fit_percent", "", "%", OptionRule::finite, "A fit below this draws a warning",
     &IdentificationOptions::warn_fit_percent},
    {"residual_lags", "", "", OptionRule::at_least_one, "Lags of the residual tests", &IdentificationOptions::residual_lags},
    {"check_rest", "", "", OptionRule::any, "Tell whether the record starts at rest (one more fit)",
     &IdentificationOptions::check_rest},
}};

//! Throws InputError naming `field`.<member> (or, with FieldNames::flag, the flag that sets it)
//! for the first field that breaks its rule (identification_option_fields), then unless
//! max_delay_samples <= 1000 (with estimate_delay) and initial_model and initial_plant (when
//! given) are servos (a1, a2 > 0, b0 != 0).
void validate(const IdentificationOptions& options, const std::string& field = "options",
              FieldNames names = FieldNames::member);

//! One coefficient of the plant: its estimate and standard error (0 when it was not estimated).
struct CoefficientEstimate {
  std::string name;  //!< "a0", "a1", "a2", "b0"
  double value = 0.0;
  double standard_error = 0.0;
  bool estimated = true;
  //! standard_error / |value|; +inf for value 0 with a non-zero standard error.
  [[nodiscard]] double relative_standard_error() const;
};

//! A combination of coefficients that the data determine better than the coefficients apart.
struct DerivedQuantity {
  std::string name;     //!< "velocity_gain"
  std::string formula;  //!< "b0/a1"
  std::string unit;     //!< "rad/s per V"
  double value = 0.0;
  double standard_error = 0.0;
};

//! What the standard errors assume about the residuals: e_k + phi_1 e_k-1 + ... = w_k.
struct ResidualNoiseModel {
  std::vector<double> ar_coefficients;  //!< phi_1..phi_p; empty: white
  double innovation_std_rad = 0.0;      //!< of w
};

//! Where the final fit started (after a restart: the start that won).
struct FitStart {
  //! "given plant", "given model", or how the automatic estimate (or the restart) was made.
  std::string method;
  ThirdOrderPlant plant;  //!< the start's third-order form
};

struct IdentificationResult {
  // What was asked, and what was used.
  IdentificationOptions options;  //!< as given
  FitStart start;
  double loss_scale_rad = 0.0;    //!< used; 0 without a robust loss
  double sample_time_s = 0.0;

  // The fit.
  ServoModel model;  //!< with the input delay used (estimated with estimate_delay); plant() is its third-order form
  std::array<CoefficientEstimate, 4> coefficients;  //!< a0, a1, a2, b0
  Eigen::Vector3d initial_state = Eigen::Vector3d::Zero();                 //!< (y, y', y'') at t_0, SI
  Eigen::Vector3d initial_state_standard_errors = Eigen::Vector3d::Zero();  //!< 0 when not estimated
  //! The estimated quantities, in the order a0 (when free), a1, a2, b0, y(0), y'(0), y''(0) (when
  //! estimated), and their correlation matrix (empty when the covariance could not be computed).
  std::vector<std::string> parameter_names;
  Eigen::MatrixXd correlation;
  //! For a0 = 0: velocity_gain b0/a1 (rad/s per V) and lag a2/a1 (s); for a0 free: dc_gain b0/a0
  //! (rad/V) and time_constant a1/a0 (s).
  std::vector<DerivedQuantity> combinations;
  std::vector<double> fitted_output;  //!< y_sim at each of the record's samples, rad
  //! \f$ 100 (1 - \|y - \hat y\| / \|y - \bar y\|) \f$, % (100: a perfect fit; 0: no better than the mean).
  double fit_percent = 0.0;
  double residual_rms_rad = 0.0;
  //! sqrt(sum r^2 / (n - p)), rad: the noise level the fit implies, which scales the standard errors.
  double noise_std_rad = 0.0;
  std::vector<std::string> warnings;  //!< plain words; empty when the data support every coefficient

  // How it went.
  //! converged, budget_reached (max_iterations) or failure (core/termination.hpp).
  TerminationType termination = TerminationType::failure;
  std::string message;  //!< the solver's own words (of the final fit)
  int iterations = 0;   //!< Levenberg-Marquardt iterations, all fits (delays, robust stage) together
  int fits = 0;         //!< solver runs: 1, plus one per extra delay candidate, plus the robust stage
  double time_s = 0.0;  //!< wall time of the whole identification, estimate included

  // Models other than the third order, records as they come, and the checks of the fit.
  double input_offset_standard_error = 0.0;  //!< V; 0 when not estimated
  double dead_zone_standard_error = 0.0;     //!< V; 0 when not estimated
  bool uniformly_sampled = true;
  std::size_t distinct_intervals = 1;  //!< discretisations per model (1 for a uniform record)
  int restarts = 0;                    //!< starts tried after the first fit failed
  ResidualNoiseModel noise_model;      //!< what the standard errors assume
  ResidualTests residual_tests;
  FeedbackTest feedback;               //!< whether u follows y (a closed-loop record: feedback_test.hpp)
  //! 2 log-likelihood terms for Gaussian residuals: N ln(SSR/N) + 2 k and + k ln N, k the
  //! estimated quantities (the delay counted when estimated).
  std::size_t estimated_parameters = 0;
  double aic = 0.0;
  double bic = 0.0;
  //! One sentence: which of a1, a2, b0 the record determines apart, or only which combinations.
  std::string identifiability;

  [[nodiscard]] bool converged() const noexcept { return termination == TerminationType::converged; }
  //! Iterations when the budget was reached: a fit has no other budget.
  [[nodiscard]] Budget budget() const noexcept {
    return termination == TerminationType::budget_reached ? Budget::iterations : Budget::none;
  }
  [[nodiscard]] std::size_t samples() const noexcept { return fitted_output.size(); }
  //! The model's delay in whole samples, rounded.
  [[nodiscard]] std::size_t delay_samples() const;
  //! The pole that lifts a lower-order model to plant() (default_lift_pole_rad_s); 0 for the third order.
  [[nodiscard]] double lift_pole_rad_s() const;
  //! The model's third-order form, for the controllers (delay, offset and dead zone left out).
  [[nodiscard]] ThirdOrderPlant plant() const;
  //! The correlation is empty exactly when the covariance could not be computed.
  [[nodiscard]] bool covariance_available() const noexcept { return correlation.size() > 0; }
  //! "third order, angle", "first order K/(s(tau s + 1)), speed, dead zone, delay" ...
  [[nodiscard]] std::string structure_name() const;
  //! A few lines: the coefficients with their standard errors, the combinations, the fit, how the
  //! solver ended, and the warnings.
  [[nodiscard]] std::string brief_report() const;
};

//! Fits the plant to a valid record (InputError naming "data.<column>[k]" otherwise, see
//! fsmc::find_issue, or naming the option that is out of range). Does not throw when the solver
//! fails: the result says so (termination, message).
[[nodiscard]] IdentificationResult identify_third_order(const SampledRecord& data,
                                                        const IdentificationOptions& options = {});

//! Why a converged fit is still not a result (empty: it is one): a non-finite coefficient, fit,
//! residual or fitted output; an estimated coefficient whose standard error is not finite (the
//! record does not determine it); b0 = 0; or a plant still exactly at the automatic start (the
//! solver found nothing; a user's guess that is already the optimum is a result). The words name
//! the quantity, never a flag: the caller adds what its user can do (fit_acceptance.cpp).
[[nodiscard]] std::string fit_defect(const IdentificationResult& result);

//! Why the record's input cannot determine an input offset or a dead zone (empty: it can). A
//! dead zone shrinks every level |u| by the same w, which a gain imitates when |u| takes one
//! value (a step, a +-A PRBS); an offset shifts every level, which a gain imitates when u takes one.
[[nodiscard]] std::string input_nonlinearity_issue(const SampledRecord& data, bool offset, bool dead_zone);

//! For a fit from rest (`result`, of `data` with `options`): the same fit with its initial state
//! estimated, when its three more parameters fit significantly better (an F-test at 99 %) and
//! the state is not zero within its errors, in words (the start found, both fits, both b0);
//! empty otherwise, or when the options estimate the state already.
[[nodiscard]] std::string moving_start_warning(const SampledRecord& data, const IdentificationOptions& options,
                                               const IdentificationResult& result);

//! The same for the model the options name (order, output, delay, offset, dead zone); InputError
//! when the input cannot determine the offset or the dead zone asked for.
[[nodiscard]] IdentificationResult identify(const SampledRecord& data, const IdentificationOptions& options = {});

}  // namespace fsmc::identification
