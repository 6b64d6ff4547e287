// identify() on records as they come (every record made here by the exact simulation of a known
// model, so the truth is known): a step applied at the first sample, event-driven times, a speed
// output, a dead zone, a fractional delay, a record whose automatic start fails (the restart), a
// cost too flat for the tolerances (the stall), and the warnings a user must hear.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "identification_fixture.hpp"

namespace fsmc::identification {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;
using test::relative_error;

std::vector<double> uniform_times(std::size_t n, double h) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * h;
  return t;
}

//! The record of `model` at the times t for the inputs u, with Gaussian noise of `fraction` of
//! the peak |y|.
SampledRecord record_of(const ServoModel& model, std::vector<double> t, std::vector<double> u, double fraction,
                        std::uint64_t seed, OutputKind output = OutputKind::angle,
                        const Eigen::Vector3d& x0 = Eigen::Vector3d::Zero()) {
  std::vector<double> y = simulate_servo(model, t, u, output, x0);
  add_noise(y, fraction * test::peak(y), seed);
  return {.t = std::move(t), .u = std::move(u), .y = std::move(y)};
}

std::vector<double> prbs(std::size_t n, double h, double clock_s, std::uint64_t seed = 1) {
  return make_input({.kind = InputKind::prbs, .clock_period_s = clock_s, .seed = seed}, n, h);
}

bool any_warning_has(const IdentificationResult& r, const std::string& text) {
  for (const std::string& w : r.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(IdentifyRecords, AStepAppliedAtTheFirstSampleIsAStepFromRest) {
  // 12 V from the very first sample, 1 kHz: what a logger started with the step records.
  const ThirdOrderPlant truth = test::paper_plant();
  const SampledRecord clean =
      record_of(servo_model_of(truth), uniform_times(1000, 1e-3), std::vector<double>(1000, 12.0), 0.0, 1);
  const IdentificationResult r = identify_third_order(clean);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LT(relative_error(r.plant().a1, truth.a1), 1e-6) << r.brief_report();
  EXPECT_LT(relative_error(r.plant().a2, truth.a2), 1e-6);
  EXPECT_LT(relative_error(r.plant().b0, truth.b0), 1e-6);
  EXPECT_THAT(r.brief_report(), HasSubstr("initial state: at rest, u = 0 before the first sample"));
  // With 1 % noise the step determines the combinations only, and says so.
  const SampledRecord noisy =
      record_of(servo_model_of(truth), uniform_times(1000, 1e-3), std::vector<double>(1000, 12.0), 0.01, 2);
  const IdentificationResult n = identify_third_order(noisy);
  ASSERT_TRUE(n.converged()) << n.message;
  EXPECT_LT(relative_error(n.combinations[0].value, truth.b0 / truth.a1), 0.01) << n.brief_report();
  EXPECT_THAT(n.identifiability, AllOf(HasSubstr("does not determine a1, a2 and b0 apart"),
                                       HasSubstr("only the combination"), HasSubstr("velocity_gain b0/a1")));
}

TEST(IdentifyRecords, EventDrivenTimesAreFittedExactly) {
  // An encoder logged at irregular instants (0.3 to 1.7 ms apart), the input held between them.
  const ThirdOrderPlant truth = test::paper_plant();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> gap(0.3e-3, 1.7e-3);
  std::vector<double> t = {0.0};
  while (t.size() < 1500) t.push_back(t.back() + gap(rng));
  std::vector<double> u(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) u[k] = std::fmod(t[k], 0.02) < 0.01 ? 1.0 : -1.0;  // a 50 Hz square
  const SampledRecord data = record_of(servo_model_of(truth), t, u, 0.0, 1);
  ASSERT_FALSE(data.uniformly_sampled());
  const IdentificationResult r = identify_third_order(data);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LT(relative_error(r.plant().a1, truth.a1), 1e-6) << r.brief_report();
  EXPECT_LT(relative_error(r.plant().a2, truth.a2), 1e-6);
  EXPECT_LT(relative_error(r.plant().b0, truth.b0), 1e-6);
  EXPECT_FALSE(r.uniformly_sampled);
  EXPECT_GT(r.distinct_intervals, 100u);
  EXPECT_THAT(r.brief_report(), HasSubstr("irregular"));
}

TEST(IdentifyRecords, ASpeedRecordIsFittedAsTheAngleModelsDerivative) {
  // K/(s(tau s + 1)) seen by a tachometer: K/(tau s + 1), K = 2 rad/s per V, tau = 50 ms.
  const ServoModel truth{.order = ModelOrder::first, .a1 = 20.0, .b0 = 40.0};
  const SampledRecord data =
      record_of(truth, uniform_times(2000, 2e-3), prbs(2000, 2e-3, 0.04), 0.005, 4, OutputKind::speed);
  const IdentificationResult r = identify(data, {.order = ModelOrder::first, .output = OutputKind::speed});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LT(relative_error(r.model.a1, 20.0), 0.01) << r.brief_report();
  EXPECT_LT(relative_error(r.model.b0, 40.0), 0.01);
  ASSERT_EQ(r.combinations.size(), 2u);
  EXPECT_EQ(r.combinations[1].name, "time_constant");
  EXPECT_NEAR(r.combinations[1].value, 0.05, 5e-4);
  EXPECT_THAT(r.brief_report(), HasSubstr("y is the speed (rad/s)"));
  // The same record read as an angle fits badly, and the warning says why.
  const IdentificationResult as_angle = identify(data, {.order = ModelOrder::first});
  EXPECT_LT(as_angle.fit_percent, 80.0);
  EXPECT_TRUE(any_warning_has(as_angle, "looks like a speed")) << as_angle.brief_report();
}

TEST(IdentifyRecords, ThePaperServosSpeedRecordGivesItsCoefficients) {
  const ThirdOrderPlant truth = test::paper_plant();
  const SampledRecord data =
      record_of(servo_model_of(truth), uniform_times(2000, 1e-3), prbs(2000, 1e-3, 5e-3), 0.001, 6, OutputKind::speed);
  const IdentificationResult r = identify_third_order(data, {.output = OutputKind::speed});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LT(relative_error(r.plant().a1, truth.a1), 0.01) << r.brief_report();
  EXPECT_LT(relative_error(r.plant().a2, truth.a2), 0.01);
  EXPECT_LT(relative_error(r.plant().b0, truth.b0), 0.01);
}

TEST(IdentifyRecords, ADeadZoneIsEstimatedAndLeftOutBiasesTheGain) {
  // Steps of several amplitudes, both signs: a dead zone of 0.2 V cuts each by the same 0.2 V,
  // which no gain can imitate (a +-A PRBS could not tell the zone from the gain).
  const ServoModel truth{.order = ModelOrder::first, .a1 = 20.0, .b0 = 40.0, .dead_zone_v = 0.2};
  const std::size_t n = 3000;
  std::vector<double> u(n);
  const double levels[] = {0.5, -1.0, 1.5, -0.35, 2.0, -2.0, 0.8, -0.6, 1.2, 0.3};
  for (std::size_t k = 0; k < n; ++k) u[k] = levels[(k / 150) % 10];
  const SampledRecord data = record_of(truth, uniform_times(n, 2e-3), u, 0.002, 7);
  const IdentificationResult r = identify(data, {.order = ModelOrder::first, .estimate_dead_zone = true});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(r.model.dead_zone_v, 0.2, 0.01) << r.brief_report();
  EXPECT_LT(relative_error(r.combinations[0].value, 2.0), 0.01);  // K = b0/a1
  EXPECT_GT(r.dead_zone_standard_error, 0.0);
  const IdentificationResult linear = identify(data, {.order = ModelOrder::first});
  EXPECT_GT(relative_error(linear.combinations[0].value, 2.0), 0.05) << linear.brief_report();
}

TEST(IdentifyRecords, AFractionalDelayIsFoundToAFewPercentOfASample) {
  const ThirdOrderPlant truth = test::paper_plant();
  ServoModel delayed = servo_model_of(truth);
  delayed.delay_s = 2.4e-3;  // 2.4 samples
  const SampledRecord data = record_of(delayed, uniform_times(2000, 1e-3), prbs(2000, 1e-3, 5e-3), 0.001, 8);
  const IdentificationResult r = identify_third_order(data, {.estimate_delay = true, .fractional_delay = true});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_NEAR(r.model.delay_s, 2.4e-3, 0.05e-3) << r.brief_report();
  EXPECT_EQ(r.delay_samples(), 2u);
  EXPECT_LT(relative_error(r.plant().a1, truth.a1), 0.01);
  // A known fractional delay: the same fit in one run.
  const IdentificationResult known = identify_third_order(data, {.delay_s = 2.4e-3});
  EXPECT_EQ(known.fits, 1);
  EXPECT_LT(relative_error(known.plant().a1, truth.a1), 0.01);
}

TEST(IdentifyRecords, AStartThatFailsIsRestartedFromOtherEstimates) {
  // A speed record of a lightly damped resonance near 1000 rad/s (zeta = 0.01): the
  // state-variable filter finds no candidate in the servo family, and the fit from its fallback
  // stays at 0 %. The restart (ARX here) reaches the fit the truth itself has.
  const double w = 1000.0, zeta = 0.01;
  const ThirdOrderPlant truth{.a0 = 0.0, .a1 = w * w, .a2 = 2.0 * zeta * w, .b0 = 400.0 * w * w};
  const SampledRecord data = record_of(servo_model_of(truth), uniform_times(2001, 1e-3),
                                       planned_input(test::prbs_plan(0.0)), 0.01, 1, OutputKind::speed);
  IdentificationOptions options{.output = OutputKind::speed};
  options.restart = false;
  const IdentificationResult once = identify_third_order(data, options);
  EXPECT_LT(once.fit_percent, 10.0) << "the case no longer needs the restart: " << once.brief_report();
  options.restart = true;
  const IdentificationResult r = identify_third_order(data, options);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_GE(r.restarts, 1);
  EXPECT_GT(r.fit_percent, 95.0) << r.brief_report();
  EXPECT_LT(relative_error(r.plant().a1, truth.a1), 0.01);
  EXPECT_LT(relative_error(r.plant().a2, truth.a2), 0.05);
  EXPECT_THAT(r.start.method, HasSubstr("restart"));
}

TEST(IdentifyRecords, ACostTooFlatForTheTolerancesEndsAsConvergedNotAfterThousandsOfIterations) {
  // Poles at 2.9 and 1940 rad/s sampled at 1 kHz with the initial state estimated: the fast pole
  // is half a sample, and the cost is flat along it to 1e-6. Without the stall test this ran
  // out of 2000 iterations (the "did not converge at 200, 500 and 2000").
  const double slow = 2.94, fast = 1940.0;
  const ThirdOrderPlant truth{.a0 = 0.0, .a1 = slow * fast, .a2 = slow + fast, .b0 = slow * fast};
  const ExperimentPlan plan{.input = {.kind = InputKind::prbs, .clock_period_s = 2e-3, .seed = 251},
                            .duration_s = 2.0, .sample_time_s = 1e-3, .rest_s = 0.01};
  const SampledRecord data = record_of(servo_model_of(truth), uniform_times(2001, 1e-3), planned_input(plan), 0.005,
                                       251, OutputKind::angle, Eigen::Vector3d(0.05, 0.3, 0.0));
  const IdentificationResult r = identify_third_order(data, {.estimate_initial_state = true, .max_iterations = 2000});
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_LT(r.iterations, 500);
  EXPECT_THAT(r.message, HasSubstr("less than a tenth of the noise variance"));
  EXPECT_LT(relative_error(r.combinations[0].value, truth.b0 / truth.a1), 0.01);  // the slow part is determined
}

TEST(IdentifyRecords, WarnsAboutAPoorFitADelayAtItsLimitAndAStartNoPlantAtRestHas) {
  const ThirdOrderPlant truth = test::paper_plant();
  ServoModel delayed = servo_model_of(truth);
  delayed.delay_s = 6e-3;
  const SampledRecord late = record_of(delayed, uniform_times(2000, 1e-3), prbs(2000, 1e-3, 5e-3), 0.001, 9);
  const IdentificationResult limited = identify_third_order(late, {.estimate_delay = true, .max_delay_samples = 3});
  EXPECT_EQ(limited.delay_samples(), 3u);
  EXPECT_TRUE(any_warning_has(limited, "at the search limit")) << limited.brief_report();

  // Noise four times the signal: a fit far below 80 %.
  const SampledRecord noisy =
      record_of(servo_model_of(truth), uniform_times(1000, 1e-3), prbs(1000, 1e-3, 5e-3), 4.0, 10);
  const IdentificationResult poor = identify_third_order(noisy);
  EXPECT_LT(poor.fit_percent, 80.0);
  EXPECT_TRUE(any_warning_has(poor, "The fit is only")) << poor.brief_report();

  // A record that starts at 0.5 rad, fitted as if the plant rested at 0.
  SampledRecord offset = record_of(servo_model_of(truth), uniform_times(1000, 1e-3), prbs(1000, 1e-3, 5e-3), 0.001, 11);
  for (double& y : offset.y) y += 0.5;
  EXPECT_TRUE(any_warning_has(identify_third_order(offset), "starts at y = 0.5"));

  // Moving at 5 rad/s at the first sample, where +-1 V can drive it to 0.025 rad/s at most.
  const SampledRecord moving = record_of(servo_model_of(truth), uniform_times(2000, 1e-3), prbs(2000, 1e-3, 5e-3),
                                         0.001, 12, OutputKind::angle, Eigen::Vector3d(0.0, 5.0, 0.0));
  const IdentificationResult impossible = identify_third_order(moving, {.estimate_initial_state = true});
  EXPECT_NEAR(impossible.initial_state(1), 5.0, 0.1);
  EXPECT_TRUE(any_warning_has(impossible, "no plant at rest before the record can have it")) << impossible.brief_report();
  // A state the inputs can reach draws no such warning.
  const SampledRecord reachable = record_of(servo_model_of(truth), uniform_times(2000, 1e-3), prbs(2000, 1e-3, 5e-3),
                                            0.001, 12, OutputKind::angle, Eigen::Vector3d(0.0, 0.01, 0.0));
  EXPECT_FALSE(any_warning_has(identify_third_order(reachable, {.estimate_initial_state = true}), "no plant at rest"));
}

TEST(IdentifyRecords, TheChirpSuggestionStaysBelowTheSampleRate) {
  // a2 -> 0 made the lag a2/a1 ~1e-38 and the advice "a chirp up to about 2.2e+38 Hz".
  const ThirdOrderPlant runaway{.a0 = 0.0, .a1 = 1.2e5, .a2 = 1e-30, .b0 = 3000.0};
  const ExperimentDesign d = design_experiment(runaway, test::unit_step_plan(0.01));
  ASSERT_FALSE(d.warnings.empty());
  const std::string& w = d.warnings[0];
  const auto at = w.find("a chirp up to about ");
  ASSERT_NE(at, std::string::npos) << w;
  const double hz = std::stod(w.substr(at + 20));
  EXPECT_LE(hz, 500.0) << w;  // at most the Nyquist frequency of 1 kHz sampling
  EXPECT_GT(hz, 0.0);
}

}  // namespace
}  // namespace fsmc::identification
