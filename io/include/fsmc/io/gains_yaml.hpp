// The gains file that `tune` writes and `simulate --gains` (io::load_gains) reads back:
//   controllers:
//     fuzzy:
//       surface: {c0: 12345.678, c1: 201.5}
//       k: 0
//       ...
// with exactly the keys of scenarios/paper.yaml's `controllers:` section, every number in the
// shortest text that reads back to the same double (fsmc::format_number, core/format_number.hpp), so the round trip is exact.
// Units as in the scenario: c0 1/s^2, c1 1/s, k V/(rad/s^2), epsilon V, disturbance_bound rad/s^3,
// phi rad/s^2, input_scale 1/(rad/s^2), output_scale V, kp V/rad, ki V/(rad s), kd V s/rad.
#pragma once

#include <span>
#include <string>

#include "fsmc/core/scenario.hpp"

namespace fsmc::io {

//! The YAML text of the listed controllers (at least one)' gains (each listed kind once, in the order given),
//! preceded by `comment` as `#` lines (one per line of the comment; empty: none). Validates each
//! listed controller's gains first: InputError naming "controllers.<kind>.<key>".
[[nodiscard]] std::string gains_to_yaml(const ControllerGains& gains, std::span<const ControllerKind> kinds,
                                        const std::string& comment = "");

}  // namespace fsmc::io
