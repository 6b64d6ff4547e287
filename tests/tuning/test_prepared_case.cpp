#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "fsmc/core/errors.hpp"
#include "fsmc/tuning/prepared_case.hpp"
#include "support/input_error.hpp"
#include "tuning_fixture.hpp"

namespace fsmc::tuning {
namespace {

using ::testing::HasSubstr;

TEST(PreparedCase, RunsEveryLegExactlyAsCoreSimulatesTheRobot) {
  const Scenario s = test::short_scenario();
  const PreparedCase prepared({.scenario = s});
  for (ControllerKind kind : all_controller_kinds) {
    const Trace expected = run(s, kind).trace;
    const auto controller = prepared.make_controller(kind, s.gains);
    for (int leg = 0; leg < 3; ++leg) {
      LegTrace trace;
      prepared.simulate_leg(leg, *controller, trace);
      const LegTrace& e = expected.legs[static_cast<std::size_t>(leg)];
      EXPECT_EQ(trace.position, e.position) << to_string(kind) << " leg " << leg + 1;
      EXPECT_EQ(trace.u, e.u) << to_string(kind) << " leg " << leg + 1;
      EXPECT_EQ(trace.surface, e.surface);
      EXPECT_EQ(trace.error, e.error);
    }
  }
}

TEST(PreparedCase, TaskErrorIsTheEndPointErrorCoreComputes) {
  const Scenario s = test::short_scenario();
  const PreparedCase prepared({.scenario = s});
  const RunResult expected = run(s, ControllerKind::classic);
  std::array<LegTrace, 3> legs;
  const auto controller = prepared.make_controller(ControllerKind::classic, s.gains);
  for (int leg = 0; leg < 3; ++leg) prepared.simulate_leg(leg, *controller, legs[static_cast<std::size_t>(leg)]);
  std::vector<double> task;
  prepared.task_error_mm(legs, task);
  const ErrorMetrics m = error_metrics(task, s.simulation.sample_time_s);
  EXPECT_EQ(m.iae, expected.metrics.task_mm->iae);
  EXPECT_EQ(m.max_abs_error, expected.metrics.task_mm->max_abs_error);
  // A caller's mistake, not the user's: a logic error.
  EXPECT_THAT(test::logic_error_of([&] { prepared.task_error_mm({}, task); }), HasSubstr("every leg's trace"));
}

TEST(PreparedCase, MeasurementNoiseIsGaussianWithTheGivenDeviationsAndItsOwnPerLeg) {
  const MeasurementNoise noise{.position_rad = 1e-3, .velocity_rad_s = 2e-2, .acceleration_rad_s2 = 0.5, .seed = 11};
  const PreparedCase prepared({.scenario = test::short_scenario(), .noise = noise});
  const Eigen::Vector3d sigma(1e-3, 2e-2, 0.5);
  for (int leg = 0; leg < 3; ++leg) {
    const auto& samples = prepared.noise(leg);
    ASSERT_EQ(samples.size(), prepared.samples());
    const double n = static_cast<double>(samples.size());
    for (int i = 0; i < 3; ++i) {
      double mean = 0.0, square = 0.0;
      for (const Eigen::Vector3d& v : samples) {
        mean += v[i] / n;
        square += v[i] * v[i] / n;
      }
      // 1301 draws: the mean is within 4 standard errors of 0, the deviation within 10 %.
      EXPECT_LT(std::abs(mean), 4.0 * sigma[i] / std::sqrt(n)) << "leg " << leg << " component " << i;
      EXPECT_NEAR(std::sqrt(square), sigma[i], 0.1 * sigma[i]) << "leg " << leg << " component " << i;
    }
  }
  EXPECT_NE(prepared.noise(0)[5], prepared.noise(1)[5]);
  const PreparedCase again({.scenario = test::short_scenario(), .noise = noise});
  EXPECT_EQ(again.noise(2)[100], prepared.noise(2)[100]);
  const PreparedCase quiet({.scenario = test::short_scenario()});
  EXPECT_TRUE(quiet.noise(0).empty());
}

TEST(PreparedCase, NoiseReachesTheControllerButNotThePlant) {
  const Scenario s = test::short_scenario();
  const PreparedCase clean({.scenario = s});
  const PreparedCase noisy({.scenario = s, .noise = {.position_rad = 1e-6, .seed = 3}});
  const auto controller = clean.make_controller(ControllerKind::pid, s.gains);
  LegTrace a, b;
  clean.simulate_leg(0, *controller, a);
  noisy.simulate_leg(0, *controller, b);
  // The first command already reacts to the noise; the first state is the true one in both.
  EXPECT_EQ(a.position[0], b.position[0]);
  EXPECT_EQ(a.error[0], b.error[0]);
  EXPECT_NE(a.u[0], b.u[0]);
  // PID: u = -(kp e + ...); at sample 0 the integral is 0, so the difference is kp times the noise.
  EXPECT_NEAR(b.u[0] - a.u[0], -s.gains.pid.kp * noisy.noise(0)[0][0], 1e-12);
}

TEST(PreparedCase, ReportsDivergenceLikeTheCoreLoopAndRejectsBadInput) {
  Scenario s = test::short_scenario();
  s.simulation.u_max_v = std::numeric_limits<double>::infinity();
  s.gains.classic.k = 5.0;  // far beyond the discrete stability limit 2 / (b0 h)
  const PreparedCase prepared({.scenario = s});
  const auto controller = prepared.make_controller(ControllerKind::classic, s.gains);
  LegTrace trace;
  try {
    prepared.simulate_leg(1, *controller, trace);
    FAIL() << "expected a divergence";
  } catch (const SimulationDiverged& e) {
    EXPECT_EQ(e.leg(), 2);
    EXPECT_THAT(e.what(), HasSubstr("leg 2 diverged at t = "));
  }
  EXPECT_THAT(test::logic_error_of([&] { prepared.simulate_leg(3, *controller, trace); }), HasSubstr("outside 0..2"));
  Scenario bad = test::short_scenario();
  bad.task_motion().duration_s = -1.0;
  EXPECT_THAT(test::input_error_of([&] { (void)PreparedCase({.name = "odd", .scenario = bad}); }),
              HasSubstr("tuning case 'odd': "));
  EXPECT_THAT(test::input_error_of([&] {
                (void)PreparedCase({.scenario = test::short_scenario(), .noise = {.position_rad = -1.0}});
              }),
              HasSubstr("noise.position_rad"));
}

}  // namespace
}  // namespace fsmc::tuning
