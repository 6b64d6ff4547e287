#include "fsmc/core/state_observer.hpp"

#include <cmath>
#include <numbers>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/validation.hpp"
#include "fsmc/core/uniform_draws.hpp"

namespace fsmc {

void validate(const PositionSensing& sensing, const std::string& field) {
  require_non_negative(sensing.quantisation_rad, field + ".quantisation_rad");
  require_non_negative(sensing.noise_rad, field + ".noise_rad");
  require_positive(sensing.disturbance_intensity, field + ".disturbance_intensity");
}

Encoder::Encoder(const PositionSensing& sensing, std::uint64_t seed)
    : quantum_(sensing.quantisation_rad), noise_(sensing.noise_rad), generator_(seed) {}

double Encoder::gaussian() noexcept {
  // Box-Muller on the generator's raw bits: std::normal_distribution differs between libraries.
  const double u1 = uniform_01_never_zero(generator_);
  const double u2 = uniform_01(generator_);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double Encoder::measure(double y) noexcept {
  double m = y;
  if (noise_ > 0.0) m += noise_ * gaussian();
  if (quantum_ > 0.0) m = quantum_ * std::round(m / quantum_);
  return m;
}

StateObserver::StateObserver(const ThirdOrderPlant& model, double sample_time_s, const PositionSensing& sensing) {
  validate(sensing);
  const DiscretePlant plant = DiscretePlant::discretise(model, sample_time_s);
  a_.setZero();
  a_.topLeftCorner<3, 3>() = plant.phi;
  a_.block<3, 1>(0, 3) = plant.gamma_d[0] + plant.gamma_d[1] + plant.gamma_d[2];
  a_(3, 3) = 1.0;
  b_ << plant.gamma_u, 0.0;

  // Measurement variance: noise plus the quantum's uniform error; a floor keeps the filter proper
  // when the sensor is perfect.
  const double q2 = sensing.quantisation_rad * sensing.quantisation_rad;
  const double r = std::max(sensing.noise_rad * sensing.noise_rad + q2 / 12.0, 1e-16);
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(3, 3) = sensing.disturbance_intensity * sample_time_s;

  // Riccati iteration of the a-priori covariance to its fixed point.
  Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
  Eigen::Vector4d k = Eigen::Vector4d::Zero();
  for (int iteration = 0; iteration < 100000; ++iteration) {
    k = p.col(0) / (p(0, 0) + r);
    const Eigen::Matrix4d posterior = p - k * p.row(0);
    const Eigen::Matrix4d next = a_ * posterior * a_.transpose() + q;
    const double change = (next - p).norm();
    p = next;
    if (change <= 1e-13 * p.norm()) break;
  }
  if (!k.allFinite()) throw InputError("sensing: the observer's Riccati iteration did not converge");
  gain_ = k;
}

void StateObserver::reset(const Eigen::Vector3d& state) noexcept { z_ << state, 0.0; }

Eigen::Vector3d StateObserver::correct(double measured_y) noexcept {
  z_ += gain_ * (measured_y - z_[0]);
  return z_.head<3>();
}

void StateObserver::predict(double u) noexcept { z_ = a_ * z_ + b_ * u; }

}  // namespace fsmc
