// The boundary-layer sliding mode: the classic law with sgn(S) replaced by sat(S/phi)
// (sliding_mode.hpp), as the toolkit registers it (law.hpp).
#pragma once

#include <array>
#include <tuple>

#include "fsmc/core/law.hpp"
#include "fsmc/core/sliding_mode.hpp"

namespace fsmc {

template <>
struct Law<ControllerKind::boundary> {
  static constexpr std::string_view name = "boundary";
  using Gains = BoundaryLayerSmcGains;
  static constexpr std::array<GainField<Gains>, 4> fields{{
      {"k", "V/(rad/s^2)", GainRule::non_negative, &Gains::k},
      {"epsilon", "V", GainRule::non_negative, &Gains::epsilon},
      {"disturbance_bound", "rad/s^3", GainRule::non_negative, &Gains::disturbance_bound},
      {"phi", "rad/s^2", GainRule::positive, &Gains::phi},
  }};
  // phi is a scale factor, searched by ratio over four decades.
  static constexpr std::array<GainBox, 5> boxes{
      {c0_box, c1_box, k_box, epsilon_box, {"phi", 0.01, 100.0, ParameterScale::log}}};
  static constexpr std::string_view colour = "#ff7f0e";
  static constexpr std::string_view title = "boundary layer";
  static constexpr bool u_jumps_with_s = false;
  static constexpr std::array<StudyVariant, 0> variants{};
  using Classes = std::tuple<BoundaryLayerSmc>;

  [[nodiscard]] static std::unique_ptr<Controller> make(const Scenario& scenario, const Gains& gains);
  [[nodiscard]] static CLawText c_text(const CLawWriter& writer, const Gains& gains);
  [[nodiscard]] static double term_size(const Gains& gains, const TermSizeInput& in, double& integral_bound);
};

}  // namespace fsmc
