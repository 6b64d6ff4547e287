#include "fsmc/core/reduced_truth.hpp"

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

void validate(const PlantInputExtras& e, const std::string& field) {
  if (e.voltage_limit_v) require_positive(*e.voltage_limit_v, field + ".voltage_limit_v");
}

ReducedTruth::ReducedTruth(const ThirdOrderPlant& plant, double sample_time_s, std::size_t axes,
                           const PlantInputExtras& extras)
    : plant_(DiscretePlant::discretise(plant, sample_time_s)), x_(axes, Eigen::Vector3d::Zero()), extras_(extras) {
  if (axes == 0) throw std::logic_error("ReducedTruth: a truth of no axes");
  validate(extras_);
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
  if (!extras_.any()) {  // the plant alone: its exact step, nothing in between
    for (std::size_t leg = 0; leg < x_.size(); ++leg) x_[leg] = reduced_step(plant_, x_[leg], inputs[leg]);
    return;
  }
  const double limit = *extras_.voltage_limit_v;
  for (std::size_t leg = 0; leg < x_.size(); ++leg) {
    SampleInput input = inputs[leg];
    input.u = std::clamp(input.u, -limit, limit);
    x_[leg] = reduced_step(plant_, x_[leg], input);
  }
}

}  // namespace fsmc
