// Standard errors that stay honest when the residuals are coloured: 200 fits of the paper's servo
// (PRBS, 5 ms clock, 2 s at 1 kHz), each with its own AR(2) noise e_k = 1.5 e_k-1 - 0.7 e_k-2 + w_k
// (poles 0.84 e^(+-0.46i): a correlation that lasts ~10 samples, 0.88 at lag 1) scaled to 0.3 % of
// the peak output. Each fit's 95 % interval (+-1.96 standard errors) of a1, a2 and b0 must cover
// the truth in 90-98 % of the 600 intervals; the white-noise formula, on the same fits, must not
// (it covers ~65 %: the test bites).
//
// The binomial spread of 600 intervals at 95 % is ~0.9 % (less independent than that: the three
// coefficients of one fit are correlated), so 90-98 % is a property, not a pin; the seeds are fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "identification_fixture.hpp"

namespace fsmc::identification {
namespace {

constexpr int seeds = 200;

//! AR(2) noise of unit RMS over the record.
std::vector<double> ar2_noise(std::size_t n, std::uint64_t seed) {
  std::vector<double> w(n, 0.0), e(n);
  add_noise(w, 1.0, seed);
  for (std::size_t k = 0; k < n; ++k) e[k] = w[k] + (k > 0 ? 1.5 * e[k - 1] : 0.0) - (k > 1 ? 0.7 * e[k - 2] : 0.0);
  const double rms_e = rms(e);
  for (double& v : e) v /= rms_e;
  return e;
}

TEST(IdentifyColouredNoise, NinetyFivePercentIntervalsCoverTheTruthUnderAr2Noise) {
  const ThirdOrderPlant truth = test::paper_plant();
  const std::vector<double> u = planned_input(test::prbs_plan(0.0));
  const std::vector<double> clean = simulate_output(truth, 1e-3, u);
  const double sigma = 0.003 * test::peak(clean);
  const double values[4] = {truth.a0, truth.a1, truth.a2, truth.b0};
  int covered = 0, covered_white = 0, intervals = 0, ar_orders_two_or_more = 0;
  for (int s = 0; s < seeds; ++s) {
    const std::vector<double> e = ar2_noise(u.size(), 7000 + static_cast<std::uint64_t>(s));
    std::vector<double> y = clean;
    for (std::size_t k = 0; k < y.size(); ++k) y[k] += sigma * e[k];
    const SampledRecord data = make_sampled_record(1e-3, u, y);
    const IdentificationResult r = identify_third_order(data);
    const IdentificationResult white = identify_third_order(data, {.standard_errors = StandardErrors::white});
    ASSERT_TRUE(r.converged()) << "seed " << s << ": " << r.message;
    if (r.noise_model.ar_coefficients.size() >= 2) ++ar_orders_two_or_more;
    for (std::size_t i = 1; i < 4; ++i) {
      ++intervals;
      if (std::abs(r.coefficients[i].value - values[i]) <= 1.96 * r.coefficients[i].standard_error) ++covered;
      if (std::abs(white.coefficients[i].value - values[i]) <= 1.96 * white.coefficients[i].standard_error)
        ++covered_white;
    }
  }
  const double coverage = 100.0 * covered / intervals, coverage_white = 100.0 * covered_white / intervals;
  EXPECT_GE(coverage, 90.0);
  EXPECT_LE(coverage, 98.0);
  EXPECT_LT(coverage_white, 80.0) << "the white-noise formula should under-cover here";
  // BIC finds the noise's order (2) or more in nearly every fit.
  EXPECT_GE(ar_orders_two_or_more, seeds * 9 / 10);
  RecordProperty("coverage_percent", std::to_string(coverage));
  RecordProperty("white_coverage_percent", std::to_string(coverage_white));
}

TEST(IdentifyColouredNoise, WhiteResidualsKeepTheCramerRaoStandardErrors) {
  // For white noise BIC picks no AR model, and the sandwich is sigma^2 (J^T J)^-1 exactly.
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::prbs_plan(0.001), 21);
  const IdentificationResult coloured = identify_third_order(data);
  const IdentificationResult white = identify_third_order(data, {.standard_errors = StandardErrors::white});
  EXPECT_TRUE(coloured.noise_model.ar_coefficients.empty());
  for (std::size_t i = 1; i < 4; ++i)
    EXPECT_NEAR(coloured.coefficients[i].standard_error, white.coefficients[i].standard_error,
                1e-9 * white.coefficients[i].standard_error);
  EXPECT_TRUE(coloured.residual_tests.whiteness.passed());
}

}  // namespace
}  // namespace fsmc::identification
