#include "fsmc/identification/experiment_design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"
#include "fsmc/identification/output_sensitivity.hpp"
#include "identification_report.hpp"

namespace fsmc::identification {

namespace {

std::size_t sample_count(const ExperimentPlan& plan) {
  return static_cast<std::size_t>(std::lround(plan.duration_s / plan.sample_time_s)) + 1;
}

std::size_t rest_samples(const ExperimentPlan& plan) {
  return static_cast<std::size_t>(std::lround(plan.rest_s / plan.sample_time_s));
}

double peak(const std::vector<double>& y) {
  double p = 0.0;
  for (const double v : y) p = std::max(p, std::abs(v));
  return p;
}

}  // namespace

void validate(const ExperimentPlan& plan, const std::string& field) {
  validate(plan.input, field + ".input");
  const double h = plan.sample_time_s;
  if (!std::isfinite(h) || h <= 0.0) fsmc::reject(field + ".sample_time_s", "finite and > 0", h);
  if (!std::isfinite(plan.duration_s) || plan.duration_s < 49.5 * h)
    fsmc::reject(field + ".duration_s", "finite and at least 49 samples long (49 h)", plan.duration_s);
  if (!std::isfinite(plan.rest_s) || plan.rest_s < 0.0 || plan.rest_s >= plan.duration_s)
    fsmc::reject(field + ".rest_s", "finite, >= 0 and shorter than the record", plan.rest_s);
  if (plan.input.kind == InputKind::step && rest_samples(plan) < 1)
    fsmc::reject(field + ".rest_s", "at least one sample (h/2) for a step, so that the record shows it begin", plan.rest_s);
  if (plan.noise_std_rad) {
    if (!std::isfinite(*plan.noise_std_rad) || *plan.noise_std_rad < 0.0)
      fsmc::reject(field + ".noise_std_rad", "finite and >= 0", *plan.noise_std_rad);
  } else if (!std::isfinite(plan.noise_fraction_of_peak) || plan.noise_fraction_of_peak < 0.0) {
    fsmc::reject(field + ".noise_fraction_of_peak", "finite and >= 0", plan.noise_fraction_of_peak);
  }
  if (!std::isfinite(plan.warn_relative_standard_error) || plan.warn_relative_standard_error <= 0.0)
    fsmc::reject(field + ".warn_relative_standard_error", "finite and > 0", plan.warn_relative_standard_error);
}

std::vector<double> planned_input(const ExperimentPlan& plan) {
  validate(plan);
  const std::size_t n = sample_count(plan);
  const std::size_t rest = rest_samples(plan);
  std::vector<double> u(rest, 0.0);
  const std::vector<double> signal = make_input(plan.input, n - rest, plan.sample_time_s);
  u.insert(u.end(), signal.begin(), signal.end());
  return u;
}

double planned_noise_std(const ThirdOrderPlant& plant, const ExperimentPlan& plan) {
  if (plan.noise_std_rad) return *plan.noise_std_rad;
  const std::vector<double> y = simulate_output(plant, plan.sample_time_s, planned_input(plan));
  return plan.noise_fraction_of_peak * peak(y);
}

SampledRecord simulate_experiment(const ThirdOrderPlant& plant, const ExperimentPlan& plan, std::uint64_t noise_seed) {
  std::vector<double> u = planned_input(plan);
  std::vector<double> y = simulate_output(plant, plan.sample_time_s, u);
  const double sigma = plan.noise_std_rad.value_or(plan.noise_fraction_of_peak * peak(y));
  add_noise(y, sigma, noise_seed);
  return make_sampled_record(plan.sample_time_s, std::move(u), std::move(y));
}

ExperimentDesign design_experiment(const ThirdOrderPlant& nominal, const ExperimentPlan& plan) {
  validate(plan);
  validate(nominal, "nominal");
  if (!(nominal.a1 > 0.0) || !(nominal.a2 > 0.0))
    throw InputError("nominal: a1 and a2 must be > 0 (the servo family), got " + nominal.to_string());
  ExperimentDesign d;
  d.plan = plan;
  d.nominal = nominal;
  if (plan.a0 == A0Mode::zero) d.nominal.a0 = 0.0;
  const std::vector<double> u = planned_input(plan);
  const std::size_t n = u.size();
  d.samples = n;
  const double h = plan.sample_time_s;

  const ModelStructure structure{.a0 = plan.a0, .estimate_initial_state = plan.estimate_initial_state};
  const double duration = h * static_cast<double>(n - 1);
  const ParameterMap map(structure, h, std::max(std::abs(d.nominal.a0), d.nominal.a1 / duration), d.nominal.b0);
  const std::vector<double> p = map.to_parameters(d.nominal, Eigen::Vector3d::Zero());
  const std::size_t m = map.size();
  std::vector<double> factors(m);
  map.chain_factors(p, factors);
  // J = dy/dp of the nominal output: the SI sensitivities times the map's chain rule.
  std::vector<double> y(n);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j(static_cast<Eigen::Index>(n),
                                                                          static_cast<Eigen::Index>(m));
  simulate_output(SensitivityDiscretisation::discretise(d.nominal, h), u, Eigen::Vector3d::Zero(), 0, y,
                  std::span<double>(j.data(), n * m), map.columns());
  j = j * Eigen::Map<const Eigen::VectorXd>(factors.data(), static_cast<Eigen::Index>(m)).asDiagonal();
  d.output_peak_rad = peak(y);
  d.noise_std_rad = plan.noise_std_rad.value_or(plan.noise_fraction_of_peak * d.output_peak_rad);
  if (!(d.noise_std_rad > 0.0))
    throw InputError("plan: the noise level must be > 0 (noise-free data would determine every coefficient exactly)");
  d.fisher_information = j.transpose() * j / (d.noise_std_rad * d.noise_std_rad);

  const char* names[4] = {"a0", "a1", "a2", "b0"};
  const double values[4] = {d.nominal.a0, d.nominal.a1, d.nominal.a2, d.nominal.b0};
  for (std::size_t i = 0; i < 4; ++i)
    d.coefficients[i] = CoefficientEstimate{
        .name = names[i], .value = values[i], .standard_error = 0.0, .estimated = i != 0 || plan.a0 == A0Mode::free};

  // The bound is the inverse of the information; a singular one has directions of the parameters
  // that this input cannot see at all, and whatever meets them gets an infinite bound.
  const detail::InverseInformation inverse = detail::invert_information(d.fisher_information);
  detail::CoefficientCovariance coefficient_cov;
  coefficient_cov.null_space = Eigen::Matrix4d::Identity();
  if (inverse.covariance.size() > 0) {
    const detail::QuantityCovariance q = detail::to_quantities(map, p, inverse);
    d.parameter_names = q.names;
    d.correlation = detail::correlation_of(q.covariance);
    coefficient_cov = detail::coefficient_covariance(q);
  }
  for (CoefficientEstimate& c : d.coefficients) {
    if (!c.estimated) continue;
    Eigen::Vector4d unit = Eigen::Vector4d::Zero();
    unit(&c - d.coefficients.data()) = 1.0;
    c.standard_error = coefficient_cov.standard_error(unit);
  }
  d.combinations = detail::combinations(plan.a0, d.nominal, coefficient_cov);
  d.warnings = detail::uncertainty_warnings(d.coefficients, d.combinations, servo_model_of(d.nominal),
                                            detail::facts_of(u, h, d.noise_std_rad), plan.warn_relative_standard_error,
                                            true);
  return d;
}

std::string ExperimentDesign::brief_report() const {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "planned experiment: %s input (%.4g V), %.4g s at %.6g Hz (%zu samples), %.4g s of rest first\n",
                std::string(to_string(plan.input.kind)).c_str(), plan.input.amplitude, plan.duration_s,
                1.0 / plan.sample_time_s, samples, plan.rest_s);
  out << line;
  if (plan.input.kind == InputKind::prbs) {
    std::snprintf(line, sizeof line, "  PRBS clock %.4g ms, seed %llu\n", 1e3 * plan.input.clock_period_s,
                  static_cast<unsigned long long>(plan.input.seed));
    out << line;
  } else if (plan.input.kind == InputKind::chirp) {
    std::snprintf(line, sizeof line, "  chirp %.4g Hz to %.4g Hz\n", plan.input.chirp_start_hz, plan.input.chirp_end_hz);
    out << line;
  }
  std::snprintf(line, sizeof line, "  output noise %.4g rad (peak |y| %.4g rad); nominal %s\n", noise_std_rad,
                output_peak_rad, nominal.to_string().c_str());
  out << line << "  expected standard errors (Cramer-Rao bound):\n";
  for (const CoefficientEstimate& c : coefficients) {
    if (!c.estimated) {
      std::snprintf(line, sizeof line, "  %-4s = %-14.9g (fixed)\n", c.name.c_str(), c.value);
    } else {
      std::snprintf(line, sizeof line, "  %-4s = %-14.9g +- %-11.4g (%.3g %%)\n", c.name.c_str(), c.value,
                    c.standard_error, 100.0 * c.relative_standard_error());
    }
    out << line;
  }
  for (const DerivedQuantity& c : combinations) {
    std::snprintf(line, sizeof line, "  %s %s = %.9g +- %.4g %s (%.3g %%)\n", c.name.c_str(), c.formula.c_str(), c.value,
                  c.standard_error, c.unit.c_str(), 100.0 * c.standard_error / std::abs(c.value));
    out << line;
  }
  for (const std::string& w : warnings) out << "warning: " << w << "\n";
  return out.str();
}

}  // namespace fsmc::identification
