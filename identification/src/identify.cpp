#include "fsmc/identification/identify.hpp"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/identification/initial_estimate.hpp"
#include "identification_report.hpp"
#include "output_error_cost.hpp"
#include "robust_statistics.hpp"

namespace fsmc {

std::string_view to_string(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::none: return "none";
    case RobustLoss::huber: return "huber";
    case RobustLoss::cauchy: return "cauchy";
  }
  return "none";
}

RobustLoss parse_robust_loss(std::string_view text, const std::string& field) {
  for (RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy})
    if (text == to_string(loss)) return loss;
  throw InputError(field + ": expected none, huber or cauchy, got '" + std::string(text) + "'");
}

std::string_view to_string(TerminationType type) {
  switch (type) {
    case TerminationType::convergence: return "convergence";
    case TerminationType::no_convergence: return "no_convergence";
    case TerminationType::failure: return "failure";
  }
  return "failure";
}

bool IdentificationOptions::is_valid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  for (const auto& [name, value] : {std::pair{"function_tolerance", function_tolerance},
                                    std::pair{"gradient_tolerance", gradient_tolerance},
                                    std::pair{"parameter_tolerance", parameter_tolerance}})
    if (!std::isfinite(value) || value < 0.0) return fail(std::string(name) + " must be finite and >= 0");
  if (!std::isfinite(warn_relative_standard_error) || warn_relative_standard_error <= 0.0)
    return fail("warn_relative_standard_error must be finite and > 0");
  if (loss_scale_rad && (!std::isfinite(*loss_scale_rad) || *loss_scale_rad <= 0.0))
    return fail("loss_scale_rad must be finite and > 0");
  if (estimate_delay && max_delay_samples > 1000) return fail("max_delay_samples must be <= 1000");
  if (initial_plant) {
    const ThirdOrderPlant& p = *initial_plant;
    if (!std::isfinite(p.a0) || !std::isfinite(p.b0) || p.b0 == 0.0 || !(p.a1 > 0.0) || !(p.a2 > 0.0) ||
        !std::isfinite(p.a1) || !std::isfinite(p.a2))
      return fail("initial_plant needs a1, a2 finite and > 0, b0 finite and non-zero, got " + p.to_string());
  }
  return true;
}

double CoefficientEstimate::relative_standard_error() const {
  if (standard_error == 0.0) return 0.0;
  if (value == 0.0) return std::numeric_limits<double>::infinity();
  return standard_error / std::abs(value);
}

namespace {

using Clock = std::chrono::steady_clock;

//! Below this reciprocal condition number of J^T J the covariance is not computed: its inverse
//! would be rounding noise (Ceres' own default threshold). Checked before ceres::Covariance is
//! asked too, which would otherwise log its refusal to stderr.
constexpr double covariance_reciprocal_condition = 1e-14;

struct Fit {
  std::vector<double> p;
  double cost = std::numeric_limits<double>::infinity();
  ceres::Solver::Summary summary;
};

TerminationType termination_of(ceres::TerminationType type) {
  switch (type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS: return TerminationType::convergence;
    case ceres::NO_CONVERGENCE: return TerminationType::no_convergence;
    default: return TerminationType::failure;
  }
}

//! The problem of one fit; the cost function is owned by the problem.
struct FitProblem {
  ceres::Problem problem;
  detail::OutputErrorCost* cost = nullptr;

  FitProblem(const IoData& data, const ParameterMap& map, std::size_t delay, double scale,
             std::shared_ptr<const ceres::LossFunction> loss, std::vector<double>& p) {
    cost = new detail::OutputErrorCost(data, map, delay, scale, std::move(loss));
    problem.AddResidualBlock(cost, nullptr, p.data());
  }
};

Fit solve(const IoData& data, const ParameterMap& map, std::size_t delay, double scale,
          const std::shared_ptr<const ceres::LossFunction>& loss, std::vector<double> start,
          const IdentificationOptions& options) {
  Fit fit;
  fit.p = std::move(start);
  FitProblem fp(data, map, delay, scale, loss, fit.p);
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.gradient_tolerance = options.gradient_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  ceres::Solve(so, &fp.problem, &fit.summary);
  fit.cost = fit.summary.final_cost;
  return fit;
}

//! (y_sim - y) in rad for parameters p.
std::vector<double> residuals_of(const IoData& data, const ParameterMap& map, std::size_t delay,
                                 std::span<const double> p) {
  ThirdOrderPlant plant;
  Eigen::Vector3d x0;
  map.to_model(p, plant, x0);
  std::vector<double> r = simulate_output(plant, data.sample_time_s(), data.u, x0, delay);
  for (std::size_t k = 0; k < r.size(); ++k) r[k] -= data.y[k];
  return r;
}

//! 1.4826 MAD: the standard deviation of Gaussian residuals, unmoved by a few outliers.
double robust_spread(const std::vector<double>& r) {
  const double centre = detail::median(r);
  std::vector<double> deviation(r.size());
  std::transform(r.begin(), r.end(), deviation.begin(), [centre](double v) { return std::abs(v - centre); });
  return 1.4826 * detail::median(std::move(deviation));
}

std::shared_ptr<const ceres::LossFunction> make_loss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::huber: return std::make_shared<ceres::HuberLoss>(scale);
    case RobustLoss::cauchy: return std::make_shared<ceres::CauchyLoss>(scale);
    case RobustLoss::none: break;
  }
  return nullptr;
}

//! Spread of y about its mean (falls back to its size, then 1, for a flat record), rad.
double output_scale(const std::vector<double>& y) {
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
  double sum = 0.0, peak = 0.0;
  for (const double v : y) {
    sum += (v - mean) * (v - mean);
    peak = std::max(peak, std::abs(v));
  }
  const double spread = std::sqrt(sum / static_cast<double>(y.size()));
  if (spread > 0.0) return spread;
  return peak > 0.0 ? peak : 1.0;
}

//! (J^T J)^-1 by ceres::Covariance (dense SVD of J); empty when Ceres declines.
Eigen::MatrixXd ceres_covariance(ceres::Problem& problem, std::vector<double>& p) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = 0;
  co.min_reciprocal_condition_number = covariance_reciprocal_condition;
  co.apply_loss_function = true;
  ceres::Covariance covariance(co);
  const std::vector<std::pair<const double*, const double*>> blocks = {{p.data(), p.data()}};
  if (!covariance.Compute(blocks, &problem)) return {};
  const auto m = static_cast<Eigen::Index>(p.size());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values(m, m);
  covariance.GetCovarianceBlock(p.data(), p.data(), values.data());
  return values;
}

}  // namespace

IdentificationResult identify_third_order(const IoData& data, const IdentificationOptions& options) {
  const auto started = Clock::now();
  std::string error;
  if (!options.is_valid(&error)) throw InputError("identification options: " + error);
  validate(data);

  IdentificationResult result;
  result.options = options;
  result.samples = data.size();
  result.sample_time_s = data.sample_time_s();
  const ModelStructure structure{.a0 = options.a0, .estimate_initial_state = options.estimate_initial_state};
  const double h = data.sample_time_s();
  const double duration = h * static_cast<double>(data.size() - 1);
  const double scale = output_scale(data.y);

  // Where to start.
  ThirdOrderPlant start_plant;
  Eigen::Vector3d start_state = Eigen::Vector3d::Zero();
  const std::size_t first_delay = options.estimate_delay ? 0 : options.delay_samples;
  if (options.initial_plant) {
    start_plant = *options.initial_plant;
    if (structure.a0 == A0Mode::zero) start_plant.a0 = 0.0;
    if (structure.estimate_initial_state) start_state(0) = data.y.front();
    result.start = "given plant";
  } else {
    const InitialEstimate estimate = estimate_initial_plant(data, structure, first_delay);
    start_plant = estimate.plant;
    start_state = estimate.initial_state;
    std::ostringstream method;
    method << "state-variable filter estimate (lambda = " << estimate.filter_bandwidth_rad_s << " rad/s, "
           << estimate.candidates << " candidates)";
    result.start = method.str();
  }
  result.initial_plant = start_plant;

  // a0 may be 0 or negative: a linear parameter, one unit of which is a pole at about 1/T.
  const double a0_scale = std::max(std::abs(start_plant.a0), start_plant.a1 / duration);
  const ParameterMap map(structure, h, a0_scale, start_plant.b0);
  std::vector<double> p = map.to_parameters(start_plant, start_state);

  // Least squares, for each candidate delay when it is estimated, each started from the best fit.
  Fit best;
  std::size_t best_delay = first_delay;
  const std::size_t last_delay = options.estimate_delay ? options.max_delay_samples : first_delay;
  std::size_t worse_in_a_row = 0;
  for (std::size_t delay = first_delay; delay <= last_delay; ++delay) {
    Fit fit = solve(data, map, delay, scale, nullptr, best.p.empty() ? p : best.p, options);
    ++result.fits;
    result.iterations += fit.summary.num_successful_steps + fit.summary.num_unsuccessful_steps;
    if (best.p.empty() || fit.cost < best.cost) {
      best = std::move(fit);
      best_delay = delay;
      worse_in_a_row = 0;
    } else if (++worse_in_a_row == 2) {
      break;  // past the true delay the fit only gets worse: stop looking
    }
  }
  result.delay_samples = best_delay;

  // The robust stage, on the residuals of the least-squares fit.
  std::shared_ptr<const ceres::LossFunction> loss;
  if (options.loss != RobustLoss::none) {
    const double tuning = options.loss == RobustLoss::huber ? 1.345 : 2.385;
    double spread = options.loss_scale_rad.value_or(0.0);
    if (!options.loss_scale_rad) spread = tuning * robust_spread(residuals_of(data, map, best_delay, best.p));
    if (!(spread > 0.0)) spread = 1e-12 * scale;  // an exact fit: any positive scale will do
    result.loss_scale_rad = spread;
    loss = make_loss(options.loss, spread / scale);
    Fit fit = solve(data, map, best_delay, scale, loss, best.p, options);
    ++result.fits;
    result.iterations += fit.summary.num_successful_steps + fit.summary.num_unsuccessful_steps;
    best = std::move(fit);
  }
  result.termination = termination_of(best.summary.termination_type);
  result.message = best.summary.message;

  // The fit, the output, and its uncertainty.
  map.to_model(best.p, result.plant, result.initial_state);
  FitProblem final_problem(data, map, best_delay, scale, loss, best.p);
  // The output, and (J^T J)^-1 at the fit. J^T J's eigen-decomposition decides the rank (the test
  // Ceres makes: its reciprocal condition number) and gives the (pseudo-)inverse; ceres::Covariance
  // computes the same matrix on request, from its own evaluation of J.
  detail::CovarianceInput covariance_input{.map = map, .p = best.p, .scale = scale};
  {
    const std::size_t m = map.size();
    std::vector<double> r(data.size()), jacobian(data.size() * m);
    const double* parameters = best.p.data();
    double* jacobians[] = {jacobian.data()};
    const bool evaluated = final_problem.cost->Evaluate(&parameters, r.data(), jacobians);
    result.fitted_output = final_problem.cost->simulated();
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> j(
        jacobian.data(), static_cast<Eigen::Index>(data.size()), static_cast<Eigen::Index>(m));
    if (evaluated && j.allFinite()) {
      covariance_input.unscaled = detail::invert_information(j.transpose() * j, covariance_reciprocal_condition);
      // ceres::Covariance only for a full-rank J (it would log its refusal of any other to stderr).
      if (options.covariance == CovarianceMethod::ceres && covariance_input.unscaled.null_space.cols() == 0)
        covariance_input.unscaled.covariance = ceres_covariance(final_problem.problem, best.p);
    }
  }
  detail::complete_result(data, covariance_input, result);
  result.time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace fsmc
