#include "fsmc/core/mechanism_truth.hpp"

#include <cmath>
#include <sstream>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

MechanismTruth::MechanismTruth(const ParallelRobot& robot, const std::array<ServoMotorParameters, 3>& motors,
                               const std::array<MotorExtras, 3>& extras, const MechanismParameters& parameters,
                               double b0_ref, double sample_time_s)
    : mechanism_(robot, motors, extras, parameters, {true, true, true}, integration), b0_ref_(b0_ref), h_(sample_time_s) {
  require_positive(b0_ref, "truth.b0_ref");
  require_positive(sample_time_s, "simulation.sample_time_s");
}

void MechanismTruth::reset(const JointStates& start, const Vec2& start_point_m) {
  state_ = mechanism_.rest(start_point_m);
  t_ = 0.0;
  observe();
  const JointStates& at_rest = joint_states_;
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

void MechanismTruth::advance(const std::array<SampleInput, 3>& inputs) {
  state_ = mechanism_.advance(state_, inputs, h_, t_);
  t_ += h_;
  observe();
}

void MechanismTruth::observe() {
  joint_states_ = mechanism_.joint_states(state_);
  internal_ = mechanism_.internal_torque(state_);
}

void MechanismTruth::set_powered(const std::array<bool, 3>& powered) {
  const Mechanism& m = mechanism_;
  mechanism_ = Mechanism(m.robot(), {m.motor(0), m.motor(1), m.motor(2)}, {m.extras(0), m.extras(1), m.extras(2)},
                         m.parameters(), powered, integration);
}

}  // namespace fsmc
