// The AC servo that drives each leg (paper, section "Control algorithm", Fig. 3), from its physical
// parameters to the third-order plant of eq. (1):
//   u --Kpre(u - Kv w)--> Ka(. - Ki I) = v --> Lp dI/dt = v - Rp I - Ke w --> Ktp I = J_tot dw/dt
//     --> w (motor speed, rad/s) --> dy/dt = w / i --> y (output-shaft angle, rad).
// reduced_plant() eliminates I and w to give G(s) = b0 / (s^3 + a2 s^2 + a1 s), a0 = 0 because y
// is an angle. FullOrderMotor keeps the state (y, w, I) and can add what the linear model leaves
// out (amplifier saturation, viscous and Coulomb friction, a load torque) to produce realistic data
// for identification. Units: V, A, rad, rad/s, N m, kg m^2, H, ohm; torques on the motor side.
//
// As the `motor` truth, FullOrderMotor::advance() integrates one control sample with the
// error-controlled integrator of ode_sample.hpp, the amplifier's input being the held command
// plus the disturbance in volts (SampleInput), split at a step inside the sample. step() and
// simulate() keep their fixed-step RK4 for the identification experiments, whose tests pin them.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/sample_input.hpp"

namespace fsmc {

struct OdeSampleOptions;  // ode_sample.hpp (Boost.Odeint): included only where tolerances are chosen

//! Defaults: the paper's values, except k_v and k_e, which the paper does not give.
struct ServoMotorParameters {
  double k_pre = 88.0;       //!< speed-loop gain, V/V
  double k_i = 2.2;          //!< current feedback gain, V/A
  double k_a = 6.0;          //!< power amplifier gain, V/V
  double k_tp = 3.41;        //!< torque constant, N m / A
  double l_p = 0.03837;      //!< winding inductance, H
  double r_p = 5.09;         //!< winding resistance, ohm
  double j_motor = 0.39;     //!< shaft inertia of the motor, kg m^2 (the paper's J)
  double gear_ratio = 40.0;  //!< reduction ratio i: w = i dy/dt
  double j_load = 0.1;       //!< load inertia on the slow (output) side, kg m^2
  double k_v = 1.0;          //!< ASSUMPTION (not in the paper): velocity feedback, V/(rad/s)
  //! ASSUMPTION: back-EMF constant, V/(rad/s); in SI it equals the torque constant k_tp.
  double k_e = 3.41;

  //! \f$ J_{tot} = J_{motor} + J_{load} / i^2 \f$, kg m^2, seen from the motor shaft.
  [[nodiscard]] double total_inertia() const;
};

//! Throws InputError naming `field`.<member> unless gains, inductance, resistance, the motor's
//! inertia and the ratio are finite and > 0, and k_i, k_v, k_e, j_load finite and >= 0.
void validate(const ServoMotorParameters& parameters, const std::string& field = "motor");

//! The reduced third-order plant: u -> Kpre(u - Kv w) -> Ka(. - Ki I) -> 1/(Lp s + Rp) with back-EMF
//! Ke w -> Ktp -> 1/(J_tot s) -> w -> 1/(i s) -> y:
//! \f$ a_2 = (R_p + K_a K_i)/L_p,\ a_1 = K_{tp}(K_a K_{pre} K_v + K_e)/(J_{tot} L_p),
//!     b_0 = K_{tp} K_a K_{pre}/(i J_{tot} L_p),\ a_0 = 0 \f$.
[[nodiscard]] ThirdOrderPlant reduced_plant(const ServoMotorParameters& parameters);

//! What the reduced plant leaves out. All off by default: then the full-order model is exactly
//! the reduced plant.
struct MotorExtras {
  std::optional<double> voltage_limit_v = std::nullopt;  //!< |amplifier output v| <= limit, V
  double viscous_friction = 0.0;                         //!< b in b w, N m s / rad, motor side
  //! Tc in Tc tanh(w / coulomb_smoothing), N m, motor side; the tanh keeps the ODE smooth for RK4.
  double coulomb_friction = 0.0;
  //! rad/s; below it the friction is viscous-like, of slope Tc / smoothing: keep the RK4 sub-step
  //! under ~2.5 J_tot smoothing / Tc, or the integration goes unstable near w = 0.
  double coulomb_smoothing = 1e-3;
};

//! Throws InputError naming `field`.<member>: limit > 0 when set, friction >= 0, smoothing > 0.
void validate(const MotorExtras& extras, const std::string& field = "motor_extras");

//! A linear model \f$ \dot x = A x + B u,\ y = C x \f$.
struct StateSpace {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
};

//! Full-order motor: state (y, w, I) in (rad, rad/s motor side, A). Integrated with fixed-step RK4
//! sub-steps, u held within a sample (step, simulate), or error-controlled (advance).
class FullOrderMotor {
public:
  //! Validates both arguments.
  explicit FullOrderMotor(ServoMotorParameters parameters, MotorExtras extras = {});

  [[nodiscard]] const ServoMotorParameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] const MotorExtras& extras() const noexcept { return extras_; }

  //! Amplifier output \f$ v = K_a (K_{pre}(u - K_v w) - K_i I) \f$, clipped to the voltage limit.
  [[nodiscard]] double amplifier_voltage(const Eigen::Vector3d& state, double u) const noexcept {
    return amplifier_voltage(state(1), state(2), u);
  }
  //! The same at motor speed w and current I; inline, the mechanism truth calls it per derivative.
  [[nodiscard]] double amplifier_voltage(double w, double current, double u) const noexcept {
    const auto& p = parameters_;
    const double v = p.k_a * (p.k_pre * (u - p.k_v * w) - p.k_i * current);
    if (!extras_.voltage_limit_v) return v;
    return std::clamp(v, -*extras_.voltage_limit_v, *extras_.voltage_limit_v);
  }

  //! The friction torque \f$ b w + T_c \tanh(w / w_s) \f$ at motor speed w, N m on the motor side.
  [[nodiscard]] double friction_torque(double w) const noexcept {
    const double viscous = extras_.viscous_friction * w;
    // tanh costs more than the rest of a derivative: skipped when there is no Coulomb friction.
    if (extras_.coulomb_friction == 0.0) return viscous;
    return viscous + extras_.coulomb_friction * std::tanh(w / extras_.coulomb_smoothing);
  }

  //! \f$ (\dot y, \dot w, \dot I) = (w / i,\ (K_{tp} I - b w - T_c \tanh(w/w_s) - T_L)/J_{tot},
  //!     (v - R_p I - K_e w)/L_p) \f$, with T_L = load_torque (N m, motor side).
  [[nodiscard]] Eigen::Vector3d derivative(const Eigen::Vector3d& state, double u,
                                           double load_torque = 0.0) const noexcept;

  //! The plant's own state (y, y', y'') = (y, w / i, dw/dt / i) of a motor state; y'' does not
  //! depend on u, only on the current, the friction and the load.
  [[nodiscard]] Eigen::Vector3d output_state(const Eigen::Vector3d& state,
                                             double load_torque = 0.0) const noexcept;

  //! One sample of length h: u and load_torque held, `substeps` RK4 steps (fewer than 1 counts as
  //! 1). Allocation-free.
  [[nodiscard]] Eigen::Vector3d step(const Eigen::Vector3d& state, double u, double sample_time_s,
                                     int substeps = 20, double load_torque = 0.0) const noexcept;

  //! y at t_k = k h for the input samples u[k] held over [t_k, t_k+1), from rest; n = u.size() + 1
  //! outputs.
  [[nodiscard]] std::vector<double> simulate(const std::vector<double>& u, double sample_time_s,
                                             int substeps = 20) const;
  //! As simulate(), with the whole state (y, w, I) at every t_k.
  [[nodiscard]] std::vector<Eigen::Vector3d> simulate_states(const std::vector<double>& u,
                                                             double sample_time_s, int substeps = 20) const;

  //! The motor truth over one sample [0, h): the amplifier's input is input.u + d(tau), d the
  //! input's disturbance in V (the quadratic plus its step from step_offset_s on), no load
  //! torque; error-controlled Dormand-Prince with the default OdeSampleOptions. Throws
  //! SimulationDiverged (leg 0, at start_time_s) when the state leaves the finite numbers.
  //! Allocation-free.
  [[nodiscard]] Eigen::Vector3d advance(const Eigen::Vector3d& state, const SampleInput& input,
                                        double sample_time_s, double start_time_s = 0.0) const;
  //! As advance() above, with the integrator's tolerances.
  [[nodiscard]] Eigen::Vector3d advance(const Eigen::Vector3d& state, const SampleInput& input,
                                        double sample_time_s, const OdeSampleOptions& options,
                                        double start_time_s = 0.0) const;

  //! The linear part as (A, B, C) on (y, w, I): no voltage limit, no Coulomb friction, viscous
  //! friction kept. With viscous_friction = 0 its transfer function is reduced_plant()'s.
  [[nodiscard]] StateSpace linear_model() const;

private:
  ServoMotorParameters parameters_;
  MotorExtras extras_;
  double total_inertia_;  // cached: derivative() is the hot path
};

}  // namespace fsmc
