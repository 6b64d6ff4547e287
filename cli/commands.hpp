// The subcommands of `fuzzysmc`. Each add_*_command registers its options on the app and a
// callback that does the work; errors propagate as exceptions that main() turns into one line on
// stderr and an exit code (2: bad input or a diverging run; 3: a solver that failed; 1: a bug).
#pragma once

#include <CLI/CLI.hpp>

namespace fsmc::cli {

//! The scenario every command reads unless told otherwise (README's commands run from the
//! source folder), and the law simulate and tune use by default.
inline constexpr const char* default_scenario_file = "scenarios/paper.yaml";
inline constexpr const char* default_controller = "fuzzy";

void add_simulate_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_identify_command(CLI::App& app);
void add_benchmark_command(CLI::App& app);
void add_export_command(CLI::App& app);

}  // namespace fsmc::cli
