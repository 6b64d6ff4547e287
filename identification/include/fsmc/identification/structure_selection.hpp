// Which model does the record support? `--structure auto`: every structure of servo_model.hpp —
// integrator + first order, second order, third order — each without and with an estimated
// input delay and without and with a dead zone (12 candidates; fewer when the options already
// ask for a delay or a dead zone, or when the input cannot determine a dead zone: a step or a
// +-A PRBS, whose one magnitude a gain imitates), fitted to the record and judged:
//   without validation records, by BIC = N ln(SSR/N) + k ln N (the consistent criterion: it picks
//   the true order as N grows, where AIC over-fits with a fixed probability);
//   with validation records, by the mean validation fit, and among the candidates within
//   `tie_percent` of the best, the lowest BIC (the simplest model that predicts as well).
// Only converged fits compete. The table of every candidate goes into the report.
#pragma once

#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/validation.hpp"

namespace fsmc::identification {

struct StructureCandidate {
  std::string name;               //!< "third", "first + delay + dead zone", ...
  IdentificationOptions options;  //!< what was fitted
  IdentificationResult result;
  std::vector<ValidationResult> validation;
  double mean_validation_fit_percent = 0.0;  //!< NaN without validation records
};

struct StructureSelection {
  std::vector<StructureCandidate> candidates;
  std::size_t chosen = 0;
  std::string reason;  //!< why the chosen one, in one sentence
  std::string skipped;  //!< candidates not tried, and why (empty: none)
  double time_s = 0.0;

  [[nodiscard]] const StructureCandidate& best() const { return candidates.at(chosen); }
  //! One line per candidate: parameters, fit, AIC, BIC, validation fit, the chosen one marked.
  [[nodiscard]] std::string table() const;
};

struct StructureSelectionOptions {
  //! Validation fits within this many percentage points of the best are a tie, broken by BIC.
  double tie_percent = 0.5;
  //! Also try each structure with an estimated delay and with a dead zone.
  bool try_delay = true;
  bool try_dead_zone = true;
  //! Called before each candidate's fit with its name, its place and the number of candidates
  //! (a long selection says what it is doing).
  std::function<void(const std::string& name, std::size_t index, std::size_t count)> progress;
};

//! StructureSelectionOptions' values described once (core/option_fields.hpp; the callback is not
//! a value).
inline constexpr std::array<OptionField<StructureSelectionOptions>, 3> structure_selection_option_fields{{
    {"tie_percent", "", "%", OptionRule::non_negative, "validation fits this close to the best are a tie, broken by BIC",
     &StructureSelectionOptions::tie_percent},
    {"try_delay", "", "", OptionRule::any, "also try each structure with an estimated delay",
     &StructureSelectionOptions::try_delay},
    {"try_dead_zone", "", "", OptionRule::any, "also try each structure with a dead zone",
     &StructureSelectionOptions::try_dead_zone},
}};

//! Throws InputError naming `field`.<member> for the first field that breaks its rule.
void validate(const StructureSelectionOptions& options, const std::string& field = "selection");

//! Fits every candidate to `data` starting from `base` (its output, initial state, loss, limits),
//! validates each on `validation` (names for the report, optional) and picks one. Throws what
//! identify() throws; a candidate whose fit fails is listed, not chosen (InputError when none
//! converges).
[[nodiscard]] StructureSelection select_structure(const SampledRecord& data, const IdentificationOptions& base,
                                                  std::span<const SampledRecord> validation = {},
                                                  std::span<const std::string> validation_names = {},
                                                  const StructureSelectionOptions& selection = {});

}  // namespace fsmc::identification
