#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <utility>

#include "fsmc/io/results.hpp"

namespace fsmc::io {
namespace {

Trace small_trace() {
  Trace t;
  t.legs.resize(3);
  t.sample_time_s = 0.5;
  ReferenceTable references{.sample_time_s = 0.5, .time_s = {0.0, 0.5}};
  references.task_position_m = {Vec2(0.25, 0.25), Vec2(0.26, 0.27)};
  t.references = std::make_shared<const ReferenceTable>(std::move(references));
  for (int leg = 0; leg < 3; ++leg) {
    t.legs[leg].reference = {0.1 * leg, 0.2};
    t.legs[leg].position = {0.1 * leg, 0.25};
    t.legs[leg].error = {0.0, 0.05};
    t.legs[leg].surface = {0.0, 1.5};
    t.legs[leg].u = {0.0, -2.0};
  }
  t.task_actual_m = {Vec2(0.25, 0.25), Vec2(0.261, 0.27)};
  return t;
}

TEST(TraceCsv, HasOneRowPerSampleAndLegWithTaskSpaceInMillimetres) {
  const std::string csv = trace_to_csv(small_trace());
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,leg,theta_d_rad,theta_rad,e_rad,s,u_v,x_d_mm,y_d_mm,x_mm,y_mm");
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0], "0,1,0,0,0,0,0,250,250,250,250");
  EXPECT_EQ(rows[5], "0.5,3,0.2,0.25,0.05,1.5,-2,260,270,261,270");
}

TEST(MetricsJson, HoldsEveryMetricOfEveryLegAndTheTaskSpace) {
  Metrics m;
  m.legs.resize(3);
  for (int i = 0; i < 3; ++i) {
    m.legs[i].error = {.iae = 1.0 + i, .ise = 2, .itae = 3, .rms = 4, .max_abs_error = 5};
    m.legs[i].chattering = 6;
    m.legs[i].energy = 7;
    m.legs[i].peak_u = 8;
    m.legs[i].saturated_fraction = 0.5;
  }
  m.task_mm = {.iae = 9, .ise = 10, .itae = 11, .rms = 12, .max_abs_error = 13};
  const nlohmann::json j = to_json(m);
  ASSERT_EQ(j["legs"].size(), 3u);
  EXPECT_EQ(j["legs"][2]["leg"], 3);
  EXPECT_EQ(j["legs"][2]["iae"], 3.0);
  for (const char* key : {"iae", "ise", "itae", "rms", "max_abs_error", "chattering", "energy", "peak_u", "saturated_fraction"})
    EXPECT_TRUE(j["legs"][0].contains(key)) << key;
  EXPECT_EQ(j["task_space_mm"]["max_abs_error"], 13.0);
  EXPECT_FALSE(j["task_space_mm"].contains("chattering"));
  for (const char* key : {"max_leg_mismatch_mm", "unconverged_end_points", "internal_torque_rms_n_m", "internal_joule_j"})
    EXPECT_TRUE(j.contains(key)) << key;
}

// Round trip: the text of a plant reads back to the same four doubles (awkward ones included).
TEST(PlantJson, ReadsBackToTheSameCoefficients) {
  const ThirdOrderPlant p{.a0 = 0.0, .a1 = 1.0 / 3.0, .a2 = 474.51234567890123, .b0 = 1e-300};
  const nlohmann::json j = nlohmann::json::parse(to_json(p).dump());
  ASSERT_EQ(j.size(), 4u);
  EXPECT_EQ(j["a0"].get<double>(), p.a0);
  EXPECT_EQ(j["a1"].get<double>(), p.a1);
  EXPECT_EQ(j["a2"].get<double>(), p.a2);
  EXPECT_EQ(j["b0"].get<double>(), p.b0);
}

}  // namespace
}  // namespace fsmc::io
