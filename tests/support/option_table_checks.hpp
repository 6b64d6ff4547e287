// Checks of an options table (core/option_fields.hpp) against the struct's own validate(): the
// defaults keep every rule, and each field set to a value its rule refuses is refused under its
// own name, the others left at their defaults. The value refused is chosen from the rule alone
// (0 for "> 0", -1 for ">= 0", 2 for "in [0, 1]"...), not from the code under test.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>

#include "fsmc/core/option_fields.hpp"
#include "support/input_error.hpp"

namespace fsmc::test {

//! A value `rule` refuses; nullopt for a rule that refuses nothing.
[[nodiscard]] inline std::optional<double> value_refused_by(OptionRule rule) {
  switch (rule) {
    case OptionRule::any: return std::nullopt;
    case OptionRule::finite: return std::nan("");
    case OptionRule::positive: return 0.0;
    case OptionRule::non_negative: return -1.0;
    case OptionRule::positive_or_infinite: return 0.0;
    case OptionRule::fraction: return 2.0;
    case OptionRule::step_fraction: return 0.0;
    case OptionRule::at_least_one: return 0.0;
  }
  return std::nullopt;
}

//! `validate(options)` accepts the defaults and refuses each field broken alone, naming
//! `prefix`.<field>; returns how many fields were broken (a table of rules "any" only is 0).
template <class Options, class... Enums, std::size_t N, class Validate>
int expect_each_field_refused_by_name(const std::array<OptionField<Options, Enums...>, N>& fields, Validate&& validate,
                                      const std::string& prefix) {
  EXPECT_NO_THROW(validate(Options{})) << prefix;
  int broken = 0;
  for (const auto& f : fields) {
    const std::optional<double> bad = value_refused_by(f.rule);
    if (!bad) continue;
    Options options;
    bool set = false;
    std::visit(
        [&](auto member) {
          using Value = std::remove_cvref_t<decltype(options.*member)>;
          if constexpr (std::is_same_v<Value, double> || std::is_same_v<Value, std::optional<double>>) {
            options.*member = *bad;
            set = true;
          } else if constexpr (std::is_same_v<Value, int>) {
            options.*member = static_cast<int>(*bad);
            set = true;
          }
        },
        f.member);
    if (!set) continue;
    ++broken;
    EXPECT_THAT(input_error_of([&] { validate(options); }),
                ::testing::StartsWith(prefix + "." + std::string(f.name) + " must be "))
        << f.name;
  }
  return broken;
}

}  // namespace fsmc::test
