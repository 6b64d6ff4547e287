#include "identification_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <limits>

namespace fsmc::detail {

namespace {

std::string printf_string(const char* format, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, values...);
  return buffer;
}

std::string percent(double fraction) {
  if (!std::isfinite(fraction)) return "inf %";
  return printf_string(fraction < 0.01 ? "%.2g %%" : "%.3g %%", 100.0 * fraction);
}

std::string pole_text(std::complex<double> p) {
  // The polynomial solver leaves rounding-sized parts (1e-25 rad/s for a0 = 0): show them as 0.
  if (std::abs(p.real()) < 1e-9) p.real(0.0);
  if (std::abs(p.imag()) < 1e-9) p.imag(0.0);
  if (p.imag() == 0.0) return printf_string("%.6g", p.real());
  return printf_string("%.6g %c %.6gi", p.real(), p.imag() < 0.0 ? '-' : '+', std::abs(p.imag()));
}

std::string pole_list(const ThirdOrderPlant& plant) {
  std::string s;
  for (const auto& p : plant.poles()) s += (s.empty() ? "" : ", ") + pole_text(p);
  return s;
}

double fastest_pole(const ThirdOrderPlant& plant) {
  double fastest = 0.0;
  for (const auto& p : plant.poles()) fastest = std::max(fastest, std::abs(p));
  return fastest;
}

}  // namespace

InverseInformation invert_information(const Eigen::MatrixXd& information, double reciprocal_condition) {
  InverseInformation out;
  if (information.size() == 0 || !information.allFinite()) return out;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(information);
  if (eigen.info() != Eigen::Success) return out;
  const Eigen::VectorXd& lambda = eigen.eigenvalues();  // ascending
  const double largest = lambda(lambda.size() - 1);
  if (!(largest > 0.0)) return out;
  Eigen::Index null = 0;
  while (null < lambda.size() && !(lambda(null) > reciprocal_condition * largest)) ++null;
  const Eigen::Index kept = lambda.size() - null;
  const Eigen::MatrixXd v = eigen.eigenvectors().rightCols(kept);
  out.covariance = v * lambda.tail(kept).cwiseInverse().asDiagonal() * v.transpose();
  out.null_space = eigen.eigenvectors().leftCols(null);
  return out;
}

QuantityCovariance to_quantities(const ParameterMap& map, std::span<const double> p, const InverseInformation& inverse) {
  const std::size_t m = map.size();
  std::vector<double> factors(m);
  map.chain_factors(p, factors);
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  const auto columns = map.columns();
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return columns[i] < columns[j]; });
  const std::vector<std::string> names = map.names();

  QuantityCovariance q;
  const auto size = static_cast<Eigen::Index>(m);
  q.covariance.resize(size, size);
  q.null_space.resize(size, inverse.null_space.cols());
  for (std::size_t i = 0; i < m; ++i) {
    const auto r = static_cast<Eigen::Index>(i), oi = static_cast<Eigen::Index>(order[i]);
    q.names.push_back(names[order[i]]);
    q.columns.push_back(columns[order[i]]);
    for (std::size_t j = 0; j < m; ++j)
      q.covariance(r, static_cast<Eigen::Index>(j)) =
          factors[order[i]] * factors[order[j]] * inverse.covariance(oi, static_cast<Eigen::Index>(order[j]));
    q.null_space.row(r) = factors[order[i]] * inverse.null_space.row(oi);
  }
  // Back to unit directions, so that the orthogonality test below has one scale.
  for (Eigen::Index k = 0; k < q.null_space.cols(); ++k) q.null_space.col(k).normalize();
  return q;
}

CoefficientCovariance coefficient_covariance(const QuantityCovariance& q) {
  CoefficientCovariance c;
  c.null_space = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, q.null_space.cols());
  for (std::size_t i = 0; i < q.columns.size(); ++i) {
    if (q.columns[i] > col_b0) continue;
    const auto row = static_cast<Eigen::Index>(q.columns[i]);
    c.null_space.row(row) = q.null_space.row(static_cast<Eigen::Index>(i));
    for (std::size_t j = 0; j < q.columns.size(); ++j)
      if (q.columns[j] <= col_b0)
        c.covariance(row, static_cast<Eigen::Index>(q.columns[j])) =
            q.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }
  return c;
}

double CoefficientCovariance::standard_error(const Eigen::Vector4d& gradient) const {
  // Relative to the gradient's size, in units where the null directions are unit vectors.
  for (Eigen::Index k = 0; k < null_space.cols(); ++k) {
    const double along = std::abs(gradient.dot(null_space.col(k)));
    if (along > 1e-6 * gradient.norm() * null_space.col(k).norm())
      return std::numeric_limits<double>::infinity();
  }
  return std::sqrt(std::max(gradient.dot(covariance * gradient), 0.0));
}

Eigen::MatrixXd correlation_of(const Eigen::MatrixXd& covariance) {
  const Eigen::VectorXd sd = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  Eigen::MatrixXd r = covariance;
  for (Eigen::Index i = 0; i < r.rows(); ++i)
    for (Eigen::Index j = 0; j < r.cols(); ++j)
      r(i, j) = (sd(i) > 0.0 && sd(j) > 0.0) ? covariance(i, j) / (sd(i) * sd(j)) : (i == j ? 1.0 : 0.0);
  return r;
}

std::vector<DerivedQuantity> combinations(A0Mode a0, const ThirdOrderPlant& plant,
                                          const CoefficientCovariance& covariance) {
  // The ratio x/y of two coefficients, by the delta method: grad = (1/y, -x/y^2) on (x, y).
  auto ratio = [&](const char* name, const char* formula, const char* unit, int x, int y) {
    const Eigen::Vector4d theta(plant.a0, plant.a1, plant.a2, plant.b0);
    Eigen::Vector4d grad = Eigen::Vector4d::Zero();
    grad(x) = 1.0 / theta(y);
    grad(y) = -theta(x) / (theta(y) * theta(y));
    return DerivedQuantity{.name = name,
                           .formula = formula,
                           .unit = unit,
                           .value = theta(x) / theta(y),
                           .standard_error = covariance.standard_error(grad)};
  };
  if (a0 == A0Mode::zero)
    return {ratio("velocity_gain", "b0/a1", "rad/s per V", 3, 1), ratio("lag", "a2/a1", "s", 2, 1)};
  if (plant.a0 == 0.0) return {};
  return {ratio("dc_gain", "b0/a0", "rad/V", 3, 0), ratio("time_constant", "a1/a0", "s", 1, 0)};
}

ExperimentFacts facts_of(std::span<const double> u, double sample_time_s, double noise_std_rad) {
  ExperimentFacts f{.sample_time_s = sample_time_s,
                    .noise_std_rad = noise_std_rad,
                    .duration_s = sample_time_s * static_cast<double>(u.size())};
  double previous = 0.0;  // at rest before the record
  for (const double value : u) {
    if (value != previous) ++f.input_changes;
    previous = value;
  }
  return f;
}

std::vector<std::string> uncertainty_warnings(const std::array<CoefficientEstimate, 4>& coefficients,
                                              const std::vector<DerivedQuantity>& combos, const ThirdOrderPlant& plant,
                                              const ExperimentFacts& facts, double threshold, bool planned) {
  std::vector<std::string> poor, errors, undetermined;
  for (const CoefficientEstimate& c : coefficients) {
    if (!c.estimated || !(c.relative_standard_error() > threshold)) continue;
    if (std::isfinite(c.relative_standard_error())) {
      poor.push_back(c.name);
      errors.push_back(percent(c.relative_standard_error()));
    } else {
      undetermined.push_back(c.name);
    }
  }
  if (poor.empty() && undetermined.empty()) return {};
  auto join = [](const std::vector<std::string>& items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) s += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
    return s;
  };
  std::ostringstream w;
  if (!poor.empty())
    w << (planned ? "This experiment would not determine " : "The data do not determine ") << join(poor)
      << (poor.size() > 1 ? ": their relative standard errors are " : ": its relative standard error is ")
      << join(errors) << ", above " << percent(threshold) << ".";
  if (!undetermined.empty())
    w << (poor.empty() ? "" : " ") << (planned ? "This experiment would not determine " : "The data do not determine ")
      << join(undetermined) << " at all: the fit can move along a direction that leaves the output unchanged"
      << (planned ? "." : " (here the poles are at " + pole_list(plant) + " rad/s).");
  std::vector<std::string> determined;
  for (const DerivedQuantity& d : combos)
    if (d.value != 0.0 && d.standard_error / std::abs(d.value) <= threshold)
      determined.push_back(d.name + " " + d.formula + " (" + percent(d.standard_error / std::abs(d.value)) + ")");
  if (!determined.empty()) w << (planned ? " It would determine " : " They do determine ") << join(determined) << ".";

  // The timescale of the transient: the lag a2/a1 (the sum of the fast time constants), which the
  // data determine even when the poles run away; the fastest pole when there is no lag to speak of.
  const double lag = plant.a1 > 0.0 && plant.a2 > 0.0 ? plant.a2 / plant.a1 : 1.0 / fastest_pole(plant);
  if (facts.input_changes <= 3) {
    // A step, or a few: the ramp y ~ (b0/a1)(t - a2/a1) and a transient of a few time constants.
    const double h = facts.sample_time_s;
    const double clock = std::max(h, std::round(1.25 * lag / h) * h);
    w << " The input changes only " << facts.input_changes << (facts.input_changes == 1 ? " time" : " times")
      << ": a step of this plant mostly shows a ramp, whose slope gives b0/a1 and whose lag a2/a1, while the"
      << " transient that separates the coefficients lasts only a few milliseconds. To separate them, use a PRBS"
      << " input switching about every " << printf_string("%.3g", 1e3 * clock) << " ms or a chirp up to about "
      << printf_string("%.3g", 0.4 / lag) << " Hz";
  } else if (facts.sample_time_s > lag / 3.0) {
    w << " The transient (lag a2/a1 = " << printf_string("%.3g", 1e3 * lag) << " ms) spans only "
      << printf_string("%.2g", lag / facts.sample_time_s) << " samples: sample faster";
  } else {
    w << " The input excites the plant, but the noise (" << printf_string("%.3g", facts.noise_std_rad)
      << " rad) hides the detail: lower the noise or record longer (the errors shrink as noise / sqrt(duration))";
  }
  w << (planned ? "." : "; `fuzzysmc identify --design` predicts the errors of an experiment before you run it.");
  return {w.str()};
}

void complete_result(const IoData& data, const CovarianceInput& input, IdentificationResult& r) {
  const std::size_t n = data.size();
  const std::size_t m = input.map.size();
  double ssr = 0.0, sst = 0.0;
  const double mean = std::accumulate(data.y.begin(), data.y.end(), 0.0) / static_cast<double>(n);
  std::vector<double> residuals(n);
  for (std::size_t k = 0; k < n; ++k) {
    residuals[k] = r.fitted_output[k] - data.y[k];
    ssr += residuals[k] * residuals[k];
    sst += (data.y[k] - mean) * (data.y[k] - mean);
  }
  r.fit_percent = sst > 0.0 ? 100.0 * (1.0 - std::sqrt(ssr / sst)) : (ssr == 0.0 ? 100.0 : 0.0);
  r.residual_rms_rad = std::sqrt(ssr / static_cast<double>(n));
  if (r.options.loss == RobustLoss::none || n <= m) {
    r.noise_std_rad = n > m ? std::sqrt(ssr / static_cast<double>(n - m)) : 0.0;
  } else {
    // Outliers would inflate the plain estimate: the robust spread of the residuals (1.4826 MAD).
    std::vector<double> a(n);
    std::transform(residuals.begin(), residuals.end(), a.begin(), [](double v) { return std::abs(v); });
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(n / 2), a.end());
    r.noise_std_rad = 1.4826 * a[n / 2];
  }

  const char* names[4] = {"a0", "a1", "a2", "b0"};
  const double values[4] = {r.plant.a0, r.plant.a1, r.plant.a2, r.plant.b0};
  for (std::size_t i = 0; i < 4; ++i)
    r.coefficients[i] = CoefficientEstimate{
        .name = names[i], .value = values[i], .standard_error = 0.0, .estimated = i != 0 || r.options.a0 == A0Mode::free};

  CoefficientCovariance coefficient_cov;
  r.covariance_available = input.unscaled.covariance.size() > 0;
  if (r.covariance_available) {
    const double sigma = r.noise_std_rad / input.scale;  // in the solver's normalised units
    InverseInformation scaled = input.unscaled;
    scaled.covariance *= sigma * sigma;
    const QuantityCovariance q = to_quantities(input.map, input.p, scaled);
    r.parameter_names = q.names;
    r.correlation = correlation_of(q.covariance);
    coefficient_cov = coefficient_covariance(q);
    for (std::size_t i = 0; i < q.columns.size(); ++i) {
      const auto d = static_cast<Eigen::Index>(i);
      // A quantity along an undetermined direction has no finite standard error.
      const bool determined = q.null_space.cols() == 0 || q.null_space.row(d).norm() < 1e-6;
      const double se = determined ? std::sqrt(std::max(q.covariance(d, d), 0.0))
                                   : std::numeric_limits<double>::infinity();
      if (q.columns[i] <= col_b0) r.coefficients[q.columns[i]].standard_error = se;
      else r.initial_state_standard_errors(static_cast<Eigen::Index>(q.columns[i] - col_y0)) = se;
    }
  } else {
    for (CoefficientEstimate& c : r.coefficients)
      if (c.estimated) c.standard_error = std::numeric_limits<double>::infinity();
    coefficient_cov.null_space = Eigen::Matrix4d::Identity();
  }
  r.combinations = combinations(r.options.a0, r.plant, coefficient_cov);
  r.warnings = uncertainty_warnings(r.coefficients, r.combinations, r.plant,
                                    facts_of(data.u, data.sample_time_s(), r.noise_std_rad),
                                    r.options.warn_relative_standard_error, false);
  if (!r.covariance_available)
    r.warnings.insert(r.warnings.begin(),
                      "The standard errors could not be computed: the model's output or its Jacobian is not finite "
                      "at the fit.");
}

}  // namespace fsmc::detail

namespace fsmc {

std::string IdentificationResult::brief_report() const {
  using detail::percent;
  std::ostringstream out;
  out << "third-order plant y''' + a2 y'' + a1 y' + a0 y = b0 u from " << samples << " samples at "
      << detail::printf_string("%.6g", 1.0 / sample_time_s) << " Hz";
  if (options.estimate_delay || delay_samples > 0) out << ", input delay " << delay_samples << " samples";
  out << "\n";
  for (const CoefficientEstimate& c : coefficients) {
    if (!c.estimated) {
      out << detail::printf_string("  %-4s = %-14.9g (fixed)\n", c.name.c_str(), c.value);
      continue;
    }
    out << detail::printf_string("  %-4s = %-14.9g +- %-11.4g (%s)\n", c.name.c_str(), c.value, c.standard_error,
                                 percent(c.relative_standard_error()).c_str());
  }
  for (const DerivedQuantity& d : combinations)
    out << detail::printf_string("  %s %s = %.9g +- %.4g %s (%s)\n", d.name.c_str(), d.formula.c_str(), d.value,
                                 d.standard_error, d.unit.c_str(),
                                 percent(d.value != 0.0 ? d.standard_error / std::abs(d.value) : 0.0).c_str());
  if (options.estimate_initial_state)
    out << detail::printf_string("  x(0) = (%.6g, %.6g, %.6g) +- (%.3g, %.3g, %.3g) (rad, rad/s, rad/s^2)\n",
                                 initial_state(0), initial_state(1), initial_state(2), initial_state_standard_errors(0),
                                 initial_state_standard_errors(1), initial_state_standard_errors(2));
  out << "  poles (rad/s):";
  for (const auto& p : plant.poles()) out << " " << detail::pole_text(p) << ";";
  out << "\n"
      << detail::printf_string("  fit %.4f %%, residual rms %.4g rad, noise %.4g rad\n", fit_percent, residual_rms_rad,
                               noise_std_rad)
      << "  solver: " << to_string(termination) << " after " << iterations << " iterations in " << fits
      << (fits == 1 ? " fit" : " fits") << detail::printf_string(", %.3g ms", 1e3 * time_s) << ": " << message << "\n"
      << "  start: " << start << "\n";
  for (const std::string& w : warnings) out << "warning: " << w << "\n";
  return out.str();
}

}  // namespace fsmc
