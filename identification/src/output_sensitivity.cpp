#include "fsmc/identification/output_sensitivity.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc::identification {

bool companion_transition(int degree, const std::array<double, 3>& alpha, double tau, bool with_derivatives,
                          CompanionTransition& out) noexcept {
  const int n = degree;
  const int last = n - 1;  // the row that carries -alpha and the forcing
  if (!with_derivatives) {
    // (z, v): z' = F z + e_n v, v' = 0.
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (int i = 0; i < last; ++i) m(i, i + 1) = tau;
    for (int j = 0; j < n; ++j) m(last, j) = -alpha[static_cast<std::size_t>(j)] * tau;
    m(last, 3) = tau;
    const Eigen::Matrix4d e = m.exp();
    out.phi = e.block<3, 3>(0, 0);
    out.gamma = e.block<3, 1>(0, 3);
    return e.allFinite();
  }
  // State (z, dz/dalpha_0, dz/dalpha_1, dz/dalpha_2, v) with v the forcing, constant over the interval:
  //   z' = F z + e_n v,   (dz/dalpha_i)' = F dz/dalpha_i - e_n z_i,   v' = 0.
  Eigen::Matrix<double, 13, 13> m = Eigen::Matrix<double, 13, 13>::Zero();
  for (int block = 0; block < 4; ++block) {
    const int o = 3 * block;
    for (int i = 0; i < last; ++i) m(o + i, o + i + 1) = tau;
    for (int j = 0; j < n; ++j) m(o + last, o + j) = -alpha[static_cast<std::size_t>(j)] * tau;
  }
  m(last, 12) = tau;
  for (int i = 0; i < n; ++i) m(3 * (i + 1) + last, i) = -tau;
  const Eigen::Matrix<double, 13, 13> e = m.exp();
  out.phi = e.block<3, 3>(0, 0);
  out.gamma = e.block<3, 1>(0, 12);
  for (std::size_t i = 0; i < 3; ++i) {
    const int o = 3 * static_cast<int>(i + 1);
    out.dphi[i] = e.block<3, 3>(o, 0);
    out.dgamma[i] = e.block<3, 1>(o, 12);
  }
  return e.allFinite();
}

SensitivityDiscretisation SensitivityDiscretisation::discretise(const ThirdOrderPlant& plant, double sample_time_s) {
  validate(plant);
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0)
    reject("sample_time_s", "finite and > 0", sample_time_s);
  const double h = sample_time_s;
  const std::array<double, 3> alpha = {plant.a0 * h * h * h, plant.a1 * h * h, plant.a2 * h};
  CompanionTransition transition;
  const bool finite = companion_transition(3, alpha, 1.0, true, transition);
  SensitivityDiscretisation d;
  d.sample_time_s = h;
  d.beta = plant.b0 * h * h * h;
  d.phi = transition.phi;
  d.gamma = transition.gamma;
  d.dphi = transition.dphi;
  d.dgamma = transition.dgamma;
  if (!finite)
    throw InputError("sample_time_s " + format_number(h) + " is too long for this plant: exp(A h) overflows", "sample_time_s");
  return d;
}

void simulate_output(const SensitivityDiscretisation& model, std::span<const double> u, const Eigen::Vector3d& x0,
                     std::size_t delay_samples, std::span<double> y, std::span<double> jacobian,
                     std::span<const std::size_t> columns) {
  const std::size_t n = y.size();
  if (n == 0) return;
  if (u.size() + 1 < n)
    throw std::invalid_argument("simulate_output: " + std::to_string(n) + " outputs need at least " + std::to_string(n - 1) +
                     " inputs, got " + std::to_string(u.size()));
  const bool with_jacobian = !jacobian.empty();
  const std::size_t m = columns.size();
  std::array<bool, sensitivity_columns> wanted{};
  for (const std::size_t c : columns) {
    if (c >= sensitivity_columns || wanted[c])
      throw std::invalid_argument("simulate_output: sensitivity column " + std::to_string(c) + " is unknown or repeated");
    wanted[c] = true;
  }
  if (with_jacobian && jacobian.size() != m * n)
    throw std::invalid_argument("simulate_output: the jacobian needs " + std::to_string(m * n) + " values, got " +
                     std::to_string(jacobian.size()));
  const double h = model.sample_time_s;
  const Eigen::Vector3d scale(1.0, h, h * h);  // z = scale .* x
  // Back to SI: dy/da_i = dy/dalpha_i h^(3-i), dy/db0 = dy/dbeta h^3, dy/dx0_j = dy/dz0_j h^j.
  const std::array<double, 4> to_si = {h * h * h, h * h, h, h * h * h};
  const std::array<bool, 3> alpha_wanted = {with_jacobian && wanted[col_a0], with_jacobian && wanted[col_a1],
                                            with_jacobian && wanted[col_a2]};
  const bool beta_wanted = with_jacobian && wanted[col_b0];
  const bool state_wanted = with_jacobian && (wanted[col_y0] || wanted[col_dy0] || wanted[col_ddy0]);

  Eigen::Vector3d z = scale.cwiseProduct(x0);
  std::array<Eigen::Vector3d, 3> dz_dalpha = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                              Eigen::Vector3d::Zero()};
  Eigen::Vector3d dz_dbeta = Eigen::Vector3d::Zero();
  Eigen::RowVector3d dy_dz0(1.0, 0.0, 0.0);  // e1^T phi^k: y_k's dependence on z_0
  std::array<double, sensitivity_columns> full{};

  for (std::size_t k = 0;; ++k) {
    y[k] = z(0);
    if (with_jacobian) {
      for (std::size_t i = 0; i < 3; ++i) full[col_a0 + i] = dz_dalpha[i](0) * to_si[i];
      full[col_b0] = dz_dbeta(0) * to_si[3];
      full[col_y0] = dy_dz0(0);
      full[col_dy0] = dy_dz0(1) * h;
      full[col_ddy0] = dy_dz0(2) * h * h;
      double* row = jacobian.data() + m * k;
      for (std::size_t i = 0; i < m; ++i) row[i] = full[columns[i]];
    }
    if (k + 1 == n) break;
    const double uk = k >= delay_samples ? u[k - delay_samples] : 0.0;
    const double v = model.beta * uk;
    // The sensitivities use z_k, so they are updated before z.
    for (std::size_t i = 0; i < 3; ++i)
      if (alpha_wanted[i]) dz_dalpha[i] = model.phi * dz_dalpha[i] + model.dphi[i] * z + model.dgamma[i] * v;
    if (beta_wanted) dz_dbeta = model.phi * dz_dbeta + model.gamma * uk;
    if (state_wanted) dy_dz0 = dy_dz0 * model.phi;
    z = model.phi * z + model.gamma * v;
  }
}

std::vector<double> simulate_output(const ThirdOrderPlant& plant, double sample_time_s, std::span<const double> u,
                                    const Eigen::Vector3d& x0, std::size_t delay_samples) {
  const auto model = SensitivityDiscretisation::discretise(plant, sample_time_s);
  std::vector<double> y(u.size());
  simulate_output(model, u, x0, delay_samples, y);
  return y;
}

}  // namespace fsmc::identification
