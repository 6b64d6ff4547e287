#include "fsmc/core/mechanism_truth.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

MechanismTruth::MechanismTruth(const ParallelRobot& robot, std::span<const ServoMotorParameters> motors,
                               std::span<const MotorExtras> extras, const MechanismParameters& parameters,
                               double b0_ref, double sample_time_s)
    : mechanism_(robot, three_legs(motors, "truth.motors"), three_legs(extras, "truth.extras"), parameters,
                 {true, true, true}, integration),
      b0_ref_(b0_ref), h_(sample_time_s) {
  require_positive(b0_ref, "truth.b0_ref");
  require_positive(sample_time_s, "simulation.sample_time_s");
}

void MechanismTruth::reset(std::span<const Eigen::Vector3d> start, const Vec2& start_point_m) {
  require_axes(*this, start.size(), "MechanismTruth::reset");
  state_ = mechanism_.rest(start_point_m);
  t_ = 0.0;
  observe();
  const auto& at_rest = joint_states_;
  for (std::size_t leg = 0; leg < 3; ++leg) {
    const Eigen::Vector3d gap = start[leg] - at_rest[leg];
    if (std::abs(gap[0]) > 1e-9 || std::abs(gap[1]) > 1e-9 || std::abs(gap[2]) > 1e-6) {
      std::ostringstream message;
      message << "truth: leg " << leg + 1 << " is asked to start at (" << start[leg].transpose()
              << "), not at rest at the start point: the legs of one mechanism cannot start apart";
      throw InputError(message.str());
    }
  }
}

void MechanismTruth::advance(std::span<const SampleInput> inputs) {
  std::copy_n(inputs.begin(), inputs_.size(), inputs_.begin());
  state_ = mechanism_.advance(state_, inputs_, h_, t_);
  t_ += h_;
  observe();
}

void MechanismTruth::observe() {
  joint_states_ = mechanism_.joint_states(state_);
  internal_ = mechanism_.internal_torque(state_);
}

void MechanismTruth::set_powered(std::span<const bool> powered) {
  require_axes(*this, powered.size(), "MechanismTruth::set_powered");
  const PlanarDynamics& m = mechanism_;
  mechanism_ = PlanarDynamics(m.robot(), {m.motor(0), m.motor(1), m.motor(2)}, {m.extras(0), m.extras(1), m.extras(2)},
                         m.parameters(), {powered[0], powered[1], powered[2]}, integration);
}

}  // namespace fsmc
