// `fuzzysmc export`: a tuned controller for use outside fuzzysmc.
//   --format fll|fis  the fuzzy controller's rule base, its scalings folded into the universes (S in
//                     rad/s^2, U in V), as one fuzzylite FLL or MATLAB FIS file (--out FILE);
//   --format c        the controller of any kind as C99 (--out DIR: NAME.h, NAME.c, NAME_check.c
//                     and NAME_vectors.txt), c_export.hpp.
// The gains come from --gains (as `tune` writes them); the model, the sample time and the actuator
// limit from the scenario (and --plant, as for simulate). Outputs are all-or-nothing: one file is
// replaced whole, a folder is published whole (io::OutputFolder).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "commands.hpp"
#include "option_flags.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/rule_base_smc.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/io/c_export.hpp"
#include "fsmc/io/fuzzy_interchange.hpp"
#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/io/yaml_reader.hpp"

#ifndef FSMC_VERSION
#error "FSMC_VERSION (the project's version) is defined by cli/CMakeLists.txt"
#endif

namespace fsmc::cli {
enum class ExportFormat { fll, fis, c };
}  // namespace fsmc::cli

template <>
struct fsmc::EnumNames<fsmc::cli::ExportFormat> {
  using F = fsmc::cli::ExportFormat;
  static constexpr std::array<EnumWord<F>, 3> words{{{F::fll, "fll"}, {F::fis, "fis"}, {F::c, "c"}}};
};

namespace fsmc::cli {

namespace {

struct ExportArguments {
  std::string gains;
  ExportFormat format = ExportFormat::c;
  std::string out;
  std::string scenario = default_scenario_file;
  std::string plant;
  std::string controller;
  io::CPrecision precision = io::CPrecision::double_precision;
  std::string name;
};

//! The controller the gains file is for: --controller, or the file's only one.
ControllerKind chosen_kind(const ExportArguments& a) {
  if (!a.controller.empty()) {
    return parse_enum<ControllerKind>(a.controller, "--controller");
  }
  io::YamlSection root = io::YamlSection::load_file(a.gains);
  const io::YamlSection controllers = root.section("controllers");
  std::vector<ControllerKind> listed;
  for (ControllerKind k : all_controller_kinds)
    if (controllers.has(std::string(to_string(k)))) listed.push_back(k);
  if (listed.size() == 1) return listed.front();
  root.fail("controllers", listed.empty() ? "holds no controller's gains"
                                          : "holds the gains of " + std::to_string(listed.size()) +
                                                " controllers: choose one with --controller");
}

//! The comment every exported file starts with: who wrote it, from what, and the law it holds.
std::string provenance(const ExportArguments& a, ControllerKind kind) {
  return "Written by fuzzysmc " FSMC_VERSION " (fuzzysmc export --format " + std::string(to_string(a.format)) +
         " --gains " + a.gains +
         " --controller " + std::string(to_string(kind)) + "\n--scenario " + a.scenario +
         (a.plant.empty() ? "" : " --plant " + a.plant) + (a.precision == io::CPrecision::single_precision ? " --precision float" : "") + ").";
}

std::string fuzzy_comment(const ExportArguments& a, const FuzzySmcGains& g) {
  return provenance(a, ControllerKind::fuzzy) +
         "\nThe switching term of u = u_eq - k S + U(S), the paper's diagonal rule base with its tuned"
         "\nscalings folded in: S = e'' + c1 e' + c0 e in rad/s^2 (input_scale " + format_number(g.input_scale) +
         " 1/(rad/s^2)),\nU in V (output_scale " + format_number(g.output_scale) + " V), term spread alpha " +
         format_number(g.spread_alpha) + ".\nSurface c0 = " + format_number(g.surface.c0) + " 1/s^2, c1 = " +
         format_number(g.surface.c1) + " 1/s; k = " + format_number(g.k) +
         " V/(rad/s^2).\nfuzzysmc integrates the centroid exactly; fuzzylite and MATLAB sample it.";
}

//! The gains-file location of a fuzzy key, for a refusal that is the file's (file:line: key: what).
[[noreturn]] void fail_in_gains(const std::string& file, const std::string& key, const std::string& what) {
  io::YamlSection root = io::YamlSection::load_file(file);
  root.section("controllers").section("fuzzy").fail(key, what);
}

void export_rule_base(const ExportArguments& a, ControllerKind kind, const Scenario& scenario) {
  if (kind != ControllerKind::fuzzy)
    throw InputError("--format " + std::string(to_string(a.format)) + ": only the fuzzy controller has a rule base, not the " +
                     std::string(to_string(kind)) + " controller");
  const FuzzySmcGains& g = scenario.gains.fuzzy;
  if (!(g.output_scale > 0.0))
    fail_in_gains(a.gains, "output_scale", "must be > 0 to export the rule base (its output range would be a point)");
  const fuzzy::MamdaniRuleBase rb = scaled_diagonal_rule_base(g);
  const io::FuzzyFileText text{.name = a.name.empty() ? "fsmc_fuzzy" : a.name, .comment = fuzzy_comment(a, g)};
  const std::string content = a.format == ExportFormat::fll ? io::rule_base_to_fll(rb, text) : io::rule_base_to_fis(rb, text);
  io::replace_files({{a.out, content}});
}

void export_c_folder(const ExportArguments& a, ControllerKind kind, const Scenario& scenario,
                     std::span<const std::filesystem::path> inputs) {
  const io::CControllerSpec spec{
      .name = a.name.empty() ? "fsmc_" + std::string(to_string(kind)) : a.name,
      .kind = kind,
      .gains = scenario.gains,
      .model = scenario.model(),
      .sample_time_s = scenario.simulation.sample_time_s,
      .u_max_v = scenario.simulation.u_max_v,
      .precision = a.precision,
      .provenance = provenance(a, kind),
      .version = FSMC_VERSION};
  // Everything is generated before the folder is touched: a refusal writes nothing.
  const io::CExport files = io::export_c(spec);
  io::OutputFolder output(a.out, inputs);
  output.write(spec.name + ".h", files.header);
  output.write(spec.name + ".c", files.source);
  output.write(spec.name + "_check.c", files.check);
  output.write(spec.name + "_vectors.txt", files.vectors);
  output.publish();
  std::printf("wrote %s/%s.h, %s.c, %s_check.c and %s_vectors.txt\n", a.out.c_str(), spec.name.c_str(),
              spec.name.c_str(), spec.name.c_str(), spec.name.c_str());
}

void run_export(const ExportArguments& a) {
  if (a.precision != io::CPrecision::double_precision && a.format != ExportFormat::c)
    throw InputError("--precision: only --format c has an arithmetic to choose (FLL and FIS numbers are written exactly)");
  const ControllerKind kind = chosen_kind(a);
  Scenario scenario = io::load_scenario(a.scenario);
  io::load_gains(a.gains, scenario.gains, kind);
  if (!a.plant.empty()) scenario.plant = io::load_plant(a.plant);
  const std::filesystem::path inputs[] = {a.scenario, a.gains, a.plant};
  if (a.format == ExportFormat::c) {
    export_c_folder(a, kind, scenario, inputs);
    return;
  }
  io::check_output_file(a.out, inputs, "--out");
  export_rule_base(a, kind, scenario);
  std::printf("wrote %s\n", a.out.c_str());
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto a = std::make_shared<ExportArguments>();
  CLI::App* c = app.add_subcommand(
      "export", "Write a tuned controller for other tools: its rule base as FLL or FIS, or the controller as C99");
  c->add_option("--gains", a->gains, "Gains YAML (as `tune` writes)")->required()->check(CLI::ExistingFile);
  add_word_option(*c, "--format", a->format, "fll is fuzzylite's, fis MATLAB's, c C99 source")->default_str("")->required();
  c->add_option("--out", a->out, "Output file (fll, fis) or folder (c)")->required();
  c->add_option("--scenario", a->scenario, "Scenario YAML: the model, sample time and actuator limit")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  c->add_option("--plant", a->plant, "Plant YAML (as `identify` writes) replacing the scenario's plant")
      ->check(CLI::ExistingFile);
  c->add_option("--controller", a->controller,
                "Which controller of the gains file (" + enum_word_list<ControllerKind>(" | ") + "); default: its only one");
  add_word_option(*c, "--precision", a->precision, "C arithmetic");
  c->add_option("--name", a->name, "Name of the engine (fll, fis) or prefix of the C files and symbols");
  c->callback([a, c] {
    // An empty --name would quietly become the default; the user meant some name.
    if (c->count("--name") > 0 && a->name.empty())
      throw InputError("--name: expected a name, got '' (leave out --name for the default)");
    run_export(*a);
  });
}

}  // namespace fsmc::cli
