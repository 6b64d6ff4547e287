#include "fsmc/core/motor_truth.hpp"

#include <cmath>

#include "fsmc/core/validation.hpp"

namespace fsmc {

MotorTruth::MotorTruth(const std::array<ServoMotorParameters, 3>& motors, const std::array<MotorExtras, 3>& extras,
                       double b0_ref, double sample_time_s)
    : motors_{FullOrderMotor(motors[0], extras[0]), FullOrderMotor(motors[1], extras[1]),
              FullOrderMotor(motors[2], extras[2])},
      b0_ref_(b0_ref), h_(sample_time_s) {
  require_positive(b0_ref, "truth.b0_ref");
  require_positive(sample_time_s, "simulation.sample_time_s");
}

void MotorTruth::reset(const JointStates& start, const Vec2& /*start_point_m*/) {
  t_ = 0.0;
  for (std::size_t leg = 0; leg < 3; ++leg) {
    const ServoMotorParameters& p = motors_[leg].parameters();
    const MotorExtras& e = motors_[leg].extras();
    const double w = p.gear_ratio * start[leg][1];
    // J_tot w' = Ktp I - b w - Tc tanh(w / w_s), w' = i y''.
    const double friction = e.viscous_friction * w + e.coulomb_friction * std::tanh(w / e.coulomb_smoothing);
    const double current = (p.total_inertia() * p.gear_ratio * start[leg][2] + friction) / p.k_tp;
    state_[leg] = Eigen::Vector3d(start[leg][0], w, current);
  }
}

void MotorTruth::advance(const std::array<SampleInput, 3>& inputs) {
  for (std::size_t leg = 0; leg < 3; ++leg) state_[leg] = motors_[leg].advance(state_[leg], inputs[leg], h_, t_);
  t_ += h_;
}

JointStates MotorTruth::joint_states() const {
  JointStates x;
  for (std::size_t leg = 0; leg < 3; ++leg) x[leg] = motors_[leg].output_state(state_[leg]);
  return x;
}

}  // namespace fsmc
