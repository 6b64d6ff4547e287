#include "fsmc/identification/feedback_test.hpp"

#include <vector>

#include "fsmc/identification/residual_tests.hpp"

namespace fsmc::identification {

FeedbackTest test_feedback(std::span<const double> residuals, std::span<const double> u, std::size_t lags) {
  FeedbackTest test;
  const std::size_t n = std::min(residuals.size(), u.size());
  if (n < 8) return test;
  // Time reversed and shifted by one sample: e'_j = e_{n-2-j}, u'_j = u_{n-1-j}, so that the
  // "past inputs" u'_{j-tau} of e'_j are u_{m+1+tau} for e_m: the inputs 1 .. lags + 1 samples after it.
  std::vector<double> e_reversed(n - 1), u_reversed(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    e_reversed[j] = residuals[n - 2 - j];
    u_reversed[j] = u[n - 1 - j];
  }
  const CorrelationTest future = test_residuals(e_reversed, u_reversed, lags).independence;
  test.lags = future.values.size();
  test.statistic = future.statistic;
  test.threshold = future.threshold;
  test.applicable = future.applicable && !future.values.empty();
  return test;
}

}  // namespace fsmc::identification
