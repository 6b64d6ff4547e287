#include "fsmc/tuning/tuner.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/printf_string.hpp"

namespace fsmc::tuning {

namespace {

std::string parts(const Evaluation& e) {
  return printf_string("%.6g (error %.4g + chatter %.4g + penalty %.4g)%s", e.cost, e.error_term, e.chatter_term, e.penalty,
                e.diverged ? ", diverges" : (e.feasible ? "" : ", misses a hard goal"));
}

}  // namespace

TuningResult tune_gains(Objective& objective, const ParameterSpace& space, const TuningOptions& options) {
  if (space.kind() != objective.kind())
    throw InputError("tuning: the parameters are those of the " + std::string(to_string(space.kind())) +
                     " controller, the objective scores the " + std::string(to_string(objective.kind())));
  validate(options.search);

  std::vector<Evaluation> evaluations;
  std::vector<std::vector<double>> values;
  const std::vector<double> start = space.start_point();
  const SearchFunction f = [&](std::span<const double> x) {
    // The start exactly as given, not as it maps back from the unit box (a few ulps off for a
    // log scale): the start then costs exactly w_error + w_chatter on the reference case.
    const bool at_start = std::equal(x.begin(), x.end(), start.begin(), start.end());
    const ControllerGains gains = at_start ? space.start_gains() : space.gains_at(x);
    Evaluation e = objective.evaluate(gains);
    SearchValue v{.cost = e.cost, .constraints = e.constraints, .feasible = e.feasible};
    if (options.keep_history) values.push_back(space.values_of(gains));
    evaluations.push_back(std::move(e));
    return v;
  };
  TuningResult r;
  r.search_result = search(f, start, options.search);
  const SearchResult& found = r.search_result;
  r.kind = space.kind();
  for (const PreparedCase& c : objective.cases()) r.case_names.push_back(c.name());
  r.parameters = space.parameters();
  r.objective = objective.options();
  r.search = options.search;
  r.search.stop = nullptr;
  r.search.progress = nullptr;
  r.error_reference = objective.error_reference();
  r.chatter_reference = objective.chatter_reference();
  r.threads = objective.threads();

  r.start_gains = space.start_gains();
  r.best_gains = found.best_x == start ? space.start_gains() : space.gains_at(found.best_x);
  r.start_values = space.values_of(r.start_gains);
  r.best_values = space.values_of(r.best_gains);
  r.start = evaluations.front();
  r.best = evaluations[static_cast<std::size_t>(found.best_evaluation)];

  if (options.keep_history) {
    r.history.reserve(evaluations.size());
    const std::vector<SearchStage>& stages = found.stages;
    std::size_t stage = 0;
    int stage_end = stages.empty() ? 0 : stages.front().evaluations;
    SearchValue best_value;
    for (std::size_t i = 0; i < evaluations.size(); ++i) {
      while (static_cast<int>(i) >= stage_end && stage + 1 < stages.size()) stage_end += stages[++stage].evaluations;
      Evaluation& e = evaluations[i];
      SearchValue current{.cost = e.cost, .constraints = e.constraints, .feasible = e.feasible};
      if (i == 0 || better(current, best_value)) best_value = std::move(current);
      r.history.push_back({.index = static_cast<int>(i),
                           .stage = stages.empty() ? "" : stages[stage].name,
                           .evaluation = std::move(e),
                           .best_cost = best_value.cost,
                           .values = std::move(values[i])});
    }
  }
  return r;
}

TuningResult tune_gains(ControllerKind kind, std::vector<TuningCase> cases, const TuningOptions& options) {
  if (cases.empty()) throw InputError("tuning: the set of cases is empty");
  validate(options.search);
  const ParameterSpace space(kind, cases.front().scenario.gains, options.parameters);
  Objective objective(kind, std::move(cases), space.start_gains(), options.objective);
  return tune_gains(objective, space, options);
}

std::string TuningResult::brief_report() const {
  std::string names;
  for (const std::string& n : case_names) names += (names.empty() ? "" : ", ") + n;
  std::string report = printf_string("%s controller on %zu case%s (%s): %s of %s (%s space) and chattering, weights %g and %g\n",
                              std::string(to_string(kind)).c_str(), case_names.size(), case_names.size() == 1 ? "" : "s",
                              names.c_str(), std::string(to_string(objective.aggregation)).c_str(),
                              std::string(to_string(objective.measure)).c_str(),
                              std::string(to_string(objective.space)).c_str(), objective.error_weight,
                              objective.chatter_weight);
  report += "start: " + parts(start) + "\n";
  report += "best:  " + parts(best) + "\n";
  const SearchResult& s = search_result;
  report += printf_string("%d evaluations in %.2f s (%.2f ms each, %d thread%s); %s: %s\n", s.evaluations, s.time_s,
                   s.evaluations > 0 ? 1e3 * s.time_s / s.evaluations : 0.0, threads, threads == 1 ? "" : "s",
                   termination_text(s.termination, s.budget).c_str(), s.message.c_str());
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const Parameter& p = parameters[i];
    report += printf_string("  %-13s %12.6g -> %-12.6g %s%s\n", p.name.c_str(), start_values[i], best_values[i], p.unit.c_str(),
                     p.fixed ? " (fixed)" : "");
  }
  return report;
}

}  // namespace fsmc::tuning
