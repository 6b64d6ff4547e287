#include "fsmc/core/reduced_truth.hpp"

#include <cmath>
#include <utility>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

void validate(const PlantInputExtras& e, const std::string& field) {
  if (e.voltage_limit_v) require_positive(*e.voltage_limit_v, field + ".voltage_limit_v");
  require_non_negative(e.delay_s, field + ".delay_s");
}

ReducedTruth::ReducedTruth(const ThirdOrderPlant& plant, double sample_time_s, std::size_t axes,
                           const PlantInputExtras& extras)
    : plant_(DiscretePlant::discretise(plant, sample_time_s)), x_(axes, Eigen::Vector3d::Zero()), extras_(extras) {
  if (axes == 0) throw std::logic_error("ReducedTruth: a truth of no axes");
  validate(extras_);
  const double samples = extras_.delay_s / sample_time_s;
  if (std::abs(samples - std::round(samples)) > 1e-6)
    throw InputError("truth.delay_s: " + format_number(extras_.delay_s) + " s is not a whole number of samples of " +
                         format_number(sample_time_s) + " s",
                     "truth.delay_s");
  delay_samples_ = static_cast<std::size_t>(std::llround(samples));
  delay_line_.assign(delay_samples_ * axes, 0.0);
}

void ReducedTruth::reset(std::span<const Eigen::Vector3d> start, const Vec2& /*start_point_m*/) {
  require_axes(*this, start.size(), "ReducedTruth::reset");
  std::copy(start.begin(), start.end(), x_.begin());
  std::fill(delay_line_.begin(), delay_line_.end(), 0.0);
  delay_head_ = 0;
}

double ReducedTruth::applied_input(std::size_t leg, double u) {
  if (delay_samples_ > 0) {
    double& slot = delay_line_[delay_head_ * x_.size() + leg];  // holds the input of delay_samples_ ago
    std::swap(slot, u);
  }
  if (extras_.voltage_limit_v) u = std::clamp(u, -*extras_.voltage_limit_v, *extras_.voltage_limit_v);
  return u;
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
  for (std::size_t leg = 0; leg < x_.size(); ++leg) {
    SampleInput input = inputs[leg];
    input.u = applied_input(leg, input.u);
    x_[leg] = reduced_step(plant_, x_[leg], input);
  }
  if (delay_samples_ > 0) delay_head_ = (delay_head_ + 1) % delay_samples_;
}

}  // namespace fsmc
