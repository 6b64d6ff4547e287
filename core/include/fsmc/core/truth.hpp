// The truth: the robot being simulated, as distinct from the model the controllers are designed
// on (DESIGN.md, "Truth and model"). The sampled loop (simulation.hpp) reads every leg's joint
// state from the truth at t_k, computes the three commands, and lets the truth move on over the
// sample with the commands held. Three kinds:
//   reduced    the third-order plant of eq. (1) per leg, independent legs, integrated exactly
//              (zero-order hold through the matrix exponential; a disturbance step inside a sample
//              is split out and integrated exactly too);
//   motor      each leg's full-order servo (current loop, back-EMF, amplifier voltage limit,
//              viscous and Coulomb friction), independent legs, an error-controlled integrator;
//   mechanism  the three legs as one rigid mechanism: the end point C(X, Y) has two degrees of
//              freedom, every motor angle is the inverse kinematics of C, the motors act on C
//              through the legs' Jacobians; electrical dynamics per leg.
// The controllers never see which: they read (y, y', y'') of their leg, as on a bench.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/kinematics.hpp"
#include "fsmc/core/sample_input.hpp"

namespace fsmc {

enum class TruthKind { reduced, motor, mechanism };
template <>
struct EnumNames<TruthKind> {
  static constexpr std::array<EnumWord<TruthKind>, 3> words{
      {{TruthKind::reduced, "reduced"}, {TruthKind::motor, "motor"}, {TruthKind::mechanism, "mechanism"}}};
};

using JointStates = std::array<Eigen::Vector3d, 3>;

class Truth {
public:
  virtual ~Truth() = default;
  [[nodiscard]] virtual TruthKind kind() const noexcept = 0;

  //! Starts the run: every leg at its joint state (y, y', y'') at t = 0. A mechanism starts at the
  //! end point `start_point_m` at rest and refuses joint states that are not that point's
  //! (InputError): three legs of one mechanism cannot be displaced independently.
  virtual void reset(const JointStates& start, const Vec2& start_point_m) = 0;
  //! Moves on by one control sample, each leg driven by its input (SampleInput's units: V, and
  //! the disturbance already scaled by disturbance_scale()). Allocation-free.
  virtual void advance(const std::array<SampleInput, 3>& inputs) = 0;
  //! Enables or disables each leg's amplifier (all enabled at construction); call before reset(). A disabled leg carries
  //! no current and its motor is moved by the mechanism: how one leg of a parallel robot is
  //! excited alone for identification. Independent legs need nothing: an idle leg at rest stays.
  virtual void set_powered(const std::array<bool, 3>& /*powered*/) {}
  //! What each leg's sensors would read now: (y, y', y'') in rad, rad/s, rad/s^2.
  [[nodiscard]] virtual JointStates joint_states() const = 0;
  //! The antagonistic torque of three actuators on two degrees of freedom, N m (joint side), and
  //! the Joule power it costs, W, now; zero for independent legs.
  [[nodiscard]] virtual double internal_torque_nm() const { return 0.0; }
  [[nodiscard]] virtual double internal_joule_power_w() const { return 0.0; }
  //! The factor from d(t) in rad/s^3 to the truth's input: 1 for the reduced plant, 1 / b0_ref
  //! (V per rad/s^3) for physical motors, b0_ref of the scenario's nominal servo.
  [[nodiscard]] virtual double disturbance_scale() const noexcept = 0;
  [[nodiscard]] virtual double sample_time_s() const noexcept = 0;
};

}  // namespace fsmc
