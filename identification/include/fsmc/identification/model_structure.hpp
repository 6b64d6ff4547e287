// What a fit estimates, and how the solver sees it.
//
// The coefficients span orders of magnitude (the paper's servo: b0 ~ 3e3, a2 ~ 5e2, a1 ~ 1.2e5), so
// the solver never works on them directly. Its parameters p are
//   log a1, log a2, log |b0|  (the sign of b0 is kept from the start),
//   a0 / a0_scale             (only when a0 is free: a0 may be 0 or negative, so it cannot be a log),
//   z0 = (y(0), h y'(0), h^2 y''(0))  (only when the initial state is estimated; all three in rad),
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

namespace fsmc {

enum class A0Mode {
  zero,  //!< a0 = 0: an integrating plant, y the shaft angle (the default)
  free,  //!< a0 estimated too: y a position held by a spring, or a speed
};

//! "zero" or "free".
[[nodiscard]] std::string_view to_string(A0Mode mode);
//! The mode named `text`; InputError naming `field` for anything else.
[[nodiscard]] A0Mode parse_a0_mode(std::string_view text, const std::string& field = "a0");

struct ModelStructure {
  A0Mode a0 = A0Mode::zero;
  //! Estimate x(0) = (y, y', y'') at the first sample; otherwise the plant starts at rest, x(0) = 0.
  bool estimate_initial_state = false;
};

class ParameterMap {
public:
  //! For fits of a record sampled at h: `a0_scale` (1/s^3) is the a0 worth one unit of p; the
  //! sign of b0 is fixed to `b0_sign` (+1 or -1).
  ParameterMap(ModelStructure structure, double sample_time_s, double a0_scale, double b0_sign);

  [[nodiscard]] const ModelStructure& structure() const noexcept { return structure_; }
  //! Number of solver parameters: 3 + (a0 free) + 3 (initial state estimated).
  [[nodiscard]] std::size_t size() const noexcept { return columns_.size(); }
  //! Which sensitivity column (SensitivityColumn) each solver parameter stands for.
  [[nodiscard]] std::span<const std::size_t> columns() const noexcept { return columns_; }
  //! "a1", "a2", "b0", "a0", "y(0)", "y'(0)", "y''(0)": the solver parameters' quantities, in order.
  [[nodiscard]] std::vector<std::string> names() const;

  //! p for a plant and an initial state (SI). Requires a1, a2 > 0 and b0 of the map's sign.
  [[nodiscard]] std::vector<double> to_parameters(const ThirdOrderPlant& plant, const Eigen::Vector3d& x0) const;
  //! The plant and the initial state (SI) of p; a0 = 0 and x0 = 0 when they are not estimated.
  void to_model(std::span<const double> p, ThirdOrderPlant& plant, Eigen::Vector3d& x0) const;
  //! d theta_i / d p_i for each solver parameter at p (the map is diagonal): theta for a logarithm,
  //! a0_scale for a0, 1/h^j for z0_j.
  void chain_factors(std::span<const double> p, std::span<double> factors) const;

private:
  ModelStructure structure_;
  double h_;
  double a0_scale_;
  double b0_sign_;
  std::vector<std::size_t> columns_;
};

}  // namespace fsmc
