// Records of one plant compared (record_agreement.hpp): the weighted mean, chi-square and Birge
// ratio by hand; runs of one plant that differ only in their noise agree; runs whose plant
// drifts from run to run are flagged, and the quantities that still repeat are named.
#include "fsmc/identification/record_agreement.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fsmc/identification/experiment_design.hpp"
#include "identification_fixture.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;

//! A fit holding only what the comparison reads: a1 and b0 estimated, a0 and a2 fixed, no combinations.
IdentificationResult fit_with(double a1, double a1_error, double b0, double b0_error) {
  IdentificationResult r;
  r.coefficients = {CoefficientEstimate{.name = "a0", .value = 0.0, .standard_error = 0.0, .estimated = false},
                    CoefficientEstimate{.name = "a1", .value = a1, .standard_error = a1_error},
                    CoefficientEstimate{.name = "a2", .value = 5.0, .standard_error = 0.0, .estimated = false},
                    CoefficientEstimate{.name = "b0", .value = b0, .standard_error = b0_error}};
  return r;
}

TEST(RecordAgreement, TheStatisticsAreTheWeightedMeanChiSquareAndBirgeRatio) {
  // a1: 10 +- 1 and 12 +- 1: mean 11, chi^2 = 1 + 1 = 2 (1 degree of freedom, 99 % quantile
  // 6.635): agrees. b0: 10 +- 1 and 20 +- 2: weights 1 and 1/4, mean (10 + 5) / 1.25 = 12,
  // chi^2 = (2 / 1)^2 + (8 / 2)^2 = 20 > 6.635: disagrees, Birge ratio sqrt(20).
  const RecordAgreement a = compare_records({fit_with(10, 1, 10, 1), fit_with(12, 1, 20, 2)}, {"one.csv", "two.csv"});
  ASSERT_EQ(a.quantities.size(), 2u) << "the fixed a0 and a2 are left out";
  const QuantityAcrossRecords& a1 = a.quantities[0];
  EXPECT_EQ(a1.name, "a1");
  EXPECT_DOUBLE_EQ(a1.weighted_mean, 11.0);
  EXPECT_DOUBLE_EQ(a1.chi_square, 2.0);
  EXPECT_NEAR(a1.chi_square_99, 6.634896601021214, 1e-9);  // the chi-square(1) 99 % quantile, 2.5758^2
  EXPECT_NEAR(a1.spread, std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(a1.agrees);
  const QuantityAcrossRecords& b0 = a.quantities[1];
  EXPECT_DOUBLE_EQ(b0.weighted_mean, 12.0);
  EXPECT_DOUBLE_EQ(b0.chi_square, 20.0);
  EXPECT_DOUBLE_EQ(b0.birge_ratio, std::sqrt(20.0));
  EXPECT_FALSE(b0.agrees);
  EXPECT_FALSE(a.all_agree());
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_THAT(a.warnings[0], HasSubstr("Across the records one.csv and two.csv, b0 scatters 4.47 times the standard "
                                       "errors each fit states"));
  EXPECT_THAT(a.warnings[0], HasSubstr("What repeats within its errors: a1."));
  EXPECT_THAT(a.brief_report(), HasSubstr("b0: 10 +- 1, 20 +- 2; spread 7.07 (4.47 stated errors): DISAGREES"));
  EXPECT_THROW((void)compare_records({fit_with(1, 1, 1, 1)}, {"one.csv"}), std::invalid_argument);
}

TEST(RecordAgreement, AQuantityWithoutAFiniteErrorInEveryFitIsLeftOut) {
  const RecordAgreement a = compare_records({fit_with(10, 1, 10, INFINITY), fit_with(10, 1, 10, 1)}, {"a", "b"});
  ASSERT_EQ(a.quantities.size(), 1u);
  EXPECT_EQ(a.quantities[0].name, "a1");
  EXPECT_TRUE(a.all_agree());
  EXPECT_TRUE(a.warnings.empty());
}

//! The paper's plant with its a1 and b0 scaled by `drift` (the same velocity gain b0/a1; 10 % a run
//! is about three of a1's stated errors at this noise), through
//! the PRBS plan at 0.5 % noise, fitted.
IdentificationResult prbs_fit(double drift, std::uint64_t noise_seed) {
  ThirdOrderPlant plant = test::paper_plant();
  plant.a1 *= drift;
  plant.b0 *= drift;
  return identify_third_order(simulate_experiment(plant, test::prbs_plan(0.005), noise_seed));
}

// Issue 20's done-when: records of one plant that disagree (seeded simulated runs whose
// parameters drift from run to run) are flagged; runs that differ only in noise are not.
TEST(RecordAgreement, RunsOfOnePlantAgreeAndRunsWhosePlantDriftsAreFlagged) {
  std::vector<IdentificationResult> same, drifting;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    same.push_back(prbs_fit(1.0, seed));
    drifting.push_back(prbs_fit(1.0 + 0.1 * static_cast<double>(seed), seed));
    ASSERT_TRUE(same.back().converged());
    ASSERT_TRUE(drifting.back().converged());
  }
  const std::vector<std::string> names = {"run1", "run2", "run3", "run4"};
  const RecordAgreement quiet = compare_records(same, names);
  EXPECT_TRUE(quiet.all_agree()) << quiet.brief_report();
  EXPECT_TRUE(quiet.warnings.empty());

  const RecordAgreement moved = compare_records(drifting, names);
  EXPECT_FALSE(moved.all_agree()) << moved.brief_report();
  ASSERT_EQ(moved.warnings.size(), 1u);
  bool named_a1 = false, velocity_gain_repeats = false;
  for (const QuantityAcrossRecords& q : moved.quantities) {
    if (q.name == "a1") named_a1 = !q.agrees && q.birge_ratio > 3.0;
    if (q.name.starts_with("velocity_gain")) velocity_gain_repeats = q.agrees;
  }
  EXPECT_TRUE(named_a1) << moved.brief_report();
  EXPECT_TRUE(velocity_gain_repeats) << "b0 / a1 did not drift\n" << moved.brief_report();
  EXPECT_THAT(moved.warnings[0], HasSubstr("What repeats within its errors: "));
  EXPECT_THAT(moved.warnings[0], HasSubstr("velocity_gain b0/a1"));
}

}  // namespace
}  // namespace fsmc::identification
