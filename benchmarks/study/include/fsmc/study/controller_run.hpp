// One controller's run on one of the study's cases, as the study keeps it: the figures draw it,
// the summaries and the report read it. Its own header, so that both include it.
#pragma once

#include <optional>
#include <string>

#include "fsmc/core/metrics.hpp"
#include "fsmc/core/simulation.hpp"

namespace fsmc::study {

//! Why a run has no trace: it diverged (SimulationDiverged) at time_s on leg (0: no one leg).
struct RunFailure {
  double time_s = 0.0;
  int leg = 0;
  std::string message;
};

//! One controller's run on one scenario. A run that diverged keeps only its failure; the figures
//! take runs that completed.
struct ControllerRun {
  std::string controller;  //!< "classic", "fuzzy", ...
  Trace trace;
  Metrics metrics;
  std::optional<RunFailure> failure;
};

}  // namespace fsmc::study
