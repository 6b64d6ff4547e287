// The automatic first guess: close to the truth on clean records of every structure the fit
// supports, in the servo family always, and honest about the error of its own simulation.
#include "fsmc/identification/initial_estimate.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fsmc/identification/experiment_design.hpp"
#include "identification_fixture.hpp"

namespace fsmc::identification {
namespace {

using test::relative_error;

void expect_close(const ThirdOrderPlant& estimate, const ThirdOrderPlant& truth, double tolerance) {
  EXPECT_LT(relative_error(estimate.a1, truth.a1), tolerance) << estimate.to_string();
  EXPECT_LT(relative_error(estimate.a2, truth.a2), tolerance) << estimate.to_string();
  EXPECT_LT(relative_error(estimate.b0, truth.b0), tolerance) << estimate.to_string();
}

TEST(InitialEstimate, CleanStepOfThePaperServoLandsWithinTwoPercent) {
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::unit_step_plan(0.0), 1);
  const InitialEstimate e = estimate_initial_plant(data, {});
  expect_close(e.plant, test::paper_plant(), 0.02);
  EXPECT_EQ(e.plant.a0, 0.0);
  EXPECT_GT(e.candidates, 0u);
  EXPECT_GT(e.filter_bandwidth_rad_s, 0.0);
}

TEST(InitialEstimate, CleanPrbsLandsWithinAFractionOfAPercent) {
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::prbs_plan(0.0), 1);
  expect_close(estimate_initial_plant(data, {}).plant, test::paper_plant(), 0.002);
}

TEST(InitialEstimate, FindsAFreeA0) {
  const ExperimentPlan plan{.input = {.kind = InputKind::prbs, .clock_period_s = 0.5},
                            .duration_s = 30.0,
                            .sample_time_s = 0.02,
                            .rest_s = 0.02,
                            .noise_fraction_of_peak = 0.0};
  const SampledRecord data = simulate_experiment(test::moderate_plant, plan, 1);
  const InitialEstimate e = estimate_initial_plant(data, {.a0 = A0Mode::free});
  expect_close(e.plant, test::moderate_plant, 0.002);
  EXPECT_LT(relative_error(e.plant.a0, test::moderate_plant.a0), 0.002);
}

TEST(InitialEstimate, EstimatesTheInitialStateOfARecordNotAtRest) {
  const ExperimentPlan plan = test::prbs_plan(0.0);
  const std::vector<double> u = planned_input(plan);
  const Eigen::Vector3d x0(0.01, 0.5, -20.0);
  const SampledRecord data = make_sampled_record(1e-3, u, simulate_output(test::paper_plant(), 1e-3, u, x0));
  const InitialEstimate e = estimate_initial_plant(data, {.estimate_initial_state = true});
  expect_close(e.plant, test::paper_plant(), 0.005);
  EXPECT_NEAR(e.initial_state(0), x0(0), 1e-3 * std::abs(x0(0)));
  EXPECT_NEAR(e.initial_state(1), x0(1), 1e-2 * std::abs(x0(1)));
  // Without the initial state in the model, the same record is fitted worse.
  const InitialEstimate at_rest = estimate_initial_plant(data, {});
  EXPECT_GT(at_rest.output_error_rms, 10.0 * e.output_error_rms);
}

TEST(InitialEstimate, ReportsTheRmsErrorOfItsOwnSimulation) {
  const SampledRecord data = simulate_experiment(test::paper_plant(), test::prbs_plan(0.01), 4);
  const InitialEstimate e = estimate_initial_plant(data, {});
  const std::vector<double> y = simulate_output(e.plant, data.sample_time_s(), data.u);
  double sum = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) sum += (y[k] - data.y[k]) * (y[k] - data.y[k]);
  EXPECT_NEAR(e.output_error_rms, std::sqrt(sum / static_cast<double>(y.size())), 1e-9 * e.output_error_rms);
}

TEST(InitialEstimate, StaysInTheServoFamilyOnPureNoise) {
  // A record with nothing of the plant in it: the guess is still usable by the fit (a1, a2 > 0).
  std::vector<double> u(400), y(400, 0.0);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = (k / 7) % 2 ? 1.0 : -1.0;
  add_noise(y, 1e-3, 9);
  const InitialEstimate e = estimate_initial_plant(make_sampled_record(1e-3, u, y), {});
  EXPECT_GT(e.plant.a1, 0.0);
  EXPECT_GT(e.plant.a2, 0.0);
  EXPECT_TRUE(std::isfinite(e.plant.b0));
  EXPECT_NE(e.plant.b0, 0.0);
}

TEST(InitialEstimate, UsesTheGivenDelay) {
  const ExperimentPlan plan = test::prbs_plan(0.0);
  const std::vector<double> u = planned_input(plan);
  const SampledRecord data =
      make_sampled_record(1e-3, u, simulate_output(test::paper_plant(), 1e-3, u, Eigen::Vector3d::Zero(), 4));
  const InitialEstimate delayed = estimate_initial_plant(data, {}, 4);
  expect_close(delayed.plant, test::paper_plant(), 0.002);
  EXPECT_LT(delayed.output_error_rms, 0.1 * estimate_initial_plant(data, {}, 0).output_error_rms);
}

}  // namespace
}  // namespace fsmc::identification
