// The planar robot's dynamics, behind the `mechanism` truth: its three legs as ONE rigid mechanism.
//
// The end point C = (X, Y) has two degrees of freedom and is the generalised coordinate; motor
// i's output-shaft angle is theta_i = inverse_leg(i, C), so the legs meet at C by construction
// and three actuators drive two degrees of freedom (redundant actuation). With
// g_i = grad theta_i (row i of joint_jacobian) and the curvature k_i = C'^T H_i C' (H_i the
// Hessian of theta_i):  theta_i' = g_i^T C',  theta_i'' = g_i^T C'' + k_i.
// Kinetic energy T = 1/2 sum_i J_i theta_i'^2 + 1/2 m_C |C'|^2; Lagrange's equations (the
// g_i' terms of d/dt dT/dC' cancel dT/dC) give
//   M(C) C'' = sum_i g_i (tau_i - J_i k_i),   M(C) = sum_i J_i g_i g_i^T + m_C 1.
// Each leg's motor stays a servo of its own (servo_motor.hpp, Fig. 3), on the motor side
// w_i = i theta_i':
//   v_i = K_a (K_pre (u_i + d_i(t) - K_v w_i) - K_i I_i)  (clipped to the voltage limit if set),
//   L_p I_i' = v_i - R_p I_i - K_e w_i,   tau_i = i (K_tp I_i - b w_i - T_c tanh(w_i / w_s)),
// the joint torque on the slow side. An unpowered leg's amplifier is off and its winding open:
// I_i = 0 stays 0, the leg is moved by the others (identification experiments on one leg).
//
// Inertias on the slow side: J_i = i^2 J_motor + j_load (the motor's own, the paper's 0.1 kg m^2)
// + m_p p^2 / 3 (proximal link, a uniform rod about A_i) + (m_d / 2) p^2 (half the distal link,
// lumped at B_i); m_C = end effector + sum_i m_d / 2 (the other halves, lumped at C). The
// two-point lumping keeps each distal link's mass and centre of mass but not its own rotational
// inertia about the centre (m_d l^2 / 4 instead of m_d l^2 / 12); with the paper's motors
// (i^2 J_motor = 624 kg m^2 against ~0.03 kg m^2 of links) the difference is ~1e-5 of J_i.
// The plane is horizontal: no gravity.
//
// Three torques on two degrees of freedom leave one direction unused: the unit null vector n of
// G^T (G = [g_1 g_2 g_3]^T, G^T n = 0). tau's component along n squeezes the mechanism without
// moving it (the internal, antagonistic torque) and costs copper loss. The state carries energy
// ledgers, integrated with the motion, so that the power balance can be checked and the internal
// torque's cost reported.
//
// Units: m, m/s, rad, A, kg, kg m^2, N m, J, W; time in s.
#pragma once

#include <array>
#include <span>
#include <string>

#include <Eigen/Core>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/ode_sample.hpp"
#include "fsmc/core/sample_input.hpp"
#include "fsmc/core/servo_motor.hpp"

namespace fsmc {

//! ASSUMPTION (the paper gives no masses): 244 mm aluminium links with their bearings ~0.5 kg
//! each, an end effector (platform, tool, payload) of 1 kg.
struct MechanismParameters {
  std::array<double, 3> proximal_mass_kg{0.5, 0.5, 0.5};  //!< link A_i B_i, a uniform rod
  std::array<double, 3> distal_mass_kg{0.5, 0.5, 0.5};    //!< link B_i C: half at B_i, half at C
  double end_effector_mass_kg = 1.0;                      //!< the mass at C besides the links
};

//! Throws InputError naming `field`.<member>[i] unless every mass is finite and >= 0.
void validate(const MechanismParameters& parameters, const std::string& field = "mechanism");

//! The three legs' values of one-per-axis `values`, or InputError naming `field` (the mechanism
//! takes one motor and one set of extras per leg).
template <class T>
[[nodiscard]] std::array<T, 3> three_legs(std::span<const T> values, const char* field) {
  if (values.size() != 3)
    throw InputError(std::string(field) + ": the planar robot has 3 legs, got " + std::to_string(values.size()) +
                     " entries");
  return {values[0], values[1], values[2]};
}

//! Energies integrated with the motion since the ledger was zero, J.
struct EnergyLedger {
  double supplied_j = 0.0;        //!< \f$ \int \sum_i v_i I_i\,dt \f$: into the windings
  double joule_j = 0.0;           //!< \f$ \int \sum_i R_p I_i^2\,dt \f$: copper loss
  double friction_j = 0.0;        //!< \f$ \int \sum_i f(w_i) w_i\,dt \f$: viscous + Coulomb loss
  double internal_joule_j = 0.0;  //!< the copper loss of the internal torque's currents (below)
};

struct MechanismState {
  Vec2 position_m{0.0, 0.0};          //!< C
  Vec2 velocity_m_s{0.0, 0.0};        //!< C'
  std::array<double, 3> current_a{};  //!< winding currents I_i, A
  EnergyLedger ledger;
};

//! The part of the joint torques that moves nothing.
struct InternalTorque {
  //! n = (G e_x) x (G e_y) / |.|: unit, G^T n = 0, oriented continuously along a motion.
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double torque_n_m = 0.0;  //!< \f$ \tau_{int} = n^T \tau \f$, slow side
  //! \f$ \sum_i R_{p,i} I_{int,i}^2 \f$ with \f$ I_{int,i} = \tau_{int} n_i / (i_i K_{tp,i}) \f$, the
  //! currents that produce the internal torque, W.
  double joule_power_w = 0.0;
};

class PlanarDynamics {
public:
  //! Validates everything (fields motors[i], extras[i], mechanism, integration).
  PlanarDynamics(ParallelRobot robot, std::array<ServoMotorParameters, 3> motors, std::array<MotorExtras, 3> extras = {},
            MechanismParameters parameters = {}, std::array<bool, 3> powered = {true, true, true},
            OdeSampleOptions integration = {});

  [[nodiscard]] const ParallelRobot& robot() const noexcept { return robot_; }
  [[nodiscard]] const ServoMotorParameters& motor(int leg) const { return motors_.at(index(leg)).parameters(); }
  [[nodiscard]] const MotorExtras& extras(int leg) const { return motors_.at(index(leg)).extras(); }
  [[nodiscard]] const MechanismParameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] bool powered(int leg) const { return powered_.at(index(leg)); }

  //! \f$ J_i = i^2 J_{motor} + j_{load} + m_p p^2/3 + (m_d/2) p^2 \f$, kg m^2 on the slow side.
  [[nodiscard]] double joint_inertia(int leg) const { return joint_inertia_.at(index(leg)); }
  //! \f$ m_C \f$ = end effector + half of each distal link, kg.
  [[nodiscard]] double end_point_mass() const noexcept { return end_point_mass_; }

  //! At rest at c0: C' = 0, no current, ledgers zero. Throws InputError if c0 is unreachable or
  //! near a singularity of a leg (the kinematics' message).
  [[nodiscard]] MechanismState rest(const Vec2& c0) const;

  //! One control sample [0, h): inputs[i] drives leg i's amplifier with u_i + d_i(tau), V (its
  //! step split out exactly). Error-controlled (ode_sample.hpp). Throws SimulationDiverged (with
  //! start_time_s and the leg) if a leg reaches a singular or unreachable pose, the legs' Jacobian
  //! loses rank, or the state leaves the finite numbers. Allocation-free.
  [[nodiscard]] MechanismState advance(const MechanismState& state, const std::array<SampleInput, 3>& inputs,
                                       double sample_time_s, double start_time_s = 0.0) const;

  //! What each leg's controller measures: (theta_i, theta_i', theta_i''), theta_i'' from the
  //! dynamics at this state (it depends on the currents, not on the input). Throws InputError
  //! for an unreachable state.
  [[nodiscard]] std::array<Eigen::Vector3d, 3> joint_states(const MechanismState& state) const;
  [[nodiscard]] Vec2 end_point(const MechanismState& state) const noexcept { return state.position_m; }

  //! \f$ T = \frac12 \sum_i J_i \dot\theta_i^2 + \frac12 m_C |\dot C|^2 \f$, J.
  [[nodiscard]] double kinetic_energy(const MechanismState& state) const;
  //! \f$ \frac12 \sum_i L_{p,i} I_i^2 \f$, J.
  [[nodiscard]] double magnetic_energy(const MechanismState& state) const noexcept;
  //! Kinetic + magnetic, J.
  [[nodiscard]] double stored_energy(const MechanismState& state) const;

  //! The internal torque of the joint torques at this state, and its copper loss.
  [[nodiscard]] InternalTorque internal_torque(const MechanismState& state) const;

  //! M(C), kg (the 2x2 mass matrix in the end point's coordinates). Throws InputError if c is
  //! unreachable.
  [[nodiscard]] Eigen::Matrix2d mass_matrix(const Vec2& c) const;
  //! Leg i driven alone, the other two free: the joint inertia it moves,
  //! \f$ 1 / (g_i^T M^{-1} g_i) \f$, kg m^2 on the slow side.
  [[nodiscard]] double effective_inertia(int leg, const Vec2& c) const;

private:
  struct Dynamics;  // everything the derivative needs at one (C, C', I); mechanism.cpp
  static std::size_t index(int leg);
  //! Throws SimulationDiverged at time_s for a singular or unreachable pose.
  [[nodiscard]] Dynamics evaluate(const Vec2& c, const Vec2& v, const std::array<double, 3>& current,
                                  double time_s) const;

  ParallelRobot robot_;
  std::array<FullOrderMotor, 3> motors_;  // each leg's amplifier and friction laws
  MechanismParameters parameters_;
  std::array<bool, 3> powered_;
  OdeSampleOptions integration_;
  std::array<double, 3> joint_inertia_{};
  double end_point_mass_ = 0.0;
  std::array<double, 3> current_per_torque_{};  // 1 / (i Ktp), A per N m on the slow side
};

}  // namespace fsmc
