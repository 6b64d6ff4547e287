#include "fsmc/core/motor_truth.hpp"

#include <cmath>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

MotorTruth::MotorTruth(std::span<const ServoMotorParameters> motors, std::span<const MotorExtras> extras,
                       double b0_ref, double sample_time_s)
    : b0_ref_(b0_ref), h_(sample_time_s) {
  if (motors.empty()) throw InputError("truth.motors: a motor truth needs at least one motor");
  if (extras.size() != motors.size())
    throw InputError("truth.extras: " + std::to_string(extras.size()) + " entries for " + std::to_string(motors.size()) +
                     " motors (one per axis)");
  require_positive(b0_ref, "truth.b0_ref");
  require_positive(sample_time_s, "simulation.sample_time_s");
  motors_.reserve(motors.size());
  for (std::size_t i = 0; i < motors.size(); ++i) motors_.emplace_back(motors[i], extras[i]);
  state_.assign(motors.size(), Eigen::Vector3d::Zero());
}

void MotorTruth::reset(std::span<const Eigen::Vector3d> start, const Vec2& /*start_point_m*/) {
  require_axes(*this, start.size(), "MotorTruth::reset");
  t_ = 0.0;
  for (std::size_t leg = 0; leg < motors_.size(); ++leg) {
    const ServoMotorParameters& p = motors_[leg].parameters();
    const MotorExtras& e = motors_[leg].extras();
    const double w = p.gear_ratio * start[leg][1];
    // J_tot w' = Ktp I - b w - Tc tanh(w / w_s), w' = i y''.
    const double friction = e.viscous_friction * w + e.coulomb_friction * std::tanh(w / e.coulomb_smoothing);
    const double current = (p.total_inertia() * p.gear_ratio * start[leg][2] + friction) / p.k_tp;
    state_[leg] = Eigen::Vector3d(start[leg][0], w, current);
  }
}

void MotorTruth::advance(std::span<const SampleInput> inputs) {
  for (std::size_t leg = 0; leg < motors_.size(); ++leg)
    state_[leg] = motors_[leg].advance(state_[leg], inputs[leg], h_, t_);
  t_ += h_;
}

void MotorTruth::read_joint_states(std::span<Eigen::Vector3d> out) const {
  for (std::size_t leg = 0; leg < motors_.size(); ++leg) out[leg] = motors_[leg].output_state(state_[leg]);
}

}  // namespace fsmc
