// The registry (law_registry.hpp) against what each law's own file says: every kind makes its own
// controller, every row of a law's table reaches the gain it names and checks it by its rule, and
// the words, colours and study entries are each one of a kind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "fsmc/core/gain_fields.hpp"
#include "fsmc/core/scenario.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace {

using ::testing::HasSubstr;
using test::input_error_of;

TEST(LawRegistry, EveryKindMakesTheControllerOfItsName) {
  const Scenario scenario = Scenario::paper();
  for (const ControllerKind kind : all_controller_kinds) {
    const auto controller = make_controller(kind, scenario);
    EXPECT_EQ(controller->name(), to_string(kind));
    EXPECT_EQ(controller->clone()->name(), to_string(kind));
  }
}

// What a law says of its u (u_jumps_with_s, which the study's prose reads) is what its controller
// does: u on either side of S = 0, by 1e-10 rad/s^2, from rest on a zero reference, differs by
// 2 (epsilon + D/b0) (about 2 V with the defaults) for a law with sgn(S), by less than 1e-3 V for
// one without (super-twisting's k1 |S|^(1/2) sgn(S) moves by 2 k1 1e-5 V there).
TEST(LawRegistry, AJumpOfUWithTheSignOfSIsWhatTheLawSays) {
  const Scenario scenario = Scenario::paper();
  const auto u_at = [&](ControllerKind kind, double surface) {
    ControlInput in;
    in.state = Eigen::Vector3d(0.0, 0.0, surface);  // e = y on a zero reference: S = e''
    return make_controller(kind, scenario)->compute(in).u;
  };
  for (const ControllerKind kind : all_controller_kinds) {
    const double jump = std::abs(u_at(kind, 1e-10) - u_at(kind, -1e-10));
    if (u_jumps_with_s(kind)) {
      EXPECT_GT(jump, 1.0) << kind;
    } else {
      EXPECT_LT(jump, 1e-3) << kind;
    }
    EXPECT_FALSE(law_title(kind).empty()) << kind;
  }
}

TEST(LawRegistry, TheDefaultsOfEveryLawAreValid) {
  EXPECT_NO_THROW(validate(ControllerGains{}));
  EXPECT_NO_THROW(validate(Scenario::paper().gains));
}

// Every row reaches its own double: writing through one row changes that value only, and the
// law's validate() names exactly that row when it breaks its rule.
TEST(LawRegistry, EveryRowReachesItsOwnGainAndIsCheckedByItsRule) {
  for (const ControllerKind kind : all_controller_kinds) {
    const auto fields = controller_gain_fields(kind);
    ASSERT_FALSE(fields.empty()) << kind;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      ControllerGains gains;
      fields[i].value(gains) = 12345.5;
      for (std::size_t j = 0; j < fields.size(); ++j) {
        ControllerGains fresh;
        EXPECT_EQ(fields[j].value(gains) == 12345.5, i == j) << kind << " " << fields[j].name;
        if (j != i) {
          EXPECT_EQ(fields[j].value(gains), fields[j].value(fresh)) << kind << " " << fields[j].name;
        }
      }
      fields[i].value(gains) = fields[i].rule == GainRule::positive ? 0.0 : -1.0;
      const std::string place = "controllers." + std::string(to_string(kind)) +
                                (fields[i].in_surface ? ".surface." : ".") + std::string(fields[i].name);
      EXPECT_THAT(input_error_of([&] { validate_law_gains(kind, gains); }), HasSubstr(place)) << kind;
      fields[i].value(gains) = std::nan("");
      EXPECT_THAT(input_error_of([&] { validate(gains); }), HasSubstr(place)) << kind;
    }
  }
}

TEST(LawRegistry, TheSurfaceRowsComeFirstAndOnlyWhereTheLawHasASurface) {
  for (const ControllerKind kind : all_controller_kinds) {
    const auto fields = controller_gain_fields(kind);
    const bool sliding = fields.front().in_surface;
    for (std::size_t i = 0; i < fields.size(); ++i)
      EXPECT_EQ(fields[i].in_surface, sliding && i < surface_fields.size()) << kind << " " << fields[i].name;
  }
  EXPECT_FALSE(controller_gain_fields(ControllerKind::pid).front().in_surface);  // pid.hpp: S plays no part
}

TEST(LawRegistry, NamesAndColoursAreEachOneOfAKind) {
  std::set<std::string> names, colours;
  for (const ControllerKind kind : all_controller_kinds) {
    EXPECT_TRUE(names.insert(std::string(to_string(kind))).second) << kind;
    EXPECT_TRUE(colours.insert(std::string(law_colour(kind))).second) << kind;
    for (const StudyVariant& variant : study_variants(kind)) {
      EXPECT_TRUE(names.insert(std::string(variant.name)).second) << variant.name;
      EXPECT_TRUE(colours.insert(std::string(variant.colour)).second) << variant.name;
    }
  }
  EXPECT_EQ(names.count("fuzzy_paper"), 1u);  // registered with the fuzzy law (laws/fuzzy.hpp)
}

}  // namespace
}  // namespace fsmc
