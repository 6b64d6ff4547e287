#include "tuning_json.hpp"

#include <cmath>
#include <string>
#include <type_traits>

namespace fsmc::cli {

using namespace fsmc::tuning;
using nlohmann::json;

namespace {

//! An options struct as its field table describes it (core/option_fields.hpp): one key per field,
//! the member's name; a number that is not finite (no time budget) or not given is null.
template <class Options, class... Enums, std::size_t N>
json options_json(const Options& options, const std::array<OptionField<Options, Enums...>, N>& fields) {
  json j = json::object();
  for_each_option(options, fields, [&](const auto& f, const auto& value) {
    using Value = std::remove_cvref_t<decltype(value)>;
    const std::string key(f.name);
    if constexpr (std::is_same_v<Value, std::optional<double>>)
      j[key] = value && std::isfinite(*value) ? json(*value) : json(nullptr);
    else if constexpr (std::is_same_v<Value, double>)
      j[key] = std::isfinite(value) ? json(value) : json(nullptr);
    else if constexpr (std::is_enum_v<Value>)
      j[key] = std::string(to_string(value));
    else
      j[key] = value;
  });
  return j;
}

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
          // What was asked, field by field; then what was used where it differs from what was given.
          {"objective", options_json(o, objective_option_fields)},
          {"references", {{"error", r.error_reference}, {"chatter_v_s", r.chatter_reference}}},
          {"search", options_json(s, search_option_fields)},
          {"threads", r.threads},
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
