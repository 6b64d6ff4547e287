// Internal: an AR(p) model of a fit's residuals and the sandwich information J^T Sigma J it
// implies, for standard errors that stay honest when the residuals are coloured (identify.hpp).
//
// The model: e_k + phi_1 e_k-1 + ... + phi_p e_k-p = w_k, w white with variance s^2, fitted by
// Levinson-Durbin on the biased sample autocovariance (always a stable model), the order
// p = 0..max_order minimising BIC = N ln s_p^2 + p ln N. In matrix form W e = w with W lower
// triangular (ones on the diagonal, phi_i on the i-th subdiagonal; zero before the record), so
// Sigma = s^2 W^-1 W^-T and J^T Sigma J = s^2 K^T K with K = W^-T J: J filtered backwards in
// time, K_k = J_k - sum_i phi_i K_k+i. O(n m p), no n x n matrix.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace fsmc::identification::detail {

struct ArNoise {
  std::vector<double> phi;          //!< phi_1..phi_p
  double innovation_variance = 0.0;  //!< s^2, with the fit's degrees of freedom: times N / (N - parameters)
};

//! The AR model of the residuals e (not demeaned: an offset the model misses is part of the
//! noise it leaves). `parameters` is the fit's, for the degrees-of-freedom correction.
[[nodiscard]] ArNoise fit_ar_noise(std::span<const double> e, std::size_t parameters, std::size_t max_order = 10);

//! J^T Sigma J for the row-major n x m Jacobian J.
[[nodiscard]] Eigen::MatrixXd coloured_information(std::span<const double> jacobian, std::size_t n, std::size_t m,
                                                   const ArNoise& noise);

}  // namespace fsmc::identification::detail
