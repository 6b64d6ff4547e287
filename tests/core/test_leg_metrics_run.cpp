// simulate_leg_metrics: the tuner's trace-free leg, which accumulates the metrics as it runs and
// calls the law directly (its concrete class found once per run). An equivalence test of two
// paths through our own code, not a check of the metrics' formulas (test_metrics.cpp checks
// those against closed forms): for every law, with measurement noise, a delay, an encoder and
// observer, and a divergence, it must give leg_metrics() of the trace simulate_leg writes, to the
// bit, and throw the same divergence; simulate_legs_metrics, legs of several cases interleaved,
// must give each leg's outcome alone.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/leg_metrics_run.hpp"
#include "fsmc/core/scenario.hpp"
#include "support/allocation_counter.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

struct PaperLeg {
  Scenario scenario = Scenario::paper();
  ReferenceTable references =
      sample_references(ParallelRobot(scenario.geometry()), scenario.task_motion(), scenario.simulation.sample_time_s);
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

//! The alone run's outcome of leg `run`, as simulate_legs_metrics reports it.
LegRunOutcome alone(const LegRun& run) {
  LegRunOutcome out;
  try {
    out.metrics = simulate_leg_metrics(*run.plant, *run.disturbance, *run.controller, run.reference, *run.options,
                                       run.leg_number, run.noise);
  } catch (const SimulationDiverged& e) {
    out.failed = out.diverged = true;
    out.failed_at_s = e.time_s();
    out.message = e.what();
  } catch (const std::exception& e) {
    out.failed = true;
    out.message = e.what();
  }
  return out;
}

void expect_same(const LegRunOutcome& batched, const LegRunOutcome& by_itself) {
  EXPECT_EQ(batched.failed, by_itself.failed);
  EXPECT_EQ(batched.diverged, by_itself.diverged);
  EXPECT_EQ(batched.failed_at_s, by_itself.failed_at_s);
  EXPECT_EQ(batched.message, by_itself.message);
  if (!by_itself.failed) expect_same(batched.metrics, by_itself.metrics);
}

TEST(SimulateLegsMetrics, EachLegAsItRunsAlone) {
  // Seven legs (batches of four and three) of two "cases": the paper's, and one with another plant,
  // a delay and noise on one leg. Every law; each leg against itself run alone.
  const PaperLeg& p = paper();
  SimulationOptions delayed = p.scenario.simulation;
  delayed.delay_samples = 1;
  ThirdOrderPlant heavier = p.scenario.plant;
  heavier.a1 *= 1.3;
  heavier.b0 *= 0.8;
  const DiscretePlant other = DiscretePlant::discretise(heavier, p.plant.sample_time_s);
  const std::size_t n = p.references.time_s.size();
  std::vector<Eigen::Vector3d> noise(n);
  for (std::size_t k = 0; k < n; ++k) noise[k] = Eigen::Vector3d(2e-6 * std::cos(0.23 * static_cast<double>(k)), 0.0, 0.0);
  for (ControllerKind kind : all_controller_kinds) {
    SCOPED_TRACE(std::string(to_string(kind)));
    const auto law = make_controller(kind, p.scenario);
    std::vector<std::unique_ptr<Controller>> own;
    std::vector<LegRun> legs;
    for (std::size_t i = 0; i < 7; ++i) {
      own.push_back(law->clone());
      const bool second = i >= 3;
      legs.push_back({.plant = second ? &other : &p.plant,
                      .disturbance = &p.disturbance,
                      .options = second ? &delayed : &p.scenario.simulation,
                      .controller = own.back().get(),
                      .reference = p.references.legs[i % 3],
                      .noise = i == 4 ? std::span<const Eigen::Vector3d>(noise) : std::span<const Eigen::Vector3d>(),
                      .leg_number = static_cast<int>(i % 3) + 1});
    }
    std::vector<LegRunOutcome> batched(legs.size());
    simulate_legs_metrics(legs, batched);
    for (std::size_t i = 0; i < legs.size(); ++i) {
      SCOPED_TRACE("leg run " + std::to_string(i));
      EXPECT_FALSE(batched[i].failed) << batched[i].message;
      expect_same(batched[i], alone(legs[i]));
    }
  }
}

TEST(SimulateLegsMetrics, AFailingLegStopsAlone) {
  // Under a tight limit some legs diverge, each at its own time, and one leg's inputs are refused
  // (no reference); the others, in the same batches, must end exactly as they do alone. Laws of two
  // classes alternate, so that batches also break on the class.
  const PaperLeg& p = paper();
  SimulationOptions tight = p.scenario.simulation;
  tight.divergence_limit_rad = 2e-6;
  const auto classic = make_controller(ControllerKind::classic, p.scenario);
  const auto fuzzy = make_controller(ControllerKind::fuzzy, p.scenario);
  std::vector<std::unique_ptr<Controller>> own;
  std::vector<LegRun> legs;
  for (std::size_t i = 0; i < 9; ++i) {
    own.push_back(i == 6 ? fuzzy->clone() : classic->clone());
    legs.push_back({.plant = &p.plant,
                    .disturbance = &p.disturbance,
                    .options = i % 2 == 0 ? &tight : &p.scenario.simulation,
                    .controller = own.back().get(),
                    .reference = i == 5 ? std::span<const JointReference>() : p.references.legs[i % 3],
                    .leg_number = static_cast<int>(i % 3) + 1});
  }
  std::vector<LegRunOutcome> batched(legs.size());
  simulate_legs_metrics(legs, batched);
  std::size_t diverged = 0, refused = 0, finished = 0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    SCOPED_TRACE("leg run " + std::to_string(i));
    expect_same(batched[i], alone(legs[i]));
    diverged += batched[i].diverged;
    refused += batched[i].failed && !batched[i].diverged;
    finished += !batched[i].failed;
  }
  // The test means something only when each kind of ending is there.
  EXPECT_GE(diverged, 2u);
  EXPECT_EQ(refused, 1u);
  EXPECT_GE(finished, 3u);
  EXPECT_THAT(batched[5].message, ::testing::HasSubstr("no samples"));
}

TEST(SimulateLegsMetrics, NeedsOneOutcomePerLeg) {
  const PaperLeg& p = paper();
  const auto law = make_controller(ControllerKind::fuzzy, p.scenario);
  const std::array<LegRun, 2> legs{LegRun{.plant = &p.plant, .disturbance = &p.disturbance,
                                          .options = &p.scenario.simulation, .controller = law.get(),
                                          .reference = p.references.legs[0], .leg_number = 1},
                                   LegRun{}};
  std::array<LegRunOutcome, 1> too_few;
  // The caller's mistake, never the user's: a logic error, not an InputError.
  EXPECT_THAT(test::logic_error_of([&] { simulate_legs_metrics(legs, too_few); }), ::testing::HasSubstr("one outcome per leg"));
  std::array<LegRunOutcome, 2> outcomes;
  simulate_legs_metrics(legs, outcomes);
  EXPECT_FALSE(outcomes[0].failed);
  EXPECT_TRUE(outcomes[1].failed);  // a leg with nothing to run on is refused, not run
  EXPECT_THAT(outcomes[1].message, ::testing::HasSubstr("lacks its plant"));
  EXPECT_FALSE(outcomes[1].diverged);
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
