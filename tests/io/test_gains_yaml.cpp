#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/gain_fields.hpp"
#include "fsmc/io/gains_yaml.hpp"
#include "fsmc/io/scenario_yaml.hpp"
#include "support/input_error.hpp"

namespace fsmc::io {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path write_temporary(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("fsmc-gains-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p;
}

ControllerGains read_back(const std::string& text, const ControllerGains& before) {
  const fs::path p = write_temporary("roundtrip.yaml", text);
  ControllerGains gains = before;
  load_gains(p.string(), gains);
  fs::remove(p);
  return gains;
}

// Doubles with every kind of mantissa and exponent the gains can take, drawn from the raw bits.
double random_positive(std::mt19937_64& rng, double lo_exponent, double hi_exponent) {
  std::uniform_real_distribution<double> exponent(lo_exponent, hi_exponent);
  return std::pow(10.0, exponent(rng)) * (1.0 + 0x1.0p-52 * static_cast<double>(rng() >> 12));
}

TEST(GainsYaml, WritesThePaperKeysInThePaperOrder) {
  const ControllerGains g = Scenario::paper().gains;
  // The paper's laws and the first baselines; a law registered later writes its own block after them.
  constexpr std::array paper_laws{ControllerKind::classic, ControllerKind::boundary, ControllerKind::fuzzy,
                                  ControllerKind::super_twisting, ControllerKind::pid};
  const std::string text = gains_to_yaml(g, paper_laws, "tuned by a test\n\nsecond line");
  EXPECT_EQ(text,
            "# tuned by a test\n"
            "#\n"
            "# second line\n"
            "controllers:\n"
            "  classic:\n"
            "    surface: {c0: 10000, c1: 200}\n"
            "    k: 0.2\n"
            "    epsilon: 0.1\n"
            "    disturbance_bound: 2000\n"
            "  boundary:\n"
            "    surface: {c0: 10000, c1: 200}\n"
            "    k: 0.2\n"
            "    epsilon: 0.1\n"
            "    disturbance_bound: 2000\n"
            "    phi: 5\n"
            "  fuzzy:\n"
            "    surface: {c0: 10000, c1: 200}\n"
            "    k: 0\n"
            "    input_scale: 0.6\n"
            "    output_scale: 0.4\n"
            "    spread_alpha: 1\n"
            "  super_twisting:\n"
            "    surface: {c0: 10000, c1: 200}\n"
            "    k1: 0.3\n"
            "    k2: 20\n"
            "  pid:\n"
            "    kp: 1500\n"
            "    ki: 30000\n"
            "    kd: 0\n");
}

TEST(GainsYaml, RoundTripsEveryGainBitForBitThroughLoadGains) {
  std::mt19937_64 rng(20240);
  for (int trial = 0; trial < 200; ++trial) {
    ControllerGains g;
    g.classic = {.surface = {.c0 = random_positive(rng, -3, 8), .c1 = random_positive(rng, -3, 5)},
                 .k = random_positive(rng, -9, 1),
                 .epsilon = random_positive(rng, -9, 1),
                 .disturbance_bound = random_positive(rng, -2, 6)};
    g.boundary = {.surface = {.c0 = random_positive(rng, -3, 8), .c1 = random_positive(rng, -3, 5)},
                  .k = random_positive(rng, -9, 1),
                  .epsilon = random_positive(rng, -9, 1),
                  .disturbance_bound = random_positive(rng, -2, 6),
                  .phi = random_positive(rng, -5, 3)};
    g.fuzzy = {.surface = {.c0 = random_positive(rng, -3, 8), .c1 = random_positive(rng, -3, 5)},
               .k = trial % 3 == 0 ? 0.0 : random_positive(rng, -9, 1),
               .input_scale = random_positive(rng, -5, 3),
               .output_scale = random_positive(rng, -5, 3),
               .spread_alpha = random_positive(rng, -0.5, 0.5)};
    g.super_twisting = {.surface = {.c0 = random_positive(rng, -3, 8), .c1 = random_positive(rng, -3, 5)},
                        .k1 = random_positive(rng, -6, 2),
                        .k2 = random_positive(rng, -3, 5)};
    g.pid = {.kp = random_positive(rng, 0, 6), .ki = random_positive(rng, 0, 7), .kd = random_positive(rng, -3, 2)};

    const ControllerGains back = read_back(gains_to_yaml(g, all_controller_kinds), ControllerGains{});
    EXPECT_EQ(back.classic.surface.c0, g.classic.surface.c0);
    EXPECT_EQ(back.classic.surface.c1, g.classic.surface.c1);
    EXPECT_EQ(back.classic.k, g.classic.k);
    EXPECT_EQ(back.classic.epsilon, g.classic.epsilon);
    EXPECT_EQ(back.classic.disturbance_bound, g.classic.disturbance_bound);
    EXPECT_EQ(back.super_twisting.surface.c0, g.super_twisting.surface.c0);
    EXPECT_EQ(back.super_twisting.surface.c1, g.super_twisting.surface.c1);
    EXPECT_EQ(back.super_twisting.k1, g.super_twisting.k1);
    EXPECT_EQ(back.super_twisting.k2, g.super_twisting.k2);
    EXPECT_EQ(back.boundary.surface.c0, g.boundary.surface.c0);
    EXPECT_EQ(back.boundary.surface.c1, g.boundary.surface.c1);
    EXPECT_EQ(back.boundary.k, g.boundary.k);
    EXPECT_EQ(back.boundary.epsilon, g.boundary.epsilon);
    EXPECT_EQ(back.boundary.disturbance_bound, g.boundary.disturbance_bound);
    EXPECT_EQ(back.boundary.phi, g.boundary.phi);
    EXPECT_EQ(back.fuzzy.surface.c0, g.fuzzy.surface.c0);
    EXPECT_EQ(back.fuzzy.surface.c1, g.fuzzy.surface.c1);
    EXPECT_EQ(back.fuzzy.k, g.fuzzy.k);
    EXPECT_EQ(back.fuzzy.input_scale, g.fuzzy.input_scale);
    EXPECT_EQ(back.fuzzy.output_scale, g.fuzzy.output_scale);
    EXPECT_EQ(back.fuzzy.spread_alpha, g.fuzzy.spread_alpha);
    EXPECT_EQ(back.pid.kp, g.pid.kp);
    EXPECT_EQ(back.pid.ki, g.pid.ki);
    EXPECT_EQ(back.pid.kd, g.pid.kd);
  }
}

TEST(GainsYaml, AFileWithOneControllerLeavesTheOthersAsTheyWere) {
  ControllerGains tuned = Scenario::paper().gains;
  tuned.fuzzy.surface.c0 = 12345.678;
  tuned.fuzzy.output_scale = 0.123;
  tuned.classic.k = 0.9;  // not written
  const std::array kinds{ControllerKind::fuzzy};
  const std::string text = gains_to_yaml(tuned, kinds);
  EXPECT_THAT(text, ::testing::Not(HasSubstr("classic")));
  const ControllerGains before = Scenario::paper().gains;
  const ControllerGains back = read_back(text, before);
  EXPECT_EQ(back.fuzzy.surface.c0, 12345.678);
  EXPECT_EQ(back.fuzzy.output_scale, 0.123);
  EXPECT_EQ(back.classic.k, before.classic.k);
  EXPECT_EQ(back.pid.ki, before.pid.ki);
}

TEST(GainsYaml, RefusesGainsTheLawRejectsAndBadLists) {
  ControllerGains g = Scenario::paper().gains;
  g.fuzzy.surface.c1 = -1.0;
  const std::array fuzzy{ControllerKind::fuzzy};
  EXPECT_THAT(test::input_error_of([&] { (void)gains_to_yaml(g, fuzzy); }),
              HasSubstr("controllers.fuzzy.surface.c1"));
  g = Scenario::paper().gains;
  g.pid.kd = std::nan("");
  const std::array pid{ControllerKind::pid};
  EXPECT_THAT(test::input_error_of([&] { (void)gains_to_yaml(g, pid); }), HasSubstr("controllers.pid.kd"));
  const std::array twice{ControllerKind::pid, ControllerKind::pid};
  EXPECT_THAT(test::input_error_of([&] { (void)gains_to_yaml(Scenario::paper().gains, twice); }),
              HasSubstr("listed twice"));
  EXPECT_THAT(test::input_error_of([&] { (void)gains_to_yaml(Scenario::paper().gains, {}); }),
              HasSubstr("no controller"));
}

// core/gain_fields.hpp drives the writer, the reader and the tuner; its rules must be the laws'
// own (validate), and every row must reach the file and come back from it.
TEST(GainsYaml, EveryRowOfTheGainTablesIsWrittenReadBackAndCheckedByItsRule) {
  for (const ControllerKind kind : all_controller_kinds) {
    const std::array kinds{kind};
    const std::string prefix = "controllers." + std::string(to_string(kind)) + ".";
    for (const ControllerGainField& f : controller_gain_fields(kind)) {
      const std::string key = prefix + (f.in_surface ? "surface." : "") + std::string(f.name);
      ControllerGains g = Scenario::paper().gains;
      f.value(g) = 0.125;  // a value no other gain of the paper has
      const std::string text = gains_to_yaml(g, kinds);
      EXPECT_THAT(text, HasSubstr(std::string(f.name) + ": 0.125")) << key;
      ControllerGains back = read_back(text, {});
      EXPECT_EQ(f.value(back), 0.125) << key;

      f.value(g) = -1.0;
      EXPECT_THAT(test::input_error_of([&] { (void)gains_to_yaml(g, kinds); }), HasSubstr(key));
      f.value(g) = 0.0;
      if (f.rule == GainRule::positive) {
        EXPECT_THAT(test::input_error_of([&] { (void)gains_to_yaml(g, kinds); }), HasSubstr(key));
      } else {
        EXPECT_NO_THROW((void)gains_to_yaml(g, kinds)) << key;
      }

      // The reader applies the same rule, and its one line names the file and the key.
      std::string bad = text;
      const std::string written = std::string(f.name) + ": 0.125";
      bad.replace(bad.find(written), written.size(), std::string(f.name) + ": -1");
      const fs::path file = write_temporary("bad-" + std::string(f.name) + ".yaml", bad);
      ControllerGains unused;
      const std::string message = test::input_error_of([&] { load_gains(file.string(), unused); });
      fs::remove(file);
      EXPECT_THAT(message, HasSubstr(file.string())) << key;
      EXPECT_THAT(message, HasSubstr(std::string(f.name))) << key;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace fsmc::io
