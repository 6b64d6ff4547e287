// The options tables (core/option_fields.hpp) on a struct of the test's own: each rule by its
// edges, the first broken field named as the caller asks (member or flag), the fields walked in
// the table's order with their values, and an optional field checked only when set.
#include "fsmc/core/option_fields.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "fsmc/core/enum_names.hpp"
#include "support/input_error.hpp"

namespace fsmc {
namespace option_test {
enum class Mode { fast, exact };
struct Options {
  Mode mode = Mode::exact;
  int budget = 10;
  double share = 0.5;
  double time_s = std::numeric_limits<double>::infinity();
  std::optional<double> goal;
  bool verbose = false;
};
}  // namespace option_test

template <>
struct EnumNames<option_test::Mode> {
  using M = option_test::Mode;
  static constexpr std::array<EnumWord<M>, 2> words{{{M::fast, "fast"}, {M::exact, "exact"}}};
};

namespace {

using option_test::Mode;
using option_test::Options;

constexpr std::array<OptionField<Options, Mode>, 6> fields{{
    {"mode", "--mode", "", OptionRule::any, "How", &Options::mode},
    {"budget", "--budget", "", OptionRule::at_least_one, "How many", &Options::budget},
    {"share", "", "", OptionRule::fraction, "How much", &Options::share},
    {"time_s", "--time", "s", OptionRule::positive_or_infinite, "How long", &Options::time_s},
    {"goal", "--goal", "V", OptionRule::positive, "How far", &Options::goal},
    {"verbose", "--verbose", "", OptionRule::any, "How loud", &Options::verbose},
}};

TEST(OptionFields, EachRuleHoldsAtItsEdges) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(keeps(OptionRule::positive, 1e-300));
  EXPECT_FALSE(keeps(OptionRule::positive, 0.0));
  EXPECT_FALSE(keeps(OptionRule::positive, inf));
  EXPECT_TRUE(keeps(OptionRule::non_negative, 0.0));
  EXPECT_FALSE(keeps(OptionRule::non_negative, -0.1));
  EXPECT_TRUE(keeps(OptionRule::positive_or_infinite, inf));
  EXPECT_FALSE(keeps(OptionRule::positive_or_infinite, nan));
  EXPECT_TRUE(keeps(OptionRule::fraction, 0.0));
  EXPECT_TRUE(keeps(OptionRule::fraction, 1.0));
  EXPECT_FALSE(keeps(OptionRule::fraction, nan));
  EXPECT_FALSE(keeps(OptionRule::step_fraction, 0.0));
  EXPECT_TRUE(keeps(OptionRule::step_fraction, 1.0));
  EXPECT_FALSE(keeps(OptionRule::at_least_one, 0.0));
  EXPECT_FALSE(keeps(OptionRule::finite, -inf));
  EXPECT_TRUE(keeps(OptionRule::any, nan));
}

TEST(OptionFields, TheDefaultsPassAndTheFirstBrokenFieldIsNamedAsTheCallerAsks) {
  EXPECT_NO_THROW(validate_options(Options{}, fields));
  Options bad;
  bad.budget = 0;
  bad.share = 2.0;
  EXPECT_EQ(test::input_error_of([&] { validate_options(bad, fields); }), "budget must be >= 1, got 0");
  EXPECT_EQ(test::input_error_of([&] { validate_options(bad, fields, FieldNames::flag); }),
            "--budget must be >= 1, got 0");
  bad.budget = 1;
  // A field without a flag keeps its member's name, under the caller's prefix.
  EXPECT_EQ(test::input_error_of([&] { validate_options(bad, fields, FieldNames::flag, "search"); }),
            "search.share must be in [0, 1], got 2");
  try {
    validate_options(bad, fields, FieldNames::member, "search");
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().key, "search.share");
  }
}

TEST(OptionFields, AnOptionalFieldIsCheckedOnlyWhenSet) {
  Options o;
  EXPECT_NO_THROW(validate_options(o, fields));
  o.goal = -1.0;
  EXPECT_EQ(test::input_error_of([&] { validate_options(o, fields, FieldNames::flag); }),
            "--goal must be finite and > 0, got -1");
}

TEST(OptionFields, TheFieldsAreWalkedInTheTablesOrderWithTheirValues) {
  Options o;
  o.budget = 7;
  std::vector<std::string> seen;
  for_each_option(o, fields, [&](const auto& f, const auto& value) {
    using Value = std::remove_cvref_t<decltype(value)>;
    std::string text(f.name);
    if constexpr (std::is_same_v<Value, int>) text += "=" + std::to_string(value);
    if constexpr (std::is_same_v<Value, Mode>) text += "=" + std::string(to_string(value));
    seen.push_back(text);
  });
  EXPECT_THAT(seen, ::testing::ElementsAre("mode=exact", "budget=7", "share", "time_s", "goal", "verbose"));
  // Through the reference, a walk can also set.
  for_each_option(o, fields, [](const auto&, auto& value) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(value)>, int>) value = 3;
  });
  EXPECT_EQ(o.budget, 3);
  EXPECT_EQ(option_field(fields, "time_s").unit, "s");
  EXPECT_THROW((void)option_field(fields, "nothing"), std::logic_error);
}

}  // namespace
}  // namespace fsmc
