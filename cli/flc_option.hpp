// `--flc FILE` of simulate and tune: a user's rule base (FLL or FIS) as the fuzzy switching law.
#pragma once

#include <memory>
#include <string>

#include "fsmc/core/fuzzy_rule_base.hpp"
#include "fsmc/core/scenario.hpp"

namespace fsmc::cli {

inline constexpr const char* flc_help =
    "Fuzzy rule base (fuzzylite FLL or MATLAB FIS, one input S in rad/s^2, output in V) replacing the "
    "diagonal one: u = u_eq - k S + flc(S); the gains' input_scale, output_scale and spread_alpha are not used";

//! The file's rule base, for the fuzzy controller only; InputError naming the file and line.
[[nodiscard]] std::shared_ptr<const fuzzy::MamdaniRuleBase> load_flc(const std::string& file, ControllerKind kind);

}  // namespace fsmc::cli
