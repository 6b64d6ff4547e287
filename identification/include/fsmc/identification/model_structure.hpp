// What a fit estimates, and how the solver sees it.
//
// The coefficients span orders of magnitude (the paper's servo: b0 ~ 3e3, a2 ~ 5e2, a1 ~ 1.2e5), so
// the solver never works on them directly. Its parameters p are
//   log a1, log a2, log |b0|  (the sign of b0 is kept from the start; a2 only for third order),
//   a0 / a0_scale             (only when a0 is free: a0 may be 0 or negative, so it cannot be a log),
//   offset / u_scale, dead_zone / u_scale  (only when estimated; u_scale the input's spread, V),
//   z0 = (y(0), h y'(0), h^2 y''(0))  (only when the initial state is estimated; all in rad; no
//                             y''(0) below third order, no y(0) for a speed record of an
//                             integrating model, whose angle the record cannot see),
// which makes every Jacobian column a relative sensitivity theta dy/dtheta of one order of
// magnitude, and a standard error of log a1 directly the relative standard error of a1. a1, a2 > 0
// is the servo family (a damped current loop and a speed loop); it also keeps the candidates of the
// fit physically meaningful. The map also carries the chain rule from SI sensitivities (see
// output_sensitivity.hpp) to the solver's parameters.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fsmc/core/plant.hpp"
#include "fsmc/identification/output_sensitivity.hpp"
#include "fsmc/identification/record_simulator.hpp"
#include "fsmc/identification/servo_model.hpp"

namespace fsmc::identification {

enum class A0Mode {
  zero,  //!< a0 = 0: an integrating plant, y the shaft angle (the default)
  free,  //!< a0 estimated too: y a position held by a spring, or a speed
};

}  // namespace fsmc::identification

template <>
struct fsmc::EnumNames<fsmc::identification::A0Mode> {
  using M = fsmc::identification::A0Mode;
  static constexpr std::array<EnumWord<M>, 2> words{{{M::zero, "zero"}, {M::free, "free"}}};
};

namespace fsmc::identification {

struct ModelStructure {
  //! For the third order; the first has a0 = 0 and the second a0 free whatever this says.
  A0Mode a0 = A0Mode::zero;
  //! Estimate x(0) = (y, y', y'') at the first sample; otherwise the plant starts at rest, x(0) = 0.
  bool estimate_initial_state = false;
  ModelOrder order = ModelOrder::third;
  OutputKind output = OutputKind::angle;
  bool estimate_input_offset = false;
  bool estimate_dead_zone = false;

  //! Whether a0 is a parameter of the fit.
  [[nodiscard]] bool estimates_a0() const noexcept {
    return order == ModelOrder::second || (order == ModelOrder::third && a0 == A0Mode::free);
  }
};

class ParameterMap {
public:
  //! For fits of a record sampled at h: `a0_scale` (1/s^n) is the a0 worth one unit of p; the
  //! sign of b0 is fixed to `b0_sign` (+1 or -1); `input_scale` (V) is the offset or dead zone
  //! worth one unit of p.
  ParameterMap(ModelStructure structure, double sample_time_s, double a0_scale, double b0_sign,
               double input_scale = 1.0);

  [[nodiscard]] const ModelStructure& structure() const noexcept { return structure_; }
  //! Number of solver parameters: 2 or 3 + (a0 free) + offset + dead zone + the initial state.
  [[nodiscard]] std::size_t size() const noexcept { return columns_.size(); }
  //! Which sensitivity column (SensitivityColumn, ModelColumn) each solver parameter stands for.
  [[nodiscard]] std::span<const std::size_t> columns() const noexcept { return columns_; }
  //! "a1", "a2", "b0", "a0", "offset", "dead_zone", "y(0)", "y'(0)", "y''(0)": the solver
  //! parameters' quantities, in order.
  [[nodiscard]] std::vector<std::string> names() const;
  //! The position of a column among the parameters, or size() when it is not estimated.
  [[nodiscard]] std::size_t index_of(std::size_t column) const noexcept;

  //! p for a model and an initial state (SI). Requires a1 > 0 (and a2 > 0 for third order), b0 of
  //! the map's sign, and the model's order to be the structure's.
  [[nodiscard]] std::vector<double> parameters_of(const ServoModel& model, const Eigen::Vector3d& x0) const;
  //! The model and the initial state (SI) of p; what is not estimated is 0. The delay is left as
  //! it was in `model`.
  void to_servo_model(std::span<const double> p, ServoModel& model, Eigen::Vector3d& x0) const;
  //! The third-order forms of the same, for a third-order structure.
  [[nodiscard]] std::vector<double> to_parameters(const ThirdOrderPlant& plant, const Eigen::Vector3d& x0) const;
  void to_model(std::span<const double> p, ThirdOrderPlant& plant, Eigen::Vector3d& x0) const;
  //! d theta_i / d p_i for each solver parameter at p (the map is diagonal): theta for a logarithm,
  //! a0_scale for a0, input_scale for the offset and the dead zone, 1/h^j for z0_j.
  void chain_factors(std::span<const double> p, std::span<double> factors) const;

private:
  ModelStructure structure_;
  double h_;
  double a0_scale_;
  double b0_sign_;
  double input_scale_;
  std::vector<std::size_t> columns_;
};

}  // namespace fsmc::identification
