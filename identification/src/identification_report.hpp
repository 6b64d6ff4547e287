// Internal: from the solver's covariance to what a user reads — standard errors of the
// coefficients, their correlation, the identifiable combinations, and the warnings in plain words
// with the experiment that would fix them. Shared by the fit (identify.cpp) and the planning of an
// experiment (experiment_design.cpp), which differ only in where the covariance comes from.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "fsmc/core/printf_string.hpp"
#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/model_structure.hpp"

namespace fsmc::identification::detail {

inline std::string percent(double fraction) {
  if (!std::isfinite(fraction)) return "inf %";
  return printf_string(fraction < 0.01 ? "%.2g %%" : "%.3g %%", 100.0 * fraction);
}

inline std::string pole_text(std::complex<double> p) {
  // The polynomial solver leaves rounding-sized parts (1e-25 rad/s for a0 = 0): show them as 0.
  if (std::abs(p.real()) < 1e-9) p.real(0.0);
  if (std::abs(p.imag()) < 1e-9) p.imag(0.0);
  if (p.imag() == 0.0) return printf_string("%.6g", p.real());
  return printf_string("%.6g %c %.6gi", p.real(), p.imag() < 0.0 ? '-' : '+', std::abs(p.imag()));
}

//! The inverse of an information matrix (J^T J, or the Fisher information) that may be singular:
//! the pseudo-inverse on the directions the data determine, and a basis of those they do not
//! (eigenvalues below `reciprocal_condition` times the largest). A function of the parameters has
//! a finite variance only when its gradient is orthogonal to that null space.
struct InverseInformation {
  Eigen::MatrixXd covariance;  //!< the pseudo-inverse; empty when the matrix was not usable at all
  Eigen::MatrixXd null_space;  //!< columns: unit directions the data do not determine (none: full rank)
};
[[nodiscard]] InverseInformation invert_information(const Eigen::MatrixXd& information,
                                                    double reciprocal_condition = 1e-14);
//! The same for information = J^T J from J itself (thin SVD, J = U S V^T: V S^-2 V^T), which keeps
//! the digits that forming J^T J squares away in ill-conditioned directions (as ceres::Covariance).
[[nodiscard]] InverseInformation invert_jacobian(const Eigen::MatrixXd& jacobian, double reciprocal_condition = 1e-14);

//! The covariance of the estimated quantities in SI, in the natural order a0 (when free), a1, a2,
//! b0, y(0), y'(0), y''(0) (when estimated), with the undetermined directions in the same
//! coordinates.
struct QuantityCovariance {
  std::vector<std::string> names;
  std::vector<std::size_t> columns;  //!< SensitivityColumn of each
  Eigen::MatrixXd covariance;
  Eigen::MatrixXd null_space;
};

//! Delta method through the map's (diagonal) chain rule D: Sigma_theta = D Sigma_p D, null
//! directions D v, reordered.
[[nodiscard]] QuantityCovariance to_quantities(const ParameterMap& map, std::span<const double> p,
                                               const InverseInformation& inverse);

//! The 4x4 covariance of (a0, a1, a2, b0) (zero rows for a fixed a0) and the 4 x k null
//! directions, out of a QuantityCovariance.
struct CoefficientCovariance {
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, Eigen::Dynamic> null_space;
  //! The standard error of g . theta: +inf when g meets the null space, sqrt(g^T Sigma g) otherwise.
  [[nodiscard]] double standard_error(const Eigen::Vector4d& gradient) const;
};
[[nodiscard]] CoefficientCovariance coefficient_covariance(const QuantityCovariance& q);

[[nodiscard]] Eigen::MatrixXd correlation_of(const Eigen::MatrixXd& covariance);

//! velocity_gain b0/a1 and lag a2/a1 (third order, a0 = 0), velocity_gain b0/a1 and
//! time_constant 1/a1 (first order), or dc_gain b0/a0 and time_constant a1/a0 (a0 free), with
//! standard errors by the delta method.
[[nodiscard]] std::vector<DerivedQuantity> combinations(const ModelStructure& structure, const ServoModel& model,
                                                        const CoefficientCovariance& covariance);
[[nodiscard]] std::vector<DerivedQuantity> combinations(A0Mode a0, const ThirdOrderPlant& plant,
                                                        const CoefficientCovariance& covariance);

//! The timescale of the model's transient: the lag a2/a1 (third order), tau = 1/a1 (first order),
//! a1/a0 (second order); 1/fastest pole when that is not positive and finite.
[[nodiscard]] double transient_timescale(const ServoModel& model);

//! One sentence: whether the record determines each estimated coefficient apart (relative
//! standard error within `threshold`), or only which combinations.
//! "a, b and c": a list in a sentence.
[[nodiscard]] std::string join_words(const std::vector<std::string>& items);

[[nodiscard]] std::string identifiability_sentence(const std::array<CoefficientEstimate, 4>& coefficients,
                                                   const std::vector<DerivedQuantity>& combinations,
                                                   double threshold, bool planned);

//! What the experiment looked like, for the advice.
struct ExperimentFacts {
  std::size_t input_changes = 0;  //!< samples where u differs from the previous one (the rest before counts)
  double sample_time_s = 0.0;
  double noise_std_rad = 0.0;
  double duration_s = 0.0;
};
[[nodiscard]] ExperimentFacts facts_of(std::span<const double> u, double sample_time_s, double noise_std_rad);

//! One warning naming every coefficient whose relative standard error exceeds `threshold` (none:
//! an empty list), what the data did determine, and the experiment that would fix it.
[[nodiscard]] std::vector<std::string> uncertainty_warnings(const std::array<CoefficientEstimate, 4>& coefficients,
                                                            const std::vector<DerivedQuantity>& combinations,
                                                            const ServoModel& model, const ExperimentFacts& facts,
                                                            double threshold, bool planned);

struct CovarianceInput {
  const ParameterMap& map;
  std::span<const double> p;
  double scale = 1.0;          //!< the residuals' normalisation s_y, rad
  InverseInformation unscaled;  //!< of J^T J of the normalised residuals; empty: not available
  //! The sandwich covariance of p in the normalised units (noise included); empty: sigma^2 unscaled.
  Eigen::MatrixXd sandwich;
};

//! The checks of a finished fit in plain words (fit_warnings.cpp): a fit below
//! options.warn_fit_percent, a delay on the search limit, a first sample or an estimated
//! initial state that no plant at rest before the record can have, residual tests that fail.
[[nodiscard]] std::vector<std::string> fit_warnings(const SampledRecord& data, const IdentificationResult& result,
                                                    bool delay_at_limit);

//! Fills the coefficients, initial state, correlation, combinations, fit figures and warnings of
//! `result`, whose model (its delay included), initial state, fitted output and options are set.
void complete_result(const SampledRecord& data, const CovarianceInput& input, IdentificationResult& result);

}  // namespace fsmc::identification::detail
