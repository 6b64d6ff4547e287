// The `reduced` truth: the third-order plant of eq. (1) on every leg, the legs independent, each
// integrated exactly over a sample by DiscretePlant (u held, the disturbance's continuous part as
// the quadratic through t_k, t_k + h/2, t_k + h). A step of the disturbance strictly inside the
// sample, at tau_s, adds exactly  step * \int_{tau_s}^{h} e^{A (h - tau)} e_3 d tau
// = step * Gamma(h - tau_s) / b0, Gamma(delta) the input column of the plant discretised for delta.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/truth.hpp"

namespace fsmc {

//! What a step of the disturbance strictly inside the sample adds to the next state (the rare
//! part of reduced_step(), out of line).
[[nodiscard]] Eigen::Vector3d inner_step_response(const DiscretePlant& plant, const SampleInput& input);

//! One leg of the reduced plant over one sample from x under `input`. Allocation-free. Inline:
//! it is the leg loop's every sample.
[[nodiscard, gnu::always_inline]] inline Eigen::Vector3d reduced_step(const DiscretePlant& plant,
                                                                       const Eigen::Vector3d& x,
                                                                       const SampleInput& input) {
  Eigen::Vector3d next = plant.step(x, input.u, input.d_start, input.d_mid, input.d_end);
  if (input.has_inner_step()) next += inner_step_response(plant, input);
  return next;
}

//! What a user who knows only an identified plant can state about the servo beyond it, in the
//! plant's own input (V), since that is all the plant knows of the servo: the amplifier's limit,
//! |u| <= voltage_limit_v. (A transport delay is every truth's: simulation.delay_samples, in the
//! loop.) Friction is not among them: a friction torque enters the mechanics after the current loop,
//! and a plant alone does not say where that is (stated as a voltage at its input it would close
//! an artificial loop through the electrical pole, lightly damped for any stiff Coulomb term).
struct PlantInputExtras {
  std::optional<double> voltage_limit_v;

  [[nodiscard]] bool any() const noexcept { return voltage_limit_v.has_value(); }
};

//! InputError naming `field`.voltage_limit_v unless the limit is > 0.
void validate(const PlantInputExtras& extras, const std::string& field = "truth");

class ReducedTruth final : public Truth {
public:
  //! `axes` legs of one plant, with what `extras` states on each. Validates the plant and h
  //! (InputError naming "plant" or "sample_time_s") and the extras (naming truth.<member>).
  ReducedTruth(const ThirdOrderPlant& plant, double sample_time_s, std::size_t axes = 3, const PlantInputExtras& extras = {});

  [[nodiscard]] TruthKind kind() const noexcept override { return TruthKind::reduced; }
  [[nodiscard]] std::size_t axes() const noexcept override { return x_.size(); }
  void reset(std::span<const Eigen::Vector3d> start, const Vec2& start_point_m) override;
  void advance(std::span<const SampleInput> inputs) override;
  void read_joint_states(std::span<Eigen::Vector3d> out) const override { std::copy(x_.begin(), x_.end(), out.begin()); }
  [[nodiscard]] double disturbance_scale() const noexcept override { return 1.0; }
  [[nodiscard]] double sample_time_s() const noexcept override { return plant_.sample_time_s; }

  [[nodiscard]] const DiscretePlant& discrete() const noexcept { return plant_; }

  [[nodiscard]] const PlantInputExtras& extras() const noexcept { return extras_; }

private:
  DiscretePlant plant_;
  JointStates x_;
  PlantInputExtras extras_;
};

}  // namespace fsmc
