// What tuning costs and what it buys, on the paper scenario (11.5 s at 1 kHz, 11 501 samples a leg).
//   build/bench_tuning --benchmark_filter=Evaluation   one evaluation: cases x threads x duration
//   build/bench_tuning --benchmark_filter=Default      tune's default job, against its 20 s goal on 2 cores
//   build/bench_tuning --benchmark_filter=Stages       global/local pairs at the default budget
// (Default and Stages take minutes: they run only when a filter is given.)
// Counters: ms per evaluation; start_cost and best_cost (the hand-picked gains of paper.yaml and the
// tuned ones, same weights), evaluations, and wall_s / limit_s (< 1 meets the 20 s goal).
#include <benchmark/benchmark.h>

#include <array>

#include "fsmc/tuning/tuner.hpp"
#include "fuzzysmc_bench.hpp"

namespace {

using namespace fsmc;
using namespace fsmc::tuning;

//! The paper scenario, or the robust set around it; every phase of the motion `factor` times longer.
std::vector<TuningCase> paper_cases(bool robust, double factor = 1.0) {
  Scenario s = Scenario::paper();
  s.task_motion().duration_s *= factor;
  s.task_motion().rest_before_s *= factor;
  s.task_motion().rest_after_s *= factor;
  return robust ? robust_cases(s) : std::vector<TuningCase>{{.name = "nominal", .scenario = s}};
}

//! One evaluation of the fuzzy SMC: Args(cases: 1 nominal / 5 the robust set, threads, duration
//! factor). Real time: the threads' work is what one evaluation waits for.
void BM_Evaluation(benchmark::State& state) {
  const auto cases = paper_cases(state.range(0) == 5, static_cast<double>(state.range(2)));
  const int threads = static_cast<int>(state.range(1));
  Objective objective(ControllerKind::fuzzy, cases, cases[0].scenario.gains, {.threads = threads});
  ControllerGains g = cases[0].scenario.gains;
  g.fuzzy.k = 0.05;
  for (auto _ : state) benchmark::DoNotOptimize(objective.evaluate(g).cost);
  state.SetLabel(std::to_string(cases.size()) + " case(s), " + std::to_string(objective.threads()) + " thread(s), " +
                 std::to_string(state.range(2)) + "x duration");
  state.counters["legs"] = static_cast<double>(3 * cases.size());
}
BENCHMARK(BM_Evaluation)
    ->Args({1, 1, 1})->Args({1, 2, 1})->Args({5, 1, 1})->Args({5, 2, 1})->Args({1, 1, 10})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

[[maybe_unused]] const int ratios = bench::report_ratios({
    {.item = "BM_Evaluation/5/1/1/real_time", .reference = "BM_Evaluation/5/2/1/real_time",
     .what = "robust set (5 cases): 1 thread / 2 threads, the speed-up (target >= 1.85)"},
    {.item = "BM_Evaluation/1/1/1/real_time", .reference = "BM_Evaluation/1/2/1/real_time",
     .what = "one case: 1 thread / 2 threads, the speed-up"},
    {.item = "BM_Evaluation/5/1/1/real_time", .reference = "BM_Evaluation/1/1/1/real_time",
     .what = "one thread: 5 cases / 1 case"},
    {.item = "BM_Evaluation/1/1/10/real_time", .reference = "BM_Evaluation/1/1/1/real_time",
     .what = "one case, one thread: duration x10"},
});

void report(benchmark::State& state, const TuningResult& r) {
  state.counters["start_cost"] = r.start.cost;
  state.counters["best_cost"] = r.best.cost;
  state.counters["evaluations"] = r.search_result.evaluations;
  state.counters["ms_per_eval"] = 1e3 * r.search_result.time_s / r.search_result.evaluations;
  state.counters["wall_s"] = r.search_result.time_s;
}

//! `fuzzysmc tune --controller fuzzy [--robust]` with every default: Arg(1) is the robust set.
void BM_DefaultFuzzyTuning(benchmark::State& state) {
  const bool robust = state.range(0) == 1;
  TuningResult r;
  for (auto _ : state) r = tune_gains(ControllerKind::fuzzy, paper_cases(robust), TuningOptions{});
  report(state, r);
  state.counters["wall_over_20s"] = r.search_result.time_s / 20.0;
  state.SetLabel(robust ? "robust set (5 cases)" : "nominal");
}
BENCHMARK(BM_DefaultFuzzyTuning)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

//! The same budget spent by different stage pairs, on the robust set; Arg: the pair's index.
constexpr std::array<std::array<Algorithm, 2>, 8> pairs{{{Algorithm::crs2_lm, Algorithm::bobyqa},
                                                         {Algorithm::crs2_lm, Algorithm::sbplx},
                                                         {Algorithm::direct_l, Algorithm::bobyqa},
                                                         {Algorithm::direct_l, Algorithm::sbplx},
                                                         {Algorithm::isres, Algorithm::bobyqa},
                                                         {Algorithm::esch, Algorithm::bobyqa},
                                                         {Algorithm::none, Algorithm::bobyqa},
                                                         {Algorithm::none, Algorithm::sbplx}}};

void BM_Stages(benchmark::State& state) {
  const auto [global, local] = pairs[static_cast<std::size_t>(state.range(0))];
  const ControllerKind kind = state.range(1) == 0 ? ControllerKind::fuzzy : ControllerKind::classic;
  TuningOptions options;
  options.search.global_algorithm = global;
  options.search.local_algorithm = local;
  TuningResult r;
  for (auto _ : state) r = tune_gains(kind, paper_cases(true), options);
  report(state, r);
  state.SetLabel(std::string(to_string(kind)) + ": " + std::string(to_string(global)) + " + " +
                 std::string(to_string(local)));
}
BENCHMARK(BM_Stages)->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {0, 1}})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

[[maybe_unused]] const int long_runs = bench::run_only_when_named({"BM_DefaultFuzzyTuning", "BM_Stages"});

}  // namespace
