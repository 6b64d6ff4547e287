// One inference of the paper's diagonal fuzzy controller, four ways and side by side with
// fuzzylite 6 (Mamdani, min/max, centroid at its default resolution and at 1000) when
// libfuzzylite-dev is installed: ns per inference, and the largest difference from the exact
// map over S = -3.5..3.5 in steps of 1e-3 (the closed form is the exact map: it agrees with the
// generic exact centroid to ~3e-15, tests/core/test_fuzzy_diagonal.cpp).
//   build/bench_fuzzy                       the table of fuzzysmc_bench_main.cpp follows the runs
//   build/fuzzysmc_bench --benchmark_filter=Flc --table-out flc.md
// Every benchmark walks the same inputs: S from -3.5 to 3.5 in steps of 0.0137 (every segment,
// both ends of the universe, the saturated ends).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "fsmc/core/fuzzy_diagonal.hpp"
#include "fuzzysmc_bench.hpp"

#ifdef FSMC_HAVE_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace {

using namespace fsmc;

double next_input(double s) { return s > 3.5 ? -3.5 : s + 0.0137; }

struct Accuracy {
  double max_error = 0.0;
  bool monotone = true;  //!< non-increasing along the sweep, to 1e-12
};

//! f against the closed form over S = -3.5..3.5, step 1e-3.
template <class F>
Accuracy accuracy(F&& f) {
  const fuzzy::DiagonalMap exact(1.0);
  Accuracy a;
  double previous = std::numeric_limits<double>::infinity();
  for (int i = -3500; i <= 3500; ++i) {
    const double s = 1e-3 * i;
    const double u = f(s);
    a.max_error = std::max(a.max_error, std::abs(u - exact.evaluate(s)));
    a.monotone = a.monotone && u <= previous + 1e-12;
    previous = u;
  }
  return a;
}

//! The timed loop and the table's counters; `label` is "tool|setting".
template <class F>
void inference(benchmark::State& state, F&& f, const std::string& label) {
  double s = -3.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(s));
    s = next_input(s);
  }
  const Accuracy a = accuracy(f);
  state.SetLabel(label);
  state.counters["max_error"] = a.max_error;
  state.counters["monotone"] = a.monotone ? 1.0 : 0.0;
}

void BM_FlcClosedForm(benchmark::State& state) {
  const fuzzy::DiagonalMap map(1.0);
  inference(state, [&](double s) { return map.evaluate(s); }, "fuzzysmc|exact centroid, closed form (DiagonalMap)");
}
BENCHMARK(BM_FlcClosedForm);

void BM_FlcGenericExact(benchmark::State& state) {
  const fuzzy::MamdaniRuleBase rules = fuzzy::diagonal_rule_base(1.0);
  inference(state, [&](double s) { return rules.evaluate(s); }, "fuzzysmc|exact centroid, any rule base");
}
BENCHMARK(BM_FlcGenericExact);

void BM_FlcSampled(benchmark::State& state) {
  const fuzzy::MamdaniRuleBase rules = fuzzy::diagonal_rule_base(1.0);
  const int resolution = static_cast<int>(state.range(0));
  inference(state, [&](double s) { return rules.evaluate_sampled(s, resolution); },
            "fuzzysmc|centroid sampled at " + std::to_string(resolution) + " midpoints");
}
BENCHMARK(BM_FlcSampled)->Arg(100)->Arg(1000);

#ifdef FSMC_HAVE_FUZZYLITE
//! The same controller in fuzzylite: the terms of diagonal_rule_base(1) (shoulders as ramps),
//! the anti-diagonal rules, min implication, max aggregation, centroid; S clamped to [-3, 3] as
//! ours is, 0 when nothing fires as ours.
std::unique_ptr<fl::Engine> fuzzylite_diagonal(int resolution) {
  const std::array<double, 7> c = fuzzy::diagonal_term_centres(1.0);
  const auto add_terms = [&](fl::Variable& v, char prefix) {
    const char* names[] = {"MB", "MM", "MS", "Z", "PS", "PM", "PB"};
    v.addTerm(new fl::Ramp(prefix + std::string(names[0]), c[1], c[0]));  // 1 at and below -3
    for (std::size_t i = 1; i < 6; ++i) v.addTerm(new fl::Triangle(prefix + std::string(names[i]), c[i - 1], c[i], c[i + 1]));
    v.addTerm(new fl::Ramp(prefix + std::string(names[6]), c[5], c[6]));
  };
  auto engine = std::make_unique<fl::Engine>("diagonal");
  auto* s = new fl::InputVariable("S", -3.0, 3.0);
  s->setLockValueInRange(true);
  add_terms(*s, 'S');
  engine->addInputVariable(s);
  auto* u = new fl::OutputVariable("U", -3.0, 3.0);
  add_terms(*u, 'U');
  u->setAggregation(new fl::Maximum);
  u->setDefuzzifier(new fl::Centroid(resolution));
  u->setDefaultValue(0.0);
  engine->addOutputVariable(u);
  auto* rules = new fl::RuleBlock("anti-diagonal");
  rules->setImplication(new fl::Minimum);
  rules->setActivation(new fl::General);
  const char* in[] = {"SMB", "SMM", "SMS", "SZ", "SPS", "SPM", "SPB"};
  const char* out[] = {"UPB", "UPM", "UPS", "UZ", "UMS", "UMM", "UMB"};
  for (std::size_t i = 0; i < 7; ++i)
    rules->addRule(fl::Rule::parse(std::string("if S is ") + in[i] + " then U is " + out[i], engine.get()));
  engine->addRuleBlock(rules);
  std::string status;
  if (!engine->isReady(&status)) throw std::runtime_error("fuzzylite: " + status);
  return engine;
}

void BM_FlcFuzzylite(benchmark::State& state) {
  // 0: fuzzylite's default resolution (IntegralDefuzzifier::defaultResolution(), 100 in 6.0).
  const int resolution = state.range(0) == 0 ? fl::IntegralDefuzzifier::defaultResolution()
                                             : static_cast<int>(state.range(0));
  const std::unique_ptr<fl::Engine> engine = fuzzylite_diagonal(resolution);
  fl::InputVariable& s_in = *engine->getInputVariable(0);
  fl::OutputVariable& u_out = *engine->getOutputVariable(0);
  inference(
      state,
      [&](double s) {
        s_in.setValue(s);
        engine->process();
        return u_out.getValue();
      },
      std::string("fuzzylite ") + fl::fuzzylite::version() + "|Mamdani min/max, centroid at " +
          std::to_string(resolution) + (state.range(0) == 0 ? " (default)" : ""));
}
BENCHMARK(BM_FlcFuzzylite)->Arg(0)->Arg(1000);
#endif

[[maybe_unused]] const int ratios = bench::report_ratios({
    {.item = "BM_FlcGenericExact", .reference = "BM_FlcClosedForm", .what = "generic exact centroid / closed form"},
#ifdef FSMC_HAVE_FUZZYLITE
    {.item = "BM_FlcFuzzylite/0", .reference = "BM_FlcClosedForm",
     .what = "fuzzylite at its default resolution / closed form (target >= 100x)"},
#endif
});

}  // namespace
