// report.md's sections on the evidence a reviewer asks for: where the model comes from, how the
// laws spread over drawn truths, how they compare at equal chattering, and what was assumed.
#include <cmath>
#include <sstream>

#include "fsmc/core/planar_dynamics.hpp"
#include "fsmc/study/comparison.hpp"
#include "printed.hpp"
#include "report_parts.hpp"

namespace fsmc::study::detail {

namespace {

std::string coefficient(const identification::IdentificationResult& r, std::size_t i) {
  const identification::CoefficientEstimate& c = r.coefficients[i];
  return printed(c.value, "%.6g") + " ± " + printed(c.standard_error, "%.2g");
}

//! The paper's formula with the inertia the mechanism reflects onto leg 1 at the start point.
ThirdOrderPlant formula_with_reflected_inertia(const Scenario& s, double* ratio) {
  const std::vector<ServoMotorParameters> motors = s.truth_motors();
  const PlanarDynamics m(ParallelRobot(s.geometry()), three_legs<ServoMotorParameters>(motors, "truth.motors"),
                    three_legs<MotorExtras>(s.truth.extras, "truth.extras"), s.truth.mechanism, {true, false, false});
  const double effective = m.effective_inertia(0, s.task_motion().start_m);
  ServoMotorParameters motor = s.servo();
  const double i2 = motor.gear_ratio * motor.gear_ratio;
  *ratio = effective / (i2 * motor.j_motor + motor.j_load);
  motor.j_load = effective - i2 * motor.j_motor;
  return reduced_plant(motor);
}

}  // namespace

void plant_section(std::ostringstream& md, const StudyResult& r) {
  const PlantIdentification& id = r.identification;
  md << "## 1. The plant, identified on the truth\n\nExperiments on leg 1 of the `" << id.truth << "` truth at rest at "
     << "the motion's start, " << id.legs_held << "; no disturbance; the angle read through the encoder ("
     << printed(id.encoder_quantum_rad, "%.3g") << " rad quantum at the joint, " << printed(id.encoder_noise_rad, "%.2g")
     << " rad noise). The records:\n\n";
  for (const ExperimentRecord& rec : id.records)
    md << "- `" << to_string(rec.experiment) << "`: " << rec.input << ", " << rec.data.size() << " samples\n";
  md << "\nEach fit starts from the automatic estimate (not from the formula). The controllers use: " << id.model_source
     << ".\n\n"
     << table_head({"plant", "a1 (1/s^2)", "a2 (1/s)", "b0 (rad/(s^3 V))", "fit to its record (%)", "fit on validation (%)"});
  const ThirdOrderPlant& f = id.formula;
  md << "| formula (paper's motor, per leg alone) | " << printed(f.a1, "%.6g") << " | " << printed(f.a2, "%.6g") << " | "
     << printed(f.b0, "%.6g") << " | | " << printed(id.formula_validation_fit_percent, "%.2f") << " |\n";
  if (r.scenario.truth.kind == TruthKind::mechanism) {
    double ratio = 0.0;
    const ThirdOrderPlant g = formula_with_reflected_inertia(r.scenario, &ratio);
    md << "| formula with the inertia the mechanism reflects onto leg 1 (" << printed(ratio, "%.3g") << " x its own) | "
       << printed(g.a1, "%.6g") << " | " << printed(g.a2, "%.6g") << " | " << printed(g.b0, "%.6g") << " | | "
       << printed(fit_percent_on(g, id.records.back().data), "%.2f") << " |\n";
  }
  for (const PlantFit& fit : id.fits) {
    md << "| " << to_string(fit.experiment) << " fit | ";
    if (!fit.result.converged()) {
      md << "did not converge: " << fit.result.message << " | | | | |\n";
      continue;
    }
    md << coefficient(fit.result, 1) << " | " << coefficient(fit.result, 2) << " | " << coefficient(fit.result, 3) << " | "
       << printed(fit.result.fit_percent, "%.3f") << " | " << printed(fit.validation_fit_percent, "%.3f") << " |\n";
  }
  md << "\n(± one standard error, from the fit's residuals, which assume them white.) ";
  for (const PlantFit& fit : id.fits) {
    if (!fit.result.converged()) continue;
    const ThirdOrderPlant fitted = fit.result.plant();
    md << "The " << to_string(fit.experiment) << " fit differs from the formula by "
       << printed(100.0 * (fitted.b0 / f.b0 - 1.0), "%+.1f") << " % in b0, "
       << printed(100.0 * (fitted.a1 / f.a1 - 1.0), "%+.1f") << " % in a1 and "
       << printed(100.0 * (fitted.a2 / f.a2 - 1.0), "%+.1f") << " % in a2. ";
    for (const std::string& w : fit.result.warnings) md << "Warning (" << to_string(fit.experiment) << "): " << w << " ";
  }
  if (r.scenario.truth.kind == TruthKind::mechanism)
    md << "The formula describes one servo alone; on the robot, leg 1 also moves the two other legs' motors through "
          "the mechanism, which is what the row with the reflected inertia shows, and friction adds what no linear "
          "model has.";
  md << "\n\n";
}

void monte_carlo_section(std::ostringstream& md, const StudyResult& r) {
  if (r.monte_carlo_cases.empty()) return;
  const MonteCarloRanges& g = r.monte_carlo_ranges;
  md << "## 5. Monte Carlo: " << r.monte_carlo_cases.size() << " drawn truths\n\nEvery leg's parameters drawn "
     << "uniformly and independently (seed " << r.seed << "): every moving inertia x [" << printed(g.inertia_low, "%g")
     << ", " << printed(g.inertia_high, "%g") << "], friction x [" << printed(g.friction_low, "%g") << ", "
     << printed(g.friction_high, "%g") << "], Ka x [" << printed(g.amplifier_low, "%g") << ", "
     << printed(g.amplifier_high, "%g") << "], Ktp (and Ke) x [" << printed(g.torque_constant_low, "%g") << ", "
     << printed(g.torque_constant_high, "%g") << "], Rp x [" << printed(g.resistance_low, "%g") << ", "
     << printed(g.resistance_high, "%g") << "]; each truth with its own disturbance realisation (the random part "
     << "reseeded, the step at a time in [" << printed(g.step_time_low_s, "%g") << ", " << printed(g.step_time_high_s, "%g")
     << "] s, the sinusoid at a random phase). Median and 95th percentile over the truths that ran to the end:\n\n"
     << table_head({"controller", "diverged", "max |e| median (rad)", "max |e| p95 (rad)", "chattering median (V/s)",
                    "chattering p95 (V/s)", "peak |u| median (V)", "peak |u| p95 (V)"});
  for (const MonteCarloSpread& s : monte_carlo_spreads(r))
    md << "| " << s.controller << " | " << s.diverged << " of " << s.truths << " | " << printed(s.max_error_rad.median)
       << " | " << printed(s.max_error_rad.p95) << " | " << printed(s.chattering_v_s.median) << " | "
       << printed(s.chattering_v_s.p95) << " | " << printed(s.peak_u_v.median) << " | " << printed(s.peak_u_v.p95) << " |\n";
  md << "\n";
}

void matched_section(std::ostringstream& md, const StudyResult& r) {
  const MatchedComparison matched = matched_comparison(r);
  if (matched.levels.empty()) return;
  md << "## 6. At matched chattering\n\nEach law's Pareto points (tuned on the model at " << r.budget.pareto_points
     << " chatter weights) judged on the nominal truth: the iae (rad s) each front reaches at the same chattering, "
        "interpolated in log-log between its points (each row is the chattering of some law's point); '-' where a front does not reach that level.\n\n";
  std::vector<std::string> columns = {"chattering (V/s)"};
  for (const ControllerStudy& c : r.controllers) columns.push_back(c.name);
  md << table_head(columns);
  for (const MatchedLevel& level : matched.levels) {
    md << "| " << printed(level.chattering, "%.3g") << " |";
    for (const ControllerStudy& c : r.controllers) {
      std::string cell = "-";
      for (const auto& [name, iae] : level.iae)
        if (name == c.name) cell = printed(iae, "%.3g");
      md << " " << cell << " |";
    }
    md << "\n";
  }
  md << "\nFuzzy SMC against the boundary layer: ";
  if (matched.shared_levels == 0)
    md << "the two fronts share no range of chattering, so no level compares them";
  else
    md << "at the " << matched.shared_levels << " levels both fronts reach, fuzzy's iae is the lower at "
       << matched.fuzzy_better_than_boundary.size();
  md << "; by dominance, " << matched.boundary_points_dominated_by_fuzzy << " of the boundary layer's "
     << matched.boundary_points << " points are dominated by a fuzzy point, and " << matched.fuzzy_points_dominated_by_boundary
     << " of fuzzy's " << matched.fuzzy_points << " by a boundary-layer point.\n\nThe disturbance-sensitivity front: the same points with every disturbance component doubled, max |e| "
        "(rad) against chattering (V/s):\n\n"
     << table_head({"controller", "points (chattering, max |e|)"});
  for (const ControllerStudy& c : r.controllers) {
    md << "| " << c.name << " |";
    for (const HeldOutPoint& p : c.held_out_front)
      md << " " << (p.diverged ? std::string("(diverged)") : "(" + printed(p.chattering_doubled_d, "%.3g") + ", " +
                                                                 printed(p.max_error_doubled_d, "%.3g") + ")");
    md << " |\n";
  }
  md << "\n";
}

void assumptions_section(std::ostringstream& md, const StudyResult& r) {
  const Scenario& s = r.scenario;
  const MotorExtras& e = s.truth.extras[0];
  md << "## 8. What was assumed\n\n"
     << "- The truth is the `" << to_string(s.truth.kind) << "` model of the robot. ";
  if (s.truth.kind == TruthKind::mechanism)
    md << "The legs form one rigid mechanism: C(X, Y) has two degrees of freedom, each motor's angle is the inverse "
          "kinematics of C, the motors act on C through the legs' Jacobians; proximal links are uniform rods of "
       << printed(s.truth.mechanism.proximal_mass_kg[0], "%g") << " kg, each distal link (" << printed(s.truth.mechanism.distal_mass_kg[0], "%g")
       << " kg) is lumped half at its elbow and half at C, the end effector is " << printed(s.truth.mechanism.end_effector_mass_kg, "%g")
       << " kg (the paper gives no masses). ";
  md << "Friction on every motor (motor side): viscous " << printed(e.viscous_friction, "%g") << " N m s/rad, Coulomb "
     << printed(e.coulomb_friction, "%g") << " N m smoothed over " << printed(e.coulomb_smoothing, "%g")
     << " rad/s; amplifier voltage limit: " << (e.voltage_limit_v ? printed(*e.voltage_limit_v, "%g") + " V" : std::string("none"))
     << ".\n- The disturbance d(t) of eq. (2) reaches every motor's amplifier input as d / b0 volts, b0 = "
     << printed(reduced_plant(s.servo()).b0, "%.6g") << " of the scenario's servo: exactly eq. (2) for a servo alone.\n"
     << "- The paper gives neither Kv nor Ke: Kv = " << printed(s.servo().k_v, "%g") << " V/(rad/s), Ke = "
     << printed(s.servo().k_e, "%g") << " V/(rad/s) (= Ktp in SI).\n"
     << "- The scenario's `controller_model:` is replaced by the identified fit in every run (the controllers know only "
        "what the experiments gave), and its `plant:` is used "
     << (s.truth.kind == TruthKind::reduced ? std::string("as the truth, since the truth is `reduced`")
                                            : "by no run: the `" + std::string(to_string(s.truth.kind)) + "` truth is built from `motor:` and `truth:`")
     << ".\n"
     << "- The identification experiments run without disturbance, on leg 1 only, the other legs free; the tuner "
        "never sees the truth: it tunes on the identified model, with its own disturbance realisation and magnitudes.\n"
     << "- Integration: the reduced plant exactly (matrix exponential); the motors and the mechanism by Boost.Odeint's "
        "error-controlled Dormand-Prince 5(4), the command held over each sample, a sample split at a disturbance step.\n\n";
}

}  // namespace fsmc::study::detail
