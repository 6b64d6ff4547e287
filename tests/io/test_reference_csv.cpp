// A recorded reference read from CSV (reference_csv.hpp) and from a scenario's motion: the units
// and names of the record reader, checked against the closed form the test wrote the file from.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <string>

#include "fsmc/core/mechanism_registry.hpp"
#include "fsmc/core/scenario.hpp"
#include "fsmc/io/reference_csv.hpp"
#include "fsmc/io/scenario_yaml.hpp"
#include "fsmc/io/text_file.hpp"
#include "support/input_error.hpp"
#include "support/scratch_folder.hpp"

namespace fsmc::io {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;

constexpr double pi = 3.14159265358979323846;

//! The minimum-jerk move from a to b in T: the quintic a + (b - a)(10 s^3 - 15 s^4 + 6 s^5).
std::array<double, 4> move(double a, double b, double duration, double t) {
  const double s = t / duration, d = b - a, T = duration;
  return {a + d * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5)),
          d / T * (30 * s * s - 60 * std::pow(s, 3) + 30 * std::pow(s, 4)),
          d / (T * T) * (60 * s - 180 * s * s + 120 * std::pow(s, 3)),
          d / (T * T * T) * (60 - 360 * s + 360 * s * s)};
}

//! A header and rows of t (in `t_scale` per s) and the columns' moves (in `y_scale` per SI unit).
std::string csv(const std::string& header, const std::vector<std::array<double, 2>>& moves, double t_scale,
                double y_scale, double duration = 1.0, double h = 1e-3) {
  std::string text = header + "\n";
  char line[64];
  for (std::size_t k = 0; static_cast<double>(k) * h <= duration + 1e-12; ++k) {
    const double t = static_cast<double>(k) * h;
    std::snprintf(line, sizeof line, "%.17g", t * t_scale);
    text += line;
    for (const auto& m : moves) {
      std::snprintf(line, sizeof line, ",%.17g", move(m[0], m[1], duration, t)[0] * y_scale);
      text += line;
    }
    text += "\n";
  }
  return text;
}

TEST(ReferenceCsv, ReadsOneAxisInTheRecordReadersNamesAndUnits) {
  // A logger's columns in ms and degrees, named by the user as the record reader names them.
  const std::string text = csv("time_ms,position_deg", {{10.0, 55.0}}, 1e3, 1.0);
  const RecordedMotion motion =
      parse_reference_csv(text, "ref.csv", 1, false, {.columns = "t=time_ms,y=position_deg", .units = "t=ms,y=deg"});
  ASSERT_EQ(motion.curve->dimension(), 1U);
  EXPECT_FALSE(motion.task_space);
  EXPECT_EQ(motion.source, "ref.csv");
  EXPECT_NEAR(motion.total_time_s(), 1.0, 1e-12);
  for (const double t : {0.0, 0.2345, 0.5, 0.9}) {
    std::array<Taylor<3>, 1> s;
    motion.curve->series(t, s);
    const std::array<double, 4> truth = move(10.0 * pi / 180, 55.0 * pi / 180, 1.0, t);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(s[0].derivative(k), truth[static_cast<std::size_t>(k)], 1e-6 * 60.0) << "t " << t << " k " << k;
  }
}

TEST(ReferenceCsv, ReadsAxisByAxisWithOneUnitForEveryValueColumn) {
  const std::string text = csv("t,y1,y2", {{0.0, 100.0}, {50.0, -20.0}}, 1.0, 1.0);  // mm
  const RecordedMotion motion = parse_reference_csv(text, "gantry.csv", 2, false, {.units = "y=mm"});
  std::array<Taylor<3>, 2> s;
  motion.curve->series(0.5, s);
  EXPECT_NEAR(s[0].value(), 0.05, 1e-12);
  EXPECT_NEAR(s[1].value(), 0.015, 1e-12);
  EXPECT_NEAR(s[0].derivative(1), move(0.0, 0.1, 1.0, 0.5)[1], 1e-9);
}

TEST(ReferenceCsv, ReadsTheEndPointsPathInMetresOrMillimetres) {
  const std::string text = csv("t_s,x,y", {{250.0, 300.0}, {250.0, 280.0}}, 1.0, 1.0);
  const RecordedMotion motion = parse_reference_csv(text, "path.csv", 3, true, {.units = "x=mm,y=mm"});
  EXPECT_TRUE(motion.task_space);
  ASSERT_EQ(motion.curve->dimension(), 2U);
  std::array<Taylor<3>, 2> s;
  motion.curve->series(1.0, s);
  EXPECT_NEAR(s[0].value(), 0.300, 1e-12);
  EXPECT_NEAR(s[1].value(), 0.280, 1e-12);
  EXPECT_THAT(input_error_of([&] { (void)parse_reference_csv(text, "path.csv", 3, true, {.units = "x=deg"}); }),
              HasSubstr("motion.units: x: expected a length (m, mm, um), got 'deg'"));
}

TEST(ReferenceCsv, TheQuantumIsInTheRecordsOwnUnits) {
  // One count of a 4096-count encoder: sigma = (2 pi / 4096) / sqrt(12) rad.
  std::string text = "t,y\n";
  for (int k = 0; k <= 1000; ++k)
    text += std::to_string(k * 1e-3) + "," + std::to_string(std::round(4096.0 * move(0.0, 0.5, 1.0, k * 1e-3)[0])) + "\n";
  const RecordedMotion motion = parse_reference_csv(text, "enc.csv", 1, false, {.units = "y=counts:4096", .quantum = 1.0});
  EXPECT_DOUBLE_EQ(motion.curve->fits()[0].tolerance, 2.0 * pi / 4096.0 / std::sqrt(12.0));
  EXPECT_NEAR(motion.curve->fits()[0].rms_residual, 2.0 * pi / 4096.0 / std::sqrt(12.0), 1e-3 * 2.0 * pi / 4096.0);
}

TEST(ReferenceCsv, EveryProblemIsOneLineNamingTheFileAndTheLine) {
  const std::string good = csv("t,y", {{0.0, 1.0}}, 1.0, 1.0, 0.01);
  EXPECT_THAT(input_error_of([&] { (void)parse_reference_csv(good, "r.csv", 2, false); }),
              HasSubstr("r.csv:1: header: missing column 'y1'"));
  EXPECT_THAT(input_error_of([&] { (void)parse_reference_csv(good, "r.csv", 2, false); }),
              HasSubstr("(motion.columns t=NAME,y1=NAME,y2=NAME maps other names, 1=t,2=y1,3=y2 numbers them)"));
  EXPECT_THAT(input_error_of([&] { (void)parse_reference_csv("t,y\n0,0\n0.1,1\n0.2,2\n", "r.csv", 1, false); }),
              HasSubstr("r.csv:4: 3 samples; a reference smooth to y''' needs at least 6"));
  EXPECT_THAT(input_error_of([&] {
                (void)parse_reference_csv("t,y\n0,0\n0.1,1\n0.1,2\n0.3,3\n0.4,4\n0.5,5\n0.6,6\n", "r.csv", 1, false);
              }),
              HasSubstr("r.csv:4: column 't' (field 1): time does not increase (0.1 s, then 0.1 s)"));
  EXPECT_THAT(input_error_of([&] { (void)parse_reference_csv("t,y\n0,0\n0.1,x\n", "r.csv", 1, false); }),
              HasSubstr("r.csv:3: column 'y' (field 2): expected a number, got 'x'"));
  EXPECT_THAT(input_error_of([&] { (void)parse_reference_csv(good, "r.csv", 1, false, {.units = "z=mm"}); }),
              HasSubstr("motion.units: unknown column 'z' (expected t or y)"));
  EXPECT_THAT(input_error_of([&] { (void)parse_reference_csv(good, "r.csv", 2, false, {.columns = "y=a"}); }),
              HasSubstr("motion.columns: 'y' stands for 2 columns; name each"));
  EXPECT_THAT(input_error_of([&] { (void)parse_reference_csv(good, "r.csv", 1, false, {.quantum = -1.0}); }),
              HasSubstr("motion.quantum: expected a finite number >= 0, got -1"));
}

TEST(ReferenceCsv, AScenarioReadsItsRecordFromItsOwnFolder) {
  const test::ScratchFolder folder("reference-scenario");
  std::ofstream(folder / "gantry-reference.csv") << csv("t,y1,y2", {{0.0, 100.0}, {0.0, 50.0}}, 1.0, 1.0, 2.0);
  std::string yaml = read_text_file(std::string(FSMC_SOURCE_DIR) + "/scenarios/one-axis.yaml");
  yaml.replace(yaml.find("count: 1"), 8, "count: 2");
  const auto motion_at = yaml.find("motion:");
  const auto motion_end = yaml.find("\n\n", motion_at);
  yaml.replace(motion_at, motion_end - motion_at,
               "motion: {file: gantry-reference.csv, units: \"y=mm\"}");
  std::ofstream(folder / "gantry.yaml") << yaml;
  const Scenario scenario = load_scenario((folder / "gantry.yaml").string());
  const auto* recorded = std::get_if<RecordedMotion>(&scenario.motion);
  ASSERT_NE(recorded, nullptr);
  const ReferenceTable references = make_mechanism(scenario.mechanism)->references(scenario.motion, 1e-3);
  ASSERT_EQ(references.legs.size(), 2U);
  EXPECT_NEAR(references.legs[0][1000].position, 0.05, 1e-12);
  EXPECT_NEAR(references.legs[1][1000].velocity, move(0.0, 0.05, 2.0, 1.0)[1], 1e-9);

  std::string bad_unit = yaml;
  bad_unit.replace(bad_unit.find("y=mm"), 4, "y=parsec");
  std::ofstream(folder / "gantry.yaml", std::ios::trunc) << bad_unit;
  EXPECT_THAT(input_error_of([&] { (void)load_scenario((folder / "gantry.yaml").string()); }),
              ::testing::ContainsRegex("gantry.yaml:[0-9]+: motion.units: y: expected an angle"));

  yaml.replace(yaml.find("gantry-reference.csv"), 20, "missing.csv");
  std::ofstream(folder / "gantry.yaml", std::ios::trunc) << yaml;
  EXPECT_THAT(input_error_of([&] { (void)load_scenario((folder / "gantry.yaml").string()); }),
              HasSubstr("motion.file: no file '"));
}

}  // namespace
}  // namespace fsmc::io
