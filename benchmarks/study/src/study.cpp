#include "fsmc/study/study.hpp"

#include <chrono>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/tuning/objective.hpp"

namespace fsmc::study {

namespace {

StudyBudget budget_of(const StudyOptions& options) {
  StudyBudget b = options.quick ? StudyBudget{.tuning = 40, .pareto = 12, .pareto_points = 3}
                                : StudyBudget{.tuning = 300, .pareto = 60, .pareto_points = 5};
  if (options.tuning_evaluations > 0) b.tuning = options.tuning_evaluations;
  if (options.pareto_evaluations > 0) b.pareto = options.pareto_evaluations;
  if (options.pareto_points > 0) b.pareto_points = options.pareto_points;
  return b;
}

void say(const StudyOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

//! The same objective, yardstick, robust set and budget for every controller: what makes the
//! comparison fair.
tuning::TuningOptions tuning_options(const StudyOptions& options, const Yardstick& yardstick, int evaluations) {
  tuning::TuningOptions t;
  t.objective.chatter_weight = yardstick.chatter_weight;
  t.objective.saturation_weight = yardstick.saturation_weight;
  t.objective.error_reference = yardstick.error;
  t.objective.chatter_reference = yardstick.chattering;
  t.search.max_evaluations = evaluations;
  t.search.seed = options.seed;
  t.keep_history = false;
  return t;
}

//! E_ref, C_ref of the paper's own design (fuzzy SMC, hand-picked gains) on the nominal case.
Yardstick yardstick_of(const tuning::TuningCase& nominal) {
  const tuning::Objective paper_design(ControllerKind::fuzzy, {nominal}, nominal.scenario.gains);
  return {.controller = "fuzzy, hand-picked gains",
          .error = paper_design.error_reference(),
          .chattering = paper_design.chatter_reference(),
          .chatter_weight = paper_design.options().chatter_weight,
          .saturation_weight = paper_design.options().saturation_weight};
}

//! A run that diverges is a result of the study (the law fails that case), not an error of it.
ControllerRun run_case(const StudyCase& c, ControllerKind kind, const ControllerGains& gains) {
  Scenario s = c.scenario;
  s.gains = gains;
  ControllerRun out{.controller = std::string(to_string(kind))};
  try {
    RunResult r = run(s, kind);
    out.trace = std::move(r.trace);
    out.metrics = r.metrics;
  } catch (const SimulationDiverged& diverged) {
    out.failure = RunFailure{.time_s = diverged.time_s(), .leg = diverged.leg(), .message = diverged.what()};
  }
  return out;
}

}  // namespace

std::vector<ControllerKind> study_controllers() {
  return {all_controller_kinds.begin(), all_controller_kinds.end()};
}

StudyResult run_study(const Scenario& scenario, const StudyOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const StudyBudget budget = budget_of(options);
  StudyResult result;
  result.scenario = scenario;
  result.budget = budget;
  result.seed = options.seed;

  say(options, "identifying the servo from the full-order motor's step and PRBS records");
  result.identification = identify_motor(scenario.motor);
  result.model = result.identification.formula;
  for (const MotorExperimentFit& fit : result.identification.fits)
    if (fit.experiment == "prbs" && fit.result.converged()) result.model = fit.result.plant;

  result.cases = robustness_cases(scenario, result.model);
  const Scenario& nominal = result.cases.front().scenario;
  const std::vector<tuning::TuningCase> tuning_set = tuning::robust_cases(nominal);
  for (const tuning::TuningCase& c : tuning_set) result.tuning_cases.push_back(c.name);
  if (!options.gains_dir) result.yardstick = yardstick_of(tuning_set.front());

  // Every gains file is read before anything runs, so that a bad one fails the study at once.
  for (ControllerKind kind : study_controllers()) {
    ControllerStudy study{.kind = kind, .gains_source = "hand-picked (scenario)", .gains = nominal.gains};
    if (options.gains_dir) {
      const std::filesystem::path file = *options.gains_dir / (std::string(to_string(kind)) + ".yaml");
      if (std::filesystem::exists(file)) {
        io::load_gains(file.string(), study.gains);
        study.gains_source = "file " + file.string();
      }
    }
    result.controllers.push_back(std::move(study));
  }

  for (ControllerStudy& study : result.controllers) {
    const ControllerKind kind = study.kind;
    const std::string name(to_string(kind));
    if (!options.gains_dir) {
      say(options, "tuning " + name + " (" + std::to_string(budget.tuning) + " evaluations on " +
                       std::to_string(tuning_set.size()) + " cases)");
      study.tuning = tuning::tune_gains(kind, tuning_set, tuning_options(options, *result.yardstick, budget.tuning));
      study.gains = study.tuning->best_gains;
      study.gains_source = "tuned";

      say(options, "Pareto front of " + name + " (" + std::to_string(budget.pareto_points) + " weights)");
      tuning::TuningOptions pareto_options = tuning_options(options, *result.yardstick, budget.pareto);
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
  }
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace fsmc::study
