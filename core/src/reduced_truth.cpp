#include "fsmc/core/reduced_truth.hpp"

namespace fsmc {

ReducedTruth::ReducedTruth(const ThirdOrderPlant& plant, double sample_time_s)
    : plant_(DiscretePlant::discretise(plant, sample_time_s)) {}

void ReducedTruth::reset(const JointStates& start, const Vec2& /*start_point_m*/) { x_ = start; }

Eigen::Vector3d inner_step_response(const DiscretePlant& plant, const SampleInput& input) {
  // Rare (one sample per step of the disturbance): one more small matrix exponential. The
  // tail's length lies in (0, h), for which the plant's discretisation exists when h's does.
  const double rest = plant.sample_time_s - input.step_offset_s;
  const DiscretePlant tail = DiscretePlant::discretise(plant.continuous, rest);
  return (input.step_size / plant.continuous.b0) * tail.gamma_u;
}

void ReducedTruth::advance(const std::array<SampleInput, 3>& inputs) {
  for (std::size_t leg = 0; leg < 3; ++leg) x_[leg] = reduced_step(plant_, x_[leg], inputs[leg]);
}

}  // namespace fsmc
