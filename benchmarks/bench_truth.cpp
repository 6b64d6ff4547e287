// Cost of one control sample of each truth, against the reduced plant's exact step in the same
// run: a study runs ~300 runs of 11 500 samples, so a mechanism sample must stay under ~5 us.
//   build/bench_truth
// Each benchmark drives its truth through a moving, disturbed motion (the error control works as
// in a study, not at rest); after the table the ratios to the reduced plant are printed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "fsmc/core/mechanism.hpp"
#include "fsmc/core/servo_motor.hpp"

namespace {

using namespace fsmc;

constexpr double h = 1e-3;

//! The sample's disturbance: a 3 Hz sinusoid of 0.3 V at the sample's start, middle and end.
SampleInput disturbed(double u, double t) {
  const auto d = [](double time) { return 0.3 * std::sin(2.0 * M_PI * 3.0 * time); };
  return {.u = u, .d_start = d(t), .d_mid = d(t + h / 2.0), .d_end = d(t + h)};
}

void BM_ReducedPlantStep(benchmark::State& state) {
  const ThirdOrderPlant plant = reduced_plant(ServoMotorParameters{});
  const DiscretePlant exact = DiscretePlant::discretise(plant, h);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double t = 0.0;
  for (auto _ : state) {
    const SampleInput in = disturbed(std::sin(7.0 * t), t);
    x = exact.step(x, in.u, plant.b0 * in.d_start, plant.b0 * in.d_mid, plant.b0 * in.d_end);
    benchmark::DoNotOptimize(x);
    t += h;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ReducedPlantStep);

void BM_MotorTruthSample(benchmark::State& state) {
  const FullOrderMotor motor(ServoMotorParameters{},
                             {.voltage_limit_v = 200.0, .viscous_friction = 0.5, .coulomb_friction = 1.0});
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double t = 0.0;
  for (auto _ : state) {
    x = motor.advance(x, disturbed(std::sin(7.0 * t), t), h, t);
    benchmark::DoNotOptimize(x);
    t += h;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MotorTruthSample);

void BM_MechanismSample(benchmark::State& state) {
  // Friction on one leg (the tanh costs), commands that agree on an oscillating end-point
  // velocity (u_i ~ i g_i^T V) plus each leg's own disturbance, restarted every 2 s.
  const std::array<MotorExtras, 3> extras{MotorExtras{.viscous_friction = 0.5, .coulomb_friction = 1.0},
                                          MotorExtras{}, MotorExtras{}};
  const Mechanism mech(ParallelRobot(RobotGeometry::paper()), {}, extras);
  const Vec2 start{0.275, 0.275};
  const Eigen::Matrix<double, 3, 2> g = mech.robot().joint_jacobian(start);
  MechanismState s = mech.rest(start);
  double t = 0.0;
  for (auto _ : state) {
    const Eigen::Vector3d u = 40.0 * g * Vec2{0.05 * std::sin(5.0 * t), 0.05 * std::cos(3.0 * t)};
    const std::array<SampleInput, 3> inputs{disturbed(u(0), t), disturbed(u(1), t + 0.1), disturbed(u(2), t + 0.2)};
    s = mech.advance(s, inputs, h, t);
    benchmark::DoNotOptimize(s);
    t += h;
    if (t > 2.0) {
      s = mech.rest(start);
      t = 0.0;
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MechanismSample);

//! The console table, then each truth's CPU time per sample over the reduced plant's (CPU time:
//! the machine is shared, and wall time counts the other processes).
class RatioReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration) ns_[run.benchmark_name()] = run.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const auto reference = ns_.find("BM_ReducedPlantStep");
    if (reference == ns_.end() || reference->second <= 0.0) return;
    for (const auto& [name, ns] : ns_) {
      std::printf("%-24s %10.1f ns per sample, %8.1fx the reduced plant's step\n", name.c_str(), ns,
                  ns / reference->second);
    }
  }

private:
  std::map<std::string, double> ns_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
