// Internal: the solver runs of one identification — one Levenberg-Marquardt fit at a delay, the
// search over delays, and the covariance helpers — shared by identify.cpp's stages (first fit,
// restarts, robust stage, final evaluation).
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/model_structure.hpp"
#include "fsmc/identification/record_simulator.hpp"
#include "output_error_cost.hpp"

namespace fsmc::identification::detail {

struct Fit {
  std::vector<double> p;
  double cost = std::numeric_limits<double>::infinity();
  double delay_s = 0.0;
  ceres::Solver::Summary summary;
};

[[nodiscard]] TerminationType termination_of(ceres::TerminationType type);

//! The problem of one fit: the simulator of the record at one delay, and the cost (owned by the
//! problem). A dead zone is kept >= 0 by a bound.
struct FitProblem {
  RecordSimulator simulator;
  ceres::Problem problem;
  OutputErrorCost* cost = nullptr;

  FitProblem(const SampledRecord& data, const ParameterMap& map, double delay_s, double scale,
             std::shared_ptr<const ceres::LossFunction> loss, std::vector<double>& p);
};

class Fitter {
public:
  //! `data` and `options` must outlive the fitter; `scale` normalises the residuals.
 Fitter(const SampledRecord& data, const ParameterMap& map, double scale, const IdentificationOptions& options);

 //! One fit at the delay from `start`.
 [[nodiscard]] Fit solve(double delay_s, std::vector<double> start,
                         const std::shared_ptr<const ceres::LossFunction>& loss = nullptr);
 //! The options' delay: fixed, or searched (whole samples from 0 up, each fit started from the
 //! best so far, until two in a row fit worse or max_delay_samples; then, with
 //! fractional_delay, successive parabolic interpolation within a sample of the best).
 [[nodiscard]] Fit solve_with_delay(std::vector<double> start);
 //! The fit percentage of a least-squares fit, from its cost.
 [[nodiscard]] double fit_percent(const Fit& fit) const;
 //! Converged beats not; then the lower cost.
 [[nodiscard]] static bool better(const Fit& a, const Fit& b);

 [[nodiscard]] const ParameterMap& map() const noexcept { return map_; }
 [[nodiscard]] double scale() const noexcept { return scale_; }
 int fits = 0;
 int iterations = 0;
 bool delay_at_limit = false;  //!< the searched delay ended on max_delay_samples

private:
 const SampledRecord& data_;
 ParameterMap map_;
 double scale_;
 double spread_;  //!< sum (y - mean y)^2, rad^2
 const IdentificationOptions& options_;
};

//! (y_sim - y) in rad for parameters p at a delay.
[[nodiscard]] std::vector<double> residuals_of(const SampledRecord& data, const ParameterMap& map, double delay_s,
                                               std::span<const double> p);
//! 1.4826 MAD: the standard deviation of Gaussian residuals, unmoved by a few outliers.
[[nodiscard]] double robust_spread(const std::vector<double>& r);
[[nodiscard]] std::shared_ptr<const ceres::LossFunction> make_loss(RobustLoss loss, double scale);
//! Spread of y about its mean (falls back to its size, then 1, for a flat record).
[[nodiscard]] double output_scale(const std::vector<double>& y);
//! (J^T J)^-1 by ceres::Covariance (dense SVD of J); empty when Ceres declines.
[[nodiscard]] Eigen::MatrixXd ceres_covariance(ceres::Problem& problem, std::vector<double>& p,
                                               double reciprocal_condition);

}  // namespace fsmc::identification::detail
