// The gains file that `tune` writes and `simulate --gains` (io::load_gains) reads back:
//   controllers:
//     fuzzy:
//       surface: {c0: 12345.678, c1: 201.5}
//       k: 0
//       ...
// with exactly the keys of scenarios/paper.yaml's `controllers:` section, every number in the
// shortest text that reads back to the same double (fsmc::format_number, core/format_number.hpp), so the round trip is exact.
// The keys, their order, units and the values each accepts are the tables of core/gain_fields.hpp,
// which the reader (scenario_yaml.hpp) follows too.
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
