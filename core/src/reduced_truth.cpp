#include "fsmc/core/reduced_truth.hpp"

namespace fsmc {

ReducedTruth::ReducedTruth(const ThirdOrderPlant& plant, double sample_time_s, std::size_t axes)
    : plant_(DiscretePlant::discretise(plant, sample_time_s)), x_(axes, Eigen::Vector3d::Zero()) {
  if (axes == 0) throw std::logic_error("ReducedTruth: a truth of no axes");
}

void ReducedTruth::reset(std::span<const Eigen::Vector3d> start, const Vec2& /*start_point_m*/) {
  require_axes(*this, start.size(), "ReducedTruth::reset");
  std::copy(start.begin(), start.end(), x_.begin());
}

Eigen::Vector3d inner_step_response(const DiscretePlant& plant, const SampleInput& input) {
  // Rare (one sample per step of the disturbance): one more small matrix exponential. The
  // tail's length lies in (0, h), for which the plant's discretisation exists when h's does.
  const double rest = plant.sample_time_s - input.step_offset_s;
  const DiscretePlant tail = DiscretePlant::discretise(plant.continuous, rest);
  return (input.step_size / plant.continuous.b0) * tail.gamma_u;
}

void ReducedTruth::advance(std::span<const SampleInput> inputs) {
  for (std::size_t leg = 0; leg < x_.size(); ++leg) x_[leg] = reduced_step(plant_, x_[leg], inputs[leg]);
}

}  // namespace fsmc
