#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fsmc/core/errors.hpp"
#include "fsmc/tuning/parameters.hpp"
#include "support/input_error.hpp"

namespace fsmc::tuning {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

ControllerGains paper_gains() { return Scenario::paper().gains; }

std::vector<std::string> names(const ParameterSpace& space) {
  std::vector<std::string> n;
  for (const Parameter& p : space.parameters()) n.push_back(p.name);
  return n;
}

TEST(ParameterTable, NamesTheGainsOfTheIssueForEveryController) {
  const auto g = paper_gains();
  EXPECT_THAT(names(ParameterSpace(ControllerKind::classic, g)), ElementsAre("c0", "c1", "k", "epsilon"));
  EXPECT_THAT(names(ParameterSpace(ControllerKind::boundary, g)), ElementsAre("c0", "c1", "k", "epsilon", "phi"));
  EXPECT_THAT(names(ParameterSpace(ControllerKind::fuzzy, g)),
              ElementsAre("c0", "c1", "k", "input_scale", "output_scale", "spread_alpha"));
  EXPECT_THAT(names(ParameterSpace(ControllerKind::super_twisting, g)), ElementsAre("c0", "c1", "k1", "k2"));
  EXPECT_THAT(names(ParameterSpace(ControllerKind::pid, g)), ElementsAre("kp", "ki", "kd"));
}

TEST(ParameterTable, EveryRowPointsAtItsOwnGainAndItsDefaultBoxHoldsThePaperGains) {
  for (ControllerKind kind : all_controller_kinds) {
    std::set<const double*> fields;
    for (const ParameterDefinition& d : parameter_table(kind)) {
      ControllerGains g = paper_gains();
      const double before = d.field(g);
      // Writing through the accessor changes exactly that value of the gains.
      d.field(g) = before + 1.0;
      EXPECT_EQ(d.field(g), before + 1.0) << d.name;
      fields.insert(&d.field(g));
      EXPECT_LE(d.lower, before) << to_string(kind) << "." << d.name;
      EXPECT_GE(d.upper, before) << to_string(kind) << "." << d.name;
    }
    ControllerGains g = paper_gains();
    std::set<const double*> distinct;
    for (const ParameterDefinition& d : parameter_table(kind)) distinct.insert(&d.field(g));
    EXPECT_EQ(distinct.size(), parameter_table(kind).size()) << "two rows share a gain";
  }
}

TEST(ParameterSpace, MapsTheUnitBoxOntoTheBoundsLinearlyOrByRatio) {
  const ParameterSpace space(ControllerKind::classic, paper_gains());
  // c0 is log-scaled on [1e2, 1e6]: x = 0.5 is the geometric mean 1e4.
  EXPECT_EQ(space.value_at(0, 0.0), 1e2);
  EXPECT_EQ(space.value_at(0, 1.0), 1e6);
  EXPECT_NEAR(space.value_at(0, 0.5), 1e4, 1e-9);
  EXPECT_NEAR(space.value_at(0, 0.25), 1e3, 1e-10);
  // k is linear on [0, 1].
  EXPECT_DOUBLE_EQ(space.value_at(2, 0.3), 0.3);
  // Out of the box is clamped onto it.
  EXPECT_EQ(space.value_at(0, -1.0), 1e2);
  EXPECT_EQ(space.value_at(2, 7.0), 1.0);
}

TEST(ParameterSpace, CoordinatesAndValuesRoundTrip) {
  const ParameterSpace space(ControllerKind::fuzzy, paper_gains());
  for (std::size_t i = 0; i < space.parameters().size(); ++i)
    for (double x : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0})
      EXPECT_NEAR(space.coordinate_of(i, space.value_at(i, x)), x, 1e-12) << space.parameters()[i].name;
}

TEST(ParameterSpace, TheStartPointGivesBackTheStartingGains) {
  const ControllerGains g = paper_gains();
  const ParameterSpace space(ControllerKind::fuzzy, g);
  const ControllerGains back = space.gains_at(space.start_point());
  EXPECT_NEAR(back.fuzzy.surface.c0, g.fuzzy.surface.c0, 1e-9 * g.fuzzy.surface.c0);
  EXPECT_NEAR(back.fuzzy.surface.c1, g.fuzzy.surface.c1, 1e-12 * g.fuzzy.surface.c1);
  EXPECT_EQ(back.fuzzy.k, g.fuzzy.k);
  EXPECT_NEAR(back.fuzzy.input_scale, g.fuzzy.input_scale, 1e-12);
  EXPECT_NEAR(back.fuzzy.output_scale, g.fuzzy.output_scale, 1e-12);
  EXPECT_NEAR(back.fuzzy.spread_alpha, g.fuzzy.spread_alpha, 1e-12);
  // What the search does not touch stays as given.
  EXPECT_EQ(back.classic.k, g.classic.k);
  EXPECT_EQ(back.pid.kp, g.pid.kp);
}

TEST(ParameterSpace, FixedParametersLeaveTheSearchAndHoldTheirValue) {
  const std::vector<ParameterSetting> settings{{.name = "k", .fixed = 0.05}, {.name = "spread_alpha", .fixed = 1.0}};
  const ParameterSpace space(ControllerKind::fuzzy, paper_gains(), settings);
  EXPECT_EQ(space.free_count(), 4u);
  EXPECT_THAT(space.free_indices(), ElementsAre(0, 1, 3, 4));
  const ControllerGains g = space.gains_at(std::vector<double>{0.0, 1.0, 0.5, 0.5});
  EXPECT_EQ(g.fuzzy.k, 0.05);
  EXPECT_EQ(g.fuzzy.spread_alpha, 1.0);
  EXPECT_EQ(g.fuzzy.surface.c0, 1e2);
  EXPECT_EQ(g.fuzzy.surface.c1, 2000.0);
  const auto values = space.values_at(std::vector<double>{0.0, 1.0, 0.5, 0.5});
  ASSERT_EQ(values.size(), 6u);
  EXPECT_EQ(values[2], 0.05);
}

TEST(ParameterSpace, AStartOutsideTheBoxIsClampedAndReportedAsGivenVersusUsed) {
  const std::vector<ParameterSetting> settings{{.name = "c0", .lower = 2e4, .upper = 1e5}};
  const ParameterSpace space(ControllerKind::classic, paper_gains(), settings);
  const Parameter& c0 = space.parameters()[0];
  EXPECT_EQ(c0.given, 1e4);
  EXPECT_EQ(c0.start, 2e4);
  EXPECT_EQ(space.start_gains().classic.surface.c0, 2e4);
}

TEST(ParameterSpace, SettingsChangeBoundsAndScale) {
  const std::vector<ParameterSetting> settings{{.name = "k", .lower = 0.01, .upper = 0.5, .scale = ParameterScale::log}};
  const ParameterSpace space(ControllerKind::classic, paper_gains(), settings);
  EXPECT_EQ(space.parameters()[2].scale, ParameterScale::log);
  EXPECT_NEAR(space.value_at(2, 0.5), std::sqrt(0.01 * 0.5), 1e-15);
}

TEST(ParameterSpace, RejectsBadSettingsWithOneLineNamingTheParameter) {
  const auto g = paper_gains();
  auto error = [&](std::vector<ParameterSetting> s, ControllerKind kind = ControllerKind::fuzzy) {
    return test::input_error_of([&] { (void)ParameterSpace(kind, g, s); });
  };
  EXPECT_THAT(error({{.name = "c0", .lower = 5e4, .upper = 1e3}}),
              HasSubstr("parameter c0: the lower bound 50000 is above the upper bound 1000"));
  EXPECT_THAT(error({{.name = "c0", .lower = 0.0}}), HasSubstr("parameter c0: the lower bound must be finite and > 0"));
  EXPECT_THAT(error({{.name = "c1", .lower = -1.0}}), HasSubstr("parameter c1: the lower bound"));
  EXPECT_THAT(error({{.name = "k", .upper = -1.0}}), HasSubstr("parameter k: the upper bound"));
  EXPECT_THAT(error({{.name = "k", .scale = ParameterScale::log}}), HasSubstr("a log scale needs a lower bound > 0"));
  EXPECT_THAT(error({{.name = "phi"}}), HasSubstr("'phi' is not a parameter of the fuzzy controller (expected one of c0, c1, k"));
  EXPECT_THAT(error({{.name = "k", .fixed = -0.1}}), HasSubstr("parameter k: the fixed value"));
  EXPECT_THAT(error({{.name = "kp", .fixed = 1}, {.name = "ki", .fixed = 1}, {.name = "kd", .fixed = 1}}, ControllerKind::pid),
              HasSubstr("nothing to tune"));
}

TEST(ParameterSetting, ParsesBoundsScalesAndFixedValues) {
  const ParameterSetting a = parse_parameter_setting("c0=100:1e5:log", false, "--param");
  EXPECT_EQ(a.name, "c0");
  EXPECT_EQ(a.lower, 100.0);
  EXPECT_EQ(a.upper, 1e5);
  EXPECT_EQ(a.scale, ParameterScale::log);
  EXPECT_FALSE(a.fixed);
  const ParameterSetting b = parse_parameter_setting("k=:0.5", false, "--param");
  EXPECT_FALSE(b.lower);
  EXPECT_EQ(b.upper, 0.5);
  EXPECT_FALSE(b.scale);
  const ParameterSetting c = parse_parameter_setting("k=0.25", true, "--fix");
  EXPECT_EQ(c.fixed, 0.25);
  EXPECT_FALSE(c.lower);
}

TEST(ParameterSetting, RejectsMalformedText) {
  EXPECT_THAT(test::input_error_of([] { (void)parse_parameter_setting("c0", false, "--param"); }),
              HasSubstr("--param c0: expected NAME=LOWER:UPPER"));
  EXPECT_THAT(test::input_error_of([] { (void)parse_parameter_setting("c0=1:x", false, "--param"); }),
              HasSubstr("expected a finite number, got 'x'"));
  EXPECT_THAT(test::input_error_of([] { (void)parse_parameter_setting("c0=1:2:cubic", false, "--param"); }),
              HasSubstr("got 'cubic'"));
  EXPECT_THAT(test::input_error_of([] { (void)parse_parameter_setting("k=", true, "--fix"); }),
              HasSubstr("--fix k=: expected NAME=VALUE"));
  EXPECT_THAT(test::input_error_of([] { (void)parse_parameter_setting("k=inf", true, "--fix"); }),
              HasSubstr("expected a finite number"));
}

}  // namespace
}  // namespace fsmc::tuning
