#include "fsmc/core/servo_motor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/ode_sample.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

double ServoMotorParameters::total_inertia() const { return j_motor + j_load / (gear_ratio * gear_ratio); }

void validate(const ServoMotorParameters& p, const std::string& field) {
  require_positive(p.k_pre, field + ".k_pre");
  require_non_negative(p.k_i, field + ".k_i");
  require_positive(p.k_a, field + ".k_a");
  require_positive(p.k_tp, field + ".k_tp");
  require_positive(p.l_p, field + ".l_p");
  require_positive(p.r_p, field + ".r_p");
  require_positive(p.j_motor, field + ".j_motor");
  require_positive(p.gear_ratio, field + ".gear_ratio");
  require_non_negative(p.j_load, field + ".j_load");
  require_non_negative(p.k_v, field + ".k_v");
  require_non_negative(p.k_e, field + ".k_e");
}

ThirdOrderPlant reduced_plant(const ServoMotorParameters& p) {
  validate(p);
  const double j = p.total_inertia();
  // Characteristic polynomial of the current loop times the mechanics, divided by J Lp:
  // (J s)(Lp s + Rp + Ka Ki) + Ktp (Ka Kpre Kv + Ke), then the gear's integrator 1/(i s).
  return ThirdOrderPlant{
      .a0 = 0.0,
      .a1 = p.k_tp * (p.k_a * p.k_pre * p.k_v + p.k_e) / (j * p.l_p),
      .a2 = (p.r_p + p.k_a * p.k_i) / p.l_p,
      .b0 = p.k_tp * p.k_a * p.k_pre / (p.gear_ratio * j * p.l_p),
  };
}

void validate(const MotorExtras& extras, const std::string& field) {
  if (extras.voltage_limit_v) require_positive(*extras.voltage_limit_v, field + ".voltage_limit_v");
  require_non_negative(extras.viscous_friction, field + ".viscous_friction");
  require_non_negative(extras.coulomb_friction, field + ".coulomb_friction");
  require_positive(extras.coulomb_smoothing, field + ".coulomb_smoothing");
}

namespace {
ServoMotorParameters validated(ServoMotorParameters p) {
  validate(p);
  return p;
}
MotorExtras validated(MotorExtras e) {
  validate(e);
  return e;
}
}  // namespace

FullOrderMotor::FullOrderMotor(ServoMotorParameters parameters, MotorExtras extras)
    : parameters_(validated(parameters)),
      extras_(validated(extras)),
      total_inertia_(parameters_.total_inertia()) {}

Eigen::Vector3d FullOrderMotor::derivative(const Eigen::Vector3d& state, double u,
                                           double load_torque) const noexcept {
  const auto& p = parameters_;
  const double w = state(1);
  const double current = state(2);
  return {w / p.gear_ratio, (p.k_tp * current - friction_torque(w) - load_torque) / total_inertia_,
          (amplifier_voltage(state, u) - p.r_p * current - p.k_e * w) / p.l_p};
}

Eigen::Vector3d FullOrderMotor::output_state(const Eigen::Vector3d& state,
                                             double load_torque) const noexcept {
  // y'' = (dw/dt) / i, and dw/dt depends on the state and the load only: take it from derivative()
  // with any u.
  const Eigen::Vector3d dx = derivative(state, 0.0, load_torque);
  return {state(0), dx(0), dx(1) / parameters_.gear_ratio};
}

Eigen::Vector3d FullOrderMotor::step(const Eigen::Vector3d& state, double u, double sample_time_s,
                                     int substeps, double load_torque) const noexcept {
  const int n = std::max(substeps, 1);
  const double dt = sample_time_s / n;
  Eigen::Vector3d x = state;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d k1 = derivative(x, u, load_torque);
    const Eigen::Vector3d k2 = derivative(x + 0.5 * dt * k1, u, load_torque);
    const Eigen::Vector3d k3 = derivative(x + 0.5 * dt * k2, u, load_torque);
    const Eigen::Vector3d k4 = derivative(x + dt * k3, u, load_torque);
    x += (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

Eigen::Vector3d FullOrderMotor::advance(const Eigen::Vector3d& state, const SampleInput& input,
                                        double sample_time_s, double start_time_s) const {
  return advance(state, input, sample_time_s, OdeSampleOptions{}, start_time_s);
}

Eigen::Vector3d FullOrderMotor::advance(const Eigen::Vector3d& state, const SampleInput& input,
                                        double sample_time_s, const OdeSampleOptions& options,
                                        double start_time_s) const {
  using State = std::array<double, 3>;
  require_positive(sample_time_s, "sample_time_s");
  // The amplifier sees u + d(tau): the command and the disturbance in volts, eq. (2) / b0.
  auto system = [&](const State& x, State& dx, double tau, double piece_start) {
    const double w_in = input.u + disturbance_on_piece(input, tau, sample_time_s, piece_start);
    const Eigen::Vector3d d = derivative(Eigen::Vector3d(x[0], x[1], x[2]), w_in);
    dx = {d(0), d(1), d(2)};
  };
  State x{state(0), state(1), state(2)};
  integrate_sample(system, x, input, sample_time_s, options);
  const Eigen::Vector3d next(x[0], x[1], x[2]);
  if (!next.allFinite()) {
    throw SimulationDiverged("the motor's state left the finite numbers in the sample from t = " +
                                 format_number(start_time_s) + " s",
                             start_time_s, 0);
  }
  return next;
}

std::vector<Eigen::Vector3d> FullOrderMotor::simulate_states(const std::vector<double>& u,
                                                             double sample_time_s, int substeps) const {
  require_positive(sample_time_s, "sample_time_s");
  if (substeps < 1) reject("substeps", "an integer >= 1", substeps);
  for (std::size_t k = 0; k < u.size(); ++k) require_finite(u[k], "u[" + std::to_string(k) + "]");
  std::vector<Eigen::Vector3d> states;
  states.reserve(u.size() + 1);
  states.push_back(Eigen::Vector3d::Zero());
  for (const double uk : u) states.push_back(step(states.back(), uk, sample_time_s, substeps));
  return states;
}

std::vector<double> FullOrderMotor::simulate(const std::vector<double>& u, double sample_time_s,
                                             int substeps) const {
  const std::vector<Eigen::Vector3d> states = simulate_states(u, sample_time_s, substeps);
  std::vector<double> y(states.size());
  std::transform(states.begin(), states.end(), y.begin(), [](const Eigen::Vector3d& x) { return x(0); });
  return y;
}

StateSpace FullOrderMotor::linear_model() const {
  const auto& p = parameters_;
  const double j = total_inertia_;
  StateSpace model;
  model.a << 0.0, 1.0 / p.gear_ratio, 0.0,             //
      0.0, -extras_.viscous_friction / j, p.k_tp / j,  //
      0.0, -(p.k_a * p.k_pre * p.k_v + p.k_e) / p.l_p, -(p.r_p + p.k_a * p.k_i) / p.l_p;
  model.b << 0.0, 0.0, p.k_a * p.k_pre / p.l_p;
  model.c << 1.0, 0.0, 0.0;
  return model;
}

}  // namespace fsmc
