// The `motor` truth: every leg its own full-order servo (FullOrderMotor: current loop, back-EMF,
// the amplifier's voltage limit, viscous and Coulomb friction), the legs independent, each sample
// integrated by the error-controlled integrator of ode_sample.hpp. The disturbance reaches the
// amplifier's input as d / b0_ref volts (sample_input.hpp).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "fsmc/core/servo_motor.hpp"
#include "fsmc/core/truth.hpp"

namespace fsmc {

class MotorTruth final : public Truth {
public:
  //! b0_ref: the high-frequency gain (rad/s^3 per V) the disturbance is scaled by, > 0.
  //! One axis per motor; `extras` one per motor (InputError naming truth.extras otherwise).
  MotorTruth(std::span<const ServoMotorParameters> motors, std::span<const MotorExtras> extras, double b0_ref,
             double sample_time_s);

  [[nodiscard]] TruthKind kind() const noexcept override { return TruthKind::motor; }
  [[nodiscard]] std::size_t axes() const noexcept override { return motors_.size(); }
  //! Each motor at (y, w = i y', I) with the current that gives y'' against the friction at w.
  void reset(std::span<const Eigen::Vector3d> start, const Vec2& start_point_m) override;
  void advance(std::span<const SampleInput> inputs) override;
  void read_joint_states(std::span<Eigen::Vector3d> out) const override;
  [[nodiscard]] double disturbance_scale() const noexcept override { return 1.0 / b0_ref_; }
  [[nodiscard]] double sample_time_s() const noexcept override { return h_; }

private:
  std::vector<FullOrderMotor> motors_;
  std::vector<Eigen::Vector3d> state_;  // (y, w, I) of each motor
  double b0_ref_;
  double h_;
  double t_ = 0.0;
};

}  // namespace fsmc
