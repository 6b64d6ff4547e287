#include "fsmc/io/results.hpp"
#include "fsmc/study/comparison.hpp"
#include "fsmc/study/summary.hpp"
#include "report_parts.hpp"

namespace fsmc::study::detail {

namespace {

nlohmann::json summary_json(const RunSummary& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const SummaryField& field : summary_fields()) j[std::string(field.key)] = s.*field.value;
  return j;
}

//! The plant: the formula, the controllers' model, and each experiment's record and fit.
nlohmann::json plant_json(const StudyResult& r) {
  const PlantIdentification& id = r.identification;
  nlohmann::json plant = {{"formula", io::to_json(id.formula)},
                          {"formula_validation_fit_percent", id.formula_validation_fit_percent},
                          {"controllers_model", io::to_json(r.model)},
                          {"controllers_model_source", id.model_source},
                          {"legs_held", id.legs_held},
                          {"encoder_quantum_rad", id.encoder_quantum_rad},
                          {"encoder_noise_rad", id.encoder_noise_rad}};
  for (const ExperimentRecord& rec : id.records)
    plant["records"][std::string(to_string(rec.experiment))] = {{"input", rec.input}, {"samples", rec.data.size()}};
  for (const PlantFit& fit : id.fits) {
    nlohmann::json f = {{"converged", fit.result.converged()}, {"message", fit.result.message}};
    if (fit.result.converged()) {
      f["plant"] = io::to_json(fit.result.plant());
      for (const identification::CoefficientEstimate& c : fit.result.coefficients) f["standard_errors"][c.name] = c.standard_error;
      f["fit_percent"] = fit.result.fit_percent;
      f["validation_fit_percent"] = fit.validation_fit_percent;
      f["warnings"] = fit.result.warnings;
    }
    plant["fits"][std::string(to_string(fit.experiment))] = std::move(f);
  }
  return plant;
}

//! The Monte Carlo truths' spread of each controller's measures.
nlohmann::json monte_carlo_json(const StudyResult& r) {
  nlohmann::json mc;
  mc["truths"] = r.monte_carlo_cases.size();
  for (const MonteCarloSpread& s : monte_carlo_spreads(r))
    mc["controllers"][s.controller] = {
        {"diverged", s.diverged},
        {"max_abs_error_rad", {{"median", s.max_error_rad.median}, {"p95", s.max_error_rad.p95}}},
        {"chattering_v_s", {{"median", s.chattering_v_s.median}, {"p95", s.chattering_v_s.p95}}},
        {"peak_u_v", {{"median", s.peak_u_v.median}, {"p95", s.peak_u_v.p95}}}};
  return mc;
}

//! The comparison at matched chattering (comparison.hpp).
nlohmann::json matched_json(const StudyResult& r) {
  const MatchedComparison matched = matched_comparison(r);
  nlohmann::json m;
  for (const MatchedLevel& level : matched.levels) {
    nlohmann::json iae = nlohmann::json::object();
    for (const auto& [name, value] : level.iae) iae[name] = value;
    m["levels"].push_back({{"chattering_v_s", level.chattering}, {"iae_rad_s", std::move(iae)}});
  }
  m["shared_levels_fuzzy_boundary"] = matched.shared_levels;
  m["fuzzy_better_than_boundary_at_v_s"] = matched.fuzzy_better_than_boundary;
  m["boundary_points_dominated_by_fuzzy"] = matched.boundary_points_dominated_by_fuzzy;
  m["fuzzy_points_dominated_by_boundary"] = matched.fuzzy_points_dominated_by_boundary;
  m["boundary_points"] = matched.boundary_points;
  m["fuzzy_points"] = matched.fuzzy_points;
  return m;
}

//! One controller: where its gains came from, its tuning, every run, its fronts.
nlohmann::json controller_json(const ControllerStudy& c, const StudyResult& r) {
  nlohmann::json controller;
  controller["gains_source"] = c.gains_source;
  if (c.tuning) {
    controller["tuning"] = {{"evaluations", c.tuning->search_result.evaluations},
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
  for (const HeldOutPoint& p : c.held_out_front)
    controller["held_out_front"].push_back({{"diverged", p.diverged},
                                            {"iae_rad_s", p.iae},
                                            {"chattering_v_s", p.chattering},
                                            {"max_abs_error_doubled_d_rad", p.max_error_doubled_d},
                                            {"chattering_doubled_d_v_s", p.chattering_doubled_d}});
  controller["kind"] = std::string(to_string(c.kind));
  return controller;
}

nlohmann::json claim_json(const ClaimCheck& claim) {
  nlohmann::json ratios = nlohmann::json::object();
  for (const auto& [name, ratio] : claim.ratios) ratios[name] = ratio;
  return {{"claim", claim.claim},
          {"measure", claim.measure},
          {"fuzzy_ratio", claim.fuzzy_ratio},
          {"threshold", claim.threshold},
          {"supported", claim.supported},
          {"ratios", std::move(ratios)},
          {"finding", claim.finding}};
}

}  // namespace

nlohmann::json results_json(const StudyResult& r, const std::vector<ClaimCheck>& claims) {
  nlohmann::json j;
  j["scenario"] = r.scenario.name;
  j["seed"] = r.seed;
  j["budget"] = {{"tuning_evaluations", r.budget.tuning},
                 {"pareto_evaluations_per_point", r.budget.pareto},
                 {"pareto_points", r.budget.pareto_points}};
  j["truth"] = std::string(to_string(r.scenario.truth.kind));
  for (const auto& [name, description] : r.tuning_cases)
    j["tuning_cases"].push_back({{"name", name}, {"description", description}});
  if (r.yardstick)
    j["yardstick"] = {{"controller", r.yardstick->controller},
                      {"error_reference", r.yardstick->error},
                      {"chatter_reference_v_s", r.yardstick->chattering}};
  j["plant"] = plant_json(r);
  j["paper_fuzzy_reach_v"] = r.paper_fuzzy_reach_v;
  for (const StudyCase& c : r.cases)
    j["cases"].push_back({{"name", c.name}, {"family", std::string(to_string(c.family))}, {"description", c.description}});
  j["monte_carlo"] = monte_carlo_json(r);
  j["matched_chattering"] = matched_json(r);
  for (const ControllerStudy& c : r.controllers) j["controllers"][c.name] = controller_json(c, r);
  for (const ClaimCheck& claim : claims) j["verdict"].push_back(claim_json(claim));
  return j;
}

}  // namespace fsmc::study::detail
