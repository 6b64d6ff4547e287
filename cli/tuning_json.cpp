#include "tuning_json.hpp"

#include <cmath>

namespace fsmc::cli {

using namespace fsmc::tuning;
using nlohmann::json;

namespace {

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json evaluation_json(const Evaluation& e) {
  json cases = json::array();
  for (const CaseCost& c : e.cases) {
    json j = {{"cost", c.cost}, {"error", c.error}, {"chattering_v_s", c.chattering},
              {"saturated_fraction", c.saturated_fraction}, {"max_abs_error", c.max_abs_error},
              {"peak_u_v", c.peak_u}, {"diverged", c.diverged}};
    if (c.diverged) j["divergence"] = c.divergence;
    cases.push_back(std::move(j));
  }
  return {{"cost", e.cost}, {"error_ratio", e.error_ratio}, {"chatter_ratio", e.chatter_ratio},
          {"error_term", e.error_term}, {"chatter_term", e.chatter_term}, {"penalty", e.penalty},
          {"max_abs_error", e.max_abs_error}, {"peak_u_v", e.peak_u}, {"constraints", e.constraints},
          {"diverged", e.diverged}, {"feasible", e.feasible}, {"cases", std::move(cases)}};
}

}  // namespace

json tuning_result_json(const TuningResult& r, const std::vector<std::string>& case_names) {
  json parameters = json::array();
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const Parameter& p = r.parameters[i];
    parameters.push_back({{"name", p.name}, {"unit", p.unit}, {"lower", p.lower}, {"upper", p.upper},
                          {"scale", std::string(to_string(p.scale))}, {"fixed", p.fixed}, {"given", p.given},
                          {"start", p.start}, {"best", r.best_values[i]}});
  }
  json stages = json::array();
  for (const SearchStage& s : r.search_result.stages)
    stages.push_back({{"name", s.name}, {"algorithm", std::string(to_string(s.algorithm))},
                      {"augmented_lagrangian", s.augmented_lagrangian}, {"evaluations", s.evaluations},
                      {"nlopt_result", s.nlopt_result}, {"nlopt_result_name", s.nlopt_result_name},
                      {"nlopt_message", s.nlopt_message}, {"best_cost", s.best_cost}, {"time_s", s.time_s}});
  const ObjectiveOptions& o = r.objective;
  const SearchOptions& s = r.search;
  return {{"controller", std::string(to_string(r.kind))},
          {"cases", case_names},
          {"parameters", std::move(parameters)},
          {"objective",
           {{"measure", std::string(to_string(o.measure))}, {"space", std::string(to_string(o.space))},
            {"error_weight", o.error_weight}, {"chatter_weight", o.chatter_weight},
            {"saturation_weight", o.saturation_weight}, {"divergence_cost", o.divergence_cost},
            {"aggregation", std::string(to_string(o.aggregation))}, {"max_error", optional_number(o.max_error)},
            {"max_u_v", optional_number(o.max_u_v)}, {"error_reference", r.error_reference},
            {"chatter_reference_v_s", r.chatter_reference}}},
          {"search",
           {{"global_algorithm", std::string(to_string(s.global_algorithm))},
            {"local_algorithm", std::string(to_string(s.local_algorithm))}, {"max_evaluations", s.max_evaluations},
            {"max_time_s", std::isfinite(s.max_time_s) ? json(s.max_time_s) : json(nullptr)},
            {"global_share", s.global_share}, {"seed", s.seed}, {"starts", s.starts}, {"population", s.population},
            {"x_tolerance", s.x_tolerance}, {"f_tolerance", s.f_tolerance}, {"threads", r.threads}}},
          {"start", evaluation_json(r.start)},
          {"best", evaluation_json(r.best)},
          {"evaluations", r.search_result.evaluations},
          {"time_s", r.search_result.time_s},
          {"termination", std::string(to_string(r.search_result.termination))},
          {"budget", std::string(to_string(r.search_result.budget))},
          {"message", r.search_result.message},
          {"nlopt_result", r.search_result.nlopt_result},
          {"nlopt_result_name", r.search_result.nlopt_result_name},
          {"stages", std::move(stages)}};
}

}  // namespace fsmc::cli
