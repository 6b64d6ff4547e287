// Position-only sensing. A real servo measures the shaft angle, quantised by its encoder and with
// some noise, not y' and y''; the sliding-mode laws need both (S = e'' + c1 e' + c0 e). We estimate
// them with a steady-state Kalman filter on the controller's model, augmented with the disturbance
// as a slowly varying state:
//   z = (y, y', y'', d),  z_{k+1} = [phi  Gd; 0  1] z_k + [gamma_u; 0] u_k + w_k,  y_meas = y + v_k,
// with Gd = sum of the plant's gamma_d (d held over a sample), w only on d (a random walk of
// intensity q, (rad/s^3)^2 per s) and v of variance sigma^2 + quantum^2/12.
// Why an observer and not Levant's robust exact differentiator: the plant is known (identified),
// so a model-based estimate differentiates nothing; twice differentiating a quantised signal
// amplifies the quantum by 1/h^2, while the filter averages it; and estimating d removes the bias
// a constant load would leave in y''. The price is model dependence, which the robustness study
// measures (the observer uses the controller's model, not the true plant).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>

#include "fsmc/core/plant.hpp"

namespace fsmc {

struct PositionSensing {
  double quantisation_rad = 0.0;  //!< encoder quantum; 0 for none (2^17 counts/rev: 4.79e-5 rad)
  double noise_rad = 0.0;         //!< standard deviation of additive Gaussian noise on y
  std::uint64_t seed = 1;         //!< noise seed; leg i uses seed + i
  //! Random-walk intensity of d assumed by the observer, (rad/s^3)^2 per s: larger tracks a
  //! changing disturbance faster and lets more noise through.
  double disturbance_intensity = 1e9;
  //! The plant the observer believes; empty: the controllers' model (as `run` fills it in), or the
  //! simulated plant for a lone simulate_leg.
  std::optional<ThirdOrderPlant> model;
};

void validate(const PositionSensing& sensing, const std::string& field = "sensing");

//! The encoder: y + noise, rounded to the quantum. Deterministic for a seed, platform-independent.
class Encoder {
public:
  Encoder(const PositionSensing& sensing, std::uint64_t seed);
  [[nodiscard]] double measure(double y) noexcept;

private:
  [[nodiscard]] double gaussian() noexcept;
  double quantum_;
  double noise_;
  std::mt19937_64 generator_;
};

class StateObserver {
public:
  //! Designs the steady-state gain for `model` sampled at h (Riccati iteration to convergence).
  StateObserver(const ThirdOrderPlant& model, double sample_time_s, const PositionSensing& sensing);
  //! Starts from a known state, d = 0.
  void reset(const Eigen::Vector3d& state) noexcept;
  //! Corrects with the measurement at t_k; returns the estimate of (y, y', y'').
  [[nodiscard]] Eigen::Vector3d correct(double measured_y) noexcept;
  //! Moves the estimate to t_{k+1} under the applied command u_k.
  void predict(double u) noexcept;
  [[nodiscard]] double disturbance_estimate() const noexcept { return z_[3]; }
  [[nodiscard]] const Eigen::Vector4d& gain() const noexcept { return gain_; }

private:
  Eigen::Matrix4d a_;
  Eigen::Vector4d b_;
  Eigen::Vector4d gain_;
  Eigen::Vector4d z_ = Eigen::Vector4d::Zero();
};

}  // namespace fsmc
