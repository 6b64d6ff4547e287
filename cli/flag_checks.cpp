#include "flag_checks.hpp"
#include "option_flags.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "fsmc/core/format_number.hpp"
#include "fsmc/core/parse_number.hpp"
#include "fsmc/core/word_list.hpp"

namespace fsmc::cli {

namespace {

std::string got(const std::string& text) { return ", got '" + quoted_excerpt(text) + "'"; }

//! 1000000 rather than 1e+06: a range reads as the numbers a user types.
std::string plain(double value) {
  if (value == std::trunc(value) && std::abs(value) < 1e15) return std::to_string(static_cast<long long>(value));
  return format_number(value);
}

}  // namespace

CLI::Validator finite_in(double low, double high, Lowest lowest) {
  const std::string range = lowest == Lowest::included ? "a number from " + plain(low) + " to " + plain(high)
                                                      : "a number > " + plain(low) + " and <= " + plain(high);
  return CLI::Validator(
      [=](std::string& text) {
        const double value = to_number(text).value_or(std::numeric_limits<double>::quiet_NaN());
        const bool inside =
            std::isfinite(value) && value <= high && (lowest == Lowest::included ? value >= low : value > low);
        return inside ? std::string() : "expected " + range + got(text);
      },
      (lowest == Lowest::included ? "[" : "(") + plain(low) + ", " + plain(high) + "]");
}

CLI::Validator whole_in(std::int64_t low, std::int64_t high) {
  const std::string range = "a whole number from " + std::to_string(low) + " to " + std::to_string(high);
  return CLI::Validator(
      [=](std::string& text) {
        const bool negative = !text.empty() && text[0] == '-';
        const std::optional<std::uint64_t> magnitude = to_whole_number(negative ? text.substr(1) : text);
        if (!magnitude || *magnitude > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
          return "expected " + range + got(text);
        const auto value = static_cast<std::int64_t>(*magnitude) * (negative ? -1 : 1);
        return value >= low && value <= high ? std::string() : "expected " + range + got(text);
      },
      "[" + std::to_string(low) + ", " + std::to_string(high) + "]");
}

CLI::Validator number_keeping(OptionRule rule) {
  const std::string expected = "expected a number that is " + std::string(rule_text(rule));
  return CLI::Validator(
      [=](std::string& text) {
        const std::optional<double> value = to_number(text);
        return value && keeps(rule, *value) ? std::string() : expected + got(text);
      },
      std::string(rule_text(rule)));
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) {
        return to_whole_number(text) ? std::string()
                                           : "expected a whole number from 0 to 18446744073709551615" + got(text);
      },
      "SEED");
}

}  // namespace fsmc::cli
