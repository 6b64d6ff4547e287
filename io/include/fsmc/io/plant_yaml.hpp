// Plant model files: the plant YAML that `identify` writes and `simulate --plant` / `tune --plant`
// read back (io::load_plant, scenario_yaml.hpp), and the motor file `identify --motor` reads.
//
// A plant file is the `plant: {a0, a1, a2, b0}` mapping that load_plant reads, followed by what
// the reader may want to know and load_plant ignores: flat sections of numbers (standard errors,
// identifiable combinations, fit figures), the correlation matrix, and the provenance (which data,
// which options, which tool). Numbers are written in the shortest text that reads back to the same
// double (fsmc::format_number, core/format_number.hpp), so the round trip is exact:
//   # fuzzysmc identify --data step.csv
//   plant: {a0: 0, a1: 121076.01, a2: 476.67449, b0: 3007.477}
//   standard_errors: {a0: 0, a1: 412.5, a2: 1.79, b0: 10.3}
//   correlation:
//     names: [a1, a2, b0]
//     matrix:
//       - [1, 0.998, 1]
//   provenance: {tool: "fuzzysmc identify", data: "step.csv"}
//
// A motor file has the `motor:` mapping with exactly the keys of scenarios/paper.yaml's (k_pre,
// k_i, k_a, k_tp, l_p, r_p, j_motor, gear_ratio, j_load, k_v, k_e) and optionally a
// `motor_extras:` mapping (voltage_limit_v, viscous_friction, coulomb_friction,
// coulomb_smoothing; SI, motor side); other top-level keys are ignored, so a scenario file is a
// motor file too.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fsmc/core/plant.hpp"
#include "fsmc/core/servo_motor.hpp"

namespace fsmc::io {

//! A flat mapping of numbers, written `key: {name: value, ...}`.
struct NumberSection {
  std::string key;
  std::vector<std::pair<std::string, double>> values;
};

struct PlantRecord {
  std::string comment;  //!< written as '#' lines first (one per line); empty: none
  ThirdOrderPlant plant;
  std::vector<NumberSection> sections;  //!< after `plant:`, in order; keys must not repeat
  //! Written as `correlation: {names, matrix}` when not empty; a square matrix of names.size().
  std::vector<std::string> correlation_names;
  std::vector<std::vector<double>> correlation;
  //! Written as `provenance: {key: "text", ...}` when not empty.
  std::vector<std::pair<std::string, std::string>> provenance;
};

//! The YAML text of the record. InputError naming the field when the plant is invalid (see
//! fsmc::validate), a key is empty, repeated or not a plain identifier, or the correlation is not
//! square of the names' size.
[[nodiscard]] std::string plant_to_yaml(const PlantRecord& record);

struct MotorModel {
  ServoMotorParameters parameters;
  MotorExtras extras;
};

//! Reads `motor:` (every key required) and the optional `motor_extras:` (every key optional) of
//! `file`; InputError "file:line: key: what" on any problem, unknown keys included.
[[nodiscard]] MotorModel load_motor(const std::string& file);
[[nodiscard]] MotorModel parse_motor(const std::string& yaml_text, const std::string& source_name);

}  // namespace fsmc::io
