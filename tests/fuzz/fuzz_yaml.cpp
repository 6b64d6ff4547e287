// libFuzzer: the YAML readers (yaml_reader.hpp and the scenario and motor files on it) on
// arbitrary bytes. Each must answer with a value or an InputError: a yaml-cpp exception that
// escapes, a crash or a sanitizer report is a finding. An accepted scenario must be valid.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/io/plant_yaml.hpp"
#include "fsmc/io/scenario_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const fsmc::Scenario scenario = fsmc::io::parse_scenario(text, "fuzz.yaml");
    fsmc::validate(scenario);  // what the reader accepted, the core accepts
  } catch (const fsmc::InputError&) {
  }
  try {
    (void)fsmc::io::parse_motor(text, "fuzz.yaml");
  } catch (const fsmc::InputError&) {
  }
  return 0;
}
