// The NRMSE fit (core/fit_percent.hpp) against values worked by hand.
#include "fsmc/core/fit_percent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fsmc {
namespace {

TEST(FitPercent, HandWorkedValues) {
  const std::vector<double> y{1.0, 2.0, 3.0};  // mean 2, spread 2
  EXPECT_DOUBLE_EQ(fit_percent(y, y), 100.0);
  EXPECT_DOUBLE_EQ(fit_percent(y, std::vector<double>{2.0, 2.0, 2.0}), 0.0);  // the mean itself
  // Residuals (1, 0, -1): ssr 2 = spread: 0 %. Residuals (0.5, 0, 0.5): ssr 0.5, sqrt(1/4): 50 %.
  EXPECT_DOUBLE_EQ(fit_percent(y, std::vector<double>{0.0, 2.0, 4.0}), 0.0);
  EXPECT_DOUBLE_EQ(fit_percent(y, std::vector<double>{0.5, 2.0, 2.5}), 50.0);
  // Twice the mean's error: 100 (1 - 2) = -100 %.
  EXPECT_DOUBLE_EQ(fit_percent(y, std::vector<double>{-1.0, 2.0, 5.0}), -100.0);
  EXPECT_DOUBLE_EQ(fit_percent_of_sums(0.5, 2.0), 50.0);
}

TEST(FitPercent, ARecordThatDoesNotVaryIsFittedOnlyByAnExactModel) {
  const std::vector<double> flat{3.0, 3.0, 3.0};
  EXPECT_DOUBLE_EQ(fit_percent(flat, flat), 100.0);
  EXPECT_EQ(fit_percent(flat, std::vector<double>{3.0, 3.1, 3.0}), -INFINITY);
  EXPECT_EQ(fit_percent({}, {}), -INFINITY);
}

}  // namespace
}  // namespace fsmc
