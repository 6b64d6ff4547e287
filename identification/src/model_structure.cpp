#include "fsmc/identification/model_structure.hpp"

#include <cmath>
#include <sstream>

#include "fsmc/core/errors.hpp"

namespace fsmc {

std::string_view to_string(A0Mode mode) { return mode == A0Mode::zero ? "zero" : "free"; }

A0Mode parse_a0_mode(std::string_view text, const std::string& field) {
  if (text == "zero") return A0Mode::zero;
  if (text == "free") return A0Mode::free;
  throw InputError(field + ": expected zero or free, got '" + std::string(text) + "'");
}

ParameterMap::ParameterMap(ModelStructure structure, double sample_time_s, double a0_scale, double b0_sign)
    : structure_(structure), h_(sample_time_s), a0_scale_(a0_scale), b0_sign_(b0_sign < 0.0 ? -1.0 : 1.0) {
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0)
    throw InputError("sample_time_s must be finite and > 0");
  if (!std::isfinite(a0_scale) || a0_scale <= 0.0) throw InputError("a0_scale must be finite and > 0");
  columns_ = {col_a1, col_a2, col_b0};
  if (structure_.a0 == A0Mode::free) columns_.push_back(col_a0);
  if (structure_.estimate_initial_state) columns_.insert(columns_.end(), {col_y0, col_dy0, col_ddy0});
}

std::vector<std::string> ParameterMap::names() const {
  static const std::array<const char*, sensitivity_columns> all = {"a0", "a1", "a2", "b0", "y(0)", "y'(0)", "y''(0)"};
  std::vector<std::string> result;
  for (const std::size_t c : columns_) result.emplace_back(all[c]);
  return result;
}

std::vector<double> ParameterMap::to_parameters(const ThirdOrderPlant& plant, const Eigen::Vector3d& x0) const {
  if (!(plant.a1 > 0.0) || !(plant.a2 > 0.0) || !(plant.b0 * b0_sign_ > 0.0)) {
    std::ostringstream message;
    message << "start plant: a1 and a2 must be > 0 and b0 of sign " << b0_sign_ << ", got " << plant.to_string();
    throw InputError(message.str());
  }
  std::vector<double> p;
  p.reserve(size());
  for (const std::size_t c : columns_) {
    switch (c) {
      case col_a0: p.push_back(plant.a0 / a0_scale_); break;
      case col_a1: p.push_back(std::log(plant.a1)); break;
      case col_a2: p.push_back(std::log(plant.a2)); break;
      case col_b0: p.push_back(std::log(std::abs(plant.b0))); break;
      case col_y0: p.push_back(x0(0)); break;
      case col_dy0: p.push_back(x0(1) * h_); break;
      case col_ddy0: p.push_back(x0(2) * h_ * h_); break;
      default: break;
    }
  }
  return p;
}

void ParameterMap::to_model(std::span<const double> p, ThirdOrderPlant& plant, Eigen::Vector3d& x0) const {
  plant = ThirdOrderPlant{.a0 = 0.0, .a1 = 0.0, .a2 = 0.0, .b0 = 0.0};
  x0.setZero();
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    switch (columns_[i]) {
      case col_a0: plant.a0 = p[i] * a0_scale_; break;
      case col_a1: plant.a1 = std::exp(p[i]); break;
      case col_a2: plant.a2 = std::exp(p[i]); break;
      case col_b0: plant.b0 = b0_sign_ * std::exp(p[i]); break;
      case col_y0: x0(0) = p[i]; break;
      case col_dy0: x0(1) = p[i] / h_; break;
      case col_ddy0: x0(2) = p[i] / (h_ * h_); break;
      default: break;
    }
  }
}

void ParameterMap::chain_factors(std::span<const double> p, std::span<double> factors) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    switch (columns_[i]) {
      case col_a0: factors[i] = a0_scale_; break;
      case col_a1:
      case col_a2: factors[i] = std::exp(p[i]); break;
      case col_b0: factors[i] = b0_sign_ * std::exp(p[i]); break;
      case col_y0: factors[i] = 1.0; break;
      case col_dy0: factors[i] = 1.0 / h_; break;
      case col_ddy0: factors[i] = 1.0 / (h_ * h_); break;
      default: factors[i] = 0.0; break;
    }
  }
}

}  // namespace fsmc
