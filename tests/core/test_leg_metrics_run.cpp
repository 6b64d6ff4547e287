// simulate_leg_metrics: the tuner's trace-free leg, which accumulates the metrics as it runs and
// calls the law directly (its concrete class found once per run). An equivalence test of two
// paths through our own code, not a check of the metrics' formulas (test_metrics.cpp checks
// those against closed forms): for every law, with measurement noise, a delay, an encoder and
// observer, and a divergence, it must give leg_metrics() of the trace simulate_leg writes, to the
// bit, and throw the same divergence.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/leg_metrics_run.hpp"
#include "fsmc/core/scenario.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

struct PaperLeg {
  Scenario scenario = Scenario::paper();
  ReferenceTable references =
      sample_references(ParallelRobot(scenario.geometry), scenario.motion, scenario.simulation.sample_time_s);
  DiscretePlant plant = DiscretePlant::discretise(scenario.plant, scenario.simulation.sample_time_s);
  DisturbanceSamples disturbance =
      sample_disturbance(scenario.disturbance, scenario.simulation.sample_time_s, references.time_s.size());
};

const PaperLeg& paper() {
  static const PaperLeg leg;
  return leg;
}

void expect_same(const LegMetrics& a, const LegMetrics& b) {
  EXPECT_EQ(a.error.iae, b.error.iae);
  EXPECT_EQ(a.error.ise, b.error.ise);
  EXPECT_EQ(a.error.itae, b.error.itae);
  EXPECT_EQ(a.error.rms, b.error.rms);
  EXPECT_EQ(a.error.max_abs_error, b.error.max_abs_error);
  EXPECT_EQ(a.chattering, b.chattering);
  EXPECT_EQ(a.energy, b.energy);
  EXPECT_EQ(a.peak_u, b.peak_u);
  EXPECT_EQ(a.saturated_fraction, b.saturated_fraction);
}

//! Both paths on leg `leg` (0-based) of the paper case under `options` and `noise`.
void expect_same_run(ControllerKind kind, const SimulationOptions& options, const std::vector<Eigen::Vector3d>& noise,
                     int leg = 0) {
  const PaperLeg& p = paper();
  const auto& reference = p.references.legs[static_cast<std::size_t>(leg)];
  const auto law = make_controller(kind, p.scenario);
  LegTrace trace;
  simulate_leg(p.plant, p.disturbance, *law, reference, options, leg + 1, trace, noise);
  const LegMetrics from_trace = leg_metrics(trace, p.plant.sample_time_s, options.u_max_v);
  const LegMetrics accumulated =
      simulate_leg_metrics(p.plant, p.disturbance, *law, reference, options, leg + 1, noise);
  SCOPED_TRACE(std::string(to_string(kind)));
  expect_same(accumulated, from_trace);
  EXPECT_GT(from_trace.error.iae, 0.0);
  EXPECT_GT(from_trace.chattering, 0.0);
}

TEST(SimulateLegMetrics, EveryLawGivesTheTracesMetricsToTheBit) {
  for (ControllerKind kind : all_controller_kinds) expect_same_run(kind, paper().scenario.simulation, {});
}

TEST(SimulateLegMetrics, WithNoiseADelayAndASaturatingLimit) {
  SimulationOptions options = paper().scenario.simulation;
  options.delay_samples = 2;
  options.u_max_v = 0.5;  // the paper's motion needs more: some samples sit at the limit
  const std::size_t n = paper().references.time_s.size();
  std::vector<Eigen::Vector3d> noise(n);
  for (std::size_t k = 0; k < n; ++k)
    noise[k] = Eigen::Vector3d(1e-6 * std::sin(0.37 * static_cast<double>(k)), 1e-4 * std::cos(0.11 * static_cast<double>(k)), 0.0);
  for (ControllerKind kind : all_controller_kinds) expect_same_run(kind, options, noise, 2);
}

TEST(SimulateLegMetrics, WithAnEncoderAndAnObserver) {
  SimulationOptions options = paper().scenario.simulation;
  options.sensing = PositionSensing{.quantisation_rad = 4.79e-5, .noise_rad = 1e-5, .seed = 3};
  for (ControllerKind kind : all_controller_kinds) expect_same_run(kind, options, {}, 1);
}

TEST(SimulateLegMetrics, ADivergenceIsReportedAsSimulateLegReportsIt) {
  const PaperLeg& p = paper();
  SimulationOptions options = p.scenario.simulation;
  options.divergence_limit_rad = 1e-9;  // reached within the first samples
  const auto law = make_controller(ControllerKind::classic, p.scenario);
  std::string from_trace, accumulated;
  double t_trace = -1.0, t_accumulated = -2.0;
  LegTrace trace;
  try {
    simulate_leg(p.plant, p.disturbance, *law, p.references.legs[0], options, 1, trace);
  } catch (const SimulationDiverged& e) {
    from_trace = e.what();
    t_trace = e.time_s();
  }
  try {
    (void)simulate_leg_metrics(p.plant, p.disturbance, *law, p.references.legs[0], options, 1);
  } catch (const SimulationDiverged& e) {
    accumulated = e.what();
    t_accumulated = e.time_s();
  }
  EXPECT_THAT(from_trace, ::testing::HasSubstr("leg 1 diverged"));
  EXPECT_EQ(accumulated, from_trace);
  EXPECT_EQ(t_accumulated, t_trace);
}

TEST(SimulateThreeLegsMetrics, EachLegAsItRunsAlone) {
  // The three legs run together, each with its own reference and noise, against each alone.
  const PaperLeg& p = paper();
  SimulationOptions options = p.scenario.simulation;
  options.delay_samples = 1;
  const std::size_t n = p.references.time_s.size();
  std::array<std::vector<Eigen::Vector3d>, 3> noise;
  noise[1].resize(n);
  for (std::size_t k = 0; k < n; ++k) noise[1][k] = Eigen::Vector3d(2e-6 * std::cos(0.23 * static_cast<double>(k)), 0.0, 0.0);
  for (ControllerKind kind : all_controller_kinds) {
    SCOPED_TRACE(std::string(to_string(kind)));
    const auto law = make_controller(kind, p.scenario);
    const std::array<std::unique_ptr<Controller>, 3> own{law->clone(), law->clone(), law->clone()};
    std::array<LegOfThree, 3> legs;
    for (std::size_t i = 0; i < 3; ++i)
      legs[i] = {.controller = own[i].get(), .reference = p.references.legs[i], .noise = noise[i],
                 .leg_number = static_cast<int>(i) + 1};
    const std::array<LegMetrics, 3> together = simulate_three_legs_metrics(p.plant, p.disturbance, legs, options);
    for (std::size_t i = 0; i < 3; ++i)
      expect_same(together[i], simulate_leg_metrics(p.plant, p.disturbance, *law, p.references.legs[i], options,
                                                    static_cast<int>(i) + 1, noise[i]));
  }
}

TEST(SimulateThreeLegsMetrics, ThrowsTheEarliestDivergence) {
  // The legs' references differ, so under a tight limit each leg alone diverges at its own
  // time; together, the earliest of those (the first leg in order on a tie) is thrown.
  const PaperLeg& p = paper();
  SimulationOptions options = p.scenario.simulation;
  options.divergence_limit_rad = 2e-6;
  const auto law = make_controller(ControllerKind::classic, p.scenario);
  double earliest = 1e9;
  std::string expected;
  for (int i = 0; i < 3; ++i) {
    try {
      (void)simulate_leg_metrics(p.plant, p.disturbance, *law, p.references.legs[static_cast<std::size_t>(i)],
                                 options, i + 1);
    } catch (const SimulationDiverged& e) {
      if (e.time_s() < earliest) earliest = e.time_s(), expected = e.what();
    }
  }
  ASSERT_FALSE(expected.empty()) << "no leg diverged: lower the limit";
  const std::array<std::unique_ptr<Controller>, 3> own{law->clone(), law->clone(), law->clone()};
  std::array<LegOfThree, 3> legs;
  for (std::size_t i = 0; i < 3; ++i)
    legs[i] = {.controller = own[i].get(), .reference = p.references.legs[i], .leg_number = static_cast<int>(i) + 1};
  try {
    (void)simulate_three_legs_metrics(p.plant, p.disturbance, legs, options);
    ADD_FAILURE() << "no divergence";
  } catch (const SimulationDiverged& e) {
    EXPECT_EQ(e.time_s(), earliest);
    EXPECT_EQ(std::string(e.what()), expected);
  }
}

TEST(SimulateLegMetrics, AllocatesNothingPerSample) {
  // What a run allocates (the options' field names as they are checked) does not grow with it.
  const PaperLeg& p = paper();
  const auto law = make_controller(ControllerKind::fuzzy, p.scenario);
  const std::span<const JointReference> all(p.references.legs[0]);
  auto allocations_of = [&](std::size_t samples) {
    test::AllocationCounter counter;
    (void)simulate_leg_metrics(p.plant, p.disturbance, *law, all.first(samples), p.scenario.simulation, 1);
    return counter.allocations();
  };
  EXPECT_EQ(allocations_of(all.size()), allocations_of(1000));
}

}  // namespace
}  // namespace fsmc
