// How a long-running job ended, by what it means for the caller (in Ceres' spirit: its five
// values say what to do with the answer, not which test fired): the one termination type of
// every result (identification's fit, tuning's search). Every result starts as failure until a
// solver says otherwise, so that a result nobody finished is never taken for an answer.
//
// The JSON words changed once (issue 21): identification's "convergence" and tuning's
// "converged" are both "converged"; "no_convergence", "evaluation_budget" and "time_budget" are
// "budget_reached", with the budget named beside it ("iterations", "evaluations", "time").
#pragma once

#include <array>
#include <string>

#include "fsmc/core/enum_names.hpp"

namespace fsmc {

enum class TerminationType {
  converged,       //!< a tolerance was met: the answer is a (local) optimum
  budget_reached,  //!< a budget ran out first (which: Budget): the best so far, not an optimum
  user_stop,       //!< the caller raised the stop flag: the best so far
  //! The solver could not proceed (identification: e.g. every trial step gave a non-finite
  //! output; tuning: NLopt failed, its message says why, and the best so far is still valid).
  failure,
};

//! Which budget ended a run that reached one.
enum class Budget {
  none,         //!< the run did not end by a budget
  iterations,   //!< identification: max_iterations Levenberg-Marquardt steps
  evaluations,  //!< tuning: max_evaluations cost evaluations
  time,         //!< tuning: max_time_s of wall time
};

template <>
struct EnumNames<TerminationType> {
  static constexpr std::array<EnumWord<TerminationType>, 4> words{{{TerminationType::converged, "converged"},
                                                                   {TerminationType::budget_reached, "budget_reached"},
                                                                   {TerminationType::user_stop, "user_stop"},
                                                                   {TerminationType::failure, "failure"}}};
};

template <>
struct EnumNames<Budget> {
  static constexpr std::array<EnumWord<Budget>, 4> words{{{Budget::none, "none"},
                                                          {Budget::iterations, "iterations"},
                                                          {Budget::evaluations, "evaluations"},
                                                          {Budget::time, "time"}}};
};

//! How a report says it: "converged", "budget_reached (evaluations)".
[[nodiscard]] inline std::string termination_text(TerminationType type, Budget budget) {
  std::string text(to_string(type));
  if (type == TerminationType::budget_reached && budget != Budget::none) text += " (" + std::string(to_string(budget)) + ")";
  return text;
}

}  // namespace fsmc
