// The PID baseline: u = -(kp e + ki \int e dt + kd e') with conditional integration (pid.hpp),
// as the toolkit registers it (law.hpp).
#pragma once

#include <array>
#include <tuple>

#include "fsmc/core/law.hpp"
#include "fsmc/core/pid.hpp"

namespace fsmc {

template <>
struct Law<ControllerKind::pid> {
  static constexpr std::string_view name = "pid";
  using Gains = PidGains;
  static constexpr std::array<GainField<Gains>, 3> fields{{
      {"kp", "V/rad", GainRule::non_negative, &Gains::kp},
      {"ki", "V/(rad s)", GainRule::non_negative, &Gains::ki},
      {"kd", "V s/rad", GainRule::non_negative, &Gains::kd},
  }};
  // kp, ki by ratio around the shipped 1500, 30000; kd linear from 0.
  static constexpr std::array<GainBox, 3> boxes{{{"kp", 10.0, 1e5, ParameterScale::log},
                                                 {"ki", 10.0, 1e6, ParameterScale::log},
                                                 {"kd", 0.0, 100.0, ParameterScale::linear}}};
  static constexpr std::string_view colour = "#2ca02c";
  static constexpr std::string_view title = "PID";
  static constexpr bool u_jumps_with_s = false;
  static constexpr std::array<StudyVariant, 0> variants{};
  using Classes = std::tuple<Pid>;

  //! Reports the classic law's S for its error (pid.hpp), so that traces compare like with like.
  [[nodiscard]] static std::unique_ptr<Controller> make(const Scenario& scenario, const Gains& gains);
  [[nodiscard]] static CLawText c_text(const CLawWriter& writer, const Gains& gains);
  [[nodiscard]] static double term_size(const Gains& gains, const TermSizeInput& in, double& integral_bound);
};

}  // namespace fsmc
