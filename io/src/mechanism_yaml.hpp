// The scenario's mechanism and motion from YAML (scenario_yaml.cpp reads the rest).
//   mechanism: {kind: axes, count: 2}                the kind's word, then its own keys
//   mechanism: {kind: planar_3rrr, legs: [...]}      the paper's robot, any geometry
//   geometry: {legs: [...]}                          the same robot, as scenarios said it before kinds
//   motion: {start_mm: [x, y], end_mm: [x, y], ...}  the end point's move
//   motion: {start: [..], end: [..], ...}            every axis's move, one value per axis
//   motion: {file: ref.csv, columns: ..., units: ..., quantum: ...}
//                                                    a recorded reference (reference_csv.hpp)
#pragma once

#include "fsmc/core/mechanism_registry.hpp"
#include "fsmc/core/motion.hpp"
#include "fsmc/io/yaml_reader.hpp"

namespace fsmc::io {

//! From `mechanism:` or `geometry:` (one of the two; neither: the paper's robot).
[[nodiscard]] MechanismSpec read_mechanism(YamlSection& root);

//! The motion of a scenario whose mechanism is `spec` (which says how many columns a record has,
//! and whether they are the end point's).
[[nodiscard]] Motion read_motion(YamlSection section, const MechanismSpec& spec);

}  // namespace fsmc::io
