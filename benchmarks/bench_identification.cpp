// What one identification costs: the budgets are under 10 ms for one structure on 1000 samples
// and under 60 ms for `--structure auto` (every candidate), in-process (scipy's least_squares,
// carefully scaled, takes 5-20 ms per fit on this machine); and how it grows with the record
// (10 000 samples).
//   build/bench_identification                                  (all)
//   build/bench_identification --benchmark_filter=Fit1000
// Each fit benchmark reports its iterations and the relative error of a1 (the truth is known:
// the records are the paper's servo through the exact discretisation, with 0.1 % noise).
#include <benchmark/benchmark.h>

#include <cmath>

#include "fsmc/core/servo_motor.hpp"
#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/initial_estimate.hpp"
#include "fsmc/identification/output_sensitivity.hpp"
#include "fsmc/identification/structure_selection.hpp"
#include "fuzzysmc_bench.hpp"

namespace {

using namespace fsmc;
using namespace fsmc::identification;

//! `samples` samples at 1 kHz of the paper's servo: a PRBS (5 ms clock) or a unit step, 0.1 % noise.
SampledRecord record(InputKind kind, int samples = 1000) {
  const ExperimentPlan plan{.input = {.kind = kind, .amplitude = 1.0, .clock_period_s = 5e-3, .seed = 1},
                            .duration_s = 1e-3 * (samples - 1),
                            .sample_time_s = 1e-3,
                            .rest_s = 0.01,
                            .noise_fraction_of_peak = 0.001};
  return simulate_experiment(reduced_plant(ServoMotorParameters{}), plan, 1);
}

void fit(benchmark::State& state, InputKind kind, IdentificationOptions options, int samples = 1000) {
  const SampledRecord data = record(kind, samples);
  const double a1 = reduced_plant(ServoMotorParameters{}).a1;
  IdentificationResult r;
  for (auto _ : state) {
    r = identify_third_order(data, options);
    benchmark::DoNotOptimize(r.plant());
  }
  state.counters["samples"] = static_cast<double>(data.size());
  state.counters["iterations"] = r.iterations;
  state.counters["a1_rel_error"] = std::abs(r.plant().a1 / a1 - 1.0);
  state.SetLabel(std::string(to_string(r.termination)));
}

void BM_Fit1000Prbs(benchmark::State& state) { fit(state, InputKind::prbs, {}); }
BENCHMARK(BM_Fit1000Prbs)->Unit(benchmark::kMillisecond);

void BM_Fit10000Prbs(benchmark::State& state) { fit(state, InputKind::prbs, {}, 10'000); }
BENCHMARK(BM_Fit10000Prbs)->Unit(benchmark::kMillisecond);

void BM_Fit1000Step(benchmark::State& state) { fit(state, InputKind::step, {}); }
BENCHMARK(BM_Fit1000Step)->Unit(benchmark::kMillisecond);

void BM_Fit1000PrbsInitialState(benchmark::State& state) {
  fit(state, InputKind::prbs, {.estimate_initial_state = true});
}
BENCHMARK(BM_Fit1000PrbsInitialState)->Unit(benchmark::kMillisecond);

void BM_Fit1000PrbsCeresCovariance(benchmark::State& state) {
  fit(state, InputKind::prbs, {.covariance = CovarianceMethod::ceres});
}
BENCHMARK(BM_Fit1000PrbsCeresCovariance)->Unit(benchmark::kMillisecond);

//! The structures, one at a time, on 1000 PRBS samples of the paper's servo.
void BM_Fit1000Structure(benchmark::State& state) {
  const auto order = static_cast<ModelOrder>(state.range(0));
  const SampledRecord data = record(InputKind::prbs);
  IdentificationResult r;
  for (auto _ : state) {
    r = identify(data, {.order = order});
    benchmark::DoNotOptimize(r.model);
  }
  state.counters["fits"] = r.fits;
  state.counters["fit_percent"] = r.fit_percent;
  state.SetLabel(std::string(to_string(order)) + " order, " + std::string(to_string(r.termination)));
}
BENCHMARK(BM_Fit1000Structure)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Fit1000PrbsFractionalDelay(benchmark::State& state) {
  fit(state, InputKind::prbs, {.estimate_delay = true, .fractional_delay = true});
}
BENCHMARK(BM_Fit1000PrbsFractionalDelay)->Unit(benchmark::kMillisecond);

//! 1000 samples at irregular instants (0.5 to 1.5 ms apart): one discretisation per interval.
void BM_Fit1000Irregular(benchmark::State& state) {
  const ThirdOrderPlant plant = reduced_plant(ServoMotorParameters{});
  std::vector<double> t(1000), u(1000);
  for (std::size_t k = 1; k < t.size(); ++k)
    t[k] = t[k - 1] + 1e-3 * (0.5 + std::fmod(0.618034 * static_cast<double>(k), 1.0));
  for (std::size_t k = 0; k < t.size(); ++k) u[k] = std::fmod(t[k], 0.01) < 0.005 ? 1.0 : -1.0;
  const SampledRecord data{.t = t, .u = u, .y = simulate_servo(servo_model_of(plant), t, u)};
  IdentificationResult r;
  for (auto _ : state) {
    r = identify_third_order(data);
    benchmark::DoNotOptimize(r.plant());
  }
  state.counters["distinct_intervals"] = static_cast<double>(r.distinct_intervals);
  state.counters["a1_rel_error"] = std::abs(r.plant().a1 / plant.a1 - 1.0);
  state.SetLabel(std::string(to_string(r.termination)));
}
BENCHMARK(BM_Fit1000Irregular)->Unit(benchmark::kMillisecond);

//! --structure auto: first, second and third order, each with and without a delay and a dead zone
//! (a three-level PRBS, so that the dead zone is a candidate: 12 fits).
void BM_StructureAuto1000(benchmark::State& state) {
  SampledRecord data = record(InputKind::prbs);
  for (std::size_t k = 0; k < data.size(); ++k) data.u[k] *= 1.0 + 0.5 * static_cast<double>((k / 200) % 3);
  data.y = simulate_output(reduced_plant(ServoMotorParameters{}), data.sample_time_s(), data.u);
  add_noise(data.y, 1e-3 * rms(data.y), 2);
  StructureSelection s;
  for (auto _ : state) {
    s = select_structure(data, {});
    benchmark::DoNotOptimize(s.chosen);
  }
  state.counters["candidates"] = static_cast<double>(s.candidates.size());
  state.SetLabel("chose " + s.best().name);
}
BENCHMARK(BM_StructureAuto1000)->Unit(benchmark::kMillisecond);

void BM_InitialEstimate1000(benchmark::State& state) {
  const SampledRecord data = record(InputKind::prbs);
  for (auto _ : state) benchmark::DoNotOptimize(estimate_initial_plant(data, {}));
}
BENCHMARK(BM_InitialEstimate1000)->Unit(benchmark::kMicrosecond);

void BM_SimulateWithJacobian1000(benchmark::State& state) {
  // One evaluation of the fit's residuals and exact Jacobian (3 columns), discretisation included.
  const SampledRecord data = record(InputKind::prbs);
  const ThirdOrderPlant plant = reduced_plant(ServoMotorParameters{});
  std::vector<double> y(data.size()), jacobian(3 * data.size());
  const std::array<std::size_t, 3> columns = {col_a1, col_a2, col_b0};
  for (auto _ : state) {
    const auto model = SensitivityDiscretisation::discretise(plant, data.sample_time_s());
    simulate_output(model, data.u, Eigen::Vector3d::Zero(), 0, y, jacobian, columns);
    benchmark::DoNotOptimize(jacobian.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(data.size()));
}
BENCHMARK(BM_SimulateWithJacobian1000)->Unit(benchmark::kMicrosecond);

[[maybe_unused]] const int ratios = bench::report_ratios({
    {.item = "BM_Fit10000Prbs", .reference = "BM_Fit1000Prbs", .what = "PRBS fit: 10 000 samples / 1000"},
});

}  // namespace
