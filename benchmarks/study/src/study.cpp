#include "fsmc/study/study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/tuning/objective.hpp"
#include "job_queue.hpp"

namespace fsmc::study {

namespace {

StudyBudget budget_of(const StudyOptions& options) {
  StudyBudget b = options.quick ? StudyBudget{.tuning = 40, .pareto = 12, .pareto_points = 3}
                                : StudyBudget{.tuning = 1000, .pareto = 60, .pareto_points = 5};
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

//! E_ref, C_ref of the paper's own design (fuzzy SMC, hand-picked gains) on the nominal case,
//! with the objective's default weights.
Yardstick yardstick_of(const tuning::TuningCase& nominal) {
  const tuning::ObjectiveOptions objective;
  const tuning::ReferenceMeasures paper_design =
      tuning::reference_measures(ControllerKind::fuzzy, nominal, nominal.scenario.gains, objective);
  return {.controller = "fuzzy, hand-picked gains",
          .error = paper_design.error,
          .chattering = paper_design.chattering,
          .chatter_weight = objective.chatter_weight,
          .saturation_weight = objective.saturation_weight};
}

//! The tuner's world: the identified model as a reduced truth (the controllers' model too), with
//! a disturbance of the same kind as the scenario's but another realisation (its random part
//! reseeded, its step at another time, its sinusoid at another phase), a robust set of its own
//! magnitudes (1.5 x d, not the judges' 2 x) and its own sensors: tuning's robust set, whose
//! noisy case adds MeasurementNoise to the state (not the judges' encoder and observer). Both
//! seeds derive from the study's `seed`: the disturbance's random part 0x7E57 + seed, the
//! noise 1000 + seed (tuning::MeasurementNoise::seed).
//! The tuner's larger disturbance: smaller than the judges' (2 x), so that no judging case is a
//! case the tuner saw.
constexpr double tuning_disturbance_factor = 1.5;

std::vector<tuning::TuningCase> tuning_set_of(const Scenario& scenario, const ThirdOrderPlant& model,
                                              std::uint64_t seed) {
  const std::uint64_t disturbance_seed = 0x7E57ULL + seed;
  const std::uint64_t noise_seed = 1000 + seed;
  Scenario s = scenario;
  s.truth = TruthSpec{};
  s.plant = model;
  s.controller_model = model;
  s.simulation.sensing.reset();
  double step_time = 1.0;
  for (const Disturbance::Step& step : scenario.disturbance.steps()) step_time = step.time_s;
  s.disturbance = another_realisation(scenario.disturbance, disturbance_seed, step_time + 0.75, std::numbers::pi / 3.0);
  tuning::RobustSetOptions robust;
  robust.disturbance_factor = tuning_disturbance_factor;
  robust.noise.seed = noise_seed;
  std::vector<tuning::TuningCase> set = tuning::robust_cases(s, robust);
  for (tuning::TuningCase& c : set) c.name = "tuning_" + c.name;
  return set;
}

std::string tuning_case_description(tuning::RobustCase c) {
  const std::string base = "identified model as a reduced plant, another disturbance realisation";
  switch (c) {
    case tuning::RobustCase::nominal: return base;
    case tuning::RobustCase::model_high: return base + "; the controllers' model +20 % off it";
    case tuning::RobustCase::model_low: return base + "; the controllers' model -20 % off it";
    case tuning::RobustCase::disturbance:
      return base + "; every disturbance component x " + format_number(tuning_disturbance_factor);
    case tuning::RobustCase::noise: return base + "; noisy sensors (own seed)";
  }
  return base;
}

//! A run that diverges is a result of the study (the law fails that case), not an error of it.
ControllerRun run_case(const StudyCase& c, const ControllerStudy& controller, const ControllerGains& gains,
                       const std::shared_ptr<const ReferenceTable>& references, bool keep_trace) {
  const ControllerKind kind = controller.kind;
  Scenario s = c.scenario;
  s.gains = gains;
  ControllerRun out{.controller = controller.name};
  try {
    RunResult r = run(s, kind, references);
    if (keep_trace) out.trace = std::move(r.trace);
    out.metrics = r.metrics;
  } catch (const SimulationDiverged& diverged) {
    out.failure = RunFailure{.time_s = diverged.time_s(), .leg = diverged.leg(), .message = diverged.what()};
  }
  return out;
}

//! The largest push the diagonal fuzzy term can give (output_scale = 1) for these gains.
double fuzzy_reach_per_volt(const ThirdOrderPlant& model, FuzzySmcGains gains) {
  gains.output_scale = 1.0;
  const FuzzySmc law(model, gains);
  return std::abs(law.fuzzy_term(1e3 * 3.0 / gains.input_scale));
}

}  // namespace

std::vector<std::pair<ControllerKind, std::string>> study_controllers() {
  std::vector<std::pair<ControllerKind, std::string>> list;
  for (ControllerKind kind : all_controller_kinds) {
    list.emplace_back(kind, std::string(to_string(kind)));
    for (const StudyVariant& variant : study_variants(kind)) list.emplace_back(kind, std::string(variant.name));
  }
  return list;
}

const ControllerStudy& controller_named(const StudyResult& result, std::string_view name) {
  for (const ControllerStudy& c : result.controllers)
    if (c.name == name) return c;
  throw std::logic_error("the study has no controller '" + std::string(name) + "'");
}

std::size_t case_index(const StudyResult& result, JudgingCase c) {
  const std::size_t i = index_of(c);
  if (i >= result.cases.size() || result.cases[i].judging != c)
    throw std::logic_error("the study has no case '" + std::string(to_string(c)) + "' at its index " + std::to_string(i));
  return i;
}

namespace {

//! The experiment up to its runs: the model identified on the truth, the tuning set, the judging
//! and Monte Carlo cases, the yardstick (when any controller is tuned), and the controllers with
//! the gains given for them.
StudyResult set_up_study(const Scenario& scenario, const StudyOptions& options,
                         std::vector<tuning::TuningCase>& tuning_set) {
  StudyResult result;
  result.scenario = scenario;
  result.budget = budget_of(options);
  result.seed = options.seed;

  say(options, "experiments on the " + std::string(to_string(scenario.truth.kind)) +
                   " truth: a step, a PRBS and a validation PRBS on leg 1, fitted with the automatic start");
  result.identification = identify_on_truth(scenario, options.seed);
  result.model = result.identification.model;

  tuning_set = tuning_set_of(scenario, result.model, options.seed);
  for (tuning::RobustCase c : tuning::all_robust_cases)
    result.tuning_cases.emplace_back(tuning_set.at(tuning::index_of(c)).name, tuning_case_description(c));
  result.cases = robustness_cases(scenario, result.model);
  const std::size_t truths = options.monte_carlo_truths > 0 ? static_cast<std::size_t>(options.monte_carlo_truths)
                                                            : (options.quick ? 8 : 50);
  result.monte_carlo_cases = monte_carlo_cases(scenario, result.model, truths, options.seed, result.monte_carlo_ranges);
  const auto given = [&](const std::string& name) { return options.given_gains && options.given_gains->contains(name); };
  const auto controllers = study_controllers();
  if (std::any_of(controllers.begin(), controllers.end(), [&](const auto& c) { return !given(c.second); }))
    result.yardstick = yardstick_of(tuning_set.at(tuning::index_of(tuning::RobustCase::nominal)));
  result.paper_fuzzy_reach_v = scenario.disturbance.bound() / result.model.b0 + scenario.gains.classic.epsilon;

  for (const auto& [kind, name] : controllers) {
    ControllerStudy study{.kind = kind, .name = name, .gains_source = "hand-picked (scenario)", .gains = scenario.gains};
    if (options.given_gains)
      if (const auto found = options.given_gains->find(name); found != options.given_gains->end()) {
        study.gains = found->second.gains;
        study.gains_source = found->second.source;
      }
    result.controllers.push_back(std::move(study));
  }
  return result;
}

//! Every case runs the scenario's motion: its references are sampled once per sample time,
//! before anything runs, and shared by every run (the study keeps the nominal case's trace).
struct CaseReferences {
  std::vector<std::shared_ptr<const ReferenceTable>> cases;
  std::vector<std::shared_ptr<const ReferenceTable>> monte_carlo;
};

CaseReferences sample_case_references(const StudyResult& result) {
  std::map<double, std::shared_ptr<const ReferenceTable>> by_step;
  auto references_of = [&](const StudyCase& c) {
    const double h = c.scenario.simulation.sample_time_s;
    auto found = by_step.find(h);
    if (found == by_step.end())
      found = by_step
                  .emplace(h, std::make_shared<const ReferenceTable>(
                                  sample_references(ParallelRobot(c.scenario.geometry()), c.scenario.task_motion(), h)))
                  .first;
    return found->second;
  };
  CaseReferences references;
  for (const StudyCase& c : result.cases) references.cases.push_back(references_of(c));
  for (const StudyCase& c : result.monte_carlo_cases) references.monte_carlo.push_back(references_of(c));
  return references;
}

//! One queue for the whole study: each controller's tuning is a job (its objective on one
//! thread: the controllers, not the legs, share the cores, which keeps both cores busy through
//! the NLopt bookkeeping and the Pareto sweep's setup), and when it has the gains it queues its
//! runs on the truth, so that judging one law overlaps tuning the next. Every job writes only
//! its own slot and an objective's numbers do not depend on its thread count, so the results
//! are those of a serial study.
class StudyJobs {
public:
  StudyJobs(StudyResult& result, const StudyOptions& options, const std::vector<tuning::TuningCase>& tuning_set)
      : result_(result),
        options_(options),
        tuning_set_(tuning_set),
        references_(sample_case_references(result)),
        doubled_(case_index(result, JudgingCase::disturbance_x2)),
        fronts_(result.controllers.size()) {}

  //! Every controller: judged at once when its gains were given, else tuned first.
  void run() {
    const auto given = [&](const std::string& name) {
      return options_.given_gains && options_.given_gains->contains(name);
    };
    for (std::size_t i = 0; i < result_.controllers.size(); ++i) {
      if (given(result_.controllers[i].name))
        queue_runs(i);
      else
        queue_.add([this, i] { tune(i); });
    }
    say(options_, "judging on the " + std::string(to_string(result_.scenario.truth.kind)) + " truth: " +
                      std::to_string(result_.cases.size()) + " cases, " +
                      std::to_string(result_.monte_carlo_cases.size()) + " Monte Carlo truths and the Pareto points of " +
                      std::to_string(result_.controllers.size()) + " controllers, each as soon as it is tuned");
    queue_.run(options_.threads);
  }

private:
  void say_locked(const std::string& line) {
    const std::lock_guard lock(say_mutex_);
    say(options_, line);
  }

  //! Controller i's runs on every judging case, every Monte Carlo truth and, for each of its
  //! Pareto points, the nominal and doubled-disturbance cases; its slots only: no other job
  //! touches them.
  void queue_runs(std::size_t i) {
    ControllerStudy* study = &result_.controllers[i];
    const StudyResult* r = &result_;
    study->runs.resize(result_.cases.size());
    study->monte_carlo.resize(result_.monte_carlo_cases.size());
    study->held_out_front.resize(fronts_[i].size());
    for (std::size_t c = 0; c < result_.cases.size(); ++c)
      queue_.add([study, r, c, refs = references_.cases[c]] {
        study->runs[c] = run_case(r->cases[c], *study, study->gains, refs, c == 0);
      });
    for (std::size_t m = 0; m < result_.monte_carlo_cases.size(); ++m)
      queue_.add([study, r, m, refs = references_.monte_carlo[m]] {
        study->monte_carlo[m] = summarise(run_case(r->monte_carlo_cases[m], *study, study->gains, refs, false));
      });
    for (std::size_t p = 0; p < fronts_[i].size(); ++p)
      queue_.add([study, r, gains = fronts_[i][p], p, doubled = doubled_, nominal_refs = references_.cases[0],
                  doubled_refs = references_.cases[doubled_]] {
        const auto nominal = summarise(run_case(r->cases[0], *study, gains, nominal_refs, false));
        const auto twice = summarise(run_case(r->cases[doubled], *study, gains, doubled_refs, false));
        HeldOutPoint& out = study->held_out_front[p];
        out.diverged = !nominal || !twice;
        if (nominal) out.iae = nominal->joint_iae, out.chattering = nominal->chattering;
        if (twice) out.max_error_doubled_d = twice->joint_max, out.chattering_doubled_d = twice->chattering;
      });
  }

  //! Controller i tuned on the model, then its Pareto sweep: its best gains at every chatter
  //! weight are what is judged on the truth beside the tuned gains.
  void tune(std::size_t i) {
    ControllerStudy& study = result_.controllers[i];
    const StudyBudget& budget = result_.budget;
    tuning::TuningOptions t = tuning_options(options_, *result_.yardstick, budget.tuning);
    t.objective.threads = 1;
    std::string goal;
    if (study.name == "fuzzy_paper") {
      // The paper's law: the fuzzy term must reach D / b0 + epsilon, as the switching term of
      // eq. (4) does; its spread stays the paper's, so that reach = output_scale x max|U|.
      const double per_volt = fuzzy_reach_per_volt(result_.model, study.gains.fuzzy);
      const double lowest = result_.paper_fuzzy_reach_v / per_volt;
      t.parameters.push_back({.name = "spread_alpha", .fixed = study.gains.fuzzy.spread_alpha});
      t.parameters.push_back({.name = "output_scale", .lower = lowest, .upper = std::max(100.0, 10.0 * lowest)});
      goal = ", output_scale >= " + std::to_string(lowest);
    }
    say_locked("tuning " + study.name + " on the identified model (" + std::to_string(budget.tuning) +
               " evaluations on " + std::to_string(tuning_set_.size()) + " cases" + goal + ")");
    study.tuning = tuning::tune_gains(study.kind, tuning_set_, t);
    study.gains = study.tuning->best_gains;
    study.gains_source = "tuned";

    say_locked("Pareto front of " + study.name + " (" + std::to_string(budget.pareto_points) + " weights)");
    tuning::TuningOptions pareto_options = t;
    pareto_options.search.max_evaluations = budget.pareto;
    std::vector<tuning::TuningCase> start_set = tuning_set_;
    for (tuning::TuningCase& c : start_set) c.scenario.gains = study.gains;
    const tuning::ParetoResult front = tuning::pareto_front(
        study.kind, start_set, pareto_options,
        {.points = budget.pareto_points, .min_chatter_weight = 1e-2, .max_chatter_weight = 10.0});
    ParetoFront points{.controller = study.name};
    for (const tuning::FrontPoint& p : front.front) {
      points.error.push_back(p.error);
      points.chattering.push_back(p.chattering);
    }
    study.pareto = std::move(points);
    for (const tuning::ParetoPoint& p : front.points) fronts_[i].push_back(p.gains);
    say_locked("judging " + study.name + " on the " + std::string(to_string(result_.scenario.truth.kind)) + " truth");
    queue_runs(i);
  }

  StudyResult& result_;
  const StudyOptions& options_;
  const std::vector<tuning::TuningCase>& tuning_set_;
  const CaseReferences references_;
  const std::size_t doubled_;
  std::vector<std::vector<ControllerGains>> fronts_;
  std::mutex say_mutex_;
  detail::JobQueue queue_;
};

}  // namespace

void validate(const StudyOptions& options, FieldNames names) { validate_options(options, study_option_fields, names); }

StudyResult run_study(const Scenario& scenario, const StudyOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  validate(options);
  if (options.given_gains) {
    const auto controllers = study_controllers();
    for (const auto& given : *options.given_gains)
      if (std::none_of(controllers.begin(), controllers.end(), [&](const auto& c) { return c.second == given.first; }))
        throw std::logic_error("run_study: gains given for '" + given.first + "', which is no controller of the study");
  }
  std::vector<tuning::TuningCase> tuning_set;
  StudyResult result = set_up_study(scenario, options, tuning_set);
  StudyJobs(result, options, tuning_set).run();
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace fsmc::study
