// Is the model done? The two classic tests of an output-error fit's residuals e_k (Ljung,
// System Identification, 2nd ed., sec. 16.6; MATLAB's resid):
//   whiteness:    r_e(tau) = sum_k e_k e_k-tau / sum_k e_k^2, tau = 1..M. For white residuals each
//                 sqrt(N) r_e(tau) is ~N(0, 1): the 99 % band is +-2.576/sqrt(N), and the Ljung-Box
//                 statistic Q = N (N + 2) sum r_e(tau)^2 / (N - tau) is ~chi^2(M).
//   independence: r_eu(tau) = sum_k e_k u_k-tau / sqrt(sum e^2 sum u^2), tau = 0..M (the input
//                 leading the residual). When e is independent of past inputs, the vector
//                 sqrt(N) r_eu is ~N(0, R), R_ij = sum_{k=-M..M} r_e(k) r_u(k + i - j) (both
//                 autocorrelations, so that a coloured input and coloured noise get an honest
//                 band): each lag's band is +-2.576 sqrt(R_ii / N), and N r_eu^T R^-1 r_eu is
//                 ~chi^2(M + 1).
// Coloured residuals with independent ones mean coloured noise (the fit is still consistent and
// the standard errors account for it, identify.hpp); residuals that correlate with past inputs
// mean dynamics the model misses (order, delay, a nonlinearity). Both are means-removed first.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace fsmc::identification {

struct CorrelationTest {
  std::vector<double> values;  //!< the correlation at each lag (whiteness: 1..M, independence: 0..M)
  std::size_t first_lag = 1;
  double band = 0.0;           //!< the 99 % band: |value| beyond it is significant on its own
  double statistic = 0.0;      //!< the portmanteau statistic
  double threshold = 0.0;      //!< its 99 % quantile (chi-square, Wilson-Hilferty)
  std::size_t outside = 0;     //!< lags outside the band
  std::size_t largest_lag = 0;  //!< the lag of the largest |value|
  double largest = 0.0;         //!< that value
  //! False when the test cannot be made (independence from a constant input: nothing varies).
  bool applicable = true;
  [[nodiscard]] bool passed() const noexcept { return !applicable || statistic <= threshold; }
};

struct ResidualTests {
  std::size_t samples = 0;
  CorrelationTest whiteness;
  CorrelationTest independence;
};

//! Both tests over `lags` lags (clamped to 1 .. N/2 - 1); empty tests for fewer than 4 samples.
[[nodiscard]] ResidualTests test_residuals(std::span<const double> residuals, std::span<const double> input,
                                           std::size_t lags = 25);

//! The 99 % quantile of chi-square with k degrees of freedom (Wilson-Hilferty: within 0.5 % for
//! k >= 3).
[[nodiscard]] double chi_square_99(double k);

}  // namespace fsmc::identification
