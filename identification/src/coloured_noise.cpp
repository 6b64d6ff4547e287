#include "coloured_noise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsmc::identification::detail {

ArNoise fit_ar_noise(std::span<const double> e, std::size_t parameters, std::size_t max_order) {
  const std::size_t n = e.size();
  ArNoise best;
  if (n == 0) return best;
  const std::size_t order_limit = std::min(max_order, n / 10);
  std::vector<double> gamma(order_limit + 1, 0.0);  // biased autocovariance, lags 0..P
  for (std::size_t lag = 0; lag <= order_limit; ++lag) {
    double sum = 0.0;
    for (std::size_t k = lag; k < n; ++k) sum += e[k] * e[k - lag];
    gamma[lag] = sum / static_cast<double>(n);
  }
  const double dof = n > parameters ? static_cast<double>(n) / static_cast<double>(n - parameters) : 1.0;
  best.innovation_variance = gamma[0] * dof;
  if (!(gamma[0] > 0.0)) return best;

  // Levinson-Durbin in the convention e_k = sum_i a_i e_k-i + w_k (so phi = -a).
  const double log_n = std::log(static_cast<double>(n));
  std::vector<double> a, previous;
  double variance = gamma[0];
  double best_bic = static_cast<double>(n) * std::log(variance);
  for (std::size_t p = 1; p <= order_limit; ++p) {
    double acc = gamma[p];
    for (std::size_t i = 1; i < p; ++i) acc -= a[i - 1] * gamma[p - i];
    const double reflection = acc / variance;
    if (!(std::abs(reflection) < 1.0)) break;
    previous = a;
    a.resize(p);
    a[p - 1] = reflection;
    for (std::size_t i = 1; i < p; ++i) a[i - 1] = previous[i - 1] - reflection * previous[p - i - 1];
    variance *= 1.0 - reflection * reflection;
    const double bic = static_cast<double>(n) * std::log(variance) + static_cast<double>(p) * log_n;
    if (bic < best_bic) {
      best_bic = bic;
      best.phi.assign(a.size(), 0.0);
      std::transform(a.begin(), a.end(), best.phi.begin(), [](double v) { return -v; });
      best.innovation_variance = variance * dof;
    }
  }
  return best;
}

Eigen::MatrixXd coloured_information(std::span<const double> jacobian, std::size_t n, std::size_t m,
                                     const ArNoise& noise) {
  const auto rows = static_cast<Eigen::Index>(n), cols = static_cast<Eigen::Index>(m);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> j(jacobian.data(),
                                                                                                   rows, cols);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> k = j;
  const std::size_t p = noise.phi.size();
  for (std::size_t r = n; r-- > 0;)
    for (std::size_t i = 1; i <= p && r + i < n; ++i)
      k.row(static_cast<Eigen::Index>(r)) -= noise.phi[i - 1] * k.row(static_cast<Eigen::Index>(r + i));
  return noise.innovation_variance * (k.transpose() * k);
}

}  // namespace fsmc::identification::detail
