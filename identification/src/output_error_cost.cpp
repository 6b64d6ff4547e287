#include "output_error_cost.hpp"

#include <cmath>
#include <span>

namespace fsmc::identification::detail {

OutputErrorCost::OutputErrorCost(const SampledRecord& data, const ParameterMap& map, RecordSimulator& simulator,
                                 double output_scale, std::shared_ptr<const ceres::LossFunction> loss)
    : data_(data),
      map_(map),
      simulator_(&simulator),
      scale_(output_scale),
      loss_(std::move(loss)),
      y_(data.size()),
      factors_(map.size()) {
  set_num_residuals(static_cast<int>(data.size()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(map.size()));
}

bool OutputErrorCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const std::size_t n = data_.size();
  const std::size_t m = map_.size();
  const std::span<const double> p(parameters[0], m);
  ServoModel model;
  Eigen::Vector3d x0;
  map_.to_servo_model(p, model, x0);
  double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
  // exp(A h) overflowed: Ceres rejects the step and shrinks its trust region.
  if (!simulator_->set_model(model, jacobian != nullptr)) return false;
  simulator_->simulate(data_.u, x0, y_, jacobian != nullptr ? std::span<double>(jacobian, n * m) : std::span<double>(),
                       map_.columns());
  map_.chain_factors(p, factors_);
  const double inverse_scale = 1.0 / scale_;

  // The sensitivities were written into the Jacobian in place: scale each row by the chain rule
  // and the loss's weight.
  for (std::size_t k = 0; k < n; ++k) {
    const double r = (y_[k] - data_.y[k]) * inverse_scale;
    double weight = 1.0;  // dr~/dr
    double value = r;
    if (loss_) {
      double rho[3];
      loss_->Evaluate(r * r, rho);
      value = std::copysign(std::sqrt(rho[0]), r);
      weight = value != 0.0 ? rho[1] * r / value : std::sqrt(rho[1]);
    }
    if (!std::isfinite(value)) return false;
    residuals[k] = value;
    if (jacobian == nullptr) continue;
    double* row = jacobian + m * k;
    for (std::size_t i = 0; i < m; ++i) row[i] *= weight * inverse_scale * factors_[i];
  }
  return true;
}

}  // namespace fsmc::identification::detail
