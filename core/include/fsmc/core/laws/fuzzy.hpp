// The paper's fuzzy sliding mode, eq. (6): u = u_eq - k S + output_scale U(input_scale S), U the
// diagonal rule base (sliding_mode.hpp), or a user's rule base (rule_base_smc.hpp, `--flc`), as
// the toolkit registers it (law.hpp).
#pragma once

#include <array>
#include <tuple>

#include "fsmc/core/law.hpp"
#include "fsmc/core/sliding_mode.hpp"

namespace fsmc {

template <>
struct Law<ControllerKind::fuzzy> {
  static constexpr std::string_view name = "fuzzy";
  using Gains = FuzzySmcGains;
  static constexpr std::array<GainField<Gains>, 4> fields{{
      {"k", "V/(rad/s^2)", GainRule::non_negative, &Gains::k},
      {"input_scale", "1/(rad/s^2)", GainRule::positive, &Gains::input_scale},
      {"output_scale", "V", GainRule::non_negative, &Gains::output_scale},
      {"spread_alpha", "1", GainRule::positive, &Gains::spread_alpha},
  }};
  // input_scale, output_scale: scale factors, searched by ratio over four decades. spread_alpha:
  // the centres 3 sgn(k)(|k|/3)^alpha; [1/3, 3] goes from centres packed at the ends to centres
  // packed at 0. Beyond alpha ~ 600 the inner centres underflow onto 0 and the rule base refuses
  // them, hence its domain's end.
  static constexpr std::array<GainBox, 6> boxes{{c0_box,
                                                 c1_box,
                                                 k_box,
                                                 {"input_scale", 0.01, 100.0, ParameterScale::log},
                                                 {"output_scale", 0.01, 100.0, ParameterScale::log},
                                                 {"spread_alpha", 1.0 / 3.0, 3.0, ParameterScale::log, 100.0}}};
  static constexpr std::string_view colour = "#1f77b4";
  static constexpr std::string_view title = "fuzzy SMC";
  static constexpr bool u_jumps_with_s = false;
  //! The fuzzy law tuned as the paper means it: its fuzzy term must reach D / b0 + epsilon, as
  //! the switching term of eq. (4) does (the study's tuning says how).
  static constexpr std::array<StudyVariant, 1> variants{{{"fuzzy_paper", "#17becf"}}};
  using Classes = std::tuple<FuzzySmc>;  // a user's rule base runs through the virtual interface

  [[nodiscard]] static std::unique_ptr<Controller> make(const Scenario& scenario, const Gains& gains);
  [[nodiscard]] static CLawText c_text(const CLawWriter& writer, const Gains& gains);
  [[nodiscard]] static double term_size(const Gains& gains, const TermSizeInput& in, double& integral_bound);
};

}  // namespace fsmc
