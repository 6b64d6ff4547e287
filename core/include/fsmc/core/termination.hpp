// How a long-running job ended: the one termination type of every result (identification's fit,
// tuning's search), in Ceres' spirit (Summary::termination_type beside a message in the solver's
// own words).
//
// The values are the union of the words the two libraries have always written to JSON files,
// reports and the cli's output, so that no written word changed when the two enums became one:
// identification says convergence / no_convergence (Ceres' words), tuning says converged /
// evaluation_budget / time_budget / user_stop; both say failure. Each library sets only its own.
#pragma once

#include <string_view>

namespace fsmc {

enum class TerminationType {
  // ---- identification (Levenberg-Marquardt) ----
  convergence,     //!< a tolerance was met: the fit is a local minimum of the cost
  no_convergence,  //!< max_iterations reached first
  // ---- tuning (the search) ----
  converged,          //!< the last stage met its tolerance
  evaluation_budget,  //!< max_evaluations used
  time_budget,        //!< max_time_s passed
  user_stop,          //!< the stop flag was raised
  // ---- both ----
  //! The solver could not proceed (identification: e.g. every trial step gave a non-finite
  //! output; tuning: NLopt failed, its message says why, and the best so far is still valid).
  failure,
};

//! The value's name as written ("convergence", "evaluation_budget", ...).
[[nodiscard]] constexpr std::string_view to_string(TerminationType type) noexcept {
  switch (type) {
    case TerminationType::convergence: return "convergence";
    case TerminationType::no_convergence: return "no_convergence";
    case TerminationType::converged: return "converged";
    case TerminationType::evaluation_budget: return "evaluation_budget";
    case TerminationType::time_budget: return "time_budget";
    case TerminationType::user_stop: return "user_stop";
    case TerminationType::failure: return "failure";
  }
  return "unknown";
}

}  // namespace fsmc
