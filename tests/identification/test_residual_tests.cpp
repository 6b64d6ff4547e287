// The residual tests against what they must say: white noise passes both at 99 % (in ~98 % of
// seeds), AR(1) noise fails whiteness, a residual that is a filtered copy of the input fails
// independence, and the chi-square quantile against its tabulated values.
#include "fsmc/identification/residual_tests.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fsmc/identification/excitation.hpp"

namespace fsmc::identification {
namespace {

TEST(ResidualTests, ChiSquareQuantileMatchesTheTables) {
  // chi^2 99 % quantiles (Abramowitz & Stegun, table 26.8).
  EXPECT_NEAR(chi_square_99(10.0), 23.209, 0.05);
  EXPECT_NEAR(chi_square_99(25.0), 44.314, 0.05);
  EXPECT_NEAR(chi_square_99(26.0), 45.642, 0.05);
  EXPECT_NEAR(chi_square_99(100.0), 135.807, 0.1);
}

TEST(ResidualTests, WhiteNoiseIndependentOfTheInputPassesAtTheirRate) {
  const std::size_t n = 2000;
  const std::vector<double> u = make_input({.kind = InputKind::prbs, .clock_period_s = 5e-3}, n, 1e-3);
  int white = 0, independent = 0;
  const int seeds = 200;
  for (int s = 0; s < seeds; ++s) {
    std::vector<double> e(n, 0.0);
    add_noise(e, 1.0, 100 + static_cast<std::uint64_t>(s));
    const ResidualTests t = test_residuals(e, u, 25);
    white += t.whiteness.passed();
    independent += t.independence.passed();
    ASSERT_EQ(t.whiteness.values.size(), 25u);
    ASSERT_EQ(t.independence.values.size(), 26u);
    EXPECT_NEAR(t.whiteness.band, 2.5758 / std::sqrt(2000.0), 1e-4);
  }
  // A 1 % test: ~198 of 200 pass; 194 is three binomial sigmas below.
  EXPECT_GE(white, 194);
  EXPECT_GE(independent, 194);
}

TEST(ResidualTests, ColouredNoiseFailsWhitenessButNotIndependence) {
  const std::size_t n = 2000;
  const std::vector<double> u = make_input({.kind = InputKind::prbs, .clock_period_s = 5e-3, .seed = 4}, n, 1e-3);
  std::vector<double> w(n, 0.0), e(n);
  add_noise(w, 1.0, 5);
  for (std::size_t k = 0; k < n; ++k) e[k] = w[k] + (k > 0 ? 0.5 * e[k - 1] : 0.0);
  const ResidualTests t = test_residuals(e, u, 25);
  EXPECT_FALSE(t.whiteness.passed());
  EXPECT_EQ(t.whiteness.largest_lag, 1u);
  EXPECT_NEAR(t.whiteness.largest, 0.5, 0.06);  // r(1) of AR(1) is its coefficient
  EXPECT_TRUE(t.independence.passed());  // the band accounts for both colours
}

TEST(ResidualTests, IndependenceFromAConstantInputIsNotApplicable) {
  std::vector<double> e(500, 0.0);
  add_noise(e, 1.0, 8);
  const ResidualTests t = test_residuals(e, std::vector<double>(500, 12.0), 25);
  EXPECT_FALSE(t.independence.applicable);
  EXPECT_TRUE(t.independence.passed());
  EXPECT_TRUE(t.whiteness.applicable);
}

TEST(ResidualTests, AResidualThatFollowsThePastInputFailsIndependence) {
  const std::size_t n = 2000;
  const std::vector<double> u = make_input({.kind = InputKind::prbs, .clock_period_s = 5e-3, .seed = 6}, n, 1e-3);
  std::vector<double> e(n, 0.0);
  add_noise(e, 1.0, 7);
  for (std::size_t k = 3; k < n; ++k) e[k] += 0.3 * u[k - 3];  // dynamics the model missed, 3 samples late
  const ResidualTests t = test_residuals(e, u, 25);
  EXPECT_FALSE(t.independence.passed());
  EXPECT_GT(std::abs(t.independence.largest), t.independence.band);
}

}  // namespace
}  // namespace fsmc::identification
