// The classic-vs-fuzzy sliding-mode study, end to end (`fuzzysmc benchmark`):
//   1. the plant: the servo identified from the full-order motor's step and PRBS records,
//      beside the analytic formula; the controllers use the identified (PRBS) model;
//   2. the gains: every controller tuned with the same objective, robust set and budget, or read
//      from a folder of gains files. "The same objective" means one yardstick too: every cost is
//      scaled by the iae and chattering of the paper's own design (fuzzy SMC, hand-picked gains),
//      not by each controller's start, which would weigh 1 V/s of chattering a thousand times less
//      for classic SMC (1600 V/s at its start) than for fuzzy SMC (1.4 V/s);
//   3. the runs: every controller on every case of the robustness set (robustness.hpp);
//   4. the Pareto front of tracking error against chattering of every controller.
// write_study() then turns the result into report.md, results.json, trace CSVs and figures.
// Everything is deterministic for a seed: the budgets are evaluation counts, never wall time.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fsmc/identification/motor_identification.hpp"
#include "fsmc/study/figures.hpp"
#include "fsmc/study/robustness.hpp"
#include "fsmc/tuning/pareto.hpp"
#include "fsmc/tuning/tuner.hpp"

namespace fsmc::io {
class OutputFolder;
}

namespace fsmc::study {

struct StudyOptions {
  //! Small budgets (tuning, Pareto) for a run of seconds; the same steps and outputs.
  bool quick = false;
  std::uint64_t seed = 1;
  //! Read <dir>/<controller>.yaml (as `tune` writes gains.yaml) instead of tuning; a controller
  //! whose file is missing keeps the scenario's hand-picked gains.
  std::optional<std::filesystem::path> gains_dir;
  //! Evaluations per controller for the tuning, and per Pareto point; 0: the default of the mode.
  int tuning_evaluations = 0;
  int pareto_evaluations = 0;
  int pareto_points = 0;
  //! Lines of progress ("tuning fuzzy: 120/300 evaluations ...").
  std::function<void(const std::string&)> progress;
};

struct ControllerStudy {
  ControllerKind kind;
  std::string gains_source;  //!< "tuned", "file <path>" or "hand-picked (scenario)"
  ControllerGains gains;
  std::optional<tuning::TuningResult> tuning;
  std::vector<ControllerRun> runs;  //!< one per case, in the order of StudyResult::cases
  std::optional<ParetoFront> pareto;
};

//! Evaluations per controller: its tuning, and each of its Pareto points.
struct StudyBudget {
  int tuning = 0;
  int pareto = 0;
  int pareto_points = 0;
};

//! The one scale every controller's cost is measured on:
//!   J = iae / error + chatter_weight chattering / chattering_ref + saturation_weight (share at the limit)
struct Yardstick {
  std::string controller;   //!< whose measures error and chattering are
  double error = 0.0;       //!< E_ref, rad s (iae)
  double chattering = 0.0;  //!< C_ref, V/s
  double chatter_weight = 0.0;
  double saturation_weight = 0.0;
};

struct StudyResult {
  Scenario scenario;
  StudyBudget budget;
  std::uint64_t seed = 0;
  std::vector<std::string> tuning_cases;  //!< the robust set every controller is tuned on
  std::optional<Yardstick> yardstick;     //!< empty when the gains were read, not tuned
  MotorIdentification identification;
  ThirdOrderPlant model;  //!< what the controllers use
  std::vector<StudyCase> cases;
  std::vector<ControllerStudy> controllers;
  std::string error_measure = "iae";
  double time_s = 0.0;
};

//! The controllers of the study, in report order.
[[nodiscard]] std::vector<ControllerKind> study_controllers();

[[nodiscard]] StudyResult run_study(const Scenario& scenario, const StudyOptions& options);

//! report.md, results.json, traces/<controller>.csv (nominal case), figures/*.png written into
//! `out`'s staging folder, then published (all or nothing). Returns the files, relative to `out`.
std::vector<std::string> write_study(const StudyResult& result, io::OutputFolder& out);

}  // namespace fsmc::study
