#include "fsmc/study/experiments.hpp"

#include <cmath>

#include "fsmc/core/fit_percent.hpp"
#include "fsmc/core/errors.hpp"
#include "fsmc/core/reduced_truth.hpp"
#include "fsmc/core/state_observer.hpp"
#include "fsmc/identification/motor_identification.hpp"
#include "printed.hpp"

namespace fsmc::study {

namespace {

constexpr std::size_t identified_leg = 0;

//! Drives leg 1 of the truth open-loop with u (one value a sample) from rest at the motion's
//! start, the other legs free; returns what the encoder reads, relative to the start angle.
SampledRecord record(const Scenario& scenario, const std::vector<double>& u, std::uint64_t noise_seed) {
  Scenario bench = scenario;
  const std::unique_ptr<Truth> truth = make_truth(bench);
  const std::array<bool, 3> powered{true, false, false};
  truth->set_powered(powered);
  const ParallelRobot robot(scenario.geometry());
  const Eigen::Vector3d theta0 = robot.inverse(scenario.task_motion().start_m);
  JointStates rest(3);
  for (std::size_t leg = 0; leg < 3; ++leg) rest[leg] = Eigen::Vector3d(theta0[static_cast<int>(leg)], 0.0, 0.0);
  truth->reset(rest, scenario.task_motion().start_m);
  Encoder encoder(PositionSensing{.quantisation_rad = scenario.encoder_quantum_rad(),
                                  .noise_rad = scenario.truth.encoder_noise_rad,
                                  .seed = noise_seed},
                  noise_seed);
  const double h = scenario.simulation.sample_time_s;
  std::vector<double> y(u.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double angle = truth->joint_states()[identified_leg][0];
    y[k] = encoder.measure(angle - theta0[0]);
    if (k + 1 < u.size()) {
      std::array<SampleInput, 3> inputs{};
      inputs[identified_leg].u = u[k];
      truth->advance(inputs);
    }
  }
  return make_sampled_record(h, u, std::move(y));
}

std::string describe(const identification::ExperimentPlan& plan) {
  using detail::printed;
  std::string text = std::string(to_string(plan.input.kind)) + " of " + printed(plan.input.amplitude, "%g") + " V, " +
                     printed(plan.duration_s, "%g") + " s after " + printed(1e3 * plan.rest_s, "%g") + " ms at rest";
  if (plan.input.kind == identification::InputKind::prbs)
    text += ", clock " + printed(1e3 * plan.input.clock_period_s, "%g") + " ms, seed " + std::to_string(plan.input.seed);
  return text;
}

}  // namespace

double fit_percent_on(const ThirdOrderPlant& plant, const SampledRecord& data) {
  if (data.size() < 2) throw InputError("fit: the record has fewer than two samples");
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double mean = 0.0;
  for (double y : data.y) mean += y;
  mean /= static_cast<double>(data.size());
  double residual = 0.0, spread = 0.0;
  double cached_h = 0.0;
  DiscretePlant step;
  for (std::size_t k = 0; k < data.size(); ++k) {
    residual += (data.y[k] - x[0]) * (data.y[k] - x[0]);
    spread += (data.y[k] - mean) * (data.y[k] - mean);
    if (k + 1 == data.size()) break;
    const double h = data.t[k + 1] - data.t[k];
    if (h != cached_h) {
      step = DiscretePlant::discretise(plant, h);
      cached_h = h;
    }
    x = step.step(x, data.u[k], 0.0, 0.0, 0.0);
  }
  return fit_percent_of_sums(residual, spread);
}

PlantIdentification identify_on_truth(const Scenario& scenario, std::uint64_t seed) {
  PlantIdentification out;
  out.truth = std::string(to_string(scenario.truth.kind));
  out.legs_held = scenario.truth.kind == TruthKind::mechanism
                      ? "legs 2 and 3 unpowered (amplifiers disabled, motors free): with three legs on two degrees "
                        "of freedom, legs that hold their position lock the mechanism"
                      : "legs 2 and 3 at rest (independent legs)";
  out.encoder_quantum_rad = scenario.encoder_quantum_rad();
  out.encoder_noise_rad = scenario.truth.encoder_noise_rad;
  out.formula = reduced_plant(scenario.servo());

  // The plans `identify --design` evaluates by default, at the scenario's sample time.
  const identification::MotorExperimentOptions defaults;
  identification::ExperimentPlan step = defaults.step, prbs = defaults.prbs, validation = defaults.prbs;
  for (identification::ExperimentPlan* plan : {&step, &prbs, &validation})
    plan->sample_time_s = scenario.simulation.sample_time_s;
  validation.input.seed = prbs.input.seed + 1;
  const std::vector<std::pair<Experiment, const identification::ExperimentPlan*>> plans = {
      {Experiment::step, &step}, {Experiment::prbs, &prbs}, {Experiment::validation, &validation}};
  for (std::size_t i = 0; i < plans.size(); ++i)
    out.records.push_back({.experiment = plans[i].first,
                           .input = describe(*plans[i].second),
                           .data = record(scenario, planned_input(*plans[i].second), seed + 17 * (i + 1))});
  const SampledRecord& held_out = out.records[index_of(Experiment::validation)].data;
  out.formula_validation_fit_percent = fit_percent_on(out.formula, held_out);

  identification::IdentificationOptions options;  // the automatic start: no initial plant
  for (Experiment fitted : {Experiment::step, Experiment::prbs}) {
    const ExperimentRecord& rec = out.records[index_of(fitted)];
    PlantFit fit{.experiment = rec.experiment, .result = identify_third_order(rec.data, options)};
    if (fit.result.converged()) fit.validation_fit_percent = fit_percent_on(fit.result.plant(), held_out);
    out.fits.push_back(std::move(fit));
  }
  const PlantFit& from_prbs = out.fits[index_of(Experiment::prbs)];
  const PlantFit& from_step = out.fits[index_of(Experiment::step)];
  if (from_prbs.result.converged()) {
    out.model = from_prbs.result.plant();
    out.model_source = "PRBS fit (automatic start)";
  } else if (from_step.result.converged()) {
    out.model = from_step.result.plant();
    out.model_source = "step fit: the PRBS fit did not converge (" + from_prbs.result.message + ")";
  } else {
    throw SolverFailed("identification on the truth: neither the step nor the PRBS fit converged (" +
                       from_prbs.result.message + ")");
  }
  return out;
}

}  // namespace fsmc::study
