// The closed loop, sampled: at every t_k = k h each leg's controller reads its leg's state (from
// the truth, or from an observer of the truth's encoder angle) and reference, its command is
// clipped to the actuator limit, optionally delayed by whole samples, and held over [t_k, t_k+1)
// (zero-order hold) while the truth (truth.hpp) moves on over the sample, the disturbance
// integrated within it.
//
// simulate_robot runs the three legs together, time step by time step, because a mechanism truth
// couples them; each leg has its own copy of the controller (the paper decouples the control),
// and the end point C is recovered from the three actual joint angles by forward kinematics, with
// the residual that says how well the legs meet (exactly, for a mechanism; not at all, for
// independent legs whose errors differ). simulate_leg runs one leg of the reduced plant alone
// (the tuner's inner loop). Traces are allocated before the loop, so the loop allocates nothing:
// the legs' series are sized once and written by index (no capacity check per leg step), the end
// points and the mechanism's torques reserved once and appended.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "fsmc/core/controller.hpp"
#include "fsmc/core/disturbance.hpp"
#include "fsmc/core/disturbance_samples.hpp"
#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/mechanism.hpp"
#include "fsmc/core/option_fields.hpp"
#include "fsmc/core/plant.hpp"
#include "fsmc/core/state_observer.hpp"
#include "fsmc/core/trajectory.hpp"
#include "fsmc/core/truth.hpp"

namespace fsmc {

struct SimulationOptions {
  //! Control period h, s: the controller runs at 1/h with a zero-order hold (paper: 1 ms).
  double sample_time_s = 1e-3;
  //! Actuator limit |u| <= u_max, V; +infinity for none.
  double u_max_v = 10.0;
  //! The run is declared divergent when |e| exceeds this (rad) or the state is not finite.
  double divergence_limit_rad = 10.0;
  //! Initial error of every leg, (e, e', e'') at t = 0; zero starts the plant on the reference.
  //! A mechanism truth takes zero only: its legs cannot be displaced independently.
  Eigen::Vector3d initial_error = Eigen::Vector3d::Zero();
  //! Whole samples between a command's computation and its application (a drive's bus or
  //! computation delay): the command of t_k is held over [t_{k+d}, t_{k+d+1}); zero before.
  int delay_samples = 0;
  //! Empty: the controller reads the exact state. Set: it reads an observer's estimate from the
  //! encoder's quantised, noisy angle (the metrics still judge the true error).
  std::optional<PositionSensing> sensing;
};

//! SimulationOptions' scalar fields described once (option_fields.hpp): the scenario's
//! `simulation:` keys (io reads them by this table; a key left out keeps the member's default)
//! and their checks. initial_error and sensing are read and checked beside it.
inline constexpr std::array<OptionField<SimulationOptions>, 4> simulation_option_fields{{
    {"sample_time_s", "", "s", OptionRule::positive, "control period h: the controller runs at 1/h, its u held",
     &SimulationOptions::sample_time_s},
    {"u_max_v", "", "V", OptionRule::positive_or_infinite, "actuator limit |u| <= u_max (.inf for none)",
     &SimulationOptions::u_max_v},
    {"divergence_limit_rad", "", "rad", OptionRule::positive, "a run whose |e| exceeds this is divergent",
     &SimulationOptions::divergence_limit_rad},
    {"delay_samples", "", "samples", OptionRule::non_negative, "whole samples between a command and its application",
     &SimulationOptions::delay_samples},
}};

//! The largest delay_samples accepted (a drive's delay is a few samples; this bounds the buffer).
inline constexpr int max_delay_samples = 1000;

//! Throws InputError naming `field`.<member> for the first field that breaks its rule
//! (simulation_option_fields), a delay above max_delay_samples, a non-finite initial error or
//! invalid sensing.
void validate(const SimulationOptions& options, const std::string& field = "simulation");

//! One leg's samples k = 0..n (the command at sample n is computed but never applied).
struct LegTrace {
  std::vector<double> reference;  //!< theta_d, rad
  std::vector<double> position;   //!< theta = y, rad
  std::vector<double> velocity;   //!< theta' = y', rad/s
  std::vector<double> error;      //!< e = y - y_d, rad
  std::vector<double> surface;    //!< the law's S, rad/s^2
  std::vector<double> u;          //!< applied command (after the limit), V
};

//! A robot run's samples k = 0..n. The references it followed are shared with whoever sampled
//! them (the study runs every law of a case on one table), not copied: the times, the desired end
//! point and its velocity are read through them.
struct Trace {
  double sample_time_s = 0.0;
  //! What the run followed; null for a trace built by hand without references (size() is then 0).
  std::shared_ptr<const ReferenceTable> references;
  std::vector<LegTrace> legs;  //!< one per axis
  //! The mechanism that ran (its end points below, when it has one); null for a trace built by hand.
  std::shared_ptr<const Mechanism> mechanism;
  std::vector<Vec2> task_actual_m;
  //! How well the three actual angles meet at one end point: forward kinematics' rms residual
  //! |B_i C| - l_i, m, at every sample; and the samples where it did not converge.
  std::vector<double> leg_mismatch_m;
  std::size_t unconverged_end_points = 0;
  TruthKind truth = TruthKind::reduced;
  //! A mechanism truth's antagonistic torque (N m, joint side) and the Joule power it costs (W)
  //! at every sample; empty for independent legs.
  std::vector<double> internal_torque_nm;
  std::vector<double> internal_joule_power_w;

  //! t_k = k h, s (the references' times).
  [[nodiscard]] const std::vector<double>& time_s() const noexcept;
  //! C_d at every sample (the references' task positions).
  [[nodiscard]] const std::vector<Vec2>& task_desired_m() const noexcept;
  //! C_d' at every sample (the references' task velocities).
  [[nodiscard]] const std::vector<Vec2>& task_desired_velocity_m_s() const noexcept;
  [[nodiscard]] std::size_t size() const noexcept { return time_s().size(); }
  //! C' at every sample (Mechanism::end_point_velocity: for the planar robot, least squares
  //! through the joint Jacobian at the actual angles). No metric needs it, so the run does not
  //! store it: it is computed when asked for (a figure, a test). Empty without an end point.
  [[nodiscard]] std::vector<Vec2> task_actual_velocity_m_s() const;
};

//! Runs one leg over the whole reference. Throws SimulationDiverged naming `leg_number` (1..3, or
//! 0 for a lone leg) and the time. `trace` is resized once, then filled without allocating.
void simulate_leg(const DiscretePlant& plant, const DisturbanceSamples& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace);

//! The same with measurement noise: the law reads the state plus noise[min(k, size - 1)] at
//! sample k (a tuning case's noisy sensors); the truth, the trace and the divergence test see the
//! true state. Empty noise: the run above.
void simulate_leg(const DiscretePlant& plant, const DisturbanceSamples& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace, std::span<const Eigen::Vector3d> noise);

//! The same, sampling the disturbance first (one allocation before the loop).
void simulate_leg(const DiscretePlant& plant, const Disturbance& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace);

//! The whole mechanism on `truth` (reset at the references' start), every axis driven by its own
//! copy of `controller`. The trace keeps `references` (shared, not copied) and the mechanism, which
//! finds the actual end points (when it has one). Throws SimulationDiverged for an axis that
//! diverges (or a mechanism that reaches a singular pose), and (leg 0) when the legs' angles no
//! longer meet at any reachable end point.
[[nodiscard]] Trace simulate_robot(std::shared_ptr<const Mechanism> mechanism,
                                   std::shared_ptr<const ReferenceTable> references, Truth& truth,
                                   const Disturbance& disturbance, const Controller& controller,
                                   const SimulationOptions& options);

//! The same on the reduced truth of `plant` on every axis.
[[nodiscard]] Trace simulate_robot(std::shared_ptr<const Mechanism> mechanism,
                                   std::shared_ptr<const ReferenceTable> references, const ThirdOrderPlant& plant,
                                   const Disturbance& disturbance, const Controller& controller,
                                   const SimulationOptions& options);

}  // namespace fsmc
