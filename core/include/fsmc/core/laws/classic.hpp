// The classic sliding mode, eq. (4) of the paper: u = u_eq - K S - (epsilon + D/b0) sgn(S)
// (sliding_mode.hpp), as the toolkit registers it (law.hpp).
#pragma once

#include <array>
#include <tuple>

#include "fsmc/core/law.hpp"
#include "fsmc/core/sliding_mode.hpp"

namespace fsmc {

template <>
struct Law<ControllerKind::classic> {
  static constexpr std::string_view name = "classic";
  using Gains = ClassicSmcGains;
  static constexpr std::array<GainField<Gains>, 3> fields{{
      {"k", "V/(rad/s^2)", GainRule::non_negative, &Gains::k},
      {"epsilon", "V", GainRule::non_negative, &Gains::epsilon},
      {"disturbance_bound", "rad/s^3", GainRule::non_negative, &Gains::disturbance_bound},
  }};
  static constexpr std::array<GainBox, 4> boxes{{c0_box, c1_box, k_box, epsilon_box}};
  static constexpr std::string_view colour = "#d62728";
  static constexpr std::string_view title = "classic SMC";
  static constexpr bool u_jumps_with_s = true;
  static constexpr std::array<StudyVariant, 0> variants{};
  using Classes = std::tuple<ClassicSmc>;

  [[nodiscard]] static std::unique_ptr<Controller> make(const Scenario& scenario, const Gains& gains);
  [[nodiscard]] static CLawText c_text(const CLawWriter& writer, const Gains& gains);
  [[nodiscard]] static double term_size(const Gains& gains, const TermSizeInput& in, double& integral_bound);
};

}  // namespace fsmc
