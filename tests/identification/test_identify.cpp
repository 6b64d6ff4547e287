// identify_third_order against the acceptance cases (each a record of the paper's servo
// made by the exact discretisation, so the truth is known), and the result's bookkeeping.
#include "support/enum_table_checks.hpp"
#include "fsmc/identification/identify.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "fsmc/identification/experiment_design.hpp"
#include "identification_fixture.hpp"
#include "support/input_error.hpp"

namespace fsmc::identification {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;
using test::input_error_of;
using test::relative_error;

void expect_coefficients_within(const IdentificationResult& r, const ThirdOrderPlant& truth, double tolerance) {
  const ThirdOrderPlant fitted = r.plant();
  EXPECT_LT(relative_error(fitted.a1, truth.a1), tolerance) << r.brief_report();
  EXPECT_LT(relative_error(fitted.a2, truth.a2), tolerance) << r.brief_report();
  EXPECT_LT(relative_error(fitted.b0, truth.b0), tolerance) << r.brief_report();
}

TEST(Identify, NoiseFreeStepFromTheAutomaticEstimateIsExact) {
  const ThirdOrderPlant truth = test::paper_plant();
  const SampledRecord data = simulate_experiment(truth, test::unit_step_plan(0.0), 1);
  const IdentificationResult r = identify_third_order(data);
  ASSERT_TRUE(r.converged()) << r.message;
  expect_coefficients_within(r, truth, 1e-6);
  EXPECT_EQ(r.plant().a0, 0.0);
  EXPECT_GT(r.fit_percent, 99.99);
  EXPECT_THAT(r.start.method, HasSubstr("state-variable filter"));
}

TEST(Identify, NoiseFreeStepFromAGuessFiveTimesOffIsExact) {
  const ThirdOrderPlant truth = test::paper_plant();
  const SampledRecord data = simulate_experiment(truth, test::unit_step_plan(0.0), 1);
  const std::vector<std::array<double, 3>> factors = {{5, 5, 5}, {0.2, 0.2, 0.2}, {5, 0.2, 5}, {0.2, 5, 0.2}};
  for (const auto& [f1, f2, f0] : factors) {
    const ThirdOrderPlant guess{.a1 = truth.a1 * f1, .a2 = truth.a2 * f2, .b0 = truth.b0 * f0};
    const IdentificationResult r = identify_third_order(data, {.initial_plant = guess});
    ASSERT_TRUE(r.converged()) << r.message << " from " << guess.to_string();
    expect_coefficients_within(r, truth, 1e-6);
    EXPECT_GT(r.fit_percent, 99.99);
    EXPECT_EQ(r.start.method, "given plant");
    EXPECT_EQ(r.start.plant.a1, guess.a1);
  }
}

TEST(Identify, NoisyStepDeterminesTheCombinationsAndWarnsAboutTheCoefficients) {
  // 1 % noise (of the peak |y|) on a unit step: the Cramer-Rao bound on each coefficient is ~385 %,
  // on b0/a1 0.11 % and on a2/a1 16 % (see experiment_design.hpp). So b0/a1 is held to the
  // issue's 1 %, a2/a1 to three of its own bounds (1 % would be a 1-in-16 chance, not a property).
  const ThirdOrderPlant truth = test::paper_plant();
  const ExperimentPlan plan = test::unit_step_plan(0.01);
  const ExperimentDesign bound = design_experiment(truth, plan);
  const IdentificationResult r = identify_third_order(simulate_experiment(truth, plan, 2024));
  ASSERT_TRUE(r.converged()) << r.message;
  ASSERT_THAT(r.combinations, SizeIs(2));
  EXPECT_EQ(r.combinations[0].name, "velocity_gain");
  EXPECT_LT(relative_error(r.combinations[0].value, truth.b0 / truth.a1), 0.01) << r.brief_report();
  EXPECT_LT(std::abs(r.combinations[1].value - truth.a2 / truth.a1), 3.0 * bound.combinations[1].standard_error)
      << r.brief_report();
  // The reported standard errors of the combinations are finite and near their bounds.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(r.combinations[i].standard_error, 0.3 * bound.combinations[i].standard_error);
    EXPECT_LT(r.combinations[i].standard_error, 3.0 * bound.combinations[i].standard_error);
  }
  ASSERT_THAT(r.warnings, SizeIs(1));
  EXPECT_THAT(r.warnings[0], AllOf(HasSubstr("do not determine a1, a2 and b0"), HasSubstr("velocity_gain b0/a1"),
                                   HasSubstr("PRBS"), HasSubstr("chirp")));
}

TEST(Identify, PrbsWithSmallNoiseDeterminesEveryCoefficient) {
  const ThirdOrderPlant truth = test::paper_plant();
  const IdentificationResult r = identify_third_order(simulate_experiment(truth, test::prbs_plan(0.001), 7));
  ASSERT_TRUE(r.converged()) << r.message;
  expect_coefficients_within(r, truth, 0.01);
  EXPECT_THAT(r.warnings, IsEmpty());
  for (const CoefficientEstimate& c : r.coefficients) {
    if (c.estimated) {
      EXPECT_LT(c.relative_standard_error(), 0.01) << c.name;
    }
  }
}

TEST(Identify, PrbsFromAnInitialStateEstimatesIt) {
  const ThirdOrderPlant truth = test::paper_plant();
  const ExperimentPlan plan = test::prbs_plan(0.001);
  const std::vector<double> u = planned_input(plan);
  const Eigen::Vector3d x0(0.01, 0.5, -20.0);
  std::vector<double> y = simulate_output(truth, 1e-3, u, x0);
  const double sigma = 0.001 * test::peak(simulate_output(truth, 1e-3, u));  // the noise of the rest case
  add_noise(y, sigma, 8);
  const IdentificationResult r =
      identify_third_order(make_sampled_record(1e-3, u, y), {.estimate_initial_state = true});
  ASSERT_TRUE(r.converged()) << r.message;
  expect_coefficients_within(r, truth, 0.01);
  for (Eigen::Index i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(r.initial_state(i) - x0(i)), 4.0 * r.initial_state_standard_errors(i)) << i;
  EXPECT_THAT(r.parameter_names, testing::ElementsAre("a1", "a2", "b0", "y(0)", "y'(0)", "y''(0)"));
  // Fitted as if at rest, the same record is badly fitted.
  EXPECT_LT(identify_third_order(make_sampled_record(1e-3, u, y)).fit_percent, r.fit_percent - 1.0);
}

TEST(Identify, PrbsWithAThreeSampleDelayFindsTheDelay) {
  const ThirdOrderPlant truth = test::paper_plant();
  const ExperimentPlan plan = test::prbs_plan(0.001);
  const std::vector<double> u = planned_input(plan);
  std::vector<double> y = simulate_output(truth, 1e-3, u, Eigen::Vector3d::Zero(), 3);
  add_noise(y, 0.001 * test::peak(y), 9);
  const SampledRecord data = make_sampled_record(1e-3, u, y);
  const IdentificationResult r = identify_third_order(data, {.estimate_delay = true});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_EQ(r.delay_samples(), 3u);
  expect_coefficients_within(r, truth, 0.01);
  EXPECT_GE(r.fits, 4);  // 0, 1, 2, 3 and the two that fit worse
  // A known delay gives the same fit in one solver run.
  const IdentificationResult known = identify_third_order(data, {.delay_samples = 3});
  EXPECT_EQ(known.fits, 1);
  EXPECT_NEAR(known.plant().a1, r.plant().a1, 1e-6 * truth.a1);
}

TEST(Identify, RobustLossKeepsOutliersFromMovingTheCoefficients) {
  const ThirdOrderPlant truth = test::paper_plant();
  SampledRecord data = simulate_experiment(truth, test::prbs_plan(0.001), 10);
  const double spike = 0.3 * test::peak(data.y);
  for (const std::size_t k : {150, 420, 777, 1200, 1650}) data.y[k] += (k % 2 ? spike : -spike);
  const IdentificationResult plain = identify_third_order(data);
  // The test bites: least squares is dragged away by the five samples.
  EXPECT_GT(relative_error(plain.plant().a2, truth.a2), 0.02) << plain.brief_report();
  for (const RobustLoss loss : {RobustLoss::huber, RobustLoss::cauchy}) {
    const IdentificationResult r = identify_third_order(data, {.loss = loss});
    ASSERT_TRUE(r.converged()) << r.message;
    expect_coefficients_within(r, truth, 0.02);
    EXPECT_EQ(r.fits, 2);  // least squares, then the robust stage
    EXPECT_GT(r.loss_scale_rad, 0.0);
    // The noise estimate is the inliers' (0.1 % of the peak), not inflated by the spikes.
    EXPECT_LT(r.noise_std_rad, 2.0 * 0.001 * test::peak(simulate_output(truth, 1e-3, data.u)));
  }
}

TEST(Identify, FreeA0IsEstimated) {
  const ExperimentPlan plan{.input = {.kind = InputKind::prbs, .clock_period_s = 0.5},
                            .duration_s = 30.0,
                            .sample_time_s = 0.02,
                            .rest_s = 0.02,
                            .noise_fraction_of_peak = 0.0};
  const IdentificationResult r =
      identify_third_order(simulate_experiment(test::moderate_plant, plan, 1), {.a0 = A0Mode::free});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LT(relative_error(r.plant().a0, 13.0), 1e-6);
  expect_coefficients_within(r, test::moderate_plant, 1e-6);
  EXPECT_EQ(r.combinations[0].name, "dc_gain");
  EXPECT_NEAR(r.combinations[0].value, 2.0 / 13.0, 1e-6);
}

TEST(Identify, CeresCovarianceAgreesWithTheJacobians) {
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::prbs_plan(0.001), 11);
  // The two computations of (J^T J)^-1, compared through sigma^2 (J^T J)^-1 (the sandwich of the
  // coloured standard errors multiplies their ~1e-10 difference by J^T J's condition number).
  const IdentificationResult ours =
      identify_third_order(data, {.estimate_initial_state = true, .standard_errors = StandardErrors::white});
  const IdentificationResult ceres = identify_third_order(
      data, {.estimate_initial_state = true, .covariance = CovarianceMethod::ceres, .standard_errors = StandardErrors::white});
  for (std::size_t i = 1; i < 4; ++i)
    EXPECT_NEAR(ours.coefficients[i].standard_error, ceres.coefficients[i].standard_error,
                1e-6 * ours.coefficients[i].standard_error);
  EXPECT_NEAR((ours.correlation - ceres.correlation).cwiseAbs().maxCoeff(), 0.0, 1e-6);
}

TEST(Identify, FitFiguresAreThoseOfTheFittedOutput) {
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::prbs_plan(0.01), 12);
  const IdentificationResult r = identify_third_order(data);
  ASSERT_EQ(r.fitted_output.size(), data.size());
  const std::vector<double> again = simulate_output(r.plant(), data.sample_time_s(), data.u);
  double ssr = 0.0, sst = 0.0;
  const double mean = std::accumulate(data.y.begin(), data.y.end(), 0.0) / static_cast<double>(data.size());
  for (std::size_t k = 0; k < data.size(); ++k) {
    EXPECT_NEAR(r.fitted_output[k], again[k], 1e-12 * test::peak(again));
    ssr += (again[k] - data.y[k]) * (again[k] - data.y[k]);
    sst += (data.y[k] - mean) * (data.y[k] - mean);
  }
  EXPECT_NEAR(r.fit_percent, 100.0 * (1.0 - std::sqrt(ssr / sst)), 1e-9);
  EXPECT_NEAR(r.residual_rms_rad, std::sqrt(ssr / static_cast<double>(data.size())), 1e-12);
  EXPECT_NEAR(r.noise_std_rad, std::sqrt(ssr / static_cast<double>(data.size() - 3)), 1e-12);
  // The correlation matrix is one of a covariance: unit diagonal, symmetric, entries within [-1, 1].
  ASSERT_EQ(r.correlation.rows(), 3);
  EXPECT_NEAR((r.correlation - r.correlation.transpose()).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(r.correlation(i, i), 1.0, 1e-12);
  EXPECT_LE(r.correlation.cwiseAbs().maxCoeff(), 1.0 + 1e-12);
}

TEST(Identify, TooFewIterationsEndsAsTheIterationBudgetWithCeresMessage) {
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::unit_step_plan(0.001), 3);
  const IdentificationResult r = identify_third_order(data, {.max_iterations = 1});
  EXPECT_EQ(r.termination, TerminationType::budget_reached);
  EXPECT_EQ(r.budget(), Budget::iterations);
  EXPECT_FALSE(r.converged());
  EXPECT_THAT(r.message, HasSubstr("Maximum number of iterations"));
  EXPECT_THAT(r.brief_report(), HasSubstr("solver: budget_reached (iterations) after"));
}

TEST(Identify, AResultNobodyFinishedIsAFailure) {
  const IdentificationResult r;
  EXPECT_EQ(r.termination, TerminationType::failure);
  EXPECT_FALSE(r.converged());
}

TEST(Identify, BriefReportShowsTheCoefficientsTheSolverAndTheWarnings) {
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::unit_step_plan(0.01), 5);
  const IdentificationResult r = identify_third_order(data);
  const std::string report = r.brief_report();
  for (const char* text : {"a0   = 0", "(fixed)", "a1   =", "velocity_gain b0/a1", "lag a2/a1", "poles (rad/s)",
                           "fit ", "solver: converged", "warning: "})
    EXPECT_THAT(report, HasSubstr(text));
}

TEST(Identify, RefusesBadOptionsAndBadData) {
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::unit_step_plan(0.0), 1);
  EXPECT_THAT(input_error_of([&] { (void)identify_third_order(data, {.max_iterations = 0}); }),
              HasSubstr("max_iterations"));
  EXPECT_THAT(input_error_of([&] { (void)identify_third_order(data, {.loss_scale_rad = -1.0}); }),
              HasSubstr("loss_scale_rad"));
  EXPECT_THAT(input_error_of([&] {
                (void)identify_third_order(data, {.initial_plant = ThirdOrderPlant{.a1 = -5, .a2 = 1, .b0 = 1}});
              }),
              HasSubstr("initial_plant"));
  SampledRecord bad = data;
  bad.y[12] = std::nan("");
  EXPECT_THAT(input_error_of([&] { (void)identify_third_order(bad); }), HasSubstr("data.y[12]"));
  validate(IdentificationOptions{});
  EXPECT_EQ(input_error_of([] { validate(IdentificationOptions{.function_tolerance = -1}, "fit"); }),
            "fit.function_tolerance must be finite and >= 0, got -1");
  EXPECT_THAT(input_error_of([] { validate(IdentificationOptions{.max_iterations = 0}); }),
              HasSubstr("options.max_iterations must be >= 1, got 0"));
}

TEST(Identify, LossNamesRoundTrip) {
  test::check_enum_table<RobustLoss>();
  test::check_enum_table<ModelOrder>();
  test::check_enum_table<TerminationType>();
  test::check_enum_table<Budget>();
  test::check_enum_table<CovarianceMethod>();
  test::check_enum_table<StandardErrors>();
  EXPECT_THAT(input_error_of([] { (void)parse_enum<RobustLoss>("l1", "--robust"); }), HasSubstr("--robust"));
}

}  // namespace
}  // namespace fsmc::identification
