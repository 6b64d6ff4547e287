#include "fsmc/identification/initial_estimate.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "fsmc/identification/output_sensitivity.hpp"
#include "robust_statistics.hpp"

namespace fsmc {

namespace {

//! 1/(s + lambda)^3 in companion form, discretised in samples: xi_k+1 = phi xi_k + g0 w_k +
//! g1 (w_k+1 - w_k) for w linear between samples (g1 = 0 makes it a zero-order hold).
struct SvfFilter {
  Eigen::Matrix3d phi;
  Eigen::Vector3d g0, g1;
  double lambda = 0.0;

  SvfFilter(double lambda_rad_s, double h) : lambda(lambda_rad_s) {
    const double l = lambda_rad_s;
    Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Zero();
    m(0, 1) = h;
    m(1, 2) = h;
    m(2, 0) = -l * l * l * h;
    m(2, 1) = -3.0 * l * l * h;
    m(2, 2) = -3.0 * l * h;
    m(2, 3) = h;    // w = q1 drives xi3' (time in samples: every rate times h)
    m(3, 4) = 1.0;  // q1' = q2 = the slope of w per sample
    const Eigen::Matrix<double, 5, 5> e = m.exp();
    phi = e.block<3, 3>(0, 0);
    g0 = e.block<3, 1>(0, 3);
    g1 = e.block<3, 1>(0, 4);
  }
};

//! Least squares through the normal equations, accumulated row by row: the regressions here have
//! at most 7 columns, and no n x 7 matrix is ever stored. Columns are scaled to unit norm first,
//! so the rank decision does not depend on the coefficients' units. False when singular.
template <int Max>
class StreamingLeastSquares {
public:
  explicit StreamingLeastSquares(int columns) : m_(columns) {
    ata_.setZero();
    atb_.setZero();
  }
  void add(const double* row, double target) {
    for (int i = 0; i < m_; ++i) {
      atb_(i) += row[i] * target;
      for (int j = 0; j <= i; ++j) ata_(i, j) += row[i] * row[j];
    }
  }
  bool solve(double* theta) const {
    Eigen::MatrixXd a = ata_.topLeftCorner(m_, m_).template selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd d = a.diagonal().cwiseSqrt();
    if (!(d.minCoeff() > 0.0) || !d.allFinite()) return false;
    a = d.cwiseInverse().asDiagonal() * a * d.cwiseInverse().asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(a);
    if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()(0) > 1e-13 * eigen.eigenvalues()(m_ - 1))) return false;
    const Eigen::VectorXd x = eigen.eigenvectors() *
                              (eigen.eigenvalues().cwiseInverse().asDiagonal() *
                               (eigen.eigenvectors().transpose() * atb_.head(m_).cwiseQuotient(d)));
    const Eigen::VectorXd solution = x.cwiseQuotient(d);
    for (int i = 0; i < m_; ++i) theta[i] = solution(i);
    return solution.allFinite();
  }

private:
  int m_;
  Eigen::Matrix<double, Max, Max> ata_;
  Eigen::Matrix<double, Max, 1> atb_;
};

//! Candidate plant from the SVF least squares at one lambda; false when the system is singular.
bool svf_least_squares(const IoData& data, const ModelStructure& structure, std::size_t delay, const SvfFilter& f,
                       ThirdOrderPlant& plant) {
  const std::size_t n = data.size();
  const bool a0_free = structure.a0 == A0Mode::free;
  const int ic = structure.estimate_initial_state ? 3 : 0;
  // Columns: a2, a1, [a0], b0, [c0, c1, c2]; the target is s^3 F y.
  const int columns = 3 + (a0_free ? 1 : 0) + ic;
  StreamingLeastSquares<7> ls(columns);
  Eigen::Vector3d xy = Eigen::Vector3d::Zero(), xu = Eigen::Vector3d::Zero();
  Eigen::Vector3d xi = Eigen::Vector3d(0.0, 0.0, 1.0);  // free response: e^{A_f t} e3
  const double l = f.lambda;
  double row[7];
  for (std::size_t k = 0; k < n; ++k) {
    // xi3' = w - 3 l xi3 - 3 l^2 xi2 - l^3 xi1 is s^3 F w, the third derivative of the filtered w.
    const double target = data.y[k] - 3.0 * l * xy(2) - 3.0 * l * l * xy(1) - l * l * l * xy(0);
    int c = 0;
    row[c++] = -xy(2);
    row[c++] = -xy(1);
    if (a0_free) row[c++] = -xy(0);
    row[c++] = xu(0);
    for (int j = 0; j < ic; ++j) row[c++] = xi(j);
    ls.add(row, target);
    if (k + 1 == n) break;
    const double uk = k >= delay ? data.u[k - delay] : 0.0;
    xy = f.phi * xy + f.g0 * data.y[k] + f.g1 * (data.y[k + 1] - data.y[k]);
    xu = f.phi * xu + f.g0 * uk;
    xi = f.phi * xi;
  }
  double theta[7];
  if (!ls.solve(theta)) return false;
  int c = 0;
  plant.a2 = theta[c++];
  plant.a1 = theta[c++];
  plant.a0 = a0_free ? theta[c++] : 0.0;
  plant.b0 = theta[c++];
  return true;
}

//! With the poles of `plant` fixed, the b0 and initial state that reproduce the record best
//! (y is linear in both); returns the RMS output error, +inf when the candidate is unusable.
double refit_linear_part(const IoData& data, const ModelStructure& structure, std::size_t delay,
                         ThirdOrderPlant& plant, Eigen::Vector3d& x0, std::vector<double>& y,
                         std::vector<double>& jacobian) {
  const std::size_t n = data.size();
  plant.b0 = 1.0;  // y = b0 dy/db0 + (dy/dx0) x0 exactly, for any b0: compute at b0 = 1
  SensitivityDiscretisation model;
  try {
    model = SensitivityDiscretisation::discretise(plant, data.sample_time_s());
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
  static constexpr std::array<std::size_t, 4> wanted = {col_b0, col_y0, col_dy0, col_ddy0};
  const int columns = structure.estimate_initial_state ? 4 : 1;
  const auto used = std::span<const std::size_t>(wanted).first(static_cast<std::size_t>(columns));
  simulate_output(model, data.u, Eigen::Vector3d::Zero(), delay, y,
                  std::span<double>(jacobian).first(n * used.size()), used);
  StreamingLeastSquares<4> ls(columns);
  for (std::size_t k = 0; k < n; ++k) ls.add(jacobian.data() + used.size() * k, data.y[k]);
  double theta[4];
  if (!ls.solve(theta) || theta[0] == 0.0) return std::numeric_limits<double>::infinity();
  plant.b0 = theta[0];
  x0.setZero();
  for (int j = 1; j < columns; ++j) x0(j - 1) = theta[j];
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double* s = jacobian.data() + used.size() * k;
    double model_y = 0.0;
    for (int j = 0; j < columns; ++j) model_y += theta[j] * s[j];
    sum += (model_y - data.y[k]) * (model_y - data.y[k]);
  }
  const double rms = std::sqrt(sum / static_cast<double>(n));
  return std::isfinite(rms) ? rms : std::numeric_limits<double>::infinity();
}

}  // namespace

InitialEstimate estimate_initial_plant(const IoData& data, const ModelStructure& structure, std::size_t delay_samples) {
  validate(data);
  const double h = data.sample_time_s();
  const double duration = h * static_cast<double>(data.size() - 1);
  std::vector<double> y(data.size()), jacobian(4 * data.size());

  InitialEstimate best;
  best.output_error_rms = std::numeric_limits<double>::infinity();
  std::vector<double> a1s, a2s;
  // The ladder: from 0.5/h (a filter as fast as the sampling allows) down by factors of 2.5 to
  // ~4/T (a filter that still settles within the record).
  for (double lambda = 0.5 / h; lambda >= 4.0 / duration; lambda /= 2.5) {
    ThirdOrderPlant candidate;
    if (!svf_least_squares(data, structure, delay_samples, SvfFilter(lambda, h), candidate)) continue;
    a1s.push_back(std::abs(candidate.a1));
    a2s.push_back(std::abs(candidate.a2));
    if (!(candidate.a1 > 0.0) || !(candidate.a2 > 0.0)) continue;
    Eigen::Vector3d x0;
    const double error = refit_linear_part(data, structure, delay_samples, candidate, x0, y, jacobian);
    if (!std::isfinite(error)) continue;
    ++best.candidates;
    if (error < best.output_error_rms) {
      best.plant = candidate;
      best.initial_state = x0;
      best.filter_bandwidth_rad_s = lambda;
      best.output_error_rms = error;
    }
  }
  if (best.candidates > 0) return best;

  // No candidate in the servo family: keep the typical magnitudes and refit b0.
  ThirdOrderPlant fallback{.a0 = 0.0, .a1 = detail::median(a1s), .a2 = detail::median(a2s), .b0 = 1.0};
  if (!std::isfinite(fallback.a1) || fallback.a1 <= 0.0) fallback.a1 = 0.01 / (h * h);
  if (!std::isfinite(fallback.a2) || fallback.a2 <= 0.0) fallback.a2 = 0.1 / h;
  best.plant = fallback;
  best.output_error_rms = refit_linear_part(data, structure, delay_samples, best.plant, best.initial_state, y, jacobian);
  if (!std::isfinite(best.output_error_rms)) best.plant.b0 = 1.0;
  return best;
}

}  // namespace fsmc
