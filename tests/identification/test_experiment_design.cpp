// The planned experiment: its input, its simulated record, and the Cramer-Rao bound, checked
// against the issue's figures, against an information matrix built by finite differences, and
// against the bound's own scaling laws.
#include "fsmc/identification/experiment_design.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numeric>

#include "identification_fixture.hpp"
#include "support/input_error.hpp"

namespace fsmc::identification {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;
using test::input_error_of;

TEST(ExperimentDesign, PlannedInputRestsThenFollowsTheSignal) {
  const ExperimentPlan plan = test::unit_step_plan(0.01);
  const std::vector<double> u = planned_input(plan);
  ASSERT_EQ(u.size(), 1001u);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(u[k], 0.0);
  for (std::size_t k = 10; k < u.size(); ++k) EXPECT_EQ(u[k], 1.0);
}

TEST(ExperimentDesign, TheIssuesFiguresForThePaperServo) {
  // "With 1 % output noise at 1 kHz over 1 s, the Cramer-Rao bound on each coefficient's relative
  // standard error is about 400 %; a PRBS that switches every 5 ms brings it to about 3 %."
  const ExperimentDesign step = design_experiment(test::paper_plant(), test::unit_step_plan(0.01));
  ExperimentPlan prbs = test::prbs_plan(0.01);
  prbs.duration_s = 1.0;
  const ExperimentDesign shaped = design_experiment(test::paper_plant(), prbs);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_GT(step.coefficients[i].relative_standard_error(), 3.0) << i;
    EXPECT_LT(step.coefficients[i].relative_standard_error(), 5.0) << i;
    EXPECT_GT(shaped.coefficients[i].relative_standard_error(), 0.015) << i;
    EXPECT_LT(shaped.coefficients[i].relative_standard_error(), 0.04) << i;
  }
  // The step does determine the velocity gain, to about a thousandth.
  EXPECT_LT(step.combinations[0].standard_error / step.combinations[0].value, 0.002);
  ASSERT_THAT(step.warnings, SizeIs(1));
  EXPECT_THAT(step.warnings[0], HasSubstr("This experiment would not determine a1, a2 and b0"));
  EXPECT_THAT(shaped.warnings, IsEmpty());
  EXPECT_THAT(step.brief_report(), HasSubstr("Cramer-Rao"));
}

TEST(ExperimentDesign, FisherInformationIsThatOfFiniteDifferences) {
  const ThirdOrderPlant p = test::paper_plant();
  const ExperimentPlan plan = test::prbs_plan(0.01);
  const ExperimentDesign d = design_experiment(p, plan);
  // J of the log-coefficients by central differences of the simulated output.
  const std::vector<double> u = planned_input(plan);
  Eigen::MatrixXd j(static_cast<Eigen::Index>(u.size()), 3);
  for (int c = 0; c < 3; ++c) {
    auto shifted = [&](double step) {
      ThirdOrderPlant q = p;
      double* theta = c == 0 ? &q.a1 : c == 1 ? &q.a2 : &q.b0;
      *theta *= std::exp(step);
      return simulate_output(q, plan.sample_time_s, u);
    };
    const auto plus = shifted(1e-5), minus = shifted(-1e-5);
    for (std::size_t k = 0; k < u.size(); ++k) j(static_cast<Eigen::Index>(k), c) = (plus[k] - minus[k]) / 2e-5;
  }
  const Eigen::MatrixXd expected = j.transpose() * j / (d.noise_std_rad * d.noise_std_rad);
  EXPECT_NEAR((d.fisher_information - expected).norm() / expected.norm(), 0.0, 1e-7);
}

TEST(ExperimentDesign, BoundScalesWithTheNoiseAndTheSquareRootOfTheRecord) {
  ExperimentPlan plan = test::prbs_plan(0.01);
  const ExperimentDesign base = design_experiment(test::paper_plant(), plan);
  plan.noise_std_rad = 3.0 * base.noise_std_rad;
  const ExperimentDesign noisier = design_experiment(test::paper_plant(), plan);
  for (std::size_t i = 1; i < 4; ++i)
    EXPECT_NEAR(noisier.coefficients[i].standard_error / base.coefficients[i].standard_error, 3.0, 1e-9);
  // Four times the record of a stationary input: about half the error.
  plan.noise_std_rad = base.noise_std_rad;
  plan.duration_s = 8.0;
  const ExperimentDesign longer = design_experiment(test::paper_plant(), plan);
  for (std::size_t i = 1; i < 4; ++i)
    EXPECT_NEAR(longer.coefficients[i].standard_error / base.coefficients[i].standard_error, 0.5, 0.1);
}

TEST(ExperimentDesign, EstimatingMoreCostsAccuracy) {
  ExperimentPlan plan = test::prbs_plan(0.01);
  const ExperimentDesign rest = design_experiment(test::paper_plant(), plan);
  plan.estimate_initial_state = true;
  const ExperimentDesign free_start = design_experiment(test::paper_plant(), plan);
  EXPECT_THAT(free_start.parameter_names, testing::ElementsAre("a1", "a2", "b0", "y(0)", "y'(0)", "y''(0)"));
  for (std::size_t i = 1; i < 4; ++i)
    EXPECT_GE(free_start.coefficients[i].standard_error, rest.coefficients[i].standard_error * (1.0 - 1e-9));
  EXPECT_FALSE(rest.coefficients[0].estimated);
  EXPECT_EQ(rest.coefficients[0].standard_error, 0.0);
}

TEST(ExperimentDesign, SimulatedRecordHasThePlannedNoise) {
  const ExperimentPlan plan = test::prbs_plan(0.01);
  const SampledRecord clean = simulate_experiment(
      test::paper_plant(),
      {.input = plan.input, .duration_s = plan.duration_s, .rest_s = plan.rest_s, .noise_fraction_of_peak = 0.0}, 1);
  const SampledRecord noisy = simulate_experiment(test::paper_plant(), plan, 1);
  EXPECT_EQ(noisy.u, clean.u);
  double sum = 0.0;
  for (std::size_t k = 0; k < clean.size(); ++k) sum += (noisy.y[k] - clean.y[k]) * (noisy.y[k] - clean.y[k]);
  const double sigma = std::sqrt(sum / static_cast<double>(clean.size()));
  const double planned = planned_noise_std(test::paper_plant(), plan);
  EXPECT_NEAR(planned, 0.01 * test::peak(clean.y), 1e-15);
  EXPECT_NEAR(sigma, planned, 4.0 * planned / std::sqrt(2.0 * static_cast<double>(clean.size())));
  EXPECT_EQ(simulate_experiment(test::paper_plant(), plan, 1).y, noisy.y);  // reproducible
}

TEST(ExperimentDesign, RefusesBadPlans) {
  ExperimentPlan plan = test::unit_step_plan(0.01);
  plan.rest_s = 0.0;
  EXPECT_THAT(input_error_of([&] { (void)planned_input(plan); }), HasSubstr("plan.rest_s"));
  plan = test::unit_step_plan(0.01);
  plan.duration_s = 0.01;
  EXPECT_THAT(input_error_of([&] { (void)planned_input(plan); }), HasSubstr("plan.duration_s"));
  plan = test::unit_step_plan(0.0);
  EXPECT_THAT(input_error_of([&] { (void)design_experiment(test::paper_plant(), plan); }), HasSubstr("noise"));
  plan = test::unit_step_plan(0.01);
  plan.input.amplitude = 0.0;
  EXPECT_THAT(input_error_of([&] { (void)planned_input(plan); }), HasSubstr("plan.input.amplitude"));
  EXPECT_THAT(input_error_of([] {
                (void)design_experiment({.a1 = -1.0, .a2 = 1.0, .b0 = 1.0}, test::unit_step_plan(0.01));
              }),
              HasSubstr("nominal"));
}

}  // namespace
}  // namespace fsmc::identification
