// What one run may cost, checked before anything is allocated: a run beyond a limit is refused at
// once (exit 2) with its estimate, rather than dying of bad_alloc after minutes. The limits are
// stated in every command's --help and in README.md.
//   - a simulation: at most 10 million samples, and an estimated 2 GB of memory: the trace and
//     the references, about 400 bytes a sample, plus trace.csv, about 780 bytes a written sample
//     (peak resident memory of paper-600s.yaml, 601 501 samples: 0.71 GB, 0.24 GB with
//     --trace-every 100);
//   - an identification experiment (--design, --make-sample, --motor): at most 10 million samples.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "fsmc/core/scenario.hpp"

namespace fsmc::cli {

inline constexpr double max_samples_per_run = 1e7;
inline constexpr double max_run_bytes = 2e9;

//! The samples of one run of `scenario` (its motion's length over the sample time, plus one).
[[nodiscard]] double samples_of(const Scenario& scenario);

//! InputError "<source>: simulation: N samples (T s at h s) ..." when one run of the scenario,
//! writing every `trace_every`-th sample as CSV (0: no CSV), would pass a limit.
void check_run_size(const Scenario& scenario, const std::string& source, std::size_t trace_every);

//! InputError naming `flags` when an experiment of `duration_s` at `sample_time_s` passes the limit.
void check_experiment_size(double duration_s, double sample_time_s, const std::string& flags);

//! The scenario validated and its references sampled, once, for the checks and the run after them.
[[nodiscard]] std::shared_ptr<const ReferenceTable> checked_references(const Scenario& scenario);

//! "warning: <source>: motion: leg 2 needs |u| = ... V at t = ... s ..., above ... V: the run
//! will saturate there" on stderr when the scenario's `references` ask more of an axis than its
//! actuator limit allows (fsmc::beyond_the_actuator on the scenario's plant). A run may mean to
//! saturate, so it is a warning.
void warn_beyond_the_actuator(const Scenario& scenario, const ReferenceTable& references, const std::string& source);

//! The limits as --help states them (every command's footer).
inline constexpr const char* limits_footer =
    "Limits: inputs are regular files of at most 4 MB (YAML) or 64 MB (CSV); one simulation at most 10 million "
    "samples and about 2 GB of memory, an identification experiment at most 10 million samples: a run beyond "
    "a limit is refused before it starts, with its estimate (exit 2).";

//! "0.71 GB", "35 MB": a size as the messages say it.
[[nodiscard]] std::string bytes_text(double bytes);

}  // namespace fsmc::cli
