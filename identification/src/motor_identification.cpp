#include "fsmc/identification/motor_identification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/fit_percent.hpp"
#include "fsmc/identification/output_sensitivity.hpp"

namespace fsmc::identification {

SampledRecord simulate_motor_experiment(const FullOrderMotor& motor, const ExperimentPlan& plan,
                                        std::uint64_t noise_seed, int substeps) {
  if (substeps < 1) reject("substeps", std::string(rule_text(OptionRule::at_least_one)), substeps);
  std::vector<double> u = planned_input(plan);
  // simulate() gives y at t_0..t_n for u_0..u_n-1: the record keeps the first n outputs.
  std::vector<double> y = motor.simulate(u, plan.sample_time_s, substeps);
  y.pop_back();
  double peak = 0.0;
  for (const double v : y) peak = std::max(peak, std::abs(v));
  add_noise(y, plan.noise_std_rad.value_or(plan.noise_fraction_of_peak * peak), noise_seed);
  return make_sampled_record(plan.sample_time_s, std::move(u), std::move(y));
}

void validate(const MotorExperimentOptions& options, const std::string& field) {
  validate_options(options, motor_experiment_option_fields, FieldNames::member, field);
  validate(options.step, field + ".step");
  validate(options.prbs, field + ".prbs");
  validate(options.identification, field + ".identification");
}

MotorIdentification identify_motor(const ServoMotorParameters& parameters, const MotorExtras& extras,
                                   const MotorExperimentOptions& options) {
  validate(options);
  const FullOrderMotor motor(parameters, extras);  // validates both
  MotorIdentification out{.parameters = parameters, .extras = extras, .formula = reduced_plant(parameters)};
  IdentificationOptions identification = options.identification;
  if (options.start_from_formula) identification.initial_plant = out.formula;

  for (const auto& [name, plan] : {std::pair{"step", options.step}, std::pair{"prbs", options.prbs}}) {
    MotorExperimentFit fit{.experiment = name};
    fit.data = simulate_motor_experiment(motor, plan, options.noise_seed, options.substeps);
    fit.result = identify_third_order(fit.data, identification);
    fit.formula_fit_percent = fit_percent(fit.data.y, simulate_output(out.formula, plan.sample_time_s, fit.data.u));
    out.fits.push_back(std::move(fit));
  }
  return out;
}

std::string MotorIdentification::brief_report() const {
  std::ostringstream out;
  char line[256];
  out << "third-order reduction of the motor: the formula (reduced_plant) and the fits to the full-order model\n";
  std::snprintf(line, sizeof line, "  %-8s %16s", "", "formula");
  out << line;
  for (const MotorExperimentFit& f : fits) {
    std::snprintf(line, sizeof line, " %16s %10s", (f.experiment + " fit").c_str(), "vs formula");
    out << line;
  }
  out << "\n";
  const double formula_values[4] = {formula.a0, formula.a1, formula.a2, formula.b0};
  const char* names[4] = {"a0", "a1", "a2", "b0"};
  for (std::size_t i = 0; i < 4; ++i) {
    std::snprintf(line, sizeof line, "  %-8s %16.9g", names[i], formula_values[i]);
    out << line;
    for (const MotorExperimentFit& f : fits) {
      const double v = f.result.coefficients[i].value;
      if (formula_values[i] != 0.0)
        std::snprintf(line, sizeof line, " %16.9g %9.3g%%", v, 100.0 * (v / formula_values[i] - 1.0));
      else
        std::snprintf(line, sizeof line, " %16.9g %10s", v, "");
      out << line;
    }
    out << "\n";
  }
  for (const MotorExperimentFit& f : fits) {
    std::snprintf(line, sizeof line, "  %s: fit of the fitted plant %.4f %%, of the formula %.4f %% (%s, %d iterations)\n",
                  f.experiment.c_str(), f.result.fit_percent, f.formula_fit_percent,
                  std::string(to_string(f.result.termination)).c_str(), f.result.iterations);
    out << line;
  }
  const bool linear = !extras.voltage_limit_v && extras.viscous_friction == 0.0 && extras.coulomb_friction == 0.0;
  out << (linear ? "  extras off: the full-order model is linear, and the fits should equal the formula\n"
                 : "  extras on (limit or friction): the fits are the best linear stand-ins for each experiment\n");
  for (const MotorExperimentFit& f : fits)
    for (const std::string& w : f.result.warnings) out << "warning (" << f.experiment << "): " << w << "\n";
  return out.str();
}

}  // namespace fsmc::identification
