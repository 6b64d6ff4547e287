// identify_third_order: the servo's plant y''' + a2 y'' + a1 y' + a0 y = b0 u fitted to a sampled
// record (t, u, y) by output error, with its uncertainty and what the data can and cannot tell.
//
// The candidate plant is simulated over the record with the exact zero-order-hold discretisation
// (output_sensitivity.hpp), so a record made by a sampled input is fitted exactly; Ceres'
// Levenberg-Marquardt minimises sum_k rho(r_k^2), r_k = (y_sim,k - y_k) / s_y (s_y the spread of
// y, so that the tolerances are relative), on the scaled parameters of model_structure.hpp, with
// exact derivatives. It starts from a given plant or from the state-variable-filter estimate
// (initial_estimate.hpp). The covariance is sigma^2 (J^T J)^-1 at the fit, sigma^2 the residual
// variance, with (J^T J)^-1 from the exact Jacobian or from ceres::Covariance (CovarianceMethod);
// a direction J cannot see (reciprocal condition below 1e-14) gets an infinite standard error for
// whatever depends on it, while the combinations that do not keep theirs.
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

#include "fsmc/core/io_data.hpp"
#include "fsmc/core/plant.hpp"
#include "fsmc/identification/model_structure.hpp"

namespace fsmc {

enum class RobustLoss {
  none,    //!< least squares: the maximum-likelihood fit for Gaussian noise
  huber,   //!< quadratic within the scale, linear beyond: outliers weigh like 1/|r|
  cauchy,  //!< log(1 + r^2/scale^2): gross outliers weigh almost nothing
};
[[nodiscard]] std::string_view to_string(RobustLoss loss);
//! "none", "huber" or "cauchy"; InputError naming `field` otherwise.
[[nodiscard]] RobustLoss parse_robust_loss(std::string_view text, const std::string& field = "robust");

enum class CovarianceMethod {
  //! (J^T J)^-1 from the eigen-decomposition of J^T J, J the exact Jacobian at the fit.
  jacobian,
  //! ceres::Covariance (dense SVD): the same matrix (to ~1e-10), but it rebuilds the problem's
  //! Jacobian and workspaces, and costs more than the whole fit; kept as a cross-check.
  ceres,
};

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
  //! max_delay_samples is reached. One fit per candidate, so a few milliseconds each.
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
  //! Levenberg-Marquardt iterations per fit; reaching it ends the fit as no_convergence.
  int max_iterations = 200;
  //! Ceres' convergence tests (see ceres::Solver::Options): stop when the relative decrease of the
  //! cost, the scaled gradient or the relative step falls below these. They are tight on purpose:
  //! a noise-free record is fitted to ~1e-9 relative, and one iteration costs microseconds.
  double function_tolerance = 1e-13;
  double gradient_tolerance = 1e-16;
  double parameter_tolerance = 1e-11;
  //! How (J^T J)^-1 is computed for the standard errors (both scale it by the residual variance).
  CovarianceMethod covariance = CovarianceMethod::jacobian;
  //! A coefficient whose standard error exceeds this fraction of its value draws a warning.
  double warn_relative_standard_error = 0.10;

  //! False, with the reason in *error, when an option is out of range.
  [[nodiscard]] bool is_valid(std::string* error) const;
};

enum class TerminationType {
  convergence,     //!< a tolerance was met: the fit is a local minimum of the cost
  no_convergence,  //!< max_iterations reached first
  failure,         //!< the solver could not proceed (e.g. every trial step gave a non-finite output)
};
[[nodiscard]] std::string_view to_string(TerminationType type);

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

struct IdentificationResult {
  // What was asked, and what was used.
  IdentificationOptions options;                    //!< as given
  std::string start;                                //!< "given plant" or the automatic estimate's method
  ThirdOrderPlant initial_plant;                    //!< where the final fit started
  std::size_t delay_samples = 0;                    //!< used (estimated with estimate_delay)
  double loss_scale_rad = 0.0;                      //!< used; 0 without a robust loss
  std::size_t samples = 0;
  double sample_time_s = 0.0;

  // The fit.
  ThirdOrderPlant plant;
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
  std::vector<double> fitted_output;  //!< y_sim at the record's samples, rad
  //! \f$ 100 (1 - \|y - \hat y\| / \|y - \bar y\|) \f$, % (100: a perfect fit; 0: no better than the mean).
  double fit_percent = 0.0;
  double residual_rms_rad = 0.0;
  //! sqrt(sum r^2 / (n - p)), rad: the noise level the fit implies, which scales the standard errors.
  double noise_std_rad = 0.0;
  bool covariance_available = false;
  std::vector<std::string> warnings;  //!< plain words; empty when the data support every coefficient

  // How it went.
  TerminationType termination = TerminationType::failure;
  std::string message;  //!< the solver's own words (of the final fit)
  int iterations = 0;   //!< Levenberg-Marquardt iterations, all fits (delays, robust stage) together
  int fits = 0;         //!< solver runs: 1, plus one per extra delay candidate, plus the robust stage
  double time_s = 0.0;  //!< wall time of the whole identification, estimate included

  [[nodiscard]] bool converged() const noexcept { return termination == TerminationType::convergence; }
  //! A few lines: the coefficients with their standard errors, the combinations, the fit, how the
  //! solver ended, and the warnings.
  [[nodiscard]] std::string brief_report() const;
};

//! Fits the plant to a valid record (InputError naming "data.<column>[k]" otherwise, see
//! fsmc::find_issue, or naming the option that is out of range). Does not throw when the solver
//! fails: the result says so (termination, message).
[[nodiscard]] IdentificationResult identify_third_order(const IoData& data, const IdentificationOptions& options = {});

}  // namespace fsmc
