// Scenario, gains and plant files. Lengths are in millimetres in the files (the paper's unit, and
// every key that carries one says so: `base_mm`, `start_mm`) and in metres inside. Every key of a
// scenario is required except `plant` (default: the reduced plant of `motor`), `controller_model`
// (default: the plant) and `simulation.initial_error`; unknown keys are errors.
#pragma once

#include <optional>
#include <string>

#include "fsmc/core/scenario.hpp"
#include "fsmc/io/yaml_reader.hpp"

namespace fsmc::io {

//! Reads and validates a whole scenario; InputError "file:line: key: what" on any problem.
[[nodiscard]] Scenario load_scenario(const std::string& file);
[[nodiscard]] Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name);

//! The `motor:` mapping (the paper's parameters, keys as in scenarios/paper.yaml), every key required.
[[nodiscard]] ServoMotorParameters read_motor_section(YamlSection section);

//! Overrides the gains of the controllers the file lists under `controllers:` (each listed one
//! whole). InputError when it lists none, or not the controller `used_for` it is given for.
void load_gains(const std::string& file, ControllerGains& gains, std::optional<ControllerKind> used_for = std::nullopt);

//! The `plant: {a0, a1, a2, b0}` mapping of a file (as `identify` writes it); other top-level keys
//! (what produced the plant) are ignored.
[[nodiscard]] ThirdOrderPlant load_plant(const std::string& file);

}  // namespace fsmc::io
