// The `mechanism` truth: the three legs as one rigid mechanism (planar_dynamics.hpp) behind the Truth
// interface the sampled loop drives. The disturbance reaches every amplifier's input as
// d / b0_ref volts, as for the motor truth.
#pragma once

#include <algorithm>

#include "fsmc/core/planar_dynamics.hpp"
#include "fsmc/core/truth.hpp"

namespace fsmc {

class MechanismTruth final : public Truth {
public:
  //! The integrator's tolerances for closed-loop runs: at 1e-7 relative the paper case's max |e|
  //! and chattering agree with a run at 1e-9 to 9 significant digits for the smooth laws and to 5
  //! for classic SMC (whose switching makes every run sensitive), at 60 % of the cost.
  static constexpr OdeSampleOptions integration{.absolute_tolerance = 1e-9, .relative_tolerance = 1e-7};

  //! Three motors and three extras, one per leg (InputError naming truth.motors or truth.extras
  //! otherwise).
  MechanismTruth(const ParallelRobot& robot, std::span<const ServoMotorParameters> motors,
                 std::span<const MotorExtras> extras, const MechanismParameters& parameters, double b0_ref,
                 double sample_time_s);

  [[nodiscard]] TruthKind kind() const noexcept override { return TruthKind::mechanism; }
  [[nodiscard]] std::size_t axes() const noexcept override { return 3; }
  //! At rest at start_point_m; InputError unless `start` is that point's joint state at rest.
  void reset(std::span<const Eigen::Vector3d> start, const Vec2& start_point_m) override;
  void advance(std::span<const SampleInput> inputs) override;
  void read_joint_states(std::span<Eigen::Vector3d> out) const override {
    std::copy(joint_states_.begin(), joint_states_.end(), out.begin());
  }
  void set_powered(std::span<const bool> powered) override;
  [[nodiscard]] double internal_torque_nm() const override { return internal_.torque_n_m; }
  [[nodiscard]] double internal_joule_power_w() const override { return internal_.joule_power_w; }
  [[nodiscard]] double disturbance_scale() const noexcept override { return 1.0 / b0_ref_; }
  [[nodiscard]] double sample_time_s() const noexcept override { return h_; }

  [[nodiscard]] const PlanarDynamics& mechanism() const noexcept { return mechanism_; }
  [[nodiscard]] const MechanismState& state() const noexcept { return state_; }

private:
  //! The joint states and the internal torque at state_, computed once per sample.
  void observe();

  PlanarDynamics mechanism_;
  MechanismState state_;
  std::array<Eigen::Vector3d, 3> joint_states_{};
  std::array<SampleInput, 3> inputs_{};  // advance()'s, in the mechanism's own form
  InternalTorque internal_;
  double b0_ref_;
  double h_;
  double t_ = 0.0;
};

}  // namespace fsmc
