#include "fsmc/identification/structure_selection.hpp"

#include <chrono>
#include <cmath>
#include <string>
#include <limits>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "identification_report.hpp"

namespace fsmc::identification {

namespace {

//! The choice among the converged candidates: by the validation records' mean fit (ties within
//! tie_percent broken by BIC) when they can choose, else by BIC; the chosen fit's warnings and the
//! reason. SolverFailed when none converged.
void choose_structure(StructureSelection& out, const SampledRecord& data, const IdentificationOptions& base,
                      bool has_validation, const StructureSelectionOptions& selection) {
  // The choice, among the converged fits.
  double best_validation = -std::numeric_limits<double>::infinity();
  for (const StructureCandidate& c : out.candidates)
    if (c.result.converged() && has_validation) best_validation = std::max(best_validation, c.mean_validation_fit_percent);
  // A validation that every candidate predicts worse than its mean (a negative fit) cannot choose
  // between them: the choice falls back to BIC, and the chosen fit says why.
  const bool validation_chooses = has_validation && best_validation >= 0.0;
  bool found = false;
  for (std::size_t i = 0; i < out.candidates.size(); ++i) {
    const StructureCandidate& c = out.candidates[i];
    if (!c.result.converged()) continue;
    if (validation_chooses && c.mean_validation_fit_percent < best_validation - selection.tie_percent) continue;
    if (!found || c.result.bic < out.candidates[out.chosen].result.bic) out.chosen = i;
    found = true;
  }
  if (!found) throw SolverFailed("structure auto: no candidate structure converged on this record");
  StructureCandidate& chosen = out.candidates[out.chosen];
  if (base.check_rest)
    if (const std::string moving = moving_start_warning(data, chosen.options, chosen.result); !moving.empty())
      chosen.result.warnings.push_back(moving);
  if (has_validation && !validation_chooses)
    chosen.result.warnings.push_back(printf_string(
        "Every candidate structure predicts the validation records worse than their own mean (the best validation "
        "fit is %.1f %%): none carries over to them, so they cannot choose one; the structure is the lowest BIC's, and "
        "no model here should be trusted beyond the fitted record.",
        best_validation));
  out.reason = !validation_chooses
                   ? printf_string("lowest BIC (%.6g) of the %zu candidates%s", chosen.result.bic, out.candidates.size(),
                                   !has_validation ? "" : " (every validation fit is negative: no choice by them)")
                   : printf_string("best mean validation fit (%.2f %%; %.2f %% for the best of all, ties within "
                                           "%.2g points broken by the lowest BIC, %.6g)",
                                           chosen.mean_validation_fit_percent, best_validation, selection.tie_percent,
                                           chosen.result.bic);
}

}  // namespace

void validate(const StructureSelectionOptions& options, const std::string& field) {
  validate_options(options, structure_selection_option_fields, FieldNames::member, field);
}

StructureSelection select_structure(const SampledRecord& data, const IdentificationOptions& base,
                                    std::span<const SampledRecord> validation,
                                    std::span<const std::string> validation_names,
                                    const StructureSelectionOptions& selection) {
  validate(selection);
  const auto started = std::chrono::steady_clock::now();
  StructureSelection out;
  const std::vector<bool> delays = base.estimate_delay || !selection.try_delay ? std::vector<bool>{base.estimate_delay}
                                                                               : std::vector<bool>{false, true};
  // A dead zone the input cannot determine is not a candidate (it would only wander).
  const bool zone_possible = input_nonlinearity_issue(data, base.estimate_input_offset, true).empty();
  const std::vector<bool> zones = base.estimate_dead_zone || !selection.try_dead_zone || !zone_possible
                                      ? std::vector<bool>{base.estimate_dead_zone}
                                      : std::vector<bool>{false, true};
  if (!zone_possible && selection.try_dead_zone && !base.estimate_dead_zone)
    out.skipped = "no dead zone candidates: " + input_nonlinearity_issue(data, false, true);
  // Each order's variants start from its plain fit, and the dead zone's with a delay from the
  // delay found without it (a warm start and no second delay search: ~1 fit each).
  auto fit_candidate = [&](ModelOrder order, bool delay, bool zone, const StructureCandidate* from,
                           const StructureCandidate* delay_from) {
    StructureCandidate c;
    c.options = base;
    c.options.order = order;
    c.options.estimate_delay = delay;
    c.options.estimate_dead_zone = zone;
    c.options.check_rest = false;  // checked once, for the chosen structure
    c.name = std::string(to_string(order)) + (delay ? " + delay" : "") + (zone ? " + dead zone" : "");
    if (from != nullptr && from->result.converged()) c.options.initial_model = from->result.model;
    if (delay_from != nullptr && delay_from->result.converged()) {
      c.options.estimate_delay = false;
      c.options.delay_s = delay_from->result.model.delay_s;
    }
    c.result = identify(data, c.options);
    if (delay_from != nullptr && delay_from->result.converged()) {
      // The delay was estimated, by the sibling: it counts, and the report says so.
      c.result.options.estimate_delay = true;
      ++c.result.estimated_parameters;
      c.result.aic += 2.0;
      c.result.bic += std::log(static_cast<double>(data.size()));
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < validation.size(); ++i) {
      const std::string name = i < validation_names.size() ? validation_names[i] : "validation " + std::to_string(i + 1);
      c.validation.push_back(validate_fit(c.result, validation[i], name));
      sum += c.validation.back().fit_percent;
    }
    c.mean_validation_fit_percent =
        validation.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(validation.size());
    return c;
  };
  const std::size_t count = 3 * delays.size() * zones.size();
  for (const ModelOrder order : {ModelOrder::first, ModelOrder::second, ModelOrder::third}) {
    const std::size_t plain = out.candidates.size();
    for (const bool delay : delays)
      for (const bool zone : zones) {
        if (selection.progress)
          selection.progress(std::string(to_string(order)) + (delay ? " + delay" : "") + (zone ? " + dead zone" : ""),
                             out.candidates.size() + 1, count);
        const StructureCandidate* from = out.candidates.size() > plain ? &out.candidates[plain] : nullptr;
        // With both, start from the delayed fit and keep its delay.
        const StructureCandidate* delay_from = nullptr;
        if (delay && zone && !base.estimate_delay && out.candidates.size() > plain + 1) {
          delay_from = &out.candidates.back();
          from = delay_from;
        }
        StructureCandidate c = fit_candidate(order, delay, zone, from, delay_from);
        out.candidates.push_back(std::move(c));
      }
  }

  choose_structure(out, data, base, !validation.empty(), selection);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

std::string StructureSelection::table() const {
  std::ostringstream out;
  const bool validated = !candidates.empty() && !candidates.front().validation.empty();
  out << printf_string("  %-26s %3s %10s %12s %12s %10s  %s\n", "structure", "k", "fit %", "AIC", "BIC",
                               validated ? "valid. %" : "", "solver");
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const StructureCandidate& c = candidates[i];
    out << printf_string("%s %-26s %3zu %10.4f %12.6g %12.6g %10s  %s\n", i == chosen ? "*" : " ",
                                 c.name.c_str(), c.result.estimated_parameters, c.result.fit_percent, c.result.aic,
                                 c.result.bic,
                                 validated ? printf_string("%.3f", c.mean_validation_fit_percent).c_str() : "",
                                 std::string(to_string(c.result.termination)).c_str());
  }
  if (!skipped.empty()) out << "  " << skipped << "\n";
  out << "  chosen (*): " << candidates.at(chosen).name << ", " << reason << "\n";
  return out.str();
}

}  // namespace fsmc::identification
