// The classic-vs-fuzzy sliding-mode study, end to end (`fuzzysmc benchmark`), run as an
// experiment on a robot that is not the controllers' model (DESIGN.md, "Truth and model"):
//   1. the plant: step and PRBS experiments on one leg of the scenario's truth (the mechanism,
//      by default), read through its encoder, fitted with the automatic start; the controllers
//      use the PRBS fit, checked on a validation record (experiments.hpp);
//   2. the gains: every controller tuned as an engineer does, in simulation on the identified
//      model (a reduced truth of the fit) with its own robust set, disturbance realisation,
//      magnitudes and seeds, with the same objective, yardstick and budget; or read from a folder
//      of gains files. The fuzzy law is tuned twice: freely, and as the paper means it (its fuzzy
//      term must reach the disturbance bound). The yardstick scales every cost by the iae and
//      chattering of the paper's own design (fuzzy SMC, hand-picked gains);
//   3. the judgement, on cases the tuner never saw: every controller on the truth and on its
//      perturbations (robustness.hpp), and on Monte Carlo truths drawn in stated ranges;
//   4. the Pareto front of every controller, tuned on the model and judged on the truth, for the
//      comparison at matched chattering and the disturbance-sensitivity front.
// write_study() then turns the result into report.md, results.json, trace CSVs and figures.
// Everything is deterministic for a seed: the budgets are evaluation counts, never wall time,
// and the parallel judging runs each write their own slot.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fsmc/core/option_fields.hpp"
#include "fsmc/study/controller_run.hpp"
#include "fsmc/study/experiments.hpp"
#include "fsmc/study/figures.hpp"
#include "fsmc/study/robustness.hpp"
#include "fsmc/study/summary.hpp"
#include "fsmc/tuning/pareto.hpp"
#include "fsmc/tuning/tuner.hpp"

namespace fsmc::io {
class OutputFolder;
}

namespace fsmc::study {

//! A controller's gains given to the study instead of tuned, and where they came from.
struct GivenGains {
  ControllerGains gains;
  std::string source;  //!< how the report names it: "file <path>"
};

struct StudyOptions {
  //! Small budgets (tuning, Pareto) for a run of seconds; the same steps and outputs.
  bool quick = false;
  //! The study's one seed; each draw's own derives from it: the tuner's search (seed), the
  //! identification records' encoder (experiments.hpp), the tuning set's disturbance realisation
  //! and sensor noise (study.cpp, tuning_set_of), the Monte Carlo truths (robustness.hpp). The
  //! judging cases' own noise is fixed (RobustnessOptions::sensing_seed).
  std::uint64_t seed = 1;
  //! When set (`benchmark --gains-dir`, whose files the command reads), the controllers it holds,
  //! by their study_controllers() name, run its gains untuned; the others are tuned as usual. A
  //! name that is no controller of the study is a logic_error.
  std::optional<std::map<std::string, GivenGains>> given_gains;
  //! Evaluations per controller for the tuning, and per Pareto point; 0: the default of the mode.
  int tuning_evaluations = 0;
  int pareto_evaluations = 0;
  int pareto_points = 0;
  //! Monte Carlo truths; 0: the default of the mode (50, --quick 8).
  int monte_carlo_truths = 0;
  //! Threads for the judging runs; 0: the machine's cores.
  int threads = 0;
  //! Lines of progress ("tuning fuzzy: 120/300 evaluations ...").
  std::function<void(const std::string&)> progress;
};

//! StudyOptions field by field (core/option_fields.hpp): `benchmark`'s flags (their defaults
//! are the members' own) and the options' check come from it. given_gains (a folder's files, which
//! the command reads) and progress (a callback) are not values a table holds.
inline constexpr std::array<OptionField<StudyOptions>, 7> study_option_fields{{
    {"quick", "--quick", "", OptionRule::any, "Small budgets: the same study in seconds", &StudyOptions::quick},
    {"seed", "--seed", "", OptionRule::any,
     "The study's one seed (the tuner's search, the records' encoder, the tuning set's noise, the Monte Carlo truths)",
     &StudyOptions::seed},
    {"tuning_evaluations", "--tuning-evals", "", OptionRule::non_negative,
     "Evaluations per controller (0: the mode's default, 1000 or 40 with --quick)", &StudyOptions::tuning_evaluations},
    {"pareto_evaluations", "", "", OptionRule::non_negative, "Evaluations per Pareto point (0: the mode's default)",
     &StudyOptions::pareto_evaluations},
    {"pareto_points", "", "", OptionRule::non_negative, "Pareto points per controller (0: the mode's default)",
     &StudyOptions::pareto_points},
    {"monte_carlo_truths", "", "", OptionRule::non_negative, "Monte Carlo truths (0: the mode's default, 50 or 8)",
     &StudyOptions::monte_carlo_truths},
    {"threads", "", "", OptionRule::non_negative, "Threads for the judging runs (0: the machine's cores)",
     &StudyOptions::threads},
}};

//! Every field by its rule (study_option_fields): InputError naming it as `names` asks.
void validate(const StudyOptions& options, FieldNames names = FieldNames::member);

//! One Pareto point's gains judged on the truth: the tuning front carried to held-out cases.
struct HeldOutPoint {
  double iae = 0.0;                   //!< nominal truth, joint iae (rad s), the legs' mean
  double chattering = 0.0;            //!< nominal truth, V/s
  double max_error_doubled_d = 0.0;   //!< disturbance_x2 truth, max |e| (rad)
  double chattering_doubled_d = 0.0;  //!< disturbance_x2 truth, V/s
  bool diverged = false;
};

struct ControllerStudy {
  ControllerKind kind;
  //! How the report names it: the kind ("fuzzy"), or "fuzzy_paper" for the fuzzy law tuned as
  //! the paper means it (its fuzzy term must reach the disturbance bound).
  std::string name;
  std::string gains_source;  //!< "tuned", "file <path>" or "hand-picked (scenario)"
  ControllerGains gains;
  std::optional<tuning::TuningResult> tuning;
  std::vector<ControllerRun> runs;  //!< one per judging case, in the order of StudyResult::cases
  //! One per Monte Carlo truth, in order; empty for a run that diverged.
  std::vector<std::optional<RunSummary>> monte_carlo;
  std::optional<ParetoFront> pareto;       //!< on the tuning set
  std::vector<HeldOutPoint> held_out_front;  //!< the same points on the truth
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
  //! The robust set every controller is tuned on: the identified model as a reduced truth, with
  //! its own disturbance realisation, magnitudes and noise seeds (names and descriptions).
  std::vector<std::pair<std::string, std::string>> tuning_cases;
  std::optional<Yardstick> yardstick;     //!< empty when the gains were read, not tuned
  PlantIdentification identification;
  ThirdOrderPlant model;  //!< what the controllers use
  //! The fuzzy term's reach the paper's law needs: D / b0 of the model plus a margin, V.
  double paper_fuzzy_reach_v = 0.0;
  std::vector<StudyCase> cases;              //!< the judging cases, in JudgingCase order (robustness.hpp)
  std::vector<StudyCase> monte_carlo_cases;  //!< their scenarios, for the report's ranges
  MonteCarloRanges monte_carlo_ranges;
  std::vector<ControllerStudy> controllers;
  std::string error_measure = "iae";
  double time_s = 0.0;
};

//! The controllers of the study, in report order (fuzzy twice: as tuned, and as the paper means it).
[[nodiscard]] std::vector<std::pair<ControllerKind, std::string>> study_controllers();

//! The study's controller named `name`; std::logic_error when the study has none (a report
//! that asks for a missing controller is a defect, not a "not supported").
[[nodiscard]] const ControllerStudy& controller_named(const StudyResult& result, std::string_view name);
//! index_of(c), the judging case's index in result.cases and in every controller's runs;
//! std::logic_error when result.cases does not hold that case there (a result not built by
//! robustness_cases() is a defect, not a "not supported").
[[nodiscard]] std::size_t case_index(const StudyResult& result, JudgingCase c);

[[nodiscard]] StudyResult run_study(const Scenario& scenario, const StudyOptions& options);

//! report.md, results.json, traces/<controller>.csv (nominal case) and, unless `figures` is false
//! (`benchmark --no-figures`), figures/*.png written into `out`'s staging folder, then published
//! (all or nothing). Returns the files, relative to `out`.
std::vector<std::string> write_study(const StudyResult& result, io::OutputFolder& out, bool figures = true);

}  // namespace fsmc::study
