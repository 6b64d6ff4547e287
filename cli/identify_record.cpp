#include "identify_record.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "flag_checks.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/printf_string.hpp"

namespace fsmc::cli {

using namespace fsmc::identification;

namespace {

nlohmann::json test_json(const CorrelationTest& t) {
  return {{"values", t.values},         {"first_lag", t.first_lag}, {"band_99", t.band},
          {"statistic", t.statistic},   {"threshold_99", t.threshold}, {"passed", t.passed()},
          {"applicable", t.applicable},
          {"largest", t.largest},       {"largest_lag", t.largest_lag}};
}

nlohmann::json residual_json(const ResidualTests& r) {
  return {{"whiteness", test_json(r.whiteness)}, {"independence", test_json(r.independence)}};
}

//! What the record's own name says when the identification refuses it.
template <class F>
auto of_record(const std::string& file, F&& fit) {
  try {
    return fit();
  } catch (const InputError& error) {
    throw InputError(file + ": " + error.what());
  }
}

}  // namespace

void add_record_options(CLI::App& c, RecordArguments& a) {
  c.add_option("--columns", a.columns,
               "The record's columns by header name, e.g. t=time,u=voltage,y=position, or by field number, e.g. "
               "1=t,3=y (a record without a header)");
  c.add_option("--units", a.units,
               "Units of the record's columns, e.g. t=ms,y=deg: t s|ms|us, u V|mV|counts:N@V (N counts are V volts, a "
               "PWM duty), y rad|deg|rev|counts:N (an angle) or rad/s|deg/s|rpm|rev/s|counts:N/s (a speed)");
  c.add_option("--input-constant", a.input_constant_v,
               "The record has no input column: u is this on every sample, V (a step log that records only the "
               "encoder)")
      ->check(finite_in(-1e6, 1e6));
  c.add_option("--output", a.output, "What y is: angle | speed (default: what --units y says, else angle)");
  c.add_option("--structure", a.structure,
               "Model: first (K/(s(tau s + 1))) | second (b0/(s^2 + a1 s + a0)) | third | auto (every structure, "
               "with and without a delay and a dead zone, picked by BIC or by the --validate fit)")
      ->capture_default_str();
  c.add_option("--validate", a.validate, "Records to validate the fit on (same --columns and --units), each with its own "
                                         "initial state")
      ->check(CLI::ExistingFile)
      ->expected(1, -1);
  c.add_option("--delay-ms", a.delay_ms, "A known input delay, ms (fractions of a sample allowed)")
      ->check(finite_in(0.0, 1e6));
  c.add_flag("--progress", a.progress,
             "Say on stderr what the fit is doing (always for records above 200000 samples)");
  c.add_option("--max-delay-ms", a.max_delay_ms,
               "Largest delay tried by --delay, ms (instead of --max-delay in samples: for an irregular record, in "
               "its mean step)")
      ->check(finite_in(0.0, 1e6));
  c.add_flag("--dead-zone", a.dead_zone, "Estimate a symmetric dead zone of the input, V");
  c.add_flag("--offset", a.offset, "Estimate an offset of the input, V");
}

io::RecordFormat record_format(const RecordArguments& a) {
  io::RecordFormat format;
  if (!a.columns.empty()) io::parse_record_columns(a.columns, format, "--columns");
  if (!a.units.empty()) io::parse_record_units(a.units, format, "--units");
  if (a.input_constant_v) {
    if (!format.u_column.empty() || format.u_field)
      throw InputError("--input-constant: the record has no input column, so --columns names none (u=...)");
    format.input_constant_v = a.input_constant_v;
  }
  return format;
}

OutputKind output_of(const RecordArguments& a, const io::RecordFormat& format) {
  if (a.output.empty()) return format.output;
  const OutputKind kind = parse_enum<OutputKind>(a.output, "--output");
  if (format.y_unit_given && kind != format.output)
    throw InputError("--output " + a.output + " contradicts --units y=" + format.y_unit + ", which is " +
                     (format.output == OutputKind::angle ? "an angle" : "a speed"));
  return kind;
}

void apply_record_options(const RecordArguments& a, const io::RecordFormat& format, IdentificationOptions& o) {
  o.output = output_of(a, format);
  if (a.structure != "auto") o.order = parse_enum<ModelOrder>(a.structure, "--structure");
  if (a.delay_ms >= 0.0) {
    if (o.estimate_delay) throw InputError("--delay-ms and --delay exclude one another (a known delay, or estimate it)");
    o.delay_s = 1e-3 * a.delay_ms;
  }
  o.fractional_delay = true;  // the command finds a delay to a fraction of a sample
  o.estimate_dead_zone = a.dead_zone;
  o.estimate_input_offset = a.offset;
}

//! Each validation record fitted as the record was (the same structure and options), and the
//! quantities compared across all of them: whether the stated errors survive a second record.
void compare_across_records(RecordFit& fit, const std::string& file, const std::vector<std::string>& names) {
  if (fit.validation_data.empty() || !fit.result.converged()) return;
  std::vector<IdentificationResult> fits{fit.result};
  std::vector<std::string> records{file};
  for (std::size_t i = 0; i < fit.validation_data.size(); ++i) {
    IdentificationResult r = of_record(names[i], [&] { return identify(fit.validation_data[i], fit.result.options); });
    if (!r.converged()) continue;  // (its prediction is still judged above)
    fits.push_back(std::move(r));
    records.push_back(names[i]);
  }
  if (fits.size() >= 2) fit.agreement = compare_records(fits, records);
}

//! Above this many samples a fit says on stderr what it is doing (a fit costs about a
//! microsecond per sample and iteration: seconds from here on, minutes for --structure auto).
constexpr std::size_t progress_samples = 200'000;

//! A line on stderr before each candidate of --structure auto, with the time spent and, from the
//! second on, the time left at the pace so far.
std::function<void(const std::string&, std::size_t, std::size_t)> progress_printer(const std::string& file,
                                                                                   std::size_t samples) {
  const auto started = std::chrono::steady_clock::now();
  std::fprintf(stderr, "identify: fitting every structure to %zu samples of %s\n", samples, file.c_str());
  return [started](const std::string& name, std::size_t index, std::size_t count) {
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::string left;
    if (index > 1)
      left = printf_string(", about %.0f s left", spent / static_cast<double>(index - 1) * static_cast<double>(count - index + 1));
    std::fprintf(stderr, "[%6.1f s] identify: %s (%zu of %zu)%s\n", spent, name.c_str(), index, count, left.c_str());
  };
}

//! --max-delay-ms as whole samples of the record's mean step (rounded up), within the fit's limit.
std::size_t max_delay_samples(double max_delay_ms, const SampledRecord& data) {
  const double samples = std::ceil(1e-3 * max_delay_ms / data.sample_time_s() - 1e-9);
  if (!(samples <= 1000.0))
    throw InputError(printf_string("--max-delay-ms %g: %.0f samples of this record's mean step (%.4g ms), above the "
                                   "fit's limit of 1000",
                                   max_delay_ms, samples, 1e3 * data.sample_time_s()));
  return static_cast<std::size_t>(samples);
}

RecordFit fit_record(const std::string& file, const RecordArguments& a, const IdentificationOptions& given) {
  const io::RecordFormat format = record_format(a);
  RecordFit fit;
  fit.data = io::load_record_csv(file, format);
  IdentificationOptions options = given;
  if (a.max_delay_ms) options.max_delay_samples = max_delay_samples(*a.max_delay_ms, fit.data);
  for (const std::string& v : a.validate) fit.validation_data.push_back(io::load_record_csv(v, format));
  if (a.structure == "auto") {
    StructureSelectionOptions selection;
    if (a.progress || fit.data.size() > progress_samples) selection.progress = progress_printer(file, fit.data.size());
    fit.selection = of_record(file, [&] { return select_structure(fit.data, options, fit.validation_data, a.validate, selection); });
    fit.result = fit.selection->best().result;
    fit.validation = fit.selection->best().validation;
  } else {
    if (a.progress || fit.data.size() > progress_samples)
      std::fprintf(stderr, "identify: fitting %zu samples of %s (%s)...\n", fit.data.size(), file.c_str(), a.structure.c_str());
    fit.result = of_record(file, [&] { return identify(fit.data, options); });
    for (std::size_t i = 0; i < fit.validation_data.size(); ++i)
      fit.validation.push_back(
          of_record(a.validate[i], [&] { return validate_fit(fit.result, fit.validation_data[i], a.validate[i]); }));
  }
  compare_across_records(fit, file, a.validate);
  return fit;
}

std::string record_report(const RecordFit& fit, const io::RecordFormat& format) {
  std::ostringstream out;
  if (format.y_unit_given || format.t_unit != "s" || format.u_unit != "V")
    out << "  units read: t in " << format.t_unit << ", u in " << format.u_unit << ", y in " << format.y_unit
        << " (converted to s, V, " << (fit.result.options.output == OutputKind::angle ? "rad" : "rad/s") << ")\n";
  for (const ValidationResult& v : fit.validation) {
    out << printf_string("  validation on %s (%zu samples, its initial state estimated): fit %.2f %%, residual tests "
                   "whiteness %s, independence %s\n",
                   v.name.c_str(), v.samples, v.fit_percent, v.residual_tests.whiteness.passed() ? "passed" : "FAILED",
                   v.residual_tests.independence.passed() ? "passed" : "FAILED");
    if (v.fit_percent < fit.result.options.warn_fit_percent)
      out << printf_string("warning: the model predicts %s at only %.1f %% (below %.0f %%): it does not carry over to this "
                     "record\n",
                     v.name.c_str(), v.fit_percent, fit.result.options.warn_fit_percent);
  }
  if (fit.agreement) {
    out << fit.agreement->brief_report();
    for (const std::string& w : fit.agreement->warnings) out << "warning: " << w << "\n";
  }
  if (fit.selection) out << "structures tried (--structure auto):\n" << fit.selection->table();
  return out.str();
}

nlohmann::json record_json(const RecordFit& fit) {
  const IdentificationResult& r = fit.result;
  nlohmann::json j = {
      {"structure", r.structure_name()},
      {"output", to_string(r.options.output)},
      {"model",
       {{"order", to_string(r.model.order)}, {"a0", r.model.a0}, {"a1", r.model.a1}, {"a2", r.model.a2},
        {"b0", r.model.b0}, {"delay_s", r.model.delay_s}, {"input_offset_v", r.model.input_offset_v},
        {"input_offset_standard_error_v", r.input_offset_standard_error}, {"dead_zone_v", r.model.dead_zone_v},
        {"dead_zone_standard_error_v", r.dead_zone_standard_error}, {"lift_pole_rad_s", r.lift_pole_rad_s()}}},
      {"initial_state_estimated", r.options.estimate_initial_state},
      {"identifiability", r.identifiability},
      {"uniformly_sampled", r.uniformly_sampled},
      {"distinct_intervals", r.distinct_intervals},
      {"restarts", r.restarts},
      {"noise_model", {{"ar_coefficients", r.noise_model.ar_coefficients},
                       {"innovation_std", r.noise_model.innovation_std_rad}}},
      {"residual_tests", residual_json(r.residual_tests)},
      {"aic", r.aic},
      {"bic", r.bic},
      {"estimated_parameters", r.estimated_parameters}};
  nlohmann::json validation = nlohmann::json::array();
  for (const ValidationResult& v : fit.validation)
    validation.push_back({{"file", v.name}, {"samples", v.samples}, {"fit_percent", v.fit_percent},
                          {"initial_state", {v.initial_state(0), v.initial_state(1), v.initial_state(2)}},
                          {"residual_tests", residual_json(v.residual_tests)}});
  j["validation"] = validation;
  if (fit.agreement) {
    nlohmann::json quantities = nlohmann::json::array();
    for (const QuantityAcrossRecords& q : fit.agreement->quantities)
      quantities.push_back({{"name", q.name}, {"values", q.values}, {"standard_errors", q.standard_errors},
                            {"weighted_mean", q.weighted_mean}, {"spread", q.spread}, {"chi_square", q.chi_square},
                            {"chi_square_99", q.chi_square_99}, {"birge_ratio", q.birge_ratio}, {"agrees", q.agrees}});
    j["across_records"] = {{"records", fit.agreement->records}, {"quantities", quantities},
                           {"all_agree", fit.agreement->all_agree()}, {"warnings", fit.agreement->warnings}};
  }
  if (fit.selection) {
    nlohmann::json candidates = nlohmann::json::array();
    for (std::size_t i = 0; i < fit.selection->candidates.size(); ++i) {
      const StructureCandidate& c = fit.selection->candidates[i];
      candidates.push_back({{"name", c.name}, {"parameters", c.result.estimated_parameters},
                            {"fit_percent", c.result.fit_percent}, {"aic", c.result.aic}, {"bic", c.result.bic},
                            {"validation_fit_percent", c.validation.empty() ? nlohmann::json(nullptr)
                                                                            : nlohmann::json(c.mean_validation_fit_percent)},
                            {"termination", to_string(c.result.termination)},
                            {"chosen", i == fit.selection->chosen}});
    }
    j["structure_selection"] = {{"candidates", candidates}, {"reason", fit.selection->reason},
                                {"time_s", fit.selection->time_s}};
  }
  return j;
}

}  // namespace fsmc::cli
