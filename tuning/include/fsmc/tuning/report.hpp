// The tables `fuzzysmc tune` writes, as CSV text: one header line, one row per record, numbers in
// the shortest text that reads back to the same double, booleans as 0/1, the parameters last
// under their own names (in the controller's table order), in their own units.
//   history.csv  evaluation, stage, cost, error_ratio, chatter_ratio, error_term, chatter_term,
//                penalty, max_abs_error, peak_u_v, diverged, feasible, best_cost, <parameters>
//   pareto.csv   point, chatter_weight, error_weight, error_ratio, chatter_ratio, error,
//                chattering_v_s, feasible, dominated, evaluations, time_s, <parameters>
//   front.csv    error_ratio, chatter_ratio, error, chattering_v_s, sweep_point, evaluation,
//                <parameters>
// error is E in the measure's units (E_ratio * E_ref); max_abs_error in rad (mm in task space).
#pragma once

#include <string>

#include "fsmc/tuning/pareto.hpp"
#include "fsmc/tuning/tuner.hpp"

namespace fsmc::tuning {

[[nodiscard]] std::string history_csv(const TuningResult& result);
[[nodiscard]] std::string pareto_csv(const ParetoResult& result);
[[nodiscard]] std::string front_csv(const ParetoResult& result);

}  // namespace fsmc::tuning
