// Cost of the simulator's hot paths, so that "fast by design" is measured, not claimed.
//   build/bench_simulation            (all)
//   build/bench_simulation --benchmark_filter=Leg
// items/s is samples per second; the per_sample counter is what one control period of one leg costs.
#include <benchmark/benchmark.h>

#include <cmath>

#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fsmc/core/scenario.hpp"

namespace {

using namespace fsmc;

void BM_PlantStep(benchmark::State& state) {
  const DiscretePlant plant = DiscretePlant::discretise(Scenario::paper().plant, 1e-3);
  Eigen::Vector3d x(0.1, 0.0, 0.0);
  double u = 0.5;
  for (auto _ : state) {
    x = plant.step(x, u, 1.0, 2.0, 3.0);
    u = -u;
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlantStep);

void BM_DisturbanceSample(benchmark::State& state) {
  const Disturbance d = Disturbance::paper_default();
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(d(t));
    t += 1e-3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DisturbanceSample);

void BM_DiagonalFlcExactCentroid(benchmark::State& state) {
  const fuzzy::MamdaniRuleBase flc = fuzzy::diagonal_rule_base(1.0);
  double x = -3.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(flc.evaluate(x));
    x = x > 3.5 ? -3.5 : x + 0.0137;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DiagonalFlcExactCentroid);

void BM_DiagonalFlcSampledCentroid(benchmark::State& state) {
  // What a sampled defuzzifier (fuzzylite's default resolution is 100) costs, for comparison.
  const fuzzy::MamdaniRuleBase flc = fuzzy::diagonal_rule_base(1.0);
  const int resolution = static_cast<int>(state.range(0));
  double x = -3.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(flc.evaluate_sampled(x, resolution));
    x = x > 3.5 ? -3.5 : x + 0.0137;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DiagonalFlcSampledCentroid)->Arg(100)->Arg(1000);

void BM_ForwardKinematics(benchmark::State& state) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c(0.27, 0.28);
  const Eigen::Vector3d theta = robot.inverse(c) + Eigen::Vector3d(1e-4, -2e-4, 1e-4);
  for (auto _ : state) benchmark::DoNotOptimize(robot.forward(theta, c));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardKinematics);

//! One leg of the paper case, whole run (11.5 s at 1 kHz), per controller.
void BM_SimulateLeg(benchmark::State& state) {
  const Scenario scenario = Scenario::paper();
  const ControllerKind kind = all_controller_kinds[static_cast<std::size_t>(state.range(0))];
  const ReferenceTable references = sample_references(ParallelRobot(scenario.geometry), scenario.motion,
                                                      scenario.simulation.sample_time_s);
  const DiscretePlant plant = DiscretePlant::discretise(scenario.plant, scenario.simulation.sample_time_s);
  const DisturbanceSamples disturbance =
      sample_disturbance(scenario.disturbance, scenario.simulation.sample_time_s, references.time_s.size());
  const auto controller = make_controller(kind, scenario);
  LegTrace trace;
  for (auto _ : state) {
    simulate_leg(plant, disturbance, *controller, references.legs[0], scenario.simulation, 1, trace);
    benchmark::DoNotOptimize(trace.error.back());
  }
  const auto samples = static_cast<double>(references.legs[0].size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples));
  state.SetLabel(std::string(to_string(kind)));
  // seconds per sample (shown with an SI prefix: "45n" is 45 ns)
  state.counters["per_sample"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * samples, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// One run per controller kind, in the order of all_controller_kinds.
BENCHMARK(BM_SimulateLeg)->DenseRange(0, static_cast<int>(all_controller_kinds.size()) - 1)->Unit(benchmark::kMicrosecond);

//! The whole paper case as `simulate` runs it: references, three legs, forward kinematics, metrics.
void BM_RunPaperScenario(benchmark::State& state) {
  const Scenario scenario = Scenario::paper();
  for (auto _ : state) benchmark::DoNotOptimize(run(scenario, ControllerKind::fuzzy).metrics.task_mm.iae);
}
BENCHMARK(BM_RunPaperScenario)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
