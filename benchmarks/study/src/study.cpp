#include "fsmc/study/study.hpp"

#include <chrono>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/scenario_yaml.hpp"

namespace fsmc::study {

namespace {

struct Budget {
  int tuning;
  int pareto;
  int pareto_points;
};

Budget budget_of(const StudyOptions& options) {
  Budget b = options.quick ? Budget{.tuning = 40, .pareto = 12, .pareto_points = 3}
                           : Budget{.tuning = 300, .pareto = 60, .pareto_points = 5};
  if (options.tuning_evaluations > 0) b.tuning = options.tuning_evaluations;
  if (options.pareto_evaluations > 0) b.pareto = options.pareto_evaluations;
  if (options.pareto_points > 0) b.pareto_points = options.pareto_points;
  return b;
}

void say(const StudyOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

//! The same objective, robust set and budget for every controller: what makes the comparison fair.
tuning::TuningOptions tuning_options(const StudyOptions& options, int evaluations) {
  tuning::TuningOptions t;
  t.search.max_evaluations = evaluations;
  t.search.seed = options.seed;
  t.keep_history = false;
  return t;
}

ControllerRun run_case(const StudyCase& c, ControllerKind kind, const ControllerGains& gains) {
  Scenario s = c.scenario;
  s.gains = gains;
  RunResult r = run(s, kind);
  return {.controller = std::string(to_string(kind)), .trace = std::move(r.trace), .metrics = r.metrics};
}

}  // namespace

std::vector<ControllerKind> study_controllers() {
  // Super-twisting (core: super_twisting.hpp) joins when the tuner has its parameter table.
  return {ControllerKind::classic, ControllerKind::boundary, ControllerKind::fuzzy, ControllerKind::pid};
}

StudyResult run_study(const Scenario& scenario, const StudyOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const Budget budget = budget_of(options);
  StudyResult result;
  result.scenario = scenario;

  say(options, "identifying the servo from the full-order motor's step and PRBS records");
  result.identification = identify_motor(scenario.motor);
  result.model = result.identification.formula;
  for (const MotorExperimentFit& fit : result.identification.fits)
    if (fit.experiment == "prbs" && fit.result.converged()) result.model = fit.result.plant;

  result.cases = robustness_cases(scenario, result.model);
  const Scenario& nominal = result.cases.front().scenario;
  const std::vector<tuning::TuningCase> tuning_set = tuning::robust_cases(nominal);

  for (ControllerKind kind : study_controllers()) {
    const std::string name(to_string(kind));
    ControllerStudy study{.kind = kind, .gains_source = "hand-picked (scenario)", .gains = nominal.gains};
    if (options.gains_dir) {
      const std::filesystem::path file = *options.gains_dir / (name + ".yaml");
      if (std::filesystem::exists(file)) {
        io::load_gains(file.string(), study.gains);
        study.gains_source = "file " + file.string();
      }
    } else {
      say(options, "tuning " + name + " (" + std::to_string(budget.tuning) + " evaluations on " +
                       std::to_string(tuning_set.size()) + " cases)");
      study.tuning = tuning::tune_gains(kind, tuning_set, tuning_options(options, budget.tuning));
      study.gains = study.tuning->best_gains;
      study.gains_source = "tuned";

      say(options, "Pareto front of " + name + " (" + std::to_string(budget.pareto_points) + " weights)");
      tuning::TuningOptions pareto_options = tuning_options(options, budget.pareto);
      std::vector<tuning::TuningCase> start_set = tuning_set;
      for (tuning::TuningCase& c : start_set) c.scenario.gains = study.gains;
      const tuning::ParetoResult front = tuning::pareto_front(
          kind, start_set, pareto_options, {.points = budget.pareto_points, .min_chatter_weight = 1e-2, .max_chatter_weight = 10.0});
      ParetoFront points{.controller = name};
      for (const tuning::FrontPoint& p : front.front) {
        points.error.push_back(p.error_ratio * front.error_reference);
        points.chattering.push_back(p.chatter_ratio * front.chatter_reference);
      }
      study.pareto = std::move(points);
    }
    say(options, "running " + name + " on " + std::to_string(result.cases.size()) + " cases");
    for (const StudyCase& c : result.cases) study.runs.push_back(run_case(c, kind, study.gains));
    result.controllers.push_back(std::move(study));
  }
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace fsmc::study
