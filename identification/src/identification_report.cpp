#include "identification_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <limits>

#include "fsmc/core/fit_percent.hpp"

namespace fsmc::identification::detail {

namespace {

std::string pole_list(const ServoModel& model) {
  std::string s;
  for (const auto& p : model.poles()) s += (s.empty() ? "" : ", ") + pole_text(p);
  return s;
}

double fastest_pole(const ServoModel& model) {
  double fastest = 0.0;
  for (const auto& p : model.poles()) fastest = std::max(fastest, std::abs(p));
  return fastest;
}

}  // namespace

std::string join_words(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return s;
}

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

InverseInformation invert_jacobian(const Eigen::MatrixXd& jacobian, double reciprocal_condition) {
  InverseInformation out;
  if (jacobian.size() == 0 || !jacobian.allFinite()) return out;
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();  // descending
  if (!(s(0) > 0.0)) return out;
  // J^T J's eigenvalues are s^2: the same test on its reciprocal condition number.
  Eigen::Index kept = 0;
  while (kept < s.size() && s(kept) * s(kept) > reciprocal_condition * s(0) * s(0)) ++kept;
  const Eigen::MatrixXd& v = svd.matrixV();
  out.covariance = v.leftCols(kept) * s.head(kept).cwiseAbs2().cwiseInverse().asDiagonal() * v.leftCols(kept).transpose();
  out.null_space = v.rightCols(s.size() - kept);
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

std::vector<DerivedQuantity> combinations(const ModelStructure& structure, const ServoModel& model,
                                          const CoefficientCovariance& covariance) {
  const Eigen::Vector4d theta(model.a0, model.a1, model.a2, model.b0);
  auto quantity = [&](const char* name, const char* formula, const char* unit, double value,
                      const Eigen::Vector4d& gradient) {
    return DerivedQuantity{.name = name, .formula = formula, .unit = unit, .value = value,
                           .standard_error = covariance.standard_error(gradient)};
  };
  // The ratio x/y of two coefficients, by the delta method: grad = (1/y, -x/y^2) on (x, y).
  auto ratio = [&](const char* name, const char* formula, const char* unit, int x, int y) {
    Eigen::Vector4d grad = Eigen::Vector4d::Zero();
    grad(x) = 1.0 / theta(y);
    grad(y) = -theta(x) / (theta(y) * theta(y));
    return quantity(name, formula, unit, theta(x) / theta(y), grad);
  };
  if (structure.estimates_a0()) {
    if (model.a0 == 0.0) return {};
    return {ratio("dc_gain", "b0/a0", "rad/V", 3, 0), ratio("time_constant", "a1/a0", "s", 1, 0)};
  }
  if (structure.order == ModelOrder::first) {
    Eigen::Vector4d grad = Eigen::Vector4d::Zero();
    grad(1) = -1.0 / (model.a1 * model.a1);
    return {ratio("velocity_gain", "b0/a1", "rad/s per V", 3, 1),
            quantity("time_constant", "1/a1", "s", 1.0 / model.a1, grad)};
  }
  return {ratio("velocity_gain", "b0/a1", "rad/s per V", 3, 1), ratio("lag", "a2/a1", "s", 2, 1)};
}

std::vector<DerivedQuantity> combinations(A0Mode a0, const ThirdOrderPlant& plant,
                                          const CoefficientCovariance& covariance) {
  return combinations(ModelStructure{.a0 = a0}, servo_model_of(plant), covariance);
}

double transient_timescale(const ServoModel& m) {
  double lag = 0.0;
  switch (m.order) {
    case ModelOrder::first: lag = 1.0 / m.a1; break;
    case ModelOrder::second: lag = m.a1 / m.a0; break;
    case ModelOrder::third: lag = m.a2 / m.a1; break;
  }
  if (std::isfinite(lag) && lag > 0.0) return lag;
  const double fastest = fastest_pole(m);
  return fastest > 0.0 ? 1.0 / fastest : std::numeric_limits<double>::infinity();
}

std::string identifiability_sentence(const std::array<CoefficientEstimate, 4>& coefficients,
                                     const std::vector<DerivedQuantity>& combos, double threshold, bool planned) {
  std::vector<std::string> names, apart, not_apart;
  for (const CoefficientEstimate& c : coefficients) {
    if (!c.estimated) continue;
    names.push_back(c.name);
    (c.relative_standard_error() <= threshold ? apart : not_apart).push_back(c.name + " (" + percent(c.relative_standard_error()) + ")");
  }
  // Given the structure: the errors behind the sentence are those of this model on this record's
  // noise, and say nothing of what the structure leaves out (--validate tests that).
  const std::string subject =
      planned ? "Given the structure, this experiment would determine " : "Given the structure, the record determines ";
  if (not_apart.empty()) return subject + join_words(names) + " each apart: " + join_words(apart) + ".";
  std::vector<std::string> determined;
  for (const DerivedQuantity& d : combos)
    if (d.value != 0.0 && d.standard_error / std::abs(d.value) <= threshold)
      determined.push_back(d.name + " " + d.formula + " (" + percent(d.standard_error / std::abs(d.value)) + ")");
  std::string s = (planned ? "Given the structure, this experiment would not determine "
                           : "Given the structure, the record does not determine ") +
                  join_words(names) + " apart (" + join_words(not_apart) + " above " + percent(threshold) + ")";
  if (determined.empty()) return s + ", nor any of their combinations.";
  return s + "; it determines only the combination" + (determined.size() > 1 ? "s " : " ") + join_words(determined) +
         (apart.empty() ? "" : ", and " + join_words(apart)) + ".";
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
                                              const std::vector<DerivedQuantity>& combos, const ServoModel& model,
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
  const auto& join = join_words;
  std::ostringstream w;
  if (!poor.empty())
    w << (planned ? "This experiment would not determine " : "The data do not determine ") << join(poor)
      << (poor.size() > 1 ? ": their relative standard errors are " : ": its relative standard error is ")
      << join(errors) << ", above " << percent(threshold) << ".";
  if (!undetermined.empty())
    w << (poor.empty() ? "" : " ") << (planned ? "This experiment would not determine " : "The data do not determine ")
      << join(undetermined) << " at all: the fit can move along a direction that leaves the output unchanged"
      << (planned ? "." : " (here the poles are at " + pole_list(model) + " rad/s).");
  std::vector<std::string> determined;
  for (const DerivedQuantity& d : combos)
    if (d.value != 0.0 && d.standard_error / std::abs(d.value) <= threshold)
      determined.push_back(d.name + " " + d.formula + " (" + percent(d.standard_error / std::abs(d.value)) + ")");
  if (!determined.empty()) w << (planned ? " It would determine " : " They do determine ") << join(determined) << ".";

  // The timescale of the transient: the lag a2/a1 (the sum of the fast time constants), which the
  // data determine even when the poles run away; the fastest pole when there is no lag to speak of.
  // A lag that ran away below a sample (a2 -> 0 gave "a chirp up to 2.2e+38 Hz") is held to one
  // sample: no experiment at this sample rate shows anything faster.
  const double h = facts.sample_time_s;
  const double timescale = transient_timescale(model);
  const double lag = std::isfinite(timescale) ? std::max(timescale, h) : h;
  if (facts.input_changes <= 3) {
    // A step, or a few: the ramp y ~ (b0/a1)(t - a2/a1) and a transient of a few time constants.
    const double clock = std::max(h, std::round(1.25 * lag / h) * h);
    w << " The input changes only " << facts.input_changes << (facts.input_changes == 1 ? " time" : " times")
      << ": a step of this plant mostly shows a ramp, whose slope gives the velocity gain and whose lag the"
      << " transient's timescale, while the transient that separates the coefficients lasts only "
      << printf_string("%.3g", 1e3 * 4.0 * lag) << " ms. To separate them, use a PRBS"
      << " input switching about every " << printf_string("%.3g", 1e3 * clock) << " ms or a chirp up to about "
      << printf_string("%.3g", std::min(0.4 / lag, 0.4 / h)) << " Hz";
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

void complete_result(const SampledRecord& data, const CovarianceInput& input, IdentificationResult& r) {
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
  r.fit_percent = fit_percent_of_sums(ssr, sst);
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

  const ModelStructure& structure = input.map.structure();
  const char* names[4] = {"a0", "a1", "a2", "b0"};
  const double values[4] = {r.model.a0, r.model.a1, r.model.a2, r.model.b0};
  const bool estimated[4] = {structure.estimates_a0(), true, structure.order == ModelOrder::third, true};
  for (std::size_t i = 0; i < 4; ++i)
    r.coefficients[i] = CoefficientEstimate{
        .name = names[i], .value = values[i], .standard_error = 0.0, .estimated = estimated[i]};

  CoefficientCovariance coefficient_cov;
  const bool covariance_available = input.unscaled.covariance.size() > 0;
  if (covariance_available) {
    InverseInformation scaled = input.unscaled;
    if (input.sandwich.size() > 0) {
      scaled.covariance = input.sandwich;
    } else {
      const double sigma = r.noise_std_rad / input.scale;  // in the solver's normalised units
      scaled.covariance *= sigma * sigma;
    }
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
      const std::size_t c = q.columns[i];
      if (c <= col_b0) r.coefficients[c].standard_error = se;
      else if (c == col_offset) r.input_offset_standard_error = se;
      else if (c == col_dead_zone) r.dead_zone_standard_error = se;
      else r.initial_state_standard_errors(static_cast<Eigen::Index>(c - col_y0)) = se;
    }
  } else {
    for (CoefficientEstimate& c : r.coefficients)
      if (c.estimated) c.standard_error = std::numeric_limits<double>::infinity();
    coefficient_cov.null_space = Eigen::Matrix4d::Identity();
  }
  r.combinations = combinations(structure, r.model, coefficient_cov);
  r.identifiability = identifiability_sentence(r.coefficients, r.combinations, r.options.warn_relative_standard_error,
                                               false);
  r.warnings = uncertainty_warnings(r.coefficients, r.combinations, r.model,
                                    facts_of(data.u, data.sample_time_s(), r.noise_std_rad),
                                    r.options.warn_relative_standard_error, false);
  if (!covariance_available)
    r.warnings.insert(r.warnings.begin(),
                      "The standard errors could not be computed: the model's output or its Jacobian is not finite "
                      "at the fit.");
}

}  // namespace fsmc::identification::detail
