// Plant files: what plant_to_yaml writes, load_plant reads back bit for bit, and the rest of the
// record (standard errors, correlation, provenance) is valid YAML with the values written. Motor
// files: the paper's scenario is one, extras are optional, and every error names file and line.
#include "fsmc/io/plant_yaml.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>

#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/io/text_file.hpp"
#include "support/input_error.hpp"

namespace fsmc::io {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using test::input_error_of;

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("fsmc-plant-yaml-" + std::to_string(::getpid()) + "-" + name);
}

PlantRecord full_record() {
  return {.comment = "fuzzysmc identify --data step.csv\nsecond line",
          .plant = {.a0 = 0.0, .a1 = 121076.01054457693, .a2 = 476.67448527495435, .b0 = 3007.4769748187191},
          .sections = {{.key = "standard_errors", .values = {{"a0", 0.0}, {"a1", 412.5}, {"a2", 1.0 / 3.0}, {"b0", 1e-300}}},
                       {.key = "fit", .values = {{"fit_percent", 99.987654321}, {"samples", 1001}}}},
          .correlation_names = {"a1", "a2", "b0"},
          .correlation = {{1.0, 0.25, -0.5}, {0.25, 1.0, 0.125}, {-0.5, 0.125, 1.0}},
          .provenance = {{"tool", "fuzzysmc identify"}, {"data", R"(a "quoted" \ path: with colon)"}}};
}

TEST(PlantYaml, LoadPlantReadsBackExactlyWhatWasWritten) {
  const PlantRecord record = full_record();
  const fs::path file = scratch("model.yaml");
  std::ofstream(file) << plant_to_yaml(record);
  const ThirdOrderPlant back = load_plant(file.string());
  EXPECT_EQ(back.a0, record.plant.a0);
  EXPECT_EQ(back.a1, record.plant.a1);
  EXPECT_EQ(back.a2, record.plant.a2);
  EXPECT_EQ(back.b0, record.plant.b0);
  fs::remove(file);
}

TEST(PlantYaml, TheRestOfTheRecordIsYamlWithTheValuesWritten) {
  const PlantRecord record = full_record();
  const std::string text = plant_to_yaml(record);
  EXPECT_THAT(text, testing::StartsWith("# fuzzysmc identify --data step.csv\n# second line\nplant: {"));
  const YAML::Node root = YAML::Load(text);
  EXPECT_EQ(root["standard_errors"]["a2"].as<double>(), 1.0 / 3.0);
  EXPECT_EQ(root["standard_errors"]["b0"].as<double>(), 1e-300);
  EXPECT_EQ(root["fit"]["samples"].as<double>(), 1001.0);
  EXPECT_EQ(root["correlation"]["names"][2].as<std::string>(), "b0");
  EXPECT_EQ(root["correlation"]["matrix"][0][2].as<double>(), -0.5);
  EXPECT_EQ(root["correlation"]["matrix"].size(), 3u);
  EXPECT_EQ(root["provenance"]["data"].as<std::string>(), record.provenance[1].second);
}

TEST(PlantYaml, AMinimalRecordIsJustThePlant) {
  const std::string text = plant_to_yaml({.plant = {.a1 = 2.0, .a2 = 3.0, .b0 = 4.0}});
  EXPECT_EQ(text, "plant: {a0: 0, a1: 2, a2: 3, b0: 4}\n");
}

TEST(PlantYaml, RefusesWhatCouldNotBeReadBack) {
  PlantRecord bad = full_record();
  bad.plant.b0 = 0.0;
  EXPECT_THAT(input_error_of([&] { (void)plant_to_yaml(bad); }), HasSubstr("plant.b0"));
  bad = full_record();
  bad.sections.push_back({.key = "fit"});
  EXPECT_THAT(input_error_of([&] { (void)plant_to_yaml(bad); }), HasSubstr("section 'fit' repeats"));
  bad = full_record();
  bad.sections.push_back({.key = "plant"});
  EXPECT_THAT(input_error_of([&] { (void)plant_to_yaml(bad); }), HasSubstr("section 'plant' repeats"));
  bad = full_record();
  bad.sections[0].values.emplace_back("a1", 1.0);
  EXPECT_THAT(input_error_of([&] { (void)plant_to_yaml(bad); }), HasSubstr("key 'a1' repeats"));
  bad = full_record();
  bad.sections[0].values.emplace_back("not: a key", 1.0);
  EXPECT_THAT(input_error_of([&] { (void)plant_to_yaml(bad); }), HasSubstr("expected a plain key"));
  bad = full_record();
  bad.correlation.pop_back();
  EXPECT_THAT(input_error_of([&] { (void)plant_to_yaml(bad); }), HasSubstr("correlation: expected 3 rows"));
  bad = full_record();
  bad.correlation[1].pop_back();
  EXPECT_THAT(input_error_of([&] { (void)plant_to_yaml(bad); }), HasSubstr("rows of 3 values"));
}

// Issue 11, finding 3: a failed fit wrote `fit_percent: -nan` and `a1: inf`, which YAML reads
// as text. A NaN is never written; an infinite standard error (undetermined) is YAML's `.inf`.
TEST(PlantYaml, WritesNoNaNAndInfinityAsYamlReadsIt) {
  PlantRecord record = full_record();
  record.sections[0].values[1].second = std::numeric_limits<double>::infinity();
  record.correlation[0][1] = std::numeric_limits<double>::quiet_NaN();  // the correlation of a fixed quantity
  const YAML::Node root = YAML::Load(plant_to_yaml(record));
  EXPECT_EQ(root["standard_errors"]["a1"].as<double>(), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(root["correlation"]["matrix"][0][1].as<double>()));
  record.sections[1].values[0].second = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(input_error_of([&] { (void)plant_to_yaml(record); }), HasSubstr("fit.fit_percent: expected a number, got nan"));
}

TEST(MotorYaml, ThePaperScenarioIsAMotorFile) {
  const MotorModel m = load_motor("scenarios/paper.yaml");
  const ServoMotorParameters paper;
  EXPECT_EQ(m.parameters.k_pre, paper.k_pre);
  EXPECT_EQ(m.parameters.l_p, paper.l_p);
  EXPECT_EQ(m.parameters.j_load, paper.j_load);
  EXPECT_EQ(m.parameters.k_e, paper.k_e);
  EXPECT_FALSE(m.extras.voltage_limit_v.has_value());
  EXPECT_EQ(m.extras.viscous_friction, 0.0);
}

const std::string motor_text =
    "motor: {k_pre: 88, k_i: 2.2, k_a: 6, k_tp: 3.41, l_p: 0.03837, r_p: 5.09, j_motor: 0.39,\n"
    "        gear_ratio: 40, j_load: 0.1, k_v: 1.0, k_e: 3.41}\n";

TEST(MotorYaml, ExtrasAreOptionalKeyByKey) {
  const MotorModel m = parse_motor(motor_text + "motor_extras:\n  voltage_limit_v: 300\n  coulomb_friction: 0.5\n", "m.yaml");
  EXPECT_EQ(m.extras.voltage_limit_v.value_or(0.0), 300.0);
  EXPECT_EQ(m.extras.coulomb_friction, 0.5);
  EXPECT_EQ(m.extras.viscous_friction, 0.0);
  EXPECT_EQ(m.extras.coulomb_smoothing, MotorExtras{}.coulomb_smoothing);
}

TEST(MotorYaml, ErrorsNameTheFileTheLineAndTheKey) {
  EXPECT_THAT(input_error_of([&] { (void)parse_motor(motor_text + "motor_extras:\n  viscous: 1\n", "m.yaml"); }),
              ContainsRegex(R"(^m\.yaml:4: motor_extras\.viscous: unknown key)"));
  EXPECT_THAT(input_error_of([&] { (void)parse_motor(motor_text + "motor_extras: {voltage_limit_v: -3}\n", "m.yaml"); }),
              ContainsRegex(R"(^m\.yaml:3: motor_extras\.voltage_limit_v: expected a finite number > 0)"));
  EXPECT_THAT(input_error_of([] { (void)parse_motor("plant: {a0: 0}\n", "m.yaml"); }),
              ContainsRegex(R"(^m\.yaml:1: motor: missing key)"));
  std::string no_lp = motor_text;
  no_lp.replace(no_lp.find("l_p: 0.03837, "), 14, "");
  EXPECT_THAT(input_error_of([&] { (void)parse_motor(no_lp, "m.yaml"); }), HasSubstr("motor.l_p: missing key"));
  EXPECT_THAT(input_error_of([] { (void)load_motor("no/such/motor.yaml"); }), HasSubstr("no/such/motor.yaml"));
}

}  // namespace
}  // namespace fsmc::io
