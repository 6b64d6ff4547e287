// `fuzzysmc simulate`: one scenario under one controller; writes trace.csv and metrics.json and
// prints the metrics as a table. The folder is published whole (io::OutputFolder).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "flc_option.hpp"
#include "run_limits.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/io/scenario_yaml.hpp"

namespace fsmc::cli {

namespace {

struct SimulateArguments {
  std::string scenario = default_scenario_file;
  std::string controller = default_controller;
  std::string gains;
  std::string plant;
  std::string flc;
  std::string out;
  std::size_t trace_every = 1;
  bool quiet = false;
};

void print_table(const Scenario& scenario, ControllerKind kind, const Metrics& m) {
  std::printf("%s, %s controller, %.3f s at %.0f Hz\n", scenario.name.c_str(), std::string(to_string(kind)).c_str(),
              total_time_s(scenario.motion), 1.0 / scenario.simulation.sample_time_s);
  std::printf("%-6s %12s %12s %12s %14s %12s %10s %8s\n", "", "iae", "rms", "max|e|", "chattering", "energy",
              "peak|u|", "at limit");
  std::printf("%-6s %12s %12s %12s %14s %12s %10s %8s\n", "", "rad s", "rad", "rad", "V/s", "V^2 s", "V", "%");
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const LegMetrics& l = m.legs[i];
    // The planar robot's legs; an independent axis is an axis.
    std::printf("%s %-2zu %12.4e %12.4e %12.4e %14.4e %12.4e %10.4f %8.2f\n", m.task_mm ? "leg" : "axis", i + 1, l.error.iae, l.error.rms,
                l.error.max_abs_error, l.chattering, l.energy, l.peak_u, 100.0 * l.saturated_fraction);
  }
  if (!m.task_mm) return;  // no end point (independent axes)
  std::printf("%-6s %12s %12s %12s\n", "", "mm s", "mm", "mm");
  std::printf("%-6s %12.4e %12.4e %12.4e\n", "C", m.task_mm->iae, m.task_mm->rms, m.task_mm->max_abs_error);
}

void run_simulate(const SimulateArguments& args) {
  const ControllerKind kind = parse_enum<ControllerKind>(args.controller, "--controller");
  Scenario scenario = io::load_scenario(args.scenario);
  if (!args.gains.empty()) io::load_gains(args.gains, scenario.gains, kind);
  if (!args.plant.empty()) scenario.plant = io::load_plant(args.plant);
  if (!args.flc.empty()) scenario.fuzzy_rule_base = load_flc(args.flc, kind);
  check_run_size(scenario, args.scenario, args.trace_every);
  // Sampled once: for the warning and for the run.
  const std::shared_ptr<const ReferenceTable> references = checked_references(scenario);
  if (!args.quiet) warn_beyond_the_actuator(scenario, *references, args.scenario);
  // Checked and locked before the run, so that a refused folder costs nothing.
  const std::filesystem::path inputs[] = {args.scenario, args.gains, args.plant, args.flc};
  io::OutputFolder output(args.out, inputs);

  // A run of more than about two seconds says what it is doing (the loop itself reports nothing).
  const bool long_run = !args.quiet && samples_of(scenario) > 2e5;
  if (long_run)
    std::fprintf(stderr, "simulate: %.0f samples of %zu axes (%.4g s at %.4g s)...\n", samples_of(scenario),
                 scenario.axes(), total_time_s(scenario.motion), scenario.simulation.sample_time_s);
  const RunResult result = [&] {
    try {
      return run(scenario, kind, references);
    } catch (const SimulationDiverged& error) {
      // The run is the scenario with what replaced parts of it: the message names them all.
      std::string source = args.scenario;
      for (const auto& [file, what] : {std::pair{&args.plant, "plant"}, {&args.gains, "gains"}, {&args.flc, "rule base"}})
        if (!file->empty()) source += ", the " + std::string(what) + " of " + *file;
      throw SimulationDiverged(source + ": " + error.what(), error.time_s(), error.leg());
    }
  }();

  nlohmann::json metrics = io::to_json(result.metrics);
  metrics["scenario"] = scenario.name;
  metrics["controller"] = std::string(to_string(kind));
  if (!args.flc.empty()) metrics["flc"] = args.flc;
  metrics["sample_time_s"] = scenario.simulation.sample_time_s;
  metrics["duration_s"] = result.trace.time_s().back();

  if (long_run) std::fprintf(stderr, "simulate: writing trace.csv...\n");
  output.write("trace.csv", io::trace_to_csv(result.trace, args.trace_every));
  output.write("metrics.json", metrics.dump(2) + "\n");
  output.publish();
  if (!args.quiet) {
    print_table(scenario, kind, result.metrics);
    std::printf("wrote %s/trace.csv and %s/metrics.json\n", args.out.c_str(), args.out.c_str());
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArguments>();
  CLI::App* command = app.add_subcommand("simulate", "Simulate the robot under one controller; write trace.csv and metrics.json");
  command->add_option("--scenario", args->scenario, "Scenario YAML file")->capture_default_str()->check(CLI::ExistingFile);
  command->add_option("--controller", args->controller, enum_word_list<ControllerKind>(" | "))->capture_default_str();
  command->add_option("--gains", args->gains, "Gains YAML (as `tune` writes) overriding the scenario's")
      ->check(CLI::ExistingFile);
  command->add_option("--plant", args->plant, "Plant YAML (as `identify` writes) replacing the scenario's plant")
      ->check(CLI::ExistingFile);
  command->add_option("--flc", args->flc, flc_help)->check(CLI::ExistingFile);
  command->add_option("--out", args->out, "Output folder for trace.csv and metrics.json")->required();
  command->add_option("--trace-every", args->trace_every, "Write every N-th sample to trace.csv (long runs)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1'000'000'000}));
  command->add_flag("--quiet", args->quiet, "Print nothing on success");
  command->footer(limits_footer);
  command->callback([args] { run_simulate(*args); });
}

}  // namespace fsmc::cli
