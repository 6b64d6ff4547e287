// `fuzzysmc benchmark`: the classic-vs-fuzzy study, the project's main job. Identifies the servo,
// tunes every controller alike, runs the robustness set, and writes the report and its figures.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "commands.hpp"
#include "option_flags.hpp"
#include "run_limits.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/plot.hpp"
#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/study/study.hpp"

namespace fsmc::cli {

namespace {

struct BenchmarkArguments {
  std::string scenario = default_scenario_file;
  std::string out = "out/study";
  std::string gains_dir;
  study::StudyOptions options;  //!< its flags from study_option_fields
  bool quiet = false;
  bool no_figures = false;
};

//! <dir>/<controller>.yaml of every controller of the study that has one, the scenario's gains
//! updated from it, read here, before the study, at once. Each must hold its controller's gains
//! (the study would label the scenario's gains "file" otherwise); a folder that holds none is
//! refused, since the study would otherwise quietly tune everything as if it had not been given.
std::map<std::string, study::GivenGains> gains_files_in(const std::filesystem::path& dir, const Scenario& scenario) {
  std::map<std::string, study::GivenGains> given;
  std::string expected;
  for (const auto& [kind, name] : study::study_controllers()) {
    const std::filesystem::path file = dir / (name + ".yaml");
    expected += (expected.empty() ? "" : ", ") + name + ".yaml";
    if (!std::filesystem::exists(file)) continue;
    study::GivenGains read{.gains = scenario.gains, .source = "file " + file.string()};
    io::load_gains(file.string(), read.gains, kind);
    given.emplace(name, std::move(read));
  }
  if (given.empty())
    throw InputError("--gains-dir '" + dir.string() + "': holds none of " + expected +
                     " (the gains of a controller to read instead of tuning it)");
  return given;
}

//! "read classic, fuzzy from DIR; tuning boundary, ...": what a partial gains folder means.
std::string gains_notice(const std::map<std::string, study::GivenGains>& given, const std::string& dir) {
  std::string read, tuned;
  for (const auto& [kind, name] : study::study_controllers()) {
    std::string& list = given.contains(name) ? read : tuned;
    list += (list.empty() ? "" : ", ") + name;
  }
  return "benchmark: gains read from " + dir + " for " + read + (tuned.empty() ? "" : "; tuning " + tuned);
}

void run_benchmark(const BenchmarkArguments& args) {
  const Scenario scenario = io::load_scenario(args.scenario);
  check_run_size(scenario, args.scenario, 1);  // per run; the nominal runs' traces are written
  study::StudyOptions options = args.options;
  if (!args.gains_dir.empty()) {
    options.given_gains = gains_files_in(args.gains_dir, scenario);
    if (!args.quiet) std::fprintf(stderr, "%s\n", gains_notice(*options.given_gains, args.gains_dir).c_str());
  }
  if (!args.no_figures) io::require_gnuplot("the study's figures", "add --no-figures");
  // Checked and locked before the study, so that a refused folder costs nothing.
  const std::filesystem::path inputs[] = {args.scenario, args.gains_dir};
  io::OutputFolder output(args.out, inputs);
  const auto started = std::chrono::steady_clock::now();
  if (!args.quiet)
    options.progress = [started](const std::string& line) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::fprintf(stderr, "[%6.1f s] %s\n", elapsed, line.c_str());
    };
  const study::StudyResult result = study::run_study(scenario, options);
  if (options.progress) options.progress("writing the report, results and figures to " + args.out);
  const std::vector<std::string> files = study::write_study(result, output, !args.no_figures);
  if (!args.quiet) {
    std::printf("wrote %zu files to %s/ (report.md, results.json, traces/%s) in %.1f s\n", files.size(),
                args.out.c_str(), args.no_figures ? "" : ", figures/",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }
}

}  // namespace

void add_benchmark_command(CLI::App& app) {
  auto args = std::make_shared<BenchmarkArguments>();
  CLI::App* command = app.add_subcommand(
      "benchmark", "The classic-vs-fuzzy SMC study: identify, tune every controller alike, test robustness, report");
  command->add_option("--scenario", args->scenario, "Scenario YAML file")->capture_default_str()->check(CLI::ExistingFile);
  command->add_option("--out", args->out, "Output folder (replaced whole when the study succeeds; only a folder fuzzysmc wrote, or an empty one)")->capture_default_str();
  command->add_option("--gains-dir", args->gains_dir, "Read <dir>/<controller>.yaml gains instead of tuning that controller (the others are tuned)")
      ->check(CLI::ExistingDirectory);
  add_option_flags(*command, args->options, study::study_option_fields);
  command->add_flag("--quiet", args->quiet, "No progress, no summary");
  command->add_flag("--no-figures", args->no_figures, "Do not draw figures/*.png (which need gnuplot)");
  command->footer(limits_footer);
  command->callback([args] { run_benchmark(*args); });
}

}  // namespace fsmc::cli
