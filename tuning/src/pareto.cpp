#include "fsmc/tuning/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/validation.hpp"
#include "fsmc/core/printf_string.hpp"

namespace fsmc::tuning {

void validate(const ParetoOptions& o, FieldNames names) {
  validate_options(o, pareto_option_fields, names);
  const std::string points = field_name(option_field(pareto_option_fields, "points"), names, "");
  if (o.points < 2) reject(points, ">= 2", o.points);
  if (!(o.max_chatter_weight > o.min_chatter_weight))
    throw InputError("max_chatter_weight must be > min_chatter_weight (" + format_number(o.min_chatter_weight) +
                     "), got " + format_number(o.max_chatter_weight), "max_chatter_weight");
}

std::vector<double> chatter_weight_grid(const ParetoOptions& o) {
  validate(o);
  std::vector<double> grid(static_cast<std::size_t>(o.points));
  const double ratio = o.max_chatter_weight / o.min_chatter_weight;
  for (std::size_t i = 0; i < grid.size(); ++i)
    grid[i] = o.min_chatter_weight * std::pow(ratio, static_cast<double>(i) / static_cast<double>(grid.size() - 1));
  // The ends exactly as given.
  grid.front() = o.min_chatter_weight;
  grid.back() = o.max_chatter_weight;
  return grid;
}

std::vector<std::size_t> non_dominated(std::span<const std::array<double, 2>> points) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  // Scanning in ascending x, a point is on the front exactly when its y is below every y before it.
  std::vector<std::size_t> front;
  double lowest_y = std::numeric_limits<double>::infinity();
  for (std::size_t i : order) {
    if (points[i][1] < lowest_y) {
      front.push_back(i);
      lowest_y = points[i][1];
    }
  }
  return front;
}

ParetoResult pareto_front(ControllerKind kind, std::vector<TuningCase> cases, const TuningOptions& options,
                          const ParetoOptions& pareto) {
  const std::vector<double> grid = chatter_weight_grid(pareto);
  if (!(options.objective.error_weight > 0.0))
    reject("objective.error_weight", "> 0 for a Pareto sweep", options.objective.error_weight);
  if (cases.empty()) throw InputError("tuning: the set of cases is empty");
  const ParameterSpace space(kind, cases.front().scenario.gains, options.parameters);
  ObjectiveOptions objective_options = options.objective;
  objective_options.chatter_weight = grid.back();
  Objective objective(kind, std::move(cases), space.start_gains(), objective_options);
  TuningOptions run = options;
  run.keep_history = true;

  ParetoResult r;
  r.kind = kind;
  for (const Parameter& p : space.parameters()) r.parameter_names.push_back(p.name);
  r.error_reference = objective.error_reference();
  r.chatter_reference = objective.chatter_reference();

  std::vector<ParetoPoint> points(grid.size());
  std::vector<bool> done(grid.size(), false);
  std::vector<std::array<double, 2>> usable;
  std::vector<FrontPoint> candidates;
  ControllerGains start = space.start_gains();
  for (std::size_t i = grid.size(); i-- > 0;) {
    objective.set_weights(options.objective.error_weight, grid[i]);
    const ParameterSpace point_space(kind, pareto.warm_start ? start : space.start_gains(), options.parameters);
    TuningResult t = tune_gains(objective, point_space, run);
    if (i + 1 == grid.size()) {
      r.start_error_ratio = t.start.error_ratio;
      r.start_chatter_ratio = t.start.chatter_ratio;
    }
    points[i] = {.chatter_weight = grid[i],
                 .error_weight = options.objective.error_weight,
                 .error_ratio = t.best.error_ratio,
                 .chatter_ratio = t.best.chatter_ratio,
                 .feasible = t.best.feasible,
                 .gains = t.best_gains,
                 .values = t.best_values,
                 .evaluations = t.search_result.evaluations,
                 .time_s = t.search_result.time_s,
                 .termination = t.search_result.termination,
                 .budget = t.search_result.budget};
    done[i] = true;
    r.evaluations += t.search_result.evaluations;
    r.time_s += t.search_result.time_s;
    for (HistoryEntry& h : t.history) {
      const Evaluation& e = h.evaluation;
      if (e.diverged || !e.feasible) continue;
      usable.push_back({e.error_ratio, e.chatter_ratio});
      candidates.push_back({.error_ratio = e.error_ratio,
                            .chatter_ratio = e.chatter_ratio,
                            .error = e.error,
                            .chattering = e.chattering,
                            .sweep_point = i,
                            .evaluation = h.index,
                            .values = std::move(h.values)});
    }
    start = t.best_gains;
    if (t.search_result.termination == TerminationType::user_stop) {
      r.stopped = true;
      break;
    }
  }
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (done[i]) r.points.push_back(std::move(points[i]));

  for (ParetoPoint& p : r.points)
    for (const ParetoPoint& q : r.points)
      if (q.feasible && q.error_ratio <= p.error_ratio && q.chatter_ratio <= p.chatter_ratio &&
          (q.error_ratio < p.error_ratio || q.chatter_ratio < p.chatter_ratio))
        p.dominated = true;

  for (std::size_t i : non_dominated(usable)) r.front.push_back(std::move(candidates[i]));
  r.all_points = std::move(usable);
  return r;
}

std::string ParetoResult::brief_report() const {
  std::string report =
      printf_string("Pareto front of the %s controller: %zu points, %zu non-dominated evaluations, %d evaluations in %.1f s%s\n",
                    std::string(to_string(kind)).c_str(), points.size(), front.size(), evaluations, time_s,
                    stopped ? " (stopped early)" : "");
  report += printf_string("%8s %12s %12s %s\n", "point", "w_chatter", "E/E_ref", "C/C_ref");
  for (std::size_t i = 0; i < points.size(); ++i)
    report += printf_string("%8zu %12.4g %12.4g %12.4g%s\n", i + 1, points[i].chatter_weight, points[i].error_ratio,
                            points[i].chatter_ratio, points[i].dominated ? "  (dominated)" : "");
  return report;
}

}  // namespace fsmc::tuning
