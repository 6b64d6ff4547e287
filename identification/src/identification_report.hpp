// Internal: from the solver's covariance to what a user reads — standard errors of the
// coefficients, their correlation, the identifiable combinations, and the warnings in plain words
// with the experiment that would fix them. Shared by the fit (identify.cpp) and the planning of an
// experiment (experiment_design.cpp), which differ only in where the covariance comes from.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "fsmc/core/io_data.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/model_structure.hpp"

namespace fsmc::detail {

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

//! velocity_gain b0/a1 and lag a2/a1 (a0 = 0), or dc_gain b0/a0 and time_constant a1/a0 (a0 free),
//! with standard errors by the delta method.
[[nodiscard]] std::vector<DerivedQuantity> combinations(A0Mode a0, const ThirdOrderPlant& plant,
                                                        const CoefficientCovariance& covariance);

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
                                                            const ThirdOrderPlant& plant, const ExperimentFacts& facts,
                                                            double threshold, bool planned);

struct CovarianceInput {
  const ParameterMap& map;
  std::span<const double> p;
  double scale = 1.0;          //!< the residuals' normalisation s_y, rad
  InverseInformation unscaled;  //!< of J^T J of the normalised residuals; empty: not available
};

//! Fills the coefficients, initial state, correlation, combinations, fit figures and warnings of
//! `result`, whose plant, initial state, fitted output, delay and options are set.
void complete_result(const IoData& data, const CovarianceInput& input, IdentificationResult& result);

}  // namespace fsmc::detail
