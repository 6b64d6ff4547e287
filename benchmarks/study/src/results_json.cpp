#include "fsmc/io/results.hpp"
#include "fsmc/study/summary.hpp"
#include "report_parts.hpp"

namespace fsmc::study::detail {

namespace {

nlohmann::json plant_json(const ThirdOrderPlant& p) {
  return {{"a0", p.a0}, {"a1", p.a1}, {"a2", p.a2}, {"b0", p.b0}};
}

nlohmann::json summary_json(const RunSummary& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const SummaryField& field : summary_fields()) j[std::string(field.key)] = s.*field.value;
  return j;
}

}  // namespace

nlohmann::json results_json(const StudyResult& r, const std::vector<ClaimCheck>& claims) {
  nlohmann::json j;
  j["scenario"] = r.scenario.name;
  j["seed"] = r.seed;
  j["budget"] = {{"tuning_evaluations", r.budget.tuning},
                 {"pareto_evaluations_per_point", r.budget.pareto},
                 {"pareto_points", r.budget.pareto_points}};
  j["tuning_cases"] = r.tuning_cases;
  if (r.yardstick)
    j["yardstick"] = {{"controller", r.yardstick->controller},
                      {"error_reference", r.yardstick->error},
                      {"chatter_reference_v_s", r.yardstick->chattering}};
  j["plant"] = {{"formula", plant_json(r.identification.formula)}, {"controllers_model", plant_json(r.model)}};
  for (const MotorExperimentFit& fit : r.identification.fits)
    j["plant"]["fits"][fit.experiment] = {{"plant", plant_json(fit.result.plant)},
                                          {"fit_percent", fit.result.fit_percent},
                                          {"formula_fit_percent", fit.formula_fit_percent}};
  for (const StudyCase& c : r.cases) j["cases"].push_back({{"name", c.name}, {"description", c.description}});
  for (const ControllerStudy& c : r.controllers) {
    nlohmann::json controller;
    controller["gains_source"] = c.gains_source;
    if (c.tuning) {
      controller["tuning"] = {{"evaluations", c.tuning->evaluations},
                              {"start_cost", c.tuning->start.cost},
                              {"best_cost", c.tuning->best.cost},
                              {"parameters", nlohmann::json::object()}};
      for (std::size_t i = 0; i < c.tuning->parameters.size(); ++i)
        controller["tuning"]["parameters"][c.tuning->parameters[i].name] = c.tuning->best_values[i];
    }
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      const ControllerRun& run = c.runs[i];
      nlohmann::json j_run;
      if (run.failure) {
        j_run["diverged"] = {{"time_s", run.failure->time_s}, {"leg", run.failure->leg}, {"message", run.failure->message}};
      } else {
        j_run = io::to_json(run.metrics);
        j_run["summary"] = summary_json(summarise(run.metrics));
      }
      controller["cases"][r.cases[i].name] = std::move(j_run);
    }
    if (c.pareto) controller["pareto"] = {{"error", c.pareto->error}, {"chattering_v_s", c.pareto->chattering}};
    j["controllers"][std::string(to_string(c.kind))] = std::move(controller);
  }
  for (const ClaimCheck& claim : claims) {
    nlohmann::json ratios = nlohmann::json::object();
    for (const auto& [name, ratio] : claim.ratios) ratios[name] = ratio;
    j["verdict"].push_back({{"claim", claim.claim},
                            {"measure", claim.measure},
                            {"fuzzy_ratio", claim.fuzzy_ratio},
                            {"threshold", claim.threshold},
                            {"supported", claim.supported},
                            {"ratios", std::move(ratios)},
                            {"finding", claim.finding}});
  }
  return j;
}

}  // namespace fsmc::study::detail
