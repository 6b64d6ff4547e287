#include "run_limits.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/reference_checks.hpp"

namespace fsmc::cli {

namespace {

constexpr double trace_bytes_per_sample = 400.0;  // measured, see run_limits.hpp
constexpr double csv_bytes_per_sample = 780.0;

std::string samples_text(double samples) {
  char text[32];
  std::snprintf(text, sizeof text, samples < 1e7 ? "%.0f" : "%.3g", samples);
  return text;
}

}  // namespace

std::string bytes_text(double bytes) {
  char text[32];
  if (bytes >= 1e9) std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  else std::snprintf(text, sizeof text, "%.0f MB", std::ceil(bytes / 1e6));
  return text;
}

double samples_of(const Scenario& scenario) {
  return std::floor(total_time_s(scenario.motion) / scenario.simulation.sample_time_s) + 1.0;
}

void check_run_size(const Scenario& scenario, const std::string& source, std::size_t trace_every) {
  const double samples = samples_of(scenario);
  const double bytes =
      samples * (trace_bytes_per_sample + (trace_every > 0 ? csv_bytes_per_sample / static_cast<double>(trace_every) : 0.0));
  const std::string what = source + ": simulation: " + samples_text(samples) + " samples (" +
                           format_number(total_time_s(scenario.motion)) + " s at " +
                           format_number(scenario.simulation.sample_time_s) + " s)";
  if (!(samples <= max_samples_per_run))
    throw InputError(what + ", above the limit of 10 million samples per run; nothing was run");
  // The run keeps every sample in memory whatever --trace-every says; only trace.csv shrinks
  // with it. The advice names what would bring this run under the limit.
  const bool memory_alone = samples * trace_bytes_per_sample > max_run_bytes;
  if (bytes > max_run_bytes)
    throw InputError(what + " need about " + bytes_text(bytes) + " of memory, above the limit of " + bytes_text(max_run_bytes) +
                     " per run (" +
                     (memory_alone ? "about 400 bytes a sample are kept in memory: a shorter motion or a longer "
                                     "simulation.sample_time_s reduces them"
                                   : "a larger --trace-every writes fewer samples to trace.csv") +
                     "); nothing was run");
}

void check_experiment_size(double duration_s, double sample_time_s, const std::string& flags) {
  const double samples = std::floor(duration_s / sample_time_s) + 1.0;
  if (!(samples <= max_samples_per_run))
    throw InputError(flags + ": the experiment has " + samples_text(samples) + " samples (" + format_number(duration_s) +
                     " s at " + format_number(sample_time_s) + " s), above the limit of 10 million; nothing was run");
}

std::shared_ptr<const ReferenceTable> checked_references(const Scenario& scenario) {
  validate(scenario);
  return std::make_shared<const ReferenceTable>(
      make_mechanism(scenario.mechanism)->references(scenario.motion, scenario.simulation.sample_time_s));
}

void warn_beyond_the_actuator(const Scenario& scenario, const ReferenceTable& references, const std::string& source) {
  const std::shared_ptr<const Mechanism> mechanism = make_mechanism(scenario.mechanism);
  if (const auto beyond = beyond_the_actuator(references, scenario.plant, scenario.simulation.u_max_v,
                                              mechanism->axis_name()))
  {
    // A record's y''' is its spline's: a quantum it was not told of becomes jerk of about q / h^3.
    const auto* recorded = std::get_if<RecordedMotion>(&scenario.motion);
    const bool interpolated = recorded && recorded->curve->interpolated();
    std::fprintf(stderr, "warning: %s: %s: the run will saturate there%s\n", source.c_str(), beyond->c_str(),
                 interpolated ? " (if the record is quantised or noisy, give motion.quantum or motion.noise_rms: "
                                "interpolated, a quantum q becomes jerk of about q / h^3)"
                              : "");
  }
}

}  // namespace fsmc::cli
