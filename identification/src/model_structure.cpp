#include "fsmc/identification/model_structure.hpp"

#include <cmath>
#include <sstream>

#include "fsmc/core/errors.hpp"

namespace fsmc::identification {

ParameterMap::ParameterMap(ModelStructure structure, double sample_time_s, double a0_scale, double b0_sign,
                           double input_scale)
    : structure_(structure),
      h_(sample_time_s),
      a0_scale_(a0_scale),
      b0_sign_(b0_sign < 0.0 ? -1.0 : 1.0),
      input_scale_(input_scale) {
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0)
    throw InputError("sample_time_s must be finite and > 0");
  if (!std::isfinite(a0_scale) || a0_scale <= 0.0) throw InputError("a0_scale must be finite and > 0");
  if (!std::isfinite(input_scale) || input_scale <= 0.0) throw InputError("input_scale must be finite and > 0");
  const bool third = structure_.order == ModelOrder::third;
  columns_ = {col_a1};
  if (third) columns_.push_back(col_a2);
  columns_.push_back(col_b0);
  if (structure_.estimates_a0()) columns_.push_back(col_a0);
  if (structure_.estimate_input_offset) columns_.push_back(col_offset);
  if (structure_.estimate_dead_zone) columns_.push_back(col_dead_zone);
  if (structure_.estimate_initial_state) {
    // A speed record of an integrating model cannot see the angle: y(0) would be a null direction.
    if (structure_.output == OutputKind::angle || structure_.estimates_a0()) columns_.push_back(col_y0);
    columns_.push_back(col_dy0);
    if (third) columns_.push_back(col_ddy0);
  }
}

std::vector<std::string> ParameterMap::names() const {
  static const std::array<const char*, model_columns> all = {"a0",    "a1",    "a2",     "b0",       "y(0)",
                                                             "y'(0)", "y''(0)", "offset", "dead_zone"};
  std::vector<std::string> result;
  for (const std::size_t c : columns_) result.emplace_back(all[c]);
  return result;
}

std::size_t ParameterMap::index_of(std::size_t column) const noexcept {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == column) return i;
  return columns_.size();
}

std::vector<double> ParameterMap::parameters_of(const ServoModel& model, const Eigen::Vector3d& x0) const {
  const bool third = structure_.order == ModelOrder::third;
  if (model.order != structure_.order || !(model.a1 > 0.0) || (third && !(model.a2 > 0.0)) ||
      !(model.b0 * b0_sign_ > 0.0)) {
    std::ostringstream message;
    message << "start plant: a1" << (third ? " and a2 must be > 0" : " must be > 0") << " and b0 of sign " << b0_sign_
            << " (" << to_string(structure_.order) << " order), got " << model.to_string();
    throw InputError(message.str());
  }
  std::vector<double> p;
  p.reserve(size());
  for (const std::size_t c : columns_) {
    switch (c) {
      case col_a0: p.push_back(model.a0 / a0_scale_); break;
      case col_a1: p.push_back(std::log(model.a1)); break;
      case col_a2: p.push_back(std::log(model.a2)); break;
      case col_b0: p.push_back(std::log(std::abs(model.b0))); break;
      case col_offset: p.push_back(model.input_offset_v / input_scale_); break;
      case col_dead_zone: p.push_back(std::max(model.dead_zone_v, 0.0) / input_scale_); break;
      case col_y0: p.push_back(x0(0)); break;
      case col_dy0: p.push_back(x0(1) * h_); break;
      case col_ddy0: p.push_back(x0(2) * h_ * h_); break;
      default: break;
    }
  }
  return p;
}

void ParameterMap::to_servo_model(std::span<const double> p, ServoModel& model, Eigen::Vector3d& x0) const {
  const double delay = model.delay_s;
  model = ServoModel{.order = structure_.order, .a0 = 0.0, .a1 = 0.0, .a2 = 0.0, .b0 = 0.0, .delay_s = delay};
  x0.setZero();
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    switch (columns_[i]) {
      case col_a0: model.a0 = p[i] * a0_scale_; break;
      case col_a1: model.a1 = std::exp(p[i]); break;
      case col_a2: model.a2 = std::exp(p[i]); break;
      case col_b0: model.b0 = b0_sign_ * std::exp(p[i]); break;
      case col_offset: model.input_offset_v = p[i] * input_scale_; break;
      case col_dead_zone: model.dead_zone_v = p[i] * input_scale_; break;
      case col_y0: x0(0) = p[i]; break;
      case col_dy0: x0(1) = p[i] / h_; break;
      case col_ddy0: x0(2) = p[i] / (h_ * h_); break;
      default: break;
    }
  }
}

std::vector<double> ParameterMap::to_parameters(const ThirdOrderPlant& plant, const Eigen::Vector3d& x0) const {
  if (!(plant.a1 > 0.0) || !(plant.a2 > 0.0) || !(plant.b0 * b0_sign_ > 0.0)) {
    std::ostringstream message;
    message << "start plant: a1 and a2 must be > 0 and b0 of sign " << b0_sign_ << ", got " << plant.to_string();
    throw InputError(message.str());
  }
  return parameters_of(servo_model_of(plant), x0);
}

void ParameterMap::to_model(std::span<const double> p, ThirdOrderPlant& plant, Eigen::Vector3d& x0) const {
  ServoModel model;
  to_servo_model(p, model, x0);
  plant = ThirdOrderPlant{.a0 = model.a0, .a1 = model.a1, .a2 = model.a2, .b0 = model.b0};
}

void ParameterMap::chain_factors(std::span<const double> p, std::span<double> factors) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    switch (columns_[i]) {
      case col_a0: factors[i] = a0_scale_; break;
      case col_a1:
      case col_a2: factors[i] = std::exp(p[i]); break;
      case col_b0: factors[i] = b0_sign_ * std::exp(p[i]); break;
      case col_offset:
      case col_dead_zone: factors[i] = input_scale_; break;
      case col_y0: factors[i] = 1.0; break;
      case col_dy0: factors[i] = 1.0 / h_; break;
      case col_ddy0: factors[i] = 1.0 / (h_ * h_); break;
      default: factors[i] = 0.0; break;
    }
  }
}

}  // namespace fsmc::identification
