// Cost of one control sample of each truth, against the reduced plant's exact step in the same
// run: a study runs ~300 runs of 11 500 samples, so a mechanism sample must stay under ~5 us.
//   build/bench_truth
// Each benchmark drives its truth through a moving, disturbed motion (the error control works as
// in a study, not at rest); after the table the ratios to the reduced plant are printed
// (fuzzysmc_bench_main.cpp, CPU time: the machine is shared).
#include <benchmark/benchmark.h>

#include <cmath>

#include "fsmc/core/planar_dynamics.hpp"
#include "fsmc/core/servo_motor.hpp"
#include "fuzzysmc_bench.hpp"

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
  const PlanarDynamics mech(ParallelRobot(RobotGeometry::paper()), {}, extras);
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

[[maybe_unused]] const int ratios = bench::report_ratios({
    {.item = "BM_MotorTruthSample", .reference = "BM_ReducedPlantStep", .what = "motor truth sample / reduced plant step"},
    {.item = "BM_MechanismSample", .reference = "BM_ReducedPlantStep", .what = "mechanism sample (3 legs) / reduced plant step"},
});

}  // namespace
