// How well a model's output follows a record, as every report of ours and MATLAB's compare()
// say it (NRMSE fit): 100 (1 - ||y - y_model|| / ||y - mean(y)||) %. 100 is a perfect fit, 0 no
// better than the record's mean, below 0 worse. One formula and one edge rule for every caller.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

namespace fsmc {

//! From the sums of squares: residual_ss = sum (y - y_model)^2, spread_ss = sum (y - mean)^2.
//! A record that does not vary (spread_ss = 0) is fitted 100 % by an exact model and -inf by any
//! other (the mean, which is exact, beats it without bound): never a number that passes for a fit.
[[nodiscard]] inline double fit_percent_of_sums(double residual_ss, double spread_ss) noexcept {
  if (spread_ss > 0.0) return 100.0 * (1.0 - std::sqrt(residual_ss / spread_ss));
  return residual_ss == 0.0 ? 100.0 : -std::numeric_limits<double>::infinity();
}

//! The fit of `model` to `measured` (one length; the shorter decides otherwise).
[[nodiscard]] inline double fit_percent(std::span<const double> measured, std::span<const double> model) noexcept {
  const std::size_t n = measured.size() < model.size() ? measured.size() : model.size();
  if (n == 0) return -std::numeric_limits<double>::infinity();
  double mean = 0.0;
  for (std::size_t k = 0; k < n; ++k) mean += measured[k];
  mean /= static_cast<double>(n);
  double residual = 0.0, spread = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    residual += (measured[k] - model[k]) * (measured[k] - model[k]);
    spread += (measured[k] - mean) * (measured[k] - mean);
  }
  return fit_percent_of_sums(residual, spread);
}

}  // namespace fsmc
