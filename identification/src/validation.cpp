#include "fsmc/identification/validation.hpp"

#include <Eigen/Dense>
#include <numeric>

#include "fsmc/core/fit_percent.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/identification/record_simulator.hpp"

namespace fsmc::identification {

ValidationResult validate_fit(const IdentificationResult& fit, const SampledRecord& record, const std::string& name) {
  validate(record, name);
  ValidationResult out{.name = name, .samples = record.size()};
  const OutputKind output = fit.options.output;
  const std::size_t n = record.size();
  RecordSimulator simulator(record.t, fit.model.delay_s, fit.model.order, output);
  if (!simulator.set_model(fit.model, true))
    throw InputError(name + ": the fitted model's transition overflows over this record");
  // The initial state's columns that this record can see (not the angle of a speed record of an
  // integrating model).
  std::vector<std::size_t> columns;
  if (output == OutputKind::angle || fit.model.a0 != 0.0) columns.push_back(col_y0);
  columns.push_back(col_dy0);
  if (fit.model.order == ModelOrder::third) columns.push_back(col_ddy0);
  const std::size_t m = columns.size();
  std::vector<double> y(n), jacobian(n * m);
  simulator.simulate(record.u, Eigen::Vector3d::Zero(), y, jacobian, columns);

  // y_k = y_rest,k + J_k x0: least squares for x0, on columns scaled to unit norm.
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> j(
      jacobian.data(), static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(m));
  Eigen::VectorXd target(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) target(static_cast<Eigen::Index>(k)) = record.y[k] - y[k];
  const Eigen::VectorXd norms = j.colwise().norm().transpose().cwiseMax(1e-300);
  const Eigen::MatrixXd scaled = j * norms.cwiseInverse().asDiagonal();
  const Eigen::VectorXd x = scaled.completeOrthogonalDecomposition().solve(target).cwiseQuotient(norms);
  for (std::size_t i = 0; i < m; ++i)
    out.initial_state(static_cast<Eigen::Index>(columns[i] - col_y0)) = x(static_cast<Eigen::Index>(i));

  out.fitted_output.resize(n);
  std::vector<double> residuals(n);
  double ssr = 0.0, sst = 0.0;
  const double mean = std::accumulate(record.y.begin(), record.y.end(), 0.0) / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    double value = y[k];
    for (std::size_t i = 0; i < m; ++i) value += jacobian[k * m + i] * x(static_cast<Eigen::Index>(i));
    out.fitted_output[k] = value;
    residuals[k] = value - record.y[k];
    ssr += residuals[k] * residuals[k];
    sst += (record.y[k] - mean) * (record.y[k] - mean);
  }
  out.fit_percent = fit_percent_of_sums(ssr, sst);
  out.residual_tests = test_residuals(residuals, record.u, fit.options.residual_lags);
  return out;
}

}  // namespace fsmc::identification
