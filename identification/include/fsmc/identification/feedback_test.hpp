// Was the record taken in closed loop? In an open-loop experiment the input is chosen without
// looking at the output, so the residuals e_k of a fit (the noise, once the model is right) are
// independent of the inputs at every lag, future ones included. A controller computes u from the
// measured y, noise and all: then e_k reaches u_k+1, u_k+2, ... and correlates with them (Ljung,
// System Identification, 2nd ed., sec. 16.6: cross-correlation at negative lags shows feedback).
// The test is the independence test of residual_tests.hpp with the inputs leading by 1..M+1
// samples instead of trailing: sqrt(N) r_eu(-tau) against its band for the residuals' and the
// input's own colour, and the portmanteau N r^T R^-1 r against chi^2(M + 1).
// An output-error fit of a closed-loop record is biased, whatever its other residual tests say.
#pragma once

#include <cstddef>
#include <span>

namespace fsmc::identification {

struct FeedbackTest {
  std::size_t lags = 0;    //!< the future inputs tested: u_k+1 .. u_k+lags
  double statistic = 0.0;  //!< the portmanteau statistic
  double threshold = 0.0;  //!< its 99 % quantile
  //! False when the test cannot be made (a constant input, a record too short).
  bool applicable = false;
  [[nodiscard]] bool feedback() const noexcept { return applicable && statistic > threshold; }
};

//! The test of a fit's residuals against the inputs that follow them, over `lags` lags.
[[nodiscard]] FeedbackTest test_feedback(std::span<const double> residuals, std::span<const double> u,
                                         std::size_t lags = 25);

}  // namespace fsmc::identification
