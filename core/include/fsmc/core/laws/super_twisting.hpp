// Levant's super-twisting sliding mode: u = u_eq - k1 |S|^(1/2) sgn(S) + v, v' = -k2 sgn(S)
// (super_twisting.hpp), as the toolkit registers it (law.hpp).
#pragma once

#include <array>
#include <tuple>

#include "fsmc/core/law.hpp"
#include "fsmc/core/super_twisting.hpp"

namespace fsmc {

template <>
struct Law<ControllerKind::super_twisting> {
  static constexpr std::string_view name = "super_twisting";
  using Gains = SuperTwistingSmcGains;
  static constexpr std::array<GainField<Gains>, 2> fields{{
      {"k1", "V/(rad/s^2)^(1/2)", GainRule::non_negative, &Gains::k1},
      {"k2", "V/s", GainRule::non_negative, &Gains::k2},
  }};
  // By ratio over four decades around the shipped 0.3, 20. The classic conditions
  // (b0 k2 > |d'|, b0 k1 >= 1.5 sqrt(b0 k2)) for the paper's disturbance ask k2 of ~10 V/s and k1
  // of ~0.1; both ends of the box break them, one by too little gain, the other by a v' that the
  // 1 kHz loop turns into chattering.
  static constexpr std::array<GainBox, 4> boxes{
      {c0_box, c1_box, {"k1", 3e-3, 30.0, ParameterScale::log}, {"k2", 0.2, 2000.0, ParameterScale::log}}};
  static constexpr std::string_view colour = "#9467bd";
  static constexpr std::string_view title = "super-twisting";
  static constexpr bool u_jumps_with_s = false;
  static constexpr std::array<StudyVariant, 0> variants{};
  using Classes = std::tuple<SuperTwistingSmc>;

  [[nodiscard]] static std::unique_ptr<Controller> make(const Scenario& scenario, const Gains& gains);
  [[nodiscard]] static CLawText c_text(const CLawWriter& writer, const Gains& gains);
  [[nodiscard]] static double term_size(const Gains& gains, const TermSizeInput& in, double& integral_bound);
};

}  // namespace fsmc
