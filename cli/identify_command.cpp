// `fuzzysmc identify`: a third-order plant from data or from a motor's parameters, with its
// uncertainty, and what an experiment would tell before it is run. Four modes:
//   --data FILE.csv      fit a measured record (t, u, y); --out model.yaml, --plot fit.png
//   (no mode, --motor)   the motor's full-order model through a step and a PRBS, fitted and set
//                        beside the formula (default: the paper's motor)
//   --design             expected standard errors of a planned experiment (Fisher information)
//   --make-sample FILE   a record of the full-order motor with noise, reproducibly from a seed
// Each output file is replaced atomically (io::replace_files), all written before any is renamed;
// a fit that does not converge writes nothing (exit 3).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "flag_checks.hpp"
#include "option_flags.hpp"
#include "identify_outputs.hpp"
#include "identify_record.hpp"
#include "run_limits.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/identification/experiment_design.hpp"
#include "fsmc/identification/identify.hpp"
#include "fsmc/identification/motor_identification.hpp"
#include "fsmc/io/output_folder.hpp"
#include "fsmc/io/plant_yaml.hpp"
#include "fsmc/io/plot.hpp"
#include "fsmc/io/record_csv.hpp"
#include "fsmc/io/results.hpp"
#include "fsmc/io/scenario_yaml.hpp"

namespace fsmc::cli {

using namespace fsmc::identification;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct IdentifyArguments {
  std::string data, motor, make_sample, guess, plant, out, plot;
  bool design = false, json = false;
  //! The fit's options whose flags identification_option_fields binds (--a0, --initial-state,
  //! --delay, --max-iterations, --covariance); the others are set from the flags below.
  IdentificationOptions fit;
  std::string robust = "none";
  int max_delay = static_cast<int>(IdentificationOptions{}.max_delay_samples);
  // The experiment (--design, --make-sample, motor mode). Its defaults are the library's:
  // InputSignal's and ExperimentPlan's, and MotorExperimentOptions' lengths and noise seed (the
  // plans the study runs), so that `identify --design` evaluates those plans. The flags in other
  // units (Hz, ms, %) hold the same defaults converted.
  InputSignal input;  // --input, --amplitude-v, --chirp-start-hz, --chirp-end-hz, --seed
  double rest_s = ExperimentPlan{}.rest_s;
  double sample_rate_hz = 1.0 / ExperimentPlan{}.sample_time_s;
  double clock_ms = 1e3 * InputSignal{}.clock_period_s;
  double duration_s = 0.0;      // 0: the motor experiment's length for the input (1 s step, 2 s otherwise)
  double noise_percent = -1.0;  // of the peak |y|; < 0: the mode's default
  double noise_rad = -1.0;      // absolute; < 0: not given
  std::uint64_t noise_seed = MotorExperimentOptions{}.noise_seed;
  std::string command_line;
  RecordArguments record;  // --data: how to read the record, which model, --validate
};

// ---- arguments -> options ---------------------------------------------------------------------

IdentificationOptions fit_options(const IdentifyArguments& a) {
  IdentificationOptions o = a.fit;
  o.loss = parse_enum<RobustLoss>(a.robust.empty() ? "huber" : a.robust, "--robust");
  if (a.max_delay < 0) throw InputError("--max-delay: expected a whole number >= 0");
  o.max_delay_samples = static_cast<std::size_t>(a.max_delay);
  if (!a.guess.empty()) o.initial_plant = io::load_plant(a.guess);
  validate(o, a.guess.empty() ? "options" : a.guess + ": options");
  return o;
}

//! The record length of MotorExperimentOptions' plan for an input of this kind.
double default_duration_s(InputKind kind) {
  const MotorExperimentOptions plans;
  return kind == InputKind::step ? plans.step.duration_s : plans.prbs.duration_s;
}

//! The experiment of the flags with the input `kind`; `default_noise_percent` is the mode's.
ExperimentPlan experiment_plan(const IdentifyArguments& a, InputKind kind, double default_noise_percent) {
  if (!(a.sample_rate_hz > 0.0)) throw InputError("--sample-rate-hz: expected a number > 0");
  ExperimentPlan plan{.input = a.input, .sample_time_s = 1.0 / a.sample_rate_hz, .rest_s = a.rest_s,
                      .a0 = a.fit.a0, .estimate_initial_state = a.fit.estimate_initial_state};
  plan.input.kind = kind;
  plan.input.clock_period_s = 1e-3 * a.clock_ms;
  plan.duration_s = a.duration_s > 0.0 ? a.duration_s : default_duration_s(kind);
  check_experiment_size(plan.rest_s + plan.duration_s, plan.sample_time_s, "--duration-s, --sample-rate-hz");
  plan.noise_fraction_of_peak = 0.01 * (a.noise_percent >= 0.0 ? a.noise_percent : default_noise_percent);
  if (a.noise_rad >= 0.0) plan.noise_std_rad = a.noise_rad;
  validate(plan, "experiment");
  return plan;
}

io::MotorModel motor_model(const IdentifyArguments& a) {
  return a.motor.empty() ? io::MotorModel{} : io::load_motor(a.motor);
}

// ---- the modes ----------------------------------------------------------------------------------

//! A fit is a success only when it converged to numbers (identification::fit_defect says when a
//! converged fit still is not one): otherwise exit 3, and nothing is written.
void require_converged(const IdentificationResult& r, const std::string& source) {
  if (!r.converged()) {
    // Ceres counts the iterations of its last solve; r.iterations counts every solve's (the
    // starts, the delays tried): one count, said once, with what it counts.
    std::string why = r.message;
    if (const auto at = why.find(" Number of iterations:"); at != std::string::npos) why.erase(at);
    while (!why.empty() && (why.back() == '.' || why.back() == ' ')) why.pop_back();
    throw SolverFailed(source + ": the fit did not converge (" + termination_text(r.termination, r.budget()) + ": " + why +
                       " after " + std::to_string(r.iterations) + " iterations in " + std::to_string(r.fits) +
                       " solves); nothing was written (try --max-iterations or a --guess plant)");
  }
  if (const std::string defect = fit_defect(r); !defect.empty())
    throw SolverFailed(source + ": the fit failed: " + defect + "; nothing was written");
}

//! An output that does not vary carries nothing to fit (any b0 "fits" a zero output).
void require_varying_output(const SampledRecord& data, const std::string& source) {
  const auto [low, high] = std::minmax_element(data.y.begin(), data.y.end());
  if (low != data.y.end() && *low == *high)
    throw InputError(source + ": column 'y': the output does not vary (every sample is " + format_number(*low) +
                     "): there is nothing to fit");
}

void write_fit_outputs(const IdentifyArguments& a, const SampledRecord& data, const IdentificationResult& r,
                       const std::string& source, const std::vector<Validation>& validation = {}) {
  std::vector<std::pair<fs::path, std::string>> files;
  if (!a.out.empty()) files.emplace_back(a.out, io::plant_to_yaml(plant_record(r, source, a.command_line)));
  if (!a.plot.empty()) files.emplace_back(a.plot, fit_png(data, r, "fuzzysmc identify: " + source, validation));
  io::replace_files(files);
}

void run_fit(const IdentifyArguments& a) {
  IdentificationOptions options = fit_options(a);
  const io::RecordFormat format = record_format(a.record);
  apply_record_options(a.record, format, options);
  require_varying_output(io::load_record_csv(a.data, format), a.data);
  const RecordFit fit = fit_record(a.data, a.record, options);
  const IdentificationResult& r = fit.result;
  require_converged(r, a.data);
  std::vector<Validation> validation;
  for (std::size_t i = 0; i < fit.validation.size(); ++i) validation.emplace_back(&fit.validation_data[i], &fit.validation[i]);
  write_fit_outputs(a, fit.data, r, a.data, validation);
  if (a.json) {
    json j = result_json(r);
    j.update(record_json(fit));
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << a.data << ": " << r.brief_report() << record_report(fit, format);
  if (!a.out.empty()) std::cout << "wrote " << a.out << "\n";
  if (!a.plot.empty()) std::cout << "wrote " << a.plot << "\n";
}

void run_motor(const IdentifyArguments& a) {
  const io::MotorModel model = motor_model(a);
  MotorExperimentOptions options{.noise_seed = a.noise_seed, .identification = fit_options(a)};
  IdentifyArguments lengths = a;
  lengths.duration_s = 0.0;  // each plan its own length
  options.step = experiment_plan(lengths, InputKind::step, 100.0 * options.step.noise_fraction_of_peak);
  options.prbs = experiment_plan(lengths, InputKind::prbs, 100.0 * options.prbs.noise_fraction_of_peak);
  options.start_from_formula = a.guess.empty();
  const MotorIdentification m = identify_motor(model.parameters, model.extras, options);
  const std::string source = a.motor.empty() ? "the paper's motor" : a.motor;
  for (const MotorExperimentFit& f : m.fits) require_converged(f.result, source + " (" + f.experiment + ")");
  // The PRBS record separates the coefficients: its fit is the plant to use.
  write_fit_outputs(a, m.fits.back().data, m.fits.back().result, source + ", full-order model, PRBS experiment");
  if (a.json) {
    json fits = json::array();
    for (const MotorExperimentFit& f : m.fits) {
      json j = result_json(f.result);
      j["experiment"] = f.experiment;
      j["formula_fit_percent"] = f.formula_fit_percent;
      fits.push_back(j);
    }
    std::cout << json{{"formula", io::to_json(m.formula)}, {"fits", fits}}.dump(2) << "\n";
    return;
  }
  std::cout << source << ": " << m.brief_report();
  if (!a.out.empty()) std::cout << "wrote " << a.out << " (the PRBS fit)\n";
  if (!a.plot.empty()) std::cout << "wrote " << a.plot << " (the PRBS record)\n";
}

void run_design(const IdentifyArguments& a) {
  const ThirdOrderPlant nominal = a.plant.empty() ? reduced_plant(motor_model(a).parameters) : io::load_plant(a.plant);
  const ExperimentDesign d =
      design_experiment(nominal, experiment_plan(a, a.input.kind, 100.0 * ExperimentPlan{}.noise_fraction_of_peak));
  if (!a.json) {
    std::cout << d.brief_report();
    return;
  }
  std::cout << json{{"plan",
                     {{"input", to_string(d.plan.input.kind)}, {"duration_s", d.plan.duration_s},
                      {"sample_time_s", d.plan.sample_time_s}, {"samples", d.samples}, {"rest_s", d.plan.rest_s},
                      {"noise_std_rad", d.noise_std_rad}, {"output_peak_rad", d.output_peak_rad}}},
                    {"nominal", io::to_json(nominal)},
                    {"coefficients", coefficients_json(d.coefficients)},
                    {"combinations", combinations_json(d.combinations)},
                    {"correlation", correlation_json(d.parameter_names, d.correlation)},
                    {"warnings", d.warnings}}
                   .dump(2)
            << "\n";
}

//! The sample's noise, % of the peak |y|: a record to try a fit on, with a little noise.
constexpr double make_sample_noise_percent = 0.1;

void run_make_sample(const IdentifyArguments& a) {
  const io::MotorModel model = motor_model(a);
  const ExperimentPlan plan = experiment_plan(a, a.input.kind, make_sample_noise_percent);
  const FullOrderMotor motor(model.parameters, model.extras);
  const SampledRecord data = simulate_motor_experiment(motor, plan, a.noise_seed);
  std::ostringstream comment;
  comment << "A " << to_string(plan.input.kind) << " response of the full-order motor model ("
          << (a.motor.empty() ? "the paper's motor" : a.motor) << "), exact to the RK4 integration,\n"
          << "with Gaussian output noise; made reproducibly by\n  fuzzysmc identify " << a.command_line << "\n"
          << "t in s, u in V (held over each sample), y in rad (the output-shaft angle).";
  io::replace_files({{a.make_sample, io::record_to_csv(data, comment.str())}});
  std::cout << "wrote " << a.make_sample << " (" << data.size() << " samples)\n";
}

//! The fit's flags: the model's structure, the solver, and where it starts.
void add_fit_flags(CLI::App* c, IdentifyArguments* a) {
  add_option_flags(*c, a->fit, identification_option_fields);
  c->add_option("--max-delay", a->max_delay, "Largest delay tried by --delay, samples")
      ->capture_default_str()
      ->check(whole_in(0, 1000));
  // No default_str: CLI11 would print "[huber]" as if it were the default (the loss saved with the
  // plant said none); --robust alone leaves the string empty, which fit_options reads as huber.
  c->add_option("--robust", a->robust, "Loss against outliers: none (the default) | huber (also --robust alone) | cauchy")
      ->expected(0, 1);
  c->add_option("--guess", a->guess, "Start the fit from this plant YAML instead of the automatic estimate")
      ->check(CLI::ExistingFile);
}

//! The flags of a planned or simulated experiment (--design, --make-sample, --motor).
void add_experiment_flags(CLI::App* c, IdentifyArguments* a) {
  c->add_option("--plant", a->plant, "--design: the nominal plant YAML (default: the motor's formula)")
      ->check(CLI::ExistingFile);
  add_word_option(*c, "--input", a->input.kind, "--design, --make-sample: the input");
  c->add_option("--duration-s", a->duration_s,
                "Record length, s (default: " + format_number(default_duration_s(InputKind::step)) + " for a step, " +
                    format_number(default_duration_s(InputKind::prbs)) + " otherwise)")
      ->check(finite_in(0.0, 1e6, Lowest::excluded));
  c->add_option("--sample-rate-hz", a->sample_rate_hz, "Sample rate, Hz")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e7, Lowest::excluded));
  c->add_option("--amplitude-v", a->input.amplitude, "Input amplitude, V")->capture_default_str()->check(finite_in(-1e6, 1e6));
  c->add_option("--rest-s", a->rest_s, "u = 0 for this long at the start of the record, s")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e6));
  c->add_option("--clock-ms", a->clock_ms, "PRBS clock period, ms")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e6, Lowest::excluded));
  c->add_option("--chirp-start-hz", a->input.chirp_start_hz, "Chirp start frequency, Hz")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e7, Lowest::excluded));
  c->add_option("--chirp-end-hz", a->input.chirp_end_hz, "Chirp end frequency, Hz")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e7, Lowest::excluded));
  c->add_option("--noise-percent", a->noise_percent,
                "Output noise, % of the peak |y| (default: " + format_number(100.0 * ExperimentPlan{}.noise_fraction_of_peak) +
                    " for --design, " + format_number(make_sample_noise_percent) + " for --make-sample, " +
                    format_number(100.0 * MotorExperimentOptions{}.prbs.noise_fraction_of_peak) + " for --motor)")
      ->check(finite_in(0.0, 100.0));
  c->add_option("--noise-rad", a->noise_rad, "Output noise standard deviation, rad (instead of --noise-percent)")
      ->check(finite_in(0.0, 1e6));
  c->add_option("--seed", a->input.seed, "PRBS seed")->capture_default_str()->check(seed_value());
  c->add_option("--noise-seed", a->noise_seed, "Noise seed")->capture_default_str()->check(seed_value());
}

//! Before any work: the modes and flags that exclude one another, the command line kept for
//! the provenance of what is written, and the outputs, which may not be an input or each other.
void check_identify_arguments(IdentifyArguments& a, const CLI::App* c) {
  const int modes = (a.data.empty() ? 0 : 1) + (a.design ? 1 : 0) + (a.make_sample.empty() ? 0 : 1);
  if (modes > 1) throw InputError("--data, --design and --make-sample exclude one another");
  if (c->count("--max-delay") > 0 && c->count("--max-delay-ms") > 0)
    throw InputError("--max-delay and --max-delay-ms exclude one another (samples, or milliseconds)");
  if (c->count("--noise-percent") > 0 && c->count("--noise-rad") > 0)
    throw InputError("--noise-percent and --noise-rad exclude one another (give the noise one way)");
  if (!a.data.empty() && !a.motor.empty())
    throw InputError("--motor and --data exclude one another (to start a fit from a plant, use --guess)");
  if (!a.plant.empty() && !a.design) throw InputError("--plant is the nominal plant of --design (to start a fit, use --guess)");
  if ((a.design || !a.make_sample.empty()) && (!a.out.empty() || !a.plot.empty()))
    throw InputError("--out and --plot are for a fit (--data or --motor)");
  std::ostringstream line;  // the command, for the provenance of what is written
  for (const CLI::Option* option : c->get_options())
    if (option->count() > 0 && option->get_name() != "--help")
      line << (line.tellp() > 0 ? " " : "") << option->get_name()
           << (option->get_expected_min() > 0 ? " " + option->as<std::string>() : "");
  a.command_line = line.str();
  // The outputs are checked before the work: a refused name costs nothing.
  std::vector<fs::path> inputs = {a.data, a.motor, a.guess, a.plant};
  inputs.insert(inputs.end(), a.record.validate.begin(), a.record.validate.end());
  std::vector<io::NamedOutput> outputs;
  for (const auto& [file, option] : {std::pair{&a.out, "--out"}, {&a.plot, "--plot"}, {&a.make_sample, "--make-sample"}})
    if (c->count(option) > 0) outputs.push_back({*file, option});
  io::check_output_files(outputs, inputs);
  if (!a.plot.empty()) io::require_gnuplot("the --plot figure", "leave out --plot");
}

}  // namespace

void add_identify_command(CLI::App& app) {
  auto a = std::make_shared<IdentifyArguments>();
  CLI::App* c = app.add_subcommand(
      "identify",
      "Fit y''' + a2 y'' + a1 y' + a0 y = b0 u to a record (--data), to a motor's full-order model (--motor; "
      "default: the paper's motor), or plan an experiment (--design)");
  c->add_option("--data", a->data,
                "Record to fit: CSV (comma, semicolon, tab or blanks) with a header naming t, u, y (t_s, u_v, y_rad; "
                "--columns for other names); the plant is at rest with u = 0 before the first sample unless "
                "--initial-state, and the times may be irregular")
      ->check(CLI::ExistingFile);
  c->add_option("--motor", a->motor, "Motor YAML (a `motor:` section as in scenarios/paper.yaml, optional `motor_extras:`)")
      ->check(CLI::ExistingFile);
  c->add_flag("--design", a->design, "Expected standard errors of a planned experiment, from the Fisher information");
  c->add_option("--make-sample", a->make_sample, "Write a record of the full-order motor (with noise) to this CSV");
  add_fit_flags(c, a.get());
  c->add_option("--out", a->out, "Write the fitted plant YAML (for simulate/tune --plant)");
  c->add_flag("--json", a->json, "Print the result as JSON instead of the report");
  c->add_option("--plot", a->plot, "Write a PNG of measured vs fitted output and the residual");
  add_experiment_flags(c, a.get());
  add_record_options(*c, a->record);
  c->footer(limits_footer);
  c->callback([a, c] {
    check_identify_arguments(*a, c);
    if (!a->data.empty()) run_fit(*a);
    else if (a->design) run_design(*a);
    else if (!a->make_sample.empty()) run_make_sample(*a);
    else run_motor(*a);
  });
}

}  // namespace fsmc::cli
