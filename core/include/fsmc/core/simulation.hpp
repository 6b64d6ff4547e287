// The closed loop, sampled: at every t_k = k h the controller reads the leg's state and reference,
// its command is clipped to the actuator limit and held over [t_k, t_k+1) (zero-order hold), and
// the plant moves on by its exact discretisation, the disturbance integrated within the sample.
//
// simulate_leg runs one leg; simulate_robot runs the three legs (each with its own copy of the
// controller; the paper decouples them, so they run independently) and recovers the end point C by
// forward kinematics from the three actual joint angles. Traces are allocated before the loop, so
// the loop itself allocates nothing.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "fsmc/core/controller.hpp"
#include "fsmc/core/disturbance.hpp"
#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/plant.hpp"
#include "fsmc/core/state_observer.hpp"
#include "fsmc/core/trajectory.hpp"

namespace fsmc {

struct SimulationOptions {
  //! Control period h, s: the controller runs at 1/h with a zero-order hold (paper: 1 ms).
  double sample_time_s = 1e-3;
  //! Actuator limit |u| <= u_max, V; +infinity for none.
  double u_max_v = 10.0;
  //! The run is declared divergent when |e| exceeds this (rad) or the state is not finite.
  double divergence_limit_rad = 10.0;
  //! Initial error of every leg, (e, e', e'') at t = 0; zero starts the plant on the reference.
  Eigen::Vector3d initial_error = Eigen::Vector3d::Zero();
  //! Empty: the controller reads the exact state. Set: it reads an observer's estimate from the
  //! encoder's quantised, noisy angle (the metrics still judge the true error).
  std::optional<PositionSensing> sensing;
};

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

struct Trace {
  double sample_time_s = 0.0;
  std::vector<double> time_s;
  std::array<LegTrace, 3> legs;
  std::vector<Vec2> task_desired_m;
  std::vector<Vec2> task_actual_m;
  std::vector<Vec2> task_desired_velocity_m_s;
  //! C' from the three joint speeds, least squares through the joint Jacobian (theta' = J C').
  std::vector<Vec2> task_actual_velocity_m_s;
  [[nodiscard]] std::size_t size() const noexcept { return time_s.size(); }
};

//! d(t) at every half sample, t_j = j h / 2 for j = 0..2(n-1): the start, middle and end values
//! that the exact discretisation integrates over each of the n-1 intervals of n samples. d(t) does
//! not depend on the state, so it is sampled once and shared by the legs and by repeated runs
//! (a band-limited random disturbance costs tens of sines per value).
struct DisturbanceSamples {
  double sample_time_s = 0.0;
  std::vector<double> values;
};

[[nodiscard]] DisturbanceSamples sample_disturbance(const Disturbance& disturbance, double sample_time_s,
                                                    std::size_t samples);

//! Runs one leg over the whole reference. Throws SimulationDiverged naming `leg_number` (1..3, or
//! 0 for a lone leg) and the time. `trace` is resized once, then filled without allocating.
void simulate_leg(const DiscretePlant& plant, const DisturbanceSamples& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace);

//! The same, sampling the disturbance first (one allocation before the loop).
void simulate_leg(const DiscretePlant& plant, const Disturbance& disturbance, Controller& controller,
                  std::span<const JointReference> reference, const SimulationOptions& options,
                  int leg_number, LegTrace& trace);

//! The whole robot: every leg has the same plant and disturbance (as in the paper) and its own
//! copy of `controller`. Desired and actual end points are filled from the references and by
//! forward kinematics. Throws SimulationDiverged for a leg that diverges, and (leg 0) when the
//! legs' angles no longer meet at any end point.
[[nodiscard]] Trace simulate_robot(const ParallelRobot& robot, const ReferenceTable& references,
                                   const ThirdOrderPlant& plant, const Disturbance& disturbance,
                                   const Controller& controller, const SimulationOptions& options);

}  // namespace fsmc
