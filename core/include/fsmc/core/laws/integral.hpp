// Integral sliding mode: the boundary-layer law on S + ci \int e dt (integral_smc.hpp), as the
// toolkit registers it (law.hpp).
#pragma once

#include <array>
#include <tuple>

#include "fsmc/core/integral_smc.hpp"
#include "fsmc/core/law.hpp"

namespace fsmc {

template <>
struct Law<ControllerKind::integral> {
  static constexpr std::string_view name = "integral";
  using Gains = IntegralSmcGains;
  static constexpr std::array<GainField<Gains>, 5> fields{{
      {"ci", "1/s^3", GainRule::non_negative, &Gains::ci},
      {"k", "V/(rad/s^2)", GainRule::non_negative, &Gains::k},
      {"epsilon", "V", GainRule::non_negative, &Gains::epsilon},
      {"disturbance_bound", "rad/s^3", GainRule::non_negative, &Gains::disturbance_bound},
      {"phi", "rad/s^2", GainRule::positive, &Gains::phi},
  }};
  // ci by ratio over five decades: at the low end the integral pole (~ -ci/c0) is slower than
  // any move, at the high end c1 c0 > ci fails for most of the surface's box and the sliding
  // dynamics diverge, which the objective must cope with as with c1's high end. phi as the
  // boundary law's.
  static constexpr std::array<GainBox, 6> boxes{{c0_box,
                                                 c1_box,
                                                 {"ci", 1e2, 1e7, ParameterScale::log},
                                                 k_box,
                                                 epsilon_box,
                                                 {"phi", 0.01, 100.0, ParameterScale::log}}};
  static constexpr std::string_view colour = "#8c564b";
  static constexpr std::string_view title = "integral SMC";
  static constexpr bool u_jumps_with_s = false;
  static constexpr std::array<StudyVariant, 0> variants{};
  using Classes = std::tuple<IntegralSmc>;

  [[nodiscard]] static std::unique_ptr<Controller> make(const Scenario& scenario, const Gains& gains);
  [[nodiscard]] static CLawText c_text(const CLawWriter& writer, const Gains& gains);
  [[nodiscard]] static double term_size(const Gains& gains, const TermSizeInput& in, double& integral_bound);
};

}  // namespace fsmc
