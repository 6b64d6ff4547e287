// Closed-loop tests that check the theory of sliding-mode control, not numbers copied from a run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/metrics.hpp"
#include "fsmc/core/simulation.hpp"
#include "fsmc/core/sliding_mode.hpp"
#include "leg_fixture.hpp"
#include "fsmc/core/pid.hpp"
#include "fsmc/core/reduced_truth.hpp"
#include "support/allocation_counter.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;

constexpr double kBound = 1500.0;  // D, rad/s^3

//! |d| < D: a sinusoid and a step that add up to 80 % of the bound.
Disturbance bounded_disturbance() {
  return Disturbance({SinusoidDisturbance{.amplitude = 700.0, .frequency_hz = 2.0},
                      StepDisturbance{.amplitude = 500.0, .time_s = 0.6}});
}

SimulationOptions options(double h, double initial_error = 0.0) {
  SimulationOptions o;
  o.sample_time_s = h;
  o.u_max_v = std::numeric_limits<double>::infinity();
  o.initial_error = Eigen::Vector3d(initial_error, 0.0, 0.0);
  return o;
}

struct LegRun {
  LegTrace trace;
  double h;
};

LegRun run_leg(Controller& controller, const Disturbance& d, double h, double duration, double initial_error = 0.0) {
  const auto reference = test::sinusoid_reference(0.1, 2.0, duration, h);
  LegRun run{.trace = {}, .h = h};
  simulate_leg(DiscretePlant::discretise(test::paper_plant(), h), d, controller, reference,
               options(h, initial_error), 0, run.trace);
  return run;
}

double max_abs_after(const std::vector<double>& series, std::size_t first) {
  double m = 0.0;
  for (std::size_t k = first; k < series.size(); ++k) m = std::max(m, std::abs(series[k]));
  return m;
}

const ClassicSmcGains classic_gains{.surface = {.c0 = 400, .c1 = 40}, .k = 0.1, .epsilon = 0.05, .disturbance_bound = kBound};

TEST(ClassicSmcClosedLoop, ReachesTheSurfaceInTheTimeTheReachingLawAllows) {
  // Outside the band, |S| falls at least at (b0 epsilon + D - |d|) per second: from S(0) = c0 e0 it
  // must reach the surface before |S(0)| / (b0 epsilon + D - max|d|).
  const ThirdOrderPlant plant = test::paper_plant();
  ClassicSmc law(plant, classic_gains);
  const double e0 = 2e-3;
  const LegRun run = run_leg(law, bounded_disturbance(), 1e-4, 1.0, e0);
  const double s0 = classic_gains.surface.c0 * e0;
  const double worst_rate = plant.b0 * classic_gains.epsilon + kBound - 1200.0;
  const double reach_bound_s = s0 / worst_rate;
  const auto& s = run.trace.surface;
  const auto first_cross = std::find_if(s.begin(), s.end(), [](double v) { return v <= 0.0; });
  ASSERT_NE(first_cross, s.end());
  const double reached_at = static_cast<double>(first_cross - s.begin()) * run.h;
  EXPECT_LE(reached_at, reach_bound_s + run.h);
}

TEST(ClassicSmcClosedLoop, StaysInABandThatShrinksWithTheSampleTime) {
  // Once on the surface the discrete law chatters: each sample moves S by at most
  // h (b0 K |S| + b0 epsilon + D + |d|), so the band is O(h).
  double previous_band = 0.0;
  for (double h : {1e-3, 5e-4, 2.5e-4}) {
    ClassicSmc law(test::paper_plant(), classic_gains);
    const LegRun run = run_leg(law, bounded_disturbance(), h, 2.0, 1e-3);
    const double band = max_abs_after(run.trace.surface, run.trace.surface.size() / 4);
    const double per_sample = h * (test::paper_plant().b0 * classic_gains.epsilon + 2.0 * kBound);
    EXPECT_LE(band, 1.5 * per_sample) << "h = " << h;
    if (previous_band > 0.0) {
      EXPECT_LT(band, 0.65 * previous_band) << "h = " << h;
    }
    previous_band = band;
  }
}

TEST(SmoothedLaws, ChatterFarLessThanTheClassicLaw) {
  const ThirdOrderPlant plant = test::paper_plant();
  const double h = 1e-3;
  ClassicSmc classic(plant, classic_gains);
  BoundaryLayerSmc layer(plant, {.surface = classic_gains.surface, .k = 0.05, .epsilon = 0.05,
                                 .disturbance_bound = kBound, .phi = 5.0});
  FuzzySmc fuzzy_law(plant, {.surface = classic_gains.surface, .k = 0.0, .input_scale = 0.6,
                             .output_scale = 0.3, .spread_alpha = 1.0});
  const Disturbance d = bounded_disturbance();
  auto chattering = [&](Controller& c) {
    const LegRun run = run_leg(c, d, h, 2.0);
    return leg_metrics(run.trace, h, std::numeric_limits<double>::infinity()).chattering;
  };
  const double classic_chatter = chattering(classic);
  EXPECT_LT(chattering(layer), 0.05 * classic_chatter);
  EXPECT_LT(chattering(fuzzy_law), 0.05 * classic_chatter);
}

//! max |e| over a run without disturbance for sample time h.
template <typename Law>
double undisturbed_error(const Law& prototype, double h) {
  Law law = prototype;
  const LegRun run = run_leg(law, Disturbance{}, h, 2.0);
  return max_abs_after(run.trace.error, 0);
}

TEST(ExactModelClosedLoop, ErrorVanishesAtTheFirstOrderOfTheZeroOrderHold) {
  // With d = 0 and the exact model the continuous law tracks perfectly; holding u over a sample
  // perturbs y''' by O(h), so the error must fall by a factor 2 each time h is halved.
  const ThirdOrderPlant plant = test::paper_plant();
  const BoundaryLayerSmc layer(plant, {.surface = classic_gains.surface, .k = 0.05, .epsilon = 0.05,
                                       .disturbance_bound = kBound, .phi = 5.0});
  const FuzzySmc fuzzy_law(plant, {.surface = classic_gains.surface, .input_scale = 0.6, .output_scale = 0.3});
  const double e1 = undisturbed_error(layer, 1e-3);
  const double e2 = undisturbed_error(layer, 5e-4);
  const double e3 = undisturbed_error(layer, 2.5e-4);
  EXPECT_NEAR(std::log2(e1 / e2), 1.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e3), 1.0, 0.1);
  const double f1 = undisturbed_error(fuzzy_law, 1e-3);
  const double f2 = undisturbed_error(fuzzy_law, 5e-4);
  const double f3 = undisturbed_error(fuzzy_law, 2.5e-4);
  EXPECT_NEAR(std::log2(f1 / f2), 1.0, 0.1);
  EXPECT_NEAR(std::log2(f2 / f3), 1.0, 0.1);
}

TEST(Simulation, UnstableGainsAreReportedWithTheLegAndTheTime) {
  // b0 K h = 3 > 2: the sampled linear reaching law overshoots and grows every sample.
  ClassicSmc law(test::paper_plant(), {.surface = classic_gains.surface, .k = 1.0, .epsilon = 0.0, .disturbance_bound = 0.0});
  const double h = 1e-3;
  const auto reference = test::sinusoid_reference(0.1, 2.0, 1.0, h);
  LegTrace trace;
  try {
    simulate_leg(DiscretePlant::discretise(test::paper_plant(), h), Disturbance{}, law, reference, options(h, 1e-3), 2, trace);
    FAIL() << "an unstable loop ran to the end";
  } catch (const SimulationDiverged& e) {
    EXPECT_EQ(e.leg(), 2);
    EXPECT_GT(e.time_s(), 0.0);
    EXPECT_LT(e.time_s(), 1.0);
    EXPECT_THAT(e.what(), HasSubstr("leg 2 diverged at t ="));
  }
}

TEST(Simulation, AppliesTheActuatorLimit) {
  ClassicSmc law(test::paper_plant(), classic_gains);
  const double h = 1e-3;
  const auto reference = test::sinusoid_reference(0.1, 2.0, 0.5, h);
  SimulationOptions o = options(h, 0.05);
  o.u_max_v = 0.5;
  LegTrace trace;
  simulate_leg(DiscretePlant::discretise(test::paper_plant(), h), Disturbance{}, law, reference, o, 1, trace);
  EXPECT_LE(max_abs_after(trace.u, 0), 0.5);
  EXPECT_DOUBLE_EQ(max_abs_after(trace.u, 0), 0.5);
}

TEST(Simulation, InvalidOptionsNameTheField) {
  SimulationOptions o;
  o.sample_time_s = 0.0;
  EXPECT_THAT([&] { validate(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr("simulation.sample_time_s")));
  o = SimulationOptions{};
  o.u_max_v = -1.0;
  EXPECT_THAT([&] { validate(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr("simulation.u_max_v")));
  o = SimulationOptions{};
  o.initial_error[1] = NAN;
  EXPECT_THAT([&] { validate(o); }, ::testing::ThrowsMessage<InputError>(HasSubstr("simulation.initial_error")));
}

TEST(Simulation, SampledDisturbanceHoldsTheValuesAtEveryHalfSample) {
  const Disturbance d = bounded_disturbance();
  const DisturbanceSamples s = sample_disturbance(d, 0.01, 101);
  ASSERT_EQ(s.intervals(), 100u);
  for (std::size_t k = 0; k < s.intervals(); ++k) {
    const double t = 0.01 * static_cast<double>(k);
    const SampleInput in = s.input(k, 0.0);
    // The samples are taken at j h / 2, which rounds differently from t + h / 2.
    EXPECT_NEAR(in.d_start, d(t), 1e-9);
    EXPECT_NEAR(in.d_mid, d(t + 0.005), 1e-9);
    // The end value is the left limit: d's continuous part plus the steps already acting.
    EXPECT_NEAR(in.d_end - in.d_start, d.continuous(t + 0.01) - d.continuous(t), 1e-9);
  }
}

TEST(Simulation, AStepAtASampleInstantActsFromThatSampleOn) {
  // The paper's load step at t = 1 s with h = 1 ms: nothing of it in [0.999, 1), all of it after.
  const Disturbance d({StepDisturbance{.amplitude = 600.0, .time_s = 1.0}});
  const DisturbanceSamples s = sample_disturbance(d, 1e-3, 2001);
  EXPECT_EQ(s.input(999, 0.0).d_end, 0.0);
  EXPECT_EQ(s.input(999, 0.0).d_mid, 0.0);
  EXPECT_FALSE(s.input(999, 0.0).has_inner_step());
  EXPECT_EQ(s.input(1000, 0.0).d_start, 600.0);
  EXPECT_EQ(s.input(1000, 0.0).d_end, 600.0);
}

TEST(Simulation, AStepInsideASampleIsSplitOutAtItsTime) {
  const Disturbance d({StepDisturbance{.amplitude = 50.0, .time_s = 0.0123}, ConstantDisturbance{.value = 7.0}});
  const DisturbanceSamples s = sample_disturbance(d, 1e-3, 101);
  const SampleInput in = s.input(12, 0.0);
  ASSERT_TRUE(in.has_inner_step());
  EXPECT_NEAR(in.step_offset_s, 0.3e-3, 1e-15);
  EXPECT_EQ(in.step_size, 50.0);
  EXPECT_EQ(in.d_start, 7.0);
  EXPECT_EQ(s.input(13, 0.0).d_start, 57.0);
  EXPECT_EQ(s.input(11, 0.0).d_end, 7.0);
  // Two steps inside one sample cannot be split at both: refused, naming the time.
  const Disturbance two({StepDisturbance{.amplitude = 1.0, .time_s = 0.0121}, StepDisturbance{.amplitude = 1.0, .time_s = 0.0127}});
  EXPECT_THAT([&] { (void)sample_disturbance(two, 1e-3, 101); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("two steps fall inside")));
}

TEST(Simulation, TheReducedPlantIntegratesAStepInsideASampleExactly) {
  // Independent path: the sample cut at the step into two exact discretisations of lengths
  // tau and h - tau, the disturbance constant on each part.
  const double h = 1e-3, tau = 0.3e-3, level = 200.0, step = 600.0, u = 0.4;
  const ThirdOrderPlant plant = test::paper_plant();
  const Eigen::Vector3d x0(0.01, -0.2, 3.0);
  const SampleInput in{.u = u, .d_start = level, .d_mid = level, .d_end = level, .step_offset_s = tau, .step_size = step};
  const Eigen::Vector3d split = reduced_step(DiscretePlant::discretise(plant, h), x0, in);
  const DiscretePlant first = DiscretePlant::discretise(plant, tau);
  const DiscretePlant second = DiscretePlant::discretise(plant, h - tau);
  const Eigen::Vector3d expected =
      second.step(first.step(x0, u, level, level, level), u, level + step, level + step, level + step);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(split[i], expected[i], 1e-12 * (1.0 + std::abs(expected[i]))) << i;
  // A step spread over the whole sample (what the quadratic through t, t + h/2, t + h did) differs.
  const Eigen::Vector3d smeared = DiscretePlant::discretise(plant, h).step(x0, u, level, level + step, level + step);
  EXPECT_GT((smeared - expected).norm(), 1e3 * (split - expected).norm());
}

TEST(Simulation, TheLoadStepIsNotFeltBeforeItsTime) {
  // With and without the step at t = 1 s, the state at t = 1 s must be the same.
  const double h = 1e-3;
  const auto reference = test::sinusoid_reference(0.0, 1.0, 1.5, h);
  const DiscretePlant plant = DiscretePlant::discretise(test::paper_plant(), h);
  Pid law({.kp = 1500, .ki = 0, .kd = 0}, h, std::numeric_limits<double>::infinity(), SlidingSurface{.c0 = 1, .c1 = 1});
  LegTrace with_step, without;
  const Disturbance sine({SinusoidDisturbance{.amplitude = 1000.0, .frequency_hz = 1.0}});
  const Disturbance stepped({SinusoidDisturbance{.amplitude = 1000.0, .frequency_hz = 1.0},
                             StepDisturbance{.amplitude = 600.0, .time_s = 1.0}});
  simulate_leg(plant, stepped, law, reference, options(h), 1, with_step);
  simulate_leg(plant, sine, law, reference, options(h), 1, without);
  EXPECT_EQ(with_step.position[1000], without.position[1000]);
  EXPECT_EQ(with_step.u[1000], without.u[1000]);
  EXPECT_NE(with_step.position[1001], without.position[1001]);
}

TEST(Simulation, ACommandDelayedByOneSampleShiftsTheAppliedCommand) {
  const double h = 1e-3;
  const auto reference = test::sinusoid_reference(0.1, 2.0, 0.5, h);
  const DiscretePlant plant = DiscretePlant::discretise(test::paper_plant(), h);
  Pid law({.kp = 1500, .ki = 0, .kd = 0}, h, std::numeric_limits<double>::infinity(), SlidingSurface{.c0 = 1, .c1 = 1});
  SimulationOptions delayed = options(h);
  delayed.delay_samples = 1;
  LegTrace trace;
  simulate_leg(plant, Disturbance{}, law, reference, delayed, 1, trace);
  // The applied command at k is the law's output at k - 1: -kp e(k - 1), 0 at the start.
  EXPECT_EQ(trace.u[0], 0.0);
  for (std::size_t k = 1; k < 200; ++k) EXPECT_NEAR(trace.u[k], -1500.0 * trace.error[k - 1], 1e-12) << k;
  SimulationOptions bad = options(h);
  bad.delay_samples = -1;
  EXPECT_THAT([&] { validate(bad); }, ::testing::ThrowsMessage<InputError>(HasSubstr("simulation.delay_samples")));
}

TEST(Simulation, SampledAndContinuousDisturbanceGiveTheSameRun) {
  const double h = 1e-3;
  const auto reference = test::sinusoid_reference(0.1, 2.0, 1.0, h);
  const DiscretePlant plant = DiscretePlant::discretise(test::paper_plant(), h);
  ClassicSmc law(test::paper_plant(), classic_gains);
  LegTrace a, b;
  simulate_leg(plant, bounded_disturbance(), law, reference, options(h), 1, a);
  simulate_leg(plant, sample_disturbance(bounded_disturbance(), h, reference.size()), law, reference, options(h), 1, b);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.u, b.u);
  EXPECT_THROW(simulate_leg(plant, sample_disturbance(bounded_disturbance(), h, 10), law, reference, options(h), 1, b),
               InputError);
}

TEST(Simulation, TheLoopAllocatesNothing) {
  // The trace is sized once; a run ten times longer must not allocate more.
  const double h = 1e-3;
  FuzzySmc law(test::paper_plant(), {});
  const DiscretePlant plant = DiscretePlant::discretise(test::paper_plant(), h);
  auto allocations_for = [&](double duration) {
    const auto reference = test::sinusoid_reference(0.1, 2.0, duration, h);
    const DisturbanceSamples d = sample_disturbance(bounded_disturbance(), h, reference.size());
    LegTrace trace;
    test::AllocationCounter counter;
    simulate_leg(plant, d, law, reference, options(h), 1, trace);
    return counter.allocations();
  };
  EXPECT_EQ(allocations_for(10.0), allocations_for(1.0));
}

}  // namespace
}  // namespace fsmc
