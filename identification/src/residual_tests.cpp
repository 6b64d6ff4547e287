#include "fsmc/identification/residual_tests.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace fsmc::identification {

namespace {

constexpr double band_z = 2.5758293035489004;  // the standard normal's 99.5 % quantile: a two-sided 99 % band

std::vector<double> centred(std::span<const double> x) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  std::vector<double> c(x.begin(), x.end());
  for (double& v : c) v -= mean;
  return c;
}

//! sum_k a_k b_k-tau / sqrt(sum a^2 sum b^2), tau may be negative; 0 for a flat signal.
double correlation(const std::vector<double>& a, const std::vector<double>& b, long tau, double norm) {
  if (!(norm > 0.0)) return 0.0;
  const long n = static_cast<long>(a.size());
  double sum = 0.0;
  for (long k = std::max(0L, tau); k < n && k - tau < n; ++k) sum += a[static_cast<std::size_t>(k)] * b[static_cast<std::size_t>(k - tau)];
  return sum / norm;
}

double sum_of_squares(const std::vector<double>& x) { return std::inner_product(x.begin(), x.end(), x.begin(), 0.0); }

void mark(CorrelationTest& test) {
  test.outside = 0;
  for (std::size_t i = 0; i < test.values.size(); ++i) {
    if (std::abs(test.values[i]) > test.band) ++test.outside;
    if (std::abs(test.values[i]) > std::abs(test.largest)) {
      test.largest = test.values[i];
      test.largest_lag = test.first_lag + i;
    }
  }
}

}  // namespace

double chi_square_99(double k) {
  // Wilson-Hilferty: (X/k)^(1/3) is nearly normal with mean 1 - 2/(9k) and variance 2/(9k).
  constexpr double z99 = 2.3263478740408408;  // the standard normal's 99 % quantile
  const double c = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - c + z99 * std::sqrt(c), 3);
}

ResidualTests test_residuals(std::span<const double> residuals, std::span<const double> input, std::size_t lags) {
  ResidualTests out;
  const std::size_t n = residuals.size();
  out.samples = n;
  if (n < 4 || input.size() < n) return out;
  const std::size_t m = std::clamp<std::size_t>(lags, 1, n / 2 - 1);
  const std::vector<double> e = centred(residuals), u = centred(input.first(n));
  const double ee = sum_of_squares(e), uu = sum_of_squares(u);
  const double dn = static_cast<double>(n);

  CorrelationTest& w = out.whiteness;
  w.first_lag = 1;
  w.band = band_z / std::sqrt(dn);
  for (std::size_t tau = 1; tau <= m; ++tau) {
    const double r = correlation(e, e, static_cast<long>(tau), ee);
    w.values.push_back(r);
    w.statistic += r * r / (dn - static_cast<double>(tau));
  }
  w.statistic *= dn * (dn + 2.0);
  w.threshold = chi_square_99(static_cast<double>(m));
  mark(w);

  CorrelationTest& x = out.independence;
  x.first_lag = 0;
  if (!(uu > 0.0)) {  // a constant input (a step from the first sample): no variation to correlate with
    x.applicable = false;
    return out;
  }
  // For e independent of u, sqrt(N) (r_eu(0), .., r_eu(M)) is ~N(0, R) with
  // R_ij = sum_k r_e(k) r_u(k + i - j) (Ljung 16.6): its diagonal P gives each lag's band, and the
  // portmanteau is N r^T R^-1 r (the lags of a coloured input are correlated; summing r^2 alone
  // would reject independent residuals several times too often).
  const long big_m = static_cast<long>(m);
  std::vector<double> re(2 * m + 1), ru(4 * m + 1);
  for (long k = -big_m; k <= big_m; ++k) re[static_cast<std::size_t>(k + big_m)] = correlation(e, e, k, ee);
  for (long k = -2 * big_m; k <= 2 * big_m; ++k) ru[static_cast<std::size_t>(k + 2 * big_m)] = correlation(u, u, k, uu);
  const auto size = static_cast<Eigen::Index>(m + 1);
  Eigen::MatrixXd r_matrix(size, size);
  for (Eigen::Index i = 0; i < size; ++i)
    for (Eigen::Index j = 0; j < size; ++j) {
      double sum = 0.0;
      for (long k = -big_m; k <= big_m; ++k)
        sum += re[static_cast<std::size_t>(k + big_m)] * ru[static_cast<std::size_t>(k + i - j + 2 * big_m)];
      r_matrix(i, j) = sum;
    }
  const double p = std::max(r_matrix(0, 0), 1e-3);
  x.band = band_z * std::sqrt(p / dn);
  const double norm = std::sqrt(ee * uu);
  Eigen::VectorXd r(size);
  for (std::size_t tau = 0; tau <= m; ++tau) {
    r(static_cast<Eigen::Index>(tau)) = correlation(e, u, static_cast<long>(tau), norm);
    x.values.push_back(r(static_cast<Eigen::Index>(tau)));
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(r_matrix);
  x.statistic = ldlt.info() == Eigen::Success ? dn * r.dot(ldlt.solve(r)) : dn * r.squaredNorm() / p;
  if (!std::isfinite(x.statistic)) x.statistic = dn * r.squaredNorm() / p;
  x.threshold = chi_square_99(static_cast<double>(m + 1));
  mark(x);
  return out;
}

}  // namespace fsmc::identification
