// tune_gains: the controller's parameters (parameters.hpp) found by the search (search.hpp)
// against the cost of a set of cases (objective.hpp), in Ceres' Options / Summary style: the
// options say what to do, each with its default; the result says what was given and what was
// used, what came out, how it ended and why, and brief_report() says it in a few lines.
//
// The starting gains are the first case's scenario gains (clamped into the box, or fixed where
// the user fixed them); they are evaluated first and set the references of the cost, so the
// result is never worse than the start, and the start costs w_error + w_chatter on the first
// case.
#pragma once

#include <string>
#include <vector>

#include "fsmc/tuning/cases.hpp"
#include "fsmc/tuning/objective.hpp"
#include "fsmc/tuning/parameters.hpp"
#include "fsmc/tuning/search.hpp"

namespace fsmc::tuning {

struct TuningOptions {
  //! The cost: measure, weights, penalties, hard goals, aggregation over the cases, threads.
  ObjectiveOptions objective;
  //! The search: algorithms, budgets, seed, multi-start, stop flag, progress callback.
  SearchOptions search;
  //! Changes to the controller's parameter table: bounds, scale, fixed values (parameters.hpp).
  std::vector<ParameterSetting> parameters;
  //! Keep every evaluation in TuningResult::history (each with its cases' costs).
  bool keep_history = true;
};

//! One evaluation of the search, in order.
struct HistoryEntry {
  int index = 0;              //!< 0-based; 0 is the start
  std::string stage;          //!< "start", "global", "local", "local 2", ...
  Evaluation evaluation;      //!< what the objective returned
  double best_cost = 0.0;     //!< the best cost after this evaluation
  std::vector<double> values; //!< every parameter (fixed ones too), in table order
};

struct TuningResult {
  // ---- given vs used ----
  ControllerKind kind = ControllerKind::fuzzy;
  std::vector<std::string> case_names;
  //! Each parameter's box, scale, whether fixed, and its given and starting value.
  std::vector<Parameter> parameters;
  ObjectiveOptions objective;  //!< as used (weights after any Pareto change)
  SearchOptions search;        //!< as used (callbacks left out)
  double error_reference = 0.0;    //!< E_ref, the measure's units
  double chatter_reference = 0.0;  //!< C_ref, V/s
  int threads = 1;

  // ---- what came out ----
  ControllerGains start_gains;
  ControllerGains best_gains;
  std::vector<double> start_values;  //!< in table order
  std::vector<double> best_values;
  Evaluation start;
  Evaluation best;

  // ---- how it went ----
  //! The search's own result: evaluations, time, termination and its message, NLopt's result of
  //! the last stage, every stage; the best point in the unit box.
  SearchResult search_result;
  std::vector<HistoryEntry> history;

  //! The best is at least as good as the start (better() or equal).
  [[nodiscard]] bool improved() const noexcept { return best.cost < start.cost; }
  //! A few lines: what was tuned on what, start and best cost with their parts, evaluations and
  //! time, termination, and each parameter's start -> best value.
  [[nodiscard]] std::string brief_report() const;
};

//! Tunes the `kind` controller on `cases` (the first case's gains are the start). Throws
//! InputError for invalid options or parameters, an empty set, or starting gains that fail on
//! the first case; never for gains the search tries.
[[nodiscard]] TuningResult tune_gains(ControllerKind kind, std::vector<TuningCase> cases, const TuningOptions& options);

//! The same on an objective built once (its references stay those it was built with) and a
//! space whose start may differ from the objective's reference gains (the Pareto sweep's warm
//! starts). options.objective and options.parameters are not used here.
[[nodiscard]] TuningResult tune_gains(Objective& objective, const ParameterSpace& space, const TuningOptions& options);

}  // namespace fsmc::tuning
