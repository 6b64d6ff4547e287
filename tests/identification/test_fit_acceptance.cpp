// When a converged fit is a result (identify.hpp, fit_defect), and the warning for an estimated
// start the record contradicts (fit_warnings.cpp). Issue 20: a fit that never left its automatic
// start, or whose errors were infinite, was written with exit 0.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "identification_fixture.hpp"
#include "identification_report.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;

IdentificationResult good_fit() {
  return identify_third_order(simulate_experiment(test::paper_plant(), test::prbs_plan(0.002), 4));
}

TEST(FitAcceptance, AGoodFitIsAResult) {
  const IdentificationResult r = good_fit();
  ASSERT_TRUE(r.converged());
  EXPECT_EQ(fit_defect(r), "");
}

// The guard's own case, built from a real fit: the solver ends exactly where the automatic
// estimate started it. No record reproduces it on purpose any more (the magnitude checks refuse
// the record that did), so the rule is held here.
TEST(FitAcceptance, APlantStillAtTheAutomaticStartIsNotAResult) {
  IdentificationResult r = good_fit();
  r.model = servo_model_of(r.start.plant);  // a third-order model is its own plant
  EXPECT_THAT(fit_defect(r), HasSubstr("never left its automatic start (" + r.start.method + ")"));
}

TEST(FitAcceptance, AUsersGuessThatIsAlreadyTheOptimumIsAResult) {
  IdentificationOptions guessed;
  guessed.initial_plant = test::paper_plant();
  IdentificationResult r = identify_third_order(simulate_experiment(test::paper_plant(), test::prbs_plan(0.002), 4), guessed);
  ASSERT_TRUE(r.converged());
  r.model = servo_model_of(r.start.plant);
  EXPECT_EQ(fit_defect(r), "");
}

TEST(FitAcceptance, ACoefficientTheRecordDoesNotDetermineIsNamed) {
  IdentificationResult r = good_fit();
  r.coefficients[1].standard_error = std::numeric_limits<double>::infinity();  // a1
  EXPECT_THAT(fit_defect(r), HasSubstr("does not determine a1 (its standard error is inf)"));
}

TEST(FitAcceptance, NonFiniteNumbersAndAGainOfZeroAreNotAResult) {
  IdentificationResult r = good_fit();
  r.model.b0 = 0.0;
  EXPECT_THAT(fit_defect(r), HasSubstr("b0 = 0"));
  r = good_fit();
  r.fit_percent = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(fit_defect(r), HasSubstr("fit_percent is nan"));
  r = good_fit();
  r.fitted_output.back() = std::numeric_limits<double>::infinity();
  EXPECT_THAT(fit_defect(r), HasSubstr("fitted output is not finite"));
}

// The case, an estimated angle 15 rad from the measured one, came from a real record;
// a simulated one does not reproduce it (a least-squares fit follows even a glitched first
// sample, with a start that falls 15 rad within a sample, and a robust stage starts from that
// fit), so the rule is held on a real fit whose start is moved: 15 rad from the first sample is
// warned of, the fit's own start is not.
TEST(FitAcceptance, AnEstimatedStartTheFirstSampleContradictsIsWarnedOf) {
  IdentificationOptions estimated;
  estimated.estimate_initial_state = true;
  const SampledRecord record = simulate_experiment(test::paper_plant(), test::prbs_plan(0.002), 4);
  IdentificationResult r = identify_third_order(record, estimated);
  ASSERT_TRUE(r.converged());
  const auto contradiction = HasSubstr("The estimated initial angle y(0)");
  EXPECT_THAT(detail::fit_warnings(record, r, false), ::testing::Not(::testing::Contains(contradiction)));
  r.initial_state(0) = record.y.front() + 15.0;
  EXPECT_THAT(detail::fit_warnings(record, r, false),
              ::testing::Contains(AllOf(contradiction, HasSubstr("is 15 rad from the record's first sample"))));
}

}  // namespace
}  // namespace fsmc::identification
