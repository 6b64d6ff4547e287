// Internal to core: the one definition of the error and command metrics (metrics.hpp), as sums
// fed one sample at a time. leg_metrics() and error_metrics() feed a stored series through them;
// the leg loop feeds each sample as it is computed and stores nothing (MetricsRecord), and both
// give the same bits because they are the same operations in the same order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "fsmc/core/metrics.hpp"

namespace fsmc::detail {

//! iae, ise, itae by the trapezoid rule over [t_(k-1), t_k] as sample k arrives, max |e|, rms.
class ErrorAccumulator {
public:
  explicit ErrorAccumulator(double sample_time_s) : h_(sample_time_s) {}

  void add(std::size_t k, double e) noexcept {
    m_.max_abs_error = std::max(m_.max_abs_error, std::abs(e));
    if (k > 0) {
      const double t0 = static_cast<double>(k - 1) * h_;
      const double t1 = t0 + h_;
      m_.iae += 0.5 * h_ * (std::abs(previous_) + std::abs(e));
      m_.ise += 0.5 * h_ * (previous_ * previous_ + e * e);
      m_.itae += 0.5 * h_ * (t0 * std::abs(previous_) + t1 * std::abs(e));
    }
    previous_ = e;
  }

  //! The metrics of samples 0..n-1 (only max |e| when n < 2).
  [[nodiscard]] ErrorMetrics finish(std::size_t n) const noexcept {
    if (n < 2) return {.max_abs_error = m_.max_abs_error};
    ErrorMetrics m = m_;
    m.rms = std::sqrt(m.ise / (static_cast<double>(n - 1) * h_));
    return m;
  }

private:
  double h_;
  ErrorMetrics m_;
  double previous_ = 0.0;
};

//! A leg's metrics: its error's, and the command's over samples 0..n-2, the commands actually
//! held over an interval (chattering, energy, peak, share at the limit).
class LegMetricsAccumulator {
public:
  LegMetricsAccumulator(std::size_t n, double sample_time_s, double u_max_v)
      : n_(n), h_(sample_time_s), u_max_v_(u_max_v), limited_(std::isfinite(u_max_v)), error_(sample_time_s) {}

  void add(std::size_t k, double e, double u) noexcept {
    error_.add(k, e);
    if (k + 1 < n_) {
      if (k > 0) m_.chattering += std::abs(u - previous_u_);
      m_.energy += u * u * h_;
      m_.peak_u = std::max(m_.peak_u, std::abs(u));
      if (limited_ && std::abs(u) >= u_max_v_) ++saturated_;
      previous_u_ = u;
    }
  }

  [[nodiscard]] LegMetrics finish() const noexcept {
    LegMetrics m = m_;
    m.error = error_.finish(n_);
    if (n_ < 2) return m;
    const double duration = static_cast<double>(n_ - 1) * h_;
    m.chattering /= duration;
    m.saturated_fraction = static_cast<double>(saturated_) / static_cast<double>(n_ - 1);
    return m;
  }

private:
  std::size_t n_;
  double h_;
  double u_max_v_;
  bool limited_;
  ErrorAccumulator error_;
  LegMetrics m_;
  double previous_u_ = 0.0;
  std::size_t saturated_ = 0;
};

}  // namespace fsmc::detail
