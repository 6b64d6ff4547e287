// The `mechanism` truth: the three legs as one rigid mechanism (mechanism.hpp) behind the Truth
// interface the sampled loop drives. The disturbance reaches every amplifier's input as
// d / b0_ref volts, as for the motor truth.
#pragma once

#include "fsmc/core/mechanism.hpp"
#include "fsmc/core/truth.hpp"

namespace fsmc {

class MechanismTruth final : public Truth {
public:
  //! The integrator's tolerances for closed-loop runs: at 1e-7 relative the paper case's max |e|
  //! and chattering agree with a run at 1e-9 to 9 significant digits for the smooth laws and to 5
  //! for classic SMC (whose switching makes every run sensitive), at 60 % of the cost.
  static constexpr OdeSampleOptions integration{.absolute_tolerance = 1e-9, .relative_tolerance = 1e-7};

  MechanismTruth(const ParallelRobot& robot, const std::array<ServoMotorParameters, 3>& motors,
                 const std::array<MotorExtras, 3>& extras, const MechanismParameters& parameters, double b0_ref,
                 double sample_time_s);

  [[nodiscard]] TruthKind kind() const noexcept override { return TruthKind::mechanism; }
  //! At rest at start_point_m; InputError unless `start` is that point's joint state at rest.
  void reset(const JointStates& start, const Vec2& start_point_m) override;
  void advance(const std::array<SampleInput, 3>& inputs) override;
  [[nodiscard]] JointStates joint_states() const override { return joint_states_; }
  void set_powered(const std::array<bool, 3>& powered) override;
  [[nodiscard]] double internal_torque_nm() const override { return internal_.torque_n_m; }
  [[nodiscard]] double internal_joule_power_w() const override { return internal_.joule_power_w; }
  [[nodiscard]] double disturbance_scale() const noexcept override { return 1.0 / b0_ref_; }
  [[nodiscard]] double sample_time_s() const noexcept override { return h_; }

  [[nodiscard]] const Mechanism& mechanism() const noexcept { return mechanism_; }
  [[nodiscard]] const MechanismState& state() const noexcept { return state_; }

private:
  //! The joint states and the internal torque at state_, computed once per sample.
  void observe();

  Mechanism mechanism_;
  MechanismState state_;
  JointStates joint_states_{};
  InternalTorque internal_;
  double b0_ref_;
  double h_;
  double t_ = 0.0;
};

}  // namespace fsmc
