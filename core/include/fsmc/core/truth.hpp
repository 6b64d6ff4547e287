// The truth: the robot being simulated, as distinct from the model the controllers are designed
// on (DESIGN.md, "Truth and model"). The sampled loop (simulation.hpp) reads every leg's joint
// state from the truth at t_k, computes every axis's command, and lets the truth move on over the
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
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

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

//! Every axis's (y, y', y''), one per axis of the truth.
using JointStates = std::vector<Eigen::Vector3d>;

class Truth {
public:
  virtual ~Truth() = default;
  [[nodiscard]] virtual TruthKind kind() const noexcept = 0;
  //! How many axes (legs) it drives, fixed at construction: the length of every span below.
  [[nodiscard]] virtual std::size_t axes() const noexcept = 0;

  //! Starts the run: every axis at its joint state (y, y', y'') at t = 0. A mechanism starts at
  //! the end point `start_point_m` at rest and refuses joint states that are not that point's
  //! (InputError): three legs of one mechanism cannot be displaced independently. A `start` of
  //! another length than axes() is a caller's mistake (std::logic_error).
  virtual void reset(std::span<const Eigen::Vector3d> start, const Vec2& start_point_m) = 0;
  //! Moves on by one control sample, each axis driven by its input (SampleInput's units: V, and
  //! the disturbance already scaled by disturbance_scale()); axes() inputs. Allocation-free.
  virtual void advance(std::span<const SampleInput> inputs) = 0;
  //! Enables or disables each leg's amplifier (all enabled at construction); call before reset(). A disabled leg carries
  //! no current and its motor is moved by the mechanism: how one leg of a parallel robot is
  //! excited alone for identification. Independent axes need nothing: an idle axis at rest stays.
  virtual void set_powered(std::span<const bool> /*powered*/) {}
  //! What each axis's sensors would read now, (y, y', y'') in rad, rad/s, rad/s^2, into `out`
  //! (axes() long). Allocation-free: the sampled loop's every sample.
  virtual void read_joint_states(std::span<Eigen::Vector3d> out) const = 0;
  //! The same as a new vector (tests, experiments: not the loop).
  [[nodiscard]] JointStates joint_states() const {
    JointStates x(axes());
    read_joint_states(x);
    return x;
  }
  //! The antagonistic torque of three actuators on two degrees of freedom, N m (joint side), and
  //! the Joule power it costs, W, now; zero for independent legs.
  [[nodiscard]] virtual double internal_torque_nm() const { return 0.0; }
  [[nodiscard]] virtual double internal_joule_power_w() const { return 0.0; }
  //! The factor from d(t) in rad/s^3 to the truth's input: 1 for the reduced plant, 1 / b0_ref
  //! (V per rad/s^3) for physical motors, b0_ref of the scenario's nominal servo.
  [[nodiscard]] virtual double disturbance_scale() const noexcept = 0;
  [[nodiscard]] virtual double sample_time_s() const noexcept = 0;
};

//! Throws std::logic_error unless `length` is the truth's axes(): a caller's mistake, not the user's.
inline void require_axes(const Truth& truth, std::size_t length, const char* what) {
  if (length != truth.axes())
    throw std::logic_error(std::string(what) + ": " + std::to_string(length) + " values for a truth of " +
                           std::to_string(truth.axes()) + " axes");
}

}  // namespace fsmc
