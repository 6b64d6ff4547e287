// `fuzzysmc tune`: a controller's gains found by NLopt on one scenario or on the robust set;
// writes DIR/gains.yaml (for `simulate --gains`), DIR/result.json and DIR/history.csv, or with
// --pareto the trade-off between tracking and chattering (pareto.csv, front.csv, pareto.png,
// result.json and one gains-<k>.yaml per point). The folder is published whole (io::OutputFolder):
// all files appear together or not at all.
//
// Ctrl-C or SIGTERM stops the search; the best gains so far are still written, then the process
// ends by the signal it got (exit status 130 or 143 in a shell). A second Ctrl-C ends it at once.
#include <unistd.h>

#include <array>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flag_checks.hpp"
#include "flc_option.hpp"
#include "option_flags.hpp"
#include "run_limits.hpp"
#include "pareto_figure.hpp"
#include "tuning_json.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"
#include "fsmc/io/gains_yaml.hpp"
#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/plot.hpp"
#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/tuning/pareto.hpp"
#include "fsmc/tuning/progress.hpp"
#include "fsmc/tuning/report.hpp"
#include "fsmc/tuning/tuner.hpp"

namespace fsmc::cli {

namespace {

using namespace fsmc::tuning;
using nlohmann::json;

//! The weights as --weights writes them, "error=1,chatter=0.1,saturation=10".
std::string weights_text(const ObjectiveOptions& o) {
  return "error=" + format_number(o.error_weight) + ",chatter=" + format_number(o.chatter_weight) +
         ",saturation=" + format_number(o.saturation_weight);
}

//! The options' own fields are bound by their tables (option_flags.hpp), so their defaults are
//! the structs' own; the rest are the command's.
struct TuneArguments {
  std::string scenario = default_scenario_file;
  std::string controller = default_controller;
  std::string gains;
  std::string plant;
  std::string flc;
  ObjectiveOptions objective;
  SearchOptions search;
  ParetoOptions pareto_options;
  std::string weights = weights_text(ObjectiveOptions{});
  bool task_space = false;
  bool robust = false;
  std::vector<std::string> params;
  std::vector<std::string> fixes;
  bool pareto = false;
  bool no_figures = false;
  std::string pareto_weights =
      format_number(ParetoOptions{}.min_chatter_weight) + ":" + format_number(ParetoOptions{}.max_chatter_weight);
  std::string out;
  bool quiet = false;
};

// ---- Ctrl-C / SIGTERM ---------------------------------------------------------------------------

std::atomic<bool> stop_requested{false};
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void request_stop(int signal) {
  stop_signal = signal;
  stop_requested.store(true);
}

//! Installs the handler for the run (one-shot: a second signal has its default effect) and
//! restores the previous handlers when done.
class StopOnSignal {
public:
  StopOnSignal() {
    stop_requested.store(false);
    stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  //! After the outputs are written: end the process by the signal that stopped it, if any.
  static void finish_by_signal() {
    if (stop_signal == 0) return;
    std::fflush(nullptr);
    std::signal(stop_signal, SIG_DFL);
    std::raise(stop_signal);
  }

private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

// ---- arguments -> options ---------------------------------------------------------------------

struct Setup {
  ControllerKind kind = ControllerKind::fuzzy;
  Scenario scenario;
  std::vector<TuningCase> cases;
  TuningOptions options;
  ParetoOptions pareto;
};

Setup set_up(const TuneArguments& a, const CLI::App& command) {
  Setup s;
  s.kind = parse_enum<ControllerKind>(a.controller, "--controller");

  ObjectiveOptions& o = s.options.objective;
  o = a.objective;
  const bool hard_goal = o.max_error || o.max_u_v;
  // "Minimise chattering subject to the goals" unless the user weighs the terms otherwise.
  if (hard_goal && !command.count("--weights")) {
    o.error_weight = 0.0;
    o.chatter_weight = 1.0;
  } else {
    parse_weights(a.weights, o, "--weights");
  }
  o.space = a.task_space ? ErrorSpace::task : ErrorSpace::joint;
  try {
    validate(o);
  } catch (const InputError& e) {
    throw InputError(std::string("--weights: ") + e.what());
  }

  SearchOptions& search = s.options.search;
  search = a.search;
  // The constrained defaults take the goals natively (AUGLAG would wrap CRS2 and BOBYQA).
  if (hard_goal && !command.count("--global")) search.global_algorithm = Algorithm::isres;
  if (hard_goal && !command.count("--local")) search.local_algorithm = Algorithm::cobyla;
  validate(search, FieldNames::flag);

  for (const std::string& p : a.params) s.options.parameters.push_back(parse_parameter_setting(p, false, "--param"));
  for (const std::string& f : a.fixes) s.options.parameters.push_back(parse_parameter_setting(f, true, "--fix"));

  if (a.pareto) {
    const auto colon = a.pareto_weights.find(':');
    const std::string_view text = a.pareto_weights;
    const std::optional<double> lowest = to_number(text.substr(0, colon));
    const std::optional<double> highest = colon == std::string_view::npos ? std::nullopt : to_number(text.substr(colon + 1));
    if (!lowest || !highest)
      throw InputError("--pareto-weights: expected LOWEST:HIGHEST, got '" + quoted_excerpt(text) + "'", "--pareto-weights");
    if (!(*highest > *lowest))
      throw InputError("--pareto-weights: HIGHEST must be > LOWEST, got '" + quoted_excerpt(text) + "'", "--pareto-weights");
    s.pareto = a.pareto_options;
    s.pareto.min_chatter_weight = *lowest;
    s.pareto.max_chatter_weight = *highest;
    try {
      validate(s.pareto, FieldNames::flag);
    } catch (const InputError& e) {
      throw InputError(std::string("--pareto-weights: ") + e.what(), "--pareto-weights");
    }
    ObjectiveOptions heaviest = o;  // the sweep's last point, checked before any work
    heaviest.chatter_weight = s.pareto.max_chatter_weight;
    try {
      validate(heaviest);
    } catch (const InputError& e) {
      throw InputError(std::string("--pareto-weights: at its largest chatter weight, ") + e.what());
    }
  }

  s.scenario = io::load_scenario(a.scenario);
  if (!a.gains.empty()) io::load_gains(a.gains, s.scenario.gains, s.kind);
  if (!a.plant.empty()) s.scenario.plant = io::load_plant(a.plant);
  if (!a.flc.empty()) {
    s.scenario.fuzzy_rule_base = load_flc(a.flc, s.kind);
    // The file's universes are in rad/s^2 and V: the diagonal rule base's scalings and spread
    // play no part, and a search over them would only be wasted (fixed first, so --fix still wins).
    const FuzzySmcGains& g = s.scenario.gains.fuzzy;
    auto& p = s.options.parameters;
    p.insert(p.begin(), {ParameterSetting{.name = "input_scale", .fixed = g.input_scale},
                         ParameterSetting{.name = "output_scale", .fixed = g.output_scale},
                         ParameterSetting{.name = "spread_alpha", .fixed = g.spread_alpha}});
  }
  check_run_size(s.scenario, a.scenario, 0);  // per evaluation (no trace is written)
  // The tuner samples its cases' references itself; the warning costs one sampling more.
  if (!a.quiet) warn_beyond_the_actuator(s.scenario, *checked_references(s.scenario), a.scenario);
  if (a.robust)
    s.cases = robust_cases(s.scenario);
  else
    s.cases.push_back({.name = "nominal", .scenario = s.scenario});
  return s;
}

std::string gains_comment(const TuneArguments& a, const std::string& what) {
  return "fuzzysmc tune --controller " + a.controller + " --scenario " + a.scenario + (a.robust ? " --robust" : "") +
         (a.flc.empty() ? "" : " --flc " + a.flc) + "\n" + what;
}

void run_pareto(const TuneArguments& a, Setup& s, io::OutputFolder& output) {
  const auto names = [&] {
    std::vector<std::string> n;
    for (const TuningCase& c : s.cases) n.push_back(c.name);
    return n;
  }();
  const ParetoResult r = pareto_front(s.kind, std::move(s.cases), s.options, s.pareto);
  output.write("pareto.csv", pareto_csv(r));
  output.write("front.csv", front_csv(r));
  json points = json::array();
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const ParetoPoint& p = r.points[i];
    const std::string file = "gains-" + std::to_string(i + 1) + ".yaml";
    output.write(file, io::gains_to_yaml(p.gains, std::array{s.kind},
                                       gains_comment(a, "Pareto point " + std::to_string(i + 1) + ": chatter weight " +
                                                            format_number(p.chatter_weight) + ", E/E_ref " +
                                                            format_number(p.error_ratio) + ", C/C_ref " +
                                                            format_number(p.chatter_ratio))));
    json values = json::object();
    for (std::size_t k = 0; k < r.parameter_names.size(); ++k) values[r.parameter_names[k]] = p.values[k];
    points.push_back({{"point", i + 1}, {"chatter_weight", p.chatter_weight}, {"error_ratio", p.error_ratio},
                      {"chatter_ratio", p.chatter_ratio}, {"feasible", p.feasible}, {"dominated", p.dominated},
                      {"evaluations", p.evaluations}, {"time_s", p.time_s},
                      {"termination", std::string(to_string(p.termination))},
                      {"budget", std::string(to_string(p.budget))}, {"gains_file", file},
                      {"parameters", std::move(values)}});
  }
  const json result = {{"controller", a.controller}, {"scenario", s.scenario.name}, {"scenario_file", a.scenario},
                       {"cases", names},
                       {"error_reference", r.error_reference}, {"chatter_reference_v_s", r.chatter_reference},
                       {"start", {{"error_ratio", r.start_error_ratio}, {"chatter_ratio", r.start_chatter_ratio}}},
                       {"points", std::move(points)}, {"front_size", r.front.size()},
                       {"evaluations", r.evaluations}, {"time_s", r.time_s}, {"stopped", r.stopped}};
  output.write("result.json", result.dump(2) + "\n");
  if (!a.no_figures)
    output.write("pareto.png",
                 pareto_png(r, s.scenario.name + ", " + a.controller + " controller" + (a.robust ? ", robust set" : "")));
  output.publish();
  if (!a.quiet) {
    std::fputs(r.brief_report().c_str(), stdout);
    std::printf("wrote %s/pareto.csv, front.csv, result.json, gains-*.yaml%s\n", a.out.c_str(),
                a.no_figures ? "" : ", pareto.png");
  }
}

void run_tune(const TuneArguments& a, const CLI::App& command) {
  Setup s = set_up(a, command);
  if (a.pareto && !a.no_figures) io::require_gnuplot("pareto.png", "add --no-figures");
  // Checked and locked before the search, so that a refused folder costs nothing.
  const std::filesystem::path inputs[] = {a.scenario, a.gains, a.plant, a.flc};
  io::OutputFolder output(a.out, inputs);
  const StopOnSignal stop_on_signal;
  s.options.search.stop = &stop_requested;
  ProgressPrinter printer(stderr, ::isatty(STDERR_FILENO) == 1);
  if (!a.quiet) s.options.search.progress = &printer;

  if (a.pareto) {
    run_pareto(a, s, output);
  } else {
    std::vector<std::string> names;
    for (const TuningCase& c : s.cases) names.push_back(c.name);
    const TuningResult r = tune_gains(s.kind, std::move(s.cases), s.options);
    char line[200];
    std::snprintf(line, sizeof line, "cost %.6g -> %.6g in %d evaluations, %.2f s; %s", r.start.cost, r.best.cost,
                  r.search_result.evaluations, r.search_result.time_s, r.search_result.message.c_str());
    output.write("gains.yaml", io::gains_to_yaml(r.best_gains, std::array{s.kind}, gains_comment(a, line)));
    json result = tuning_result_json(r, names);
    result["scenario"] = s.scenario.name;
    result["scenario_file"] = a.scenario;
    output.write("result.json", result.dump(2) + "\n");
    output.write("history.csv", history_csv(r));
    output.publish();
    if (!a.quiet) {
      std::printf("%s", r.brief_report().c_str());
      std::printf("wrote %s/gains.yaml, %s/result.json and %s/history.csv\n", a.out.c_str(), a.out.c_str(),
                  a.out.c_str());
    }
  }
  StopOnSignal::finish_by_signal();
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto a = std::make_shared<TuneArguments>();
  CLI::App* c = app.add_subcommand("tune", "Tune a controller's gains with NLopt; write gains.yaml, result.json, history.csv");
  c->add_option("--scenario", a->scenario, "Scenario YAML file")->capture_default_str()->check(CLI::ExistingFile);
  c->add_option("--controller", a->controller, enum_word_list<ControllerKind>(" | "))->capture_default_str();
  c->add_option("--gains", a->gains, "Gains YAML to start from instead of the scenario's")->check(CLI::ExistingFile);
  c->add_option("--plant", a->plant, "Plant YAML (as `identify` writes) replacing the scenario's plant")
      ->check(CLI::ExistingFile);
  c->add_option("--flc", a->flc, flc_help)->check(CLI::ExistingFile);
  c->add_option("--weights", a->weights, "Cost weights error=W,chatter=W[,saturation=W], each >= 0")->capture_default_str();
  c->add_flag("--task-space", a->task_space, "Measure the end point's error |C - C_d| (mm) instead of the joints' (rad)");
  c->add_flag("--robust", a->robust, "Tune on the robust set: " + robust_set_text());
  add_option_flags(*c, a->objective, objective_option_fields);
  add_option_flags(*c, a->search, search_option_fields);
  c->add_option("--param", a->params, "Bounds and scale of a parameter, NAME=LOWER:UPPER[:log|linear] (repeatable)");
  c->add_option("--fix", a->fixes, "Hold a parameter at a value, NAME=VALUE (repeatable)");
  c->add_flag("--pareto", a->pareto, "Sweep the chatter weight and write the Pareto front (CSV and figure)");
  c->add_flag("--no-figures", a->no_figures, "With --pareto: do not draw pareto.png (which needs gnuplot)");
  add_option_flags(*c, a->pareto_options, pareto_option_fields);
  c->add_option("--pareto-weights", a->pareto_weights, "Chatter weights swept, LOWEST:HIGHEST (log grid)")->capture_default_str();
  c->add_option("--out", a->out, "Output folder")->required();
  c->add_flag("--quiet", a->quiet, "No progress on stderr and no report on stdout");
  c->footer(limits_footer);
  c->callback([a, c] { run_tune(*a, *c); });
}

}  // namespace fsmc::cli
