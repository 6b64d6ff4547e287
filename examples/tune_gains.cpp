// The fuzzy sliding-mode controller's gains tuned (fsmc::tuning) on a short motion of the paper's
// robot: c0, c1, K, the fuzzy scalings and spread against tracking error and chattering, from the
// paper's gains. The tuned cost is then recomputed from a plain simulation (fsmc::run) of the start
// and tuned gains: J = iae / iae_start + 0.1 chattering / chattering_start + 10 saturated share,
// each the mean over the three legs (tuning/objective.hpp).
#include <cstdio>

#include "fsmc/core/scenario.hpp"
#include "fsmc/tuning/tuner.hpp"

namespace {
struct LegMeans {
  double iae = 0.0, chattering = 0.0, saturated = 0.0;
};
LegMeans simulate(fsmc::Scenario scenario, const fsmc::ControllerGains& gains) {
  scenario.gains = gains;
  const fsmc::RunResult run = fsmc::run(scenario, fsmc::ControllerKind::fuzzy);
  LegMeans m;
  for (const fsmc::LegMetrics& leg : run.metrics.legs) {
    m.iae += leg.error.iae / 3.0;
    m.chattering += leg.chattering / 3.0;
    m.saturated += leg.saturated_fraction / 3.0;
  }
  return m;
}
}  // namespace

int main() {
  fsmc::Scenario scenario = fsmc::Scenario::paper();  // the paper's robot, servo and disturbance
  scenario.task_motion().end_m = fsmc::Vec2(0.26, 0.26);     // 10 mm in 1 s instead of 50 mm in 10 s: quick
  scenario.task_motion().duration_s = 1.0;
  scenario.task_motion().rest_before_s = 0.1;
  scenario.task_motion().rest_after_s = 0.2;

  fsmc::tuning::TuningOptions options;  // iae and chattering, weights 1 and 0.1; CRS2 then BOBYQA
  options.search.max_evaluations = 80;
  fsmc::tuning::TuningCase nominal;  // exact measurements (no noise)
  nominal.name = "short";
  nominal.scenario = scenario;
  const fsmc::tuning::TuningResult result = fsmc::tuning::tune_gains(fsmc::ControllerKind::fuzzy, {nominal}, options);
  std::printf("%s\n", result.brief_report().c_str());

  const LegMeans start = simulate(scenario, result.start_gains), best = simulate(scenario, result.best_gains);
  const double cost = best.iae / start.iae + 0.1 * best.chattering / start.chattering + 10.0 * best.saturated;
  std::printf("start cost = %.12g\n", result.start.cost);
  std::printf("tuned cost = %.12g\n", result.best.cost);
  std::printf("tuned cost by simulation = %.12g\n", cost);
  std::printf("tuned iae = %.6g rad s (start %.6g), chattering = %.6g V/s (start %.6g)\n", best.iae, start.iae,
              best.chattering, start.chattering);
}
