#include "fsmc/identification/identify.hpp"

#include <ceres/ceres.h>

#include <boost/math/distributions/fisher_f.hpp>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>

#include "coloured_noise.hpp"
#include "fit_engine.hpp"
#include "timestamp_tick.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"
#include "fsmc/identification/initial_estimate.hpp"
#include "identification_report.hpp"

namespace fsmc::identification {

namespace {

using Clock = std::chrono::steady_clock;
using detail::Fit;
using detail::Fitter;
using detail::FitProblem;

//! Below this reciprocal condition number of J^T J the covariance is not computed: its inverse
//! would be rounding noise (Ceres' own default threshold). Checked before ceres::Covariance is
//! asked too, which would otherwise log its refusal to stderr.
constexpr double covariance_reciprocal_condition = 1e-14;

//! Where a fit starts, and what to call it.
struct Start {
  ServoModel model;
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
  std::string name;
};

//! A third-order plant as a start of the structure's order: itself, or its slow part
//! (s^3 + a2 s^2 + a1 s + a0 ~ a2 (s^2 + (a1/a2) s + a0/a2) when the third pole is fast).
ServoModel start_model_of(const ThirdOrderPlant& plant, const ModelStructure& structure) {
  ServoModel m = servo_model_of(plant);
  if (structure.order != ModelOrder::third)
    m = {.order = structure.order, .a0 = plant.a0 / plant.a2, .a1 = plant.a1 / plant.a2, .b0 = plant.b0 / plant.a2};
  if (!structure.estimates_a0()) m.a0 = 0.0;
  return m;
}

Start primary_start(const SampledRecord& data, const IdentificationOptions& options, const ModelStructure& structure,
                    std::size_t whole_delay) {
  if (options.initial_model || options.initial_plant) {
    Start s{.model = options.initial_model ? *options.initial_model : start_model_of(*options.initial_plant, structure),
            .name = options.initial_model ? "given model" : "given plant"};
    s.model.delay_s = s.model.input_offset_v = s.model.dead_zone_v = 0.0;
    if (!structure.estimates_a0()) s.model.a0 = 0.0;
    if (structure.estimate_initial_state && structure.output == OutputKind::angle) s.x0(0) = data.y.front();
    if (structure.estimate_initial_state && structure.output == OutputKind::speed) s.x0(1) = data.y.front();
    return s;
  }
  const InitialEstimate e = estimate_initial_plant(data, structure, whole_delay);
  std::ostringstream name;
  name << "state-variable filter estimate (lambda = " << e.filter_bandwidth_rad_s << " rad/s, " << e.candidates
       << " candidates)";
  return {.model = e.model, .x0 = e.initial_state, .name = name.str()};
}

//! The starts of the restart: the other estimates, and for the third order the integrator + first
//! order fit lifted by a fast pole (two choices of the pole).
std::vector<Start> other_starts(const SampledRecord& data, const IdentificationOptions& options,
                                const ModelStructure& structure, double delay_s) {
  const double h = data.sample_time_s();
  const auto whole = static_cast<std::size_t>(std::lround(delay_s / h));
  std::vector<Start> starts;
  for (const InitialEstimate& e : alternative_starts(data, structure, whole))
    starts.push_back({.model = e.model,
                      .x0 = e.initial_state,
                      .name = e.method == "ARX" ? std::string("ARX estimate")
                                                : printf_string("state-variable filter candidate (lambda = %.4g rad/s)",
                                                                        e.filter_bandwidth_rad_s)});
  if (structure.order == ModelOrder::third) {
    IdentificationOptions low = options;
    low.order = ModelOrder::first;
    low.restart = false;
    low.estimate_delay = false;
    low.delay_s = delay_s;
    low.initial_plant.reset();
    low.initial_model.reset();
    low.loss = RobustLoss::none;
    low.estimate_dead_zone = low.estimate_input_offset = false;
    const IdentificationResult first = identify(data, low);
    if (first.model.a1 > 0.0 && std::isfinite(first.model.b0)) {
      for (const double pole : {4.0 * first.model.a1, 0.5 / h}) {
        ServoModel lifted = servo_model_of(first.model.third_order_plant(pole));
        if (structure.estimates_a0()) lifted.a0 = 0.0;
        starts.push_back({.model = lifted,
                          .x0 = first.initial_state,
                          .name = printf_string("first-order fit lifted by a pole at %.4g rad/s", pole)});
      }
    }
  }
  return starts;
}

}  // namespace

std::string moving_start_warning(const SampledRecord& data, const IdentificationOptions& options,
                                 const IdentificationResult& from_rest) {
  if (options.estimate_initial_state || !from_rest.converged() || data.size() > 1'000'000) return {};
  IdentificationOptions estimated = options;
  estimated.estimate_initial_state = true;
  estimated.initial_model = from_rest.model;
  estimated.check_rest = false;
  const IdentificationResult started = identify(data, estimated);
  if (!started.converged()) return {};
  const double n = static_cast<double>(data.size()), k = static_cast<double>(started.estimated_parameters);
  const double ssr_rest = std::pow(from_rest.residual_rms_rad, 2) * n, ssr_started = std::pow(started.residual_rms_rad, 2) * n;
  if (!(ssr_started > 0.0) || n <= k + 1.0) return {};
  const double f = ((ssr_rest - ssr_started) / 3.0) / (ssr_started / (n - k));
  const double f_99 = boost::math::quantile(boost::math::fisher_f(3.0, n - k), 0.99);
  bool nonzero = false;
  for (Eigen::Index i = 0; i < 3; ++i)
    nonzero = nonzero || std::abs(started.initial_state(i)) > 3.0 * started.initial_state_standard_errors(i);
  if (!(f > f_99) || !nonzero) return {};
  return printf_string(
      "The record does not start at rest: fitted with its initial state estimated it starts at y = %.4g rad, y' = "
      "%.4g rad/s, y'' = %.4g rad/s^2 and fits %.2f %% instead of %.2f %% (F = %.3g, 99 %% limit %.3g), with b0 = "
      "%.6g instead of %.6g. The assumption of rest bends every coefficient: use --initial-state, or cut the record "
      "where the plant rests.",
      started.initial_state(0), started.initial_state(1), started.initial_state(2), started.fit_percent,
      from_rest.fit_percent, f, f_99, started.plant().b0, from_rest.plant().b0);
}

std::string input_nonlinearity_issue(const SampledRecord& data, bool offset, bool dead_zone) {
  std::vector<double> levels, magnitudes;
  for (const double u : data.u) {
    levels.push_back(u);
    if (u != 0.0) magnitudes.push_back(std::abs(u));
  }
  auto distinct = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    return static_cast<std::size_t>(std::unique(v.begin(), v.end()) - v.begin());
  };
  if (dead_zone && distinct(magnitudes) < 2)
    return "a dead zone cannot be told from the gain: the input takes one magnitude only (|u| = " +
           printf_string("%.6g", magnitudes.empty() ? 0.0 : magnitudes.front()) +
           " V); a record with several input levels determines it";
  if (offset && distinct(levels) < 2)
    return "an input offset cannot be told from the gain: the input takes one value only; a record with several "
           "input levels determines it";
  return {};
}

IdentificationResult identify_third_order(const SampledRecord& data, const IdentificationOptions& options) {
  IdentificationOptions third = options;
  third.order = ModelOrder::third;
  return identify(data, third);
}

namespace {

//! The least-squares fit from `start` at the options' delay (searched when asked), and when it
//! failed, from every other start at the delay found, the best kept; result.start and
//! result.restarts say which start won.
Fit least_squares(const SampledRecord& data, const IdentificationOptions& options, const ModelStructure& structure,
                  const ParameterMap& map, Fitter& fitter, const Start& start, IdentificationResult& result) {
  Fit best = fitter.solve_with_delay(map.parameters_of(start.model, start.x0));
  ServoModel started_from = start.model;
  auto failed = [&](const Fit& f) {
    return detail::termination_of(f.summary.termination_type) != TerminationType::converged ||
           fitter.fit_percent(f) < options.restart_below_fit_percent;
  };
  if (options.restart && failed(best)) {
    const std::vector<Start> starts = other_starts(data, options, structure, best.delay_s);
    for (const Start& s : starts) {
      if (!(s.model.b0 * start.model.b0 > 0.0) || !(s.model.a1 > 0.0) ||
          (s.model.degree() == 3 && !(s.model.a2 > 0.0)))
        continue;  // outside the map's domain
      ++result.restarts;
      Fit fit = fitter.solve(best.delay_s, map.parameters_of(s.model, s.x0));
      if (Fitter::better(fit, best)) {
        best = std::move(fit);
        started_from = s.model;
        result.start.method = s.name + " (restart " + std::to_string(result.restarts) + " after the first start, " +
                              start.name + ", failed)";
      }
      if (!failed(best)) break;
    }
  }
  result.start.plant = started_from.third_order_plant(default_lift_pole_rad_s(started_from));
  return best;
}

//! The robust stage, on the residuals of the least-squares fit (none: no loss, `best` kept).
std::shared_ptr<const ceres::LossFunction> robust_stage(const SampledRecord& data, const IdentificationOptions& options,
                                                        const ParameterMap& map, Fitter& fitter, double scale,
                                                        Fit& best, IdentificationResult& result) {
  if (options.loss == RobustLoss::none) return nullptr;
  const double tuning = options.loss == RobustLoss::huber ? 1.345 : 2.385;
  double spread = options.loss_scale_rad.value_or(0.0);
  if (!options.loss_scale_rad)
    spread = tuning * detail::robust_spread(detail::residuals_of(data, map, best.delay_s, best.p));
  if (!(spread > 0.0)) spread = 1e-12 * scale;  // an exact fit: any positive scale will do
  result.loss_scale_rad = spread;
  std::shared_ptr<const ceres::LossFunction> loss = detail::make_loss(options.loss, spread / scale);
  best = fitter.solve(best.delay_s, best.p, loss);
  return loss;
}

//! The output at the fit, and (J^T J)^-1 there. J's thin SVD decides the rank (the test Ceres
//! makes: J^T J's reciprocal condition number) and gives the (pseudo-)inverse; ceres::Covariance
//! computes the same matrix on request, from its own evaluation of J.
//! (Ceres' problem holds the parameters by address, hence `best` not const.)
detail::CovarianceInput covariance_at_fit(const SampledRecord& data, const IdentificationOptions& options,
                                          const ParameterMap& map, Fit& best, double scale,
                                          const std::shared_ptr<const ceres::LossFunction>& loss,
                                          IdentificationResult& result) {
  FitProblem final_problem(data, map, best.delay_s, scale, loss, best.p);
  result.distinct_intervals = final_problem.simulator.distinct_lengths();
  detail::CovarianceInput covariance_input{.map = map, .p = best.p, .scale = scale};
  const std::size_t n = data.size(), m = map.size();
  std::vector<double> r(n), jacobian(n * m);
  const double* parameters = best.p.data();
  double* jacobians[] = {jacobian.data()};
  const bool evaluated = final_problem.cost->Evaluate(&parameters, r.data(), jacobians);
  result.fitted_output = final_problem.cost->simulated();
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> j(
      jacobian.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(m));
  if (!evaluated || !j.allFinite()) return covariance_input;
  covariance_input.unscaled = detail::invert_jacobian(j, covariance_reciprocal_condition);
  // ceres::Covariance only for a full-rank J (it would log its refusal of any other to stderr).
  if (options.covariance == CovarianceMethod::ceres && covariance_input.unscaled.null_space.cols() == 0)
    covariance_input.unscaled.covariance =
        detail::ceres_covariance(final_problem.problem, best.p, covariance_reciprocal_condition);
  // The sandwich for coloured residuals (identify.hpp): P (J^T Sigma J) P, all normalised.
  if (options.standard_errors == StandardErrors::coloured && options.loss == RobustLoss::none &&
      covariance_input.unscaled.covariance.size() > 0) {
    const detail::ArNoise noise = detail::fit_ar_noise(r, m);
    const Eigen::MatrixXd& pinv = covariance_input.unscaled.covariance;
    covariance_input.sandwich = pinv * detail::coloured_information(jacobian, n, m, noise) * pinv;
    result.noise_model = {.ar_coefficients = noise.phi, .innovation_std_rad = std::sqrt(noise.innovation_variance) * scale};
  }
  return covariance_input;
}

//! The residual tests and the information criteria of a finished fit.
void residual_checks(const SampledRecord& data, const IdentificationOptions& options, std::size_t map_size,
                     IdentificationResult& result) {
  std::vector<double> residuals(data.size());
  double ssr = 0.0;
  for (std::size_t k = 0; k < data.size(); ++k) {
    residuals[k] = result.fitted_output[k] - data.y[k];
    ssr += residuals[k] * residuals[k];
  }
  result.residual_tests = test_residuals(residuals, data.u, options.residual_lags);
  result.feedback = test_feedback(residuals, data.u, options.residual_lags);
  result.estimated_parameters = map_size + (options.estimate_delay ? 1 : 0);
  const double dn = static_cast<double>(data.size());
  const double log_likelihood_term = dn * std::log(std::max(ssr / dn, std::numeric_limits<double>::min()));
  result.aic = log_likelihood_term + 2.0 * static_cast<double>(result.estimated_parameters);
  result.bic = log_likelihood_term + std::log(dn) * static_cast<double>(result.estimated_parameters);
}

//! Speed data fitted as an angle: a poor angle fit that the derivative model does far better
//! (empty when it does not).
std::string looks_like_speed_warning(const SampledRecord& data, const IdentificationOptions& options,
                                     const IdentificationResult& result) {
  if (options.output != OutputKind::angle || !(result.fit_percent < options.warn_fit_percent)) return {};
  IdentificationOptions as_speed = options;
  as_speed.output = OutputKind::speed;
  as_speed.restart = false;
  as_speed.initial_plant.reset();
  as_speed.initial_model.reset();
  try {
    const IdentificationResult speed = identify(data, as_speed);
    if (speed.converged() && speed.fit_percent > result.fit_percent + 20.0)
      return printf_string(
          "y looks like a speed, not an angle: fitted as the derivative of the angle model (--output speed) the "
          "fit is %.1f %% instead of %.1f %%. An angle model cannot follow a speed: it integrates what it sees.",
          speed.fit_percent, result.fit_percent);
  } catch (const InputError&) {
    // the speed interpretation is not fittable either: nothing to say
  }
  return {};
}

}  // namespace

IdentificationResult identify(const SampledRecord& data, const IdentificationOptions& options) {
  const auto started = Clock::now();
  validate(options);
  validate(data);
  if (const std::string issue = input_nonlinearity_issue(data, options.estimate_input_offset, options.estimate_dead_zone);
      !issue.empty())
    throw InputError(issue);

  IdentificationResult result;
  result.options = options;
  result.sample_time_s = data.sample_time_s();
  result.uniformly_sampled = data.uniformly_sampled();
  const ModelStructure structure = options.structure();
  const double h = data.sample_time_s();
  const double duration = h * static_cast<double>(data.size() - 1);
  const double scale = detail::output_scale(data.y);

  // Where to start.
  const double first_delay_s =
      options.estimate_delay ? 0.0 : options.delay_s.value_or(h * static_cast<double>(options.delay_samples));
  const Start start = primary_start(data, options, structure, static_cast<std::size_t>(std::lround(first_delay_s / h)));
  result.start.method = start.name;

  // a0 may be 0 or negative: a linear parameter, one unit of which is a pole at about 1/T. The
  // offset and the dead zone: one unit is the input's RMS.
  const double a0_scale = std::max(std::abs(start.model.a0), start.model.a1 / duration);
  double input_rms = 0.0;
  for (const double v : data.u) input_rms += v * v;
  input_rms = std::sqrt(input_rms / static_cast<double>(data.size()));
  const ParameterMap map(structure, h, a0_scale, start.model.b0, input_rms > 0.0 ? input_rms : 1.0);
  Fitter fitter(data, map, scale, options);

  Fit best = least_squares(data, options, structure, map, fitter, start, result);
  const std::shared_ptr<const ceres::LossFunction> loss = robust_stage(data, options, map, fitter, scale, best, result);
  result.termination = detail::termination_of(best.summary.termination_type);
  result.message = best.summary.message;
  result.fits = fitter.fits;
  result.iterations = fitter.iterations;

  // The fit, the output, and its uncertainty.
  result.model.delay_s = best.delay_s;
  map.to_servo_model(best.p, result.model, result.initial_state);
  detail::complete_result(data, covariance_at_fit(data, options, map, best, scale, loss, result), result);
  if (result.noise_model.innovation_std_rad == 0.0) result.noise_model.innovation_std_rad = result.noise_std_rad;

  // The checks of the fit: residual tests, information criteria, warnings.
  residual_checks(data, options, map.size(), result);
  std::vector<std::string> checks = detail::fit_warnings(data, result, fitter.delay_at_limit);
  result.warnings.insert(result.warnings.end(), checks.begin(), checks.end());
  if (std::string speed = looks_like_speed_warning(data, options, result); !speed.empty())
    result.warnings.push_back(std::move(speed));
  if (options.check_rest)
    if (std::string moving = moving_start_warning(data, options, result); !moving.empty())
      result.warnings.push_back(std::move(moving));
  if (std::string lag = detail::timestamp_lag_warning(data, result, fitter, best); !lag.empty())
    result.warnings.push_back(std::move(lag));
  result.time_s = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace fsmc::identification
