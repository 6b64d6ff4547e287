// Cost of the simulator's hot paths, so that "fast by design" is measured, not claimed.
//   build/bench_simulation            (all)
//   build/bench_simulation --benchmark_filter=Leg
// The per_sample counter is what one item costs: one control period of one leg, one disturbance
// value. References measured beside them: a straight loop of the fuzzy law and the exact ZOH plant
// (no virtual call, no options, the trace the metrics need), alone and with the three legs
// interleaved: what the sampled loop could cost; and the disturbance evaluated term by term.
#include <benchmark/benchmark.h>
#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fsmc/core/scenario.hpp"
#include "fuzzysmc_bench.hpp"

namespace {

using namespace fsmc;

//! Seconds per item, shown with an SI prefix ("45n" is 45 ns), the report's cost of the run.
void per_sample(benchmark::State& state, double items_per_iteration) {
  state.counters["per_sample"] = benchmark::Counter(static_cast<double>(state.iterations()) * items_per_iteration,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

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

//! The 2n + 1 half-sample values a run of the paper scenario needs (n = 11 501), as the loop
//! samples them: Arg 0 term by term (continuous()), Arg 1 by rotating phasors (sample_continuous).
void BM_DisturbanceOfARun(benchmark::State& state) {
  const Disturbance d = Disturbance::paper_default();
  std::vector<double> values(2 * 11'500 + 1);
  const double step = 0.5e-3;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      for (std::size_t j = 0; j < values.size(); ++j) values[j] = d.continuous(step * static_cast<double>(j));
    } else {
      d.sample_continuous(step, values);
    }
    benchmark::DoNotOptimize(values.data());
  }
  state.SetLabel(state.range(0) == 0 ? "continuous(t), 33 sines a value" : "sample_continuous, rotating phasors");
  per_sample(state, static_cast<double>(values.size()));
}
BENCHMARK(BM_DisturbanceOfARun)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_ForwardKinematics(benchmark::State& state) {
  const ParallelRobot robot(RobotGeometry::paper());
  const Vec2 c(0.27, 0.28);
  const Eigen::Vector3d theta = robot.inverse(c) + Eigen::Vector3d(1e-4, -2e-4, 1e-4);
  for (auto _ : state) benchmark::DoNotOptimize(robot.forward(theta, c));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardKinematics);

//! What the loop needs of the paper case, once per benchmark.
struct PaperLeg {
  Scenario scenario = Scenario::paper();
  ReferenceTable references =
      sample_references(ParallelRobot(scenario.geometry()), scenario.task_motion(), scenario.simulation.sample_time_s);
  DiscretePlant plant = DiscretePlant::discretise(scenario.plant, scenario.simulation.sample_time_s);
  DisturbanceSamples disturbance =
      sample_disturbance(scenario.disturbance, scenario.simulation.sample_time_s, references.time_s.size());
};

//! One compute() of each law, on leg 1's reference with a small error, per call (the virtual call
//! included, as the loop pays it).
void BM_LawCompute(benchmark::State& state) {
  const PaperLeg paper;
  const ControllerKind kind = all_controller_kinds[static_cast<std::size_t>(state.range(0))];
  const auto controller = make_controller(kind, paper.scenario);
  const auto& reference = paper.references.legs[0];
  std::size_t k = 0;
  for (auto _ : state) {
    const JointReference& r = reference[k];
    const Eigen::Vector3d x(r.position + 1e-4, r.velocity - 1e-3, r.acceleration);
    benchmark::DoNotOptimize(controller->compute({.time_s = 1e-3 * static_cast<double>(k), .state = x, .reference = r}));
    k = k + 1 < reference.size() ? k + 1 : 0;
  }
  state.SetLabel(std::string(to_string(kind)));
}
BENCHMARK(BM_LawCompute)->DenseRange(0, static_cast<int>(all_controller_kinds.size()) - 1);

//! One leg of the paper case, whole run (11.5 s at 1 kHz), per controller.
void BM_SimulateLeg(benchmark::State& state) {
  const PaperLeg paper;
  const ControllerKind kind = all_controller_kinds[static_cast<std::size_t>(state.range(0))];
  const auto controller = make_controller(kind, paper.scenario);
  LegTrace trace;
  for (auto _ : state) {
    simulate_leg(paper.plant, paper.disturbance, *controller, paper.references.legs[0], paper.scenario.simulation, 1,
                 trace);
    benchmark::DoNotOptimize(trace.error.back());
  }
  state.SetLabel(std::string(to_string(kind)));
  per_sample(state, static_cast<double>(paper.references.legs[0].size()));
}
// One run per controller kind, in the order of all_controller_kinds.
BENCHMARK(BM_SimulateLeg)->DenseRange(0, static_cast<int>(all_controller_kinds.size()) - 1)->Unit(benchmark::kMicrosecond);

//! The reference: the fuzzy law of eq. (6) and the exact ZOH plant in a plain loop over `legs`
//! legs at once (each its own reference; the disturbance shared), writing the trace the metrics
//! read (position, velocity, error, surface, u), clipping u, no virtual call, no option tested.
template <std::size_t legs>
void straight_fuzzy_loop(benchmark::State& state) {
  const PaperLeg paper;
  const FuzzySmcGains& g = paper.scenario.gains.fuzzy;
  const ThirdOrderPlant m = paper.scenario.model();
  const fuzzy::DiagonalMap flc(g.spread_alpha);
  const DiscretePlant& plant = paper.plant;
  const DisturbanceSamples& d = paper.disturbance;
  const double u_max = paper.scenario.simulation.u_max_v;
  const std::size_t n = paper.references.time_s.size();
  std::array<LegTrace, legs> trace;
  for (LegTrace& t : trace)
    for (auto* series : {&t.position, &t.velocity, &t.error, &t.surface, &t.u}) series->resize(n);
  for (auto _ : state) {
    std::array<Eigen::Vector3d, legs> x;
    for (std::size_t leg = 0; leg < legs; ++leg) {
      const JointReference& r = paper.references.legs[leg][0];
      x[leg] = Eigen::Vector3d(r.position, r.velocity, r.acceleration);
    }
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t leg = 0; leg < legs; ++leg) {
        const JointReference& r = paper.references.legs[leg][k];
        const double e = x[leg][0] - r.position, ed = x[leg][1] - r.velocity, edd = x[leg][2] - r.acceleration;
        const double s = edd + g.surface.c1 * ed + g.surface.c0 * e;
        const double u_eq = (r.jerk + m.a2 * x[leg][2] + m.a1 * x[leg][1] + m.a0 * x[leg][0] - g.surface.c1 * edd -
                             g.surface.c0 * ed) / m.b0;
        const double u = std::clamp(u_eq - g.k * s + g.output_scale * flc.evaluate(g.input_scale * s), -u_max, u_max);
        LegTrace& t = trace[leg];
        t.position[k] = x[leg][0];
        t.velocity[k] = x[leg][1];
        t.error[k] = e;
        t.surface[k] = s;
        t.u[k] = u;
        if (k + 1 < n) {
          const DisturbanceSample& ds = d.samples[k];
          x[leg] = plant.step(x[leg], u, ds.start, ds.mid, ds.end);
        }
      }
    }
    benchmark::DoNotOptimize(trace[0].error.back());
  }
  state.SetLabel(std::to_string(legs) + (legs == 1 ? " leg" : " legs interleaved"));
  per_sample(state, static_cast<double>(n * legs));
}
void BM_StraightFuzzyLoop(benchmark::State& state) { straight_fuzzy_loop<1>(state); }
BENCHMARK(BM_StraightFuzzyLoop)->Unit(benchmark::kMicrosecond);
void BM_StraightFuzzyLoopThreeLegs(benchmark::State& state) { straight_fuzzy_loop<3>(state); }
BENCHMARK(BM_StraightFuzzyLoopThreeLegs)->Unit(benchmark::kMicrosecond);

//! The whole paper case as `simulate` runs it (file writing aside): references, three legs,
//! forward kinematics, metrics, fuzzy SMC. Args: the truth (0 reduced, 1 motor, 2 mechanism) and
//! the duration factor (1: the paper's 11.5 s; 10: every phase of the motion ten times longer).
void BM_RunPaperScenario(benchmark::State& state) {
  Scenario scenario = Scenario::paper();
  constexpr std::array<TruthKind, 3> truths{TruthKind::reduced, TruthKind::motor, TruthKind::mechanism};
  scenario.truth.kind = truths[static_cast<std::size_t>(state.range(0))];
  const auto factor = static_cast<double>(state.range(1));
  scenario.task_motion().duration_s *= factor;
  scenario.task_motion().rest_before_s *= factor;
  scenario.task_motion().rest_after_s *= factor;
  for (auto _ : state) benchmark::DoNotOptimize(run(scenario, ControllerKind::fuzzy).metrics.task_mm->iae);
  char label[64];
  std::snprintf(label, sizeof label, "%s, %g s", std::string(to_string(scenario.truth.kind)).c_str(),
                total_time_s(scenario.motion));
  state.SetLabel(label);
}
BENCHMARK(BM_RunPaperScenario)->ArgsProduct({{0, 1, 2}, {1, 10}})->Unit(benchmark::kMillisecond);

//! The same run with the references sampled once beforehand, as the study's and every repeated
//! run of one motion do (run(scenario, kind, references)): Arg, the truth (0 reduced, 2 mechanism).
void BM_RunPaperScenarioSharedReferences(benchmark::State& state) {
  Scenario scenario = Scenario::paper();
  scenario.truth.kind = state.range(0) == 0 ? TruthKind::reduced : TruthKind::mechanism;
  const auto references = std::make_shared<const ReferenceTable>(
      sample_references(ParallelRobot(scenario.geometry()), scenario.task_motion(), scenario.simulation.sample_time_s));
  for (auto _ : state) benchmark::DoNotOptimize(run(scenario, ControllerKind::fuzzy, references).metrics.task_mm->iae);
  state.SetLabel(std::string(to_string(scenario.truth.kind)) + ", references shared");
}
BENCHMARK(BM_RunPaperScenarioSharedReferences)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

//! What a run without shared references pays first: the paper's references (11 501 samples,
//! three legs' inverse kinematics with three derivatives each).
void BM_SampleReferences(benchmark::State& state) {
  const Scenario scenario = Scenario::paper();
  const ParallelRobot robot(scenario.geometry());
  for (auto _ : state)
    benchmark::DoNotOptimize(sample_references(robot, scenario.task_motion(), scenario.simulation.sample_time_s).time_s.data());
  // Per run, not per sample (no per_sample counter): the ratio below compares two runs.
  state.SetItemsProcessed(state.iterations() *
                          (std::llround(total_time_s(scenario.motion) / scenario.simulation.sample_time_s) + 1));
}
BENCHMARK(BM_SampleReferences)->Unit(benchmark::kMillisecond);

//! What a run's memory costs before any arithmetic: writing Arg MB (a paper run touches about 4)
//! into pages the process has just been given (mmap, then munmap: every page faults in, as a
//! run's freshly allocated references and trace do once glibc has returned the last run's memory
//! to the kernel), and the same bytes rewritten in pages already mapped.
void BM_TouchFreshPages(benchmark::State& state) {
  const auto bytes = static_cast<std::size_t>(state.range(0)) << 20;
  for (auto _ : state) {
    void* pages = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (pages == MAP_FAILED) {
      state.SkipWithError("mmap failed");
      break;
    }
    std::memset(pages, 1, bytes);
    benchmark::ClobberMemory();
    munmap(pages, bytes);
  }
  state.SetLabel(std::to_string(state.range(0)) + " MB, every page new");
}
BENCHMARK(BM_TouchFreshPages)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_TouchMappedPages(benchmark::State& state) {
  const auto bytes = static_cast<std::size_t>(state.range(0)) << 20;
  std::vector<unsigned char> pages(bytes, 0);
  unsigned char value = 0;
  for (auto _ : state) {
    std::memset(pages.data(), ++value, bytes);
    benchmark::ClobberMemory();
  }
  state.SetLabel(std::to_string(state.range(0)) + " MB, pages mapped");
}
BENCHMARK(BM_TouchMappedPages)->Arg(4)->Unit(benchmark::kMillisecond);

//! The step of one leg in a whole run on the paper's three legs, references shared (the reduced
//! truth, fuzzy SMC, the end point's kinematics and the metrics included): the reference the
//! independent axes are held to.
void BM_PaperRunLegStep(benchmark::State& state) {
  const Scenario scenario = Scenario::paper();
  const auto references = std::make_shared<const ReferenceTable>(
      make_mechanism(scenario.mechanism)->references(scenario.motion, scenario.simulation.sample_time_s));
  for (auto _ : state) benchmark::DoNotOptimize(run(scenario, ControllerKind::fuzzy, references).metrics.legs[0].error.iae);
  per_sample(state, static_cast<double>(references->time_s.size() * references->legs.size()));
}
BENCHMARK(BM_PaperRunLegStep)->Unit(benchmark::kMillisecond);

//! The same on N independent axes (the `axes` mechanism, Arg N), each its own joint move over the
//! paper's timing: the cost of one axis's step, which the run's sizes set at construction.
void BM_AxesRunLegStep(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  Scenario scenario = Scenario::paper();
  const PointToPointMotion paper = scenario.task_motion();
  scenario.mechanism = AxesSpec{.count = count};
  JointMotion move{.duration_s = paper.duration_s, .rest_before_s = paper.rest_before_s,
                   .rest_after_s = paper.rest_after_s};
  move.start.assign(count, 0.0);
  move.end.clear();
  for (std::size_t i = 0; i < count; ++i) move.end.push_back(0.05 * static_cast<double>(i + 1) / static_cast<double>(count));
  scenario.motion = move;
  scenario.truth = TruthSpec{};
  scenario.truth.extras.assign(count, MotorExtras{});
  const auto references = std::make_shared<const ReferenceTable>(
      make_mechanism(scenario.mechanism)->references(scenario.motion, scenario.simulation.sample_time_s));
  for (auto _ : state) benchmark::DoNotOptimize(run(scenario, ControllerKind::fuzzy, references).metrics.legs[0].error.iae);
  per_sample(state, static_cast<double>(references->time_s.size() * count));
}
BENCHMARK(BM_AxesRunLegStep)->Arg(1)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond);

[[maybe_unused]] const int ratios = bench::report_ratios({
    {.item = "BM_AxesRunLegStep/1", .reference = "BM_PaperRunLegStep",
     .what = "leg step of a run: 1 independent axis / the paper's three legs (target <= 1.2)"},
    {.item = "BM_AxesRunLegStep/3", .reference = "BM_PaperRunLegStep",
     .what = "leg step of a run: 3 independent axes / the paper's three legs (target <= 1.2)"},
    {.item = "BM_AxesRunLegStep/6", .reference = "BM_PaperRunLegStep",
     .what = "leg step of a run: 6 independent axes / the paper's three legs (target <= 1.2)"},
    {.item = "BM_TouchFreshPages/4", .reference = "BM_TouchMappedPages/4",
     .what = "writing 4 MB: into new pages / into mapped pages (the page faults a fresh run pays)"},
    {.item = "BM_RunPaperScenario/0/1", .reference = "BM_TouchFreshPages/4",
     .what = "paper scenario / writing the 4 MB it touches into new pages"},
    {.item = "BM_DisturbanceOfARun/0", .reference = "BM_DisturbanceOfARun/1",
     .what = "a run's disturbance: term by term / rotating phasors"},
    {.item = "BM_SimulateLeg/2", .reference = "BM_PlantStep", .what = "fuzzy-SMC leg step (simulate_leg) / ZOH plant step"},
    {.item = "BM_SimulateLeg/2", .reference = "BM_StraightFuzzyLoop",
     .what = "fuzzy-SMC leg step: simulate_leg / straight loop (target <= 40 ns)"},
    {.item = "BM_StraightFuzzyLoop", .reference = "BM_StraightFuzzyLoopThreeLegs",
     .what = "straight loop: one leg / three legs interleaved, per leg step"},
    {.item = "BM_RunPaperScenario/0/10", .reference = "BM_RunPaperScenario/0/1", .what = "reduced truth: duration x10"},
    {.item = "BM_RunPaperScenario/1/10", .reference = "BM_RunPaperScenario/1/1", .what = "motor truth: duration x10"},
    {.item = "BM_RunPaperScenario/2/10", .reference = "BM_RunPaperScenario/2/1", .what = "mechanism truth: duration x10"},
    {.item = "BM_RunPaperScenario/2/1", .reference = "BM_RunPaperScenario/0/1", .what = "paper scenario: mechanism / reduced truth"},
    {.item = "BM_RunPaperScenario/0/1", .reference = "BM_RunPaperScenarioSharedReferences/0",
     .what = "reduced truth: own references / shared references"},
    {.item = "BM_RunPaperScenarioSharedReferences/0", .reference = "BM_SampleReferences",
     .what = "reduced truth, shared references: the whole run (target 2 ms) / sampling its references"},
});

}  // namespace
