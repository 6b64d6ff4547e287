// `fuzzysmc identify --data`: the record as it comes and the model it supports. The options that
// say how to read the record (--columns, --units, --output), which model to fit (--structure,
// --delay-ms, --dead-zone, --offset) and where to check it (--validate), and the fit that uses
// them: one structure, or `--structure auto` (every candidate, picked by BIC or by the validation
// fit, structure_selection.hpp), then the validation records, each with its own initial state.
#pragma once

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fsmc/core/sampled_record.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/record_agreement.hpp"
#include "fsmc/identification/structure_selection.hpp"
#include "fsmc/identification/validation.hpp"
#include "fsmc/io/record_csv.hpp"

namespace fsmc::cli {

struct RecordArguments {
  std::string columns, units, output, structure = "third";
  std::vector<std::string> validate;
  double delay_ms = -1.0;  // < 0: not given
  std::optional<double> input_constant_v;
  std::optional<double> max_delay_ms;  // --max-delay-ms, converted with the record's mean step
  bool dead_zone = false, offset = false;
  bool progress = false;  // --progress: lines on stderr whatever the record's size
};

//! Registers the record and structure options on `command`.
void add_record_options(CLI::App& command, RecordArguments& a);

//! The record's format from --columns and --units (InputError naming the flag).
[[nodiscard]] io::RecordFormat record_format(const RecordArguments& a);
//! --output, or what the unit of y says (InputError when they disagree).
[[nodiscard]] OutputKind output_of(const RecordArguments& a, const io::RecordFormat& format);
//! The options with the record's output, structure, known delay, dead zone and offset.
void apply_record_options(const RecordArguments& a, const io::RecordFormat& format, identification::IdentificationOptions& options);

//! A fitted record: the fit, the candidates when the structure was chosen, the validations.
struct RecordFit {
  SampledRecord data;
  identification::IdentificationResult result;
  std::optional<identification::StructureSelection> selection;
  std::vector<SampledRecord> validation_data;
  std::vector<identification::ValidationResult> validation;
  //! With --validate: the record and each validation record fitted alike, compared.
  std::optional<identification::RecordAgreement> agreement;
};

//! Reads the record and the validation records, fits (every candidate for --structure auto) and
//! validates. A refusal of the record by the identification names the record (InputError).
[[nodiscard]] RecordFit fit_record(const std::string& file, const RecordArguments& a, const identification::IdentificationOptions& options);

//! The validations, the structure table and the units, as printed after the fit's report.
[[nodiscard]] std::string record_report(const RecordFit& fit, const io::RecordFormat& format);
//! The same for --json: structure, model, residual tests, validation, candidates.
[[nodiscard]] nlohmann::json record_json(const RecordFit& fit);

}  // namespace fsmc::cli
