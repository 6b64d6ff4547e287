#include "flag_checks.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "fsmc/core/format_number.hpp"

namespace fsmc::cli {

namespace {

std::string got(const std::string& text) { return ", got '" + text + "'"; }

//! 1000000 rather than 1e+06: a range reads as the numbers a user types.
std::string plain(double value) {
  if (value == std::trunc(value) && std::abs(value) < 1e15) return std::to_string(static_cast<long long>(value));
  return format_number(value);
}

//! The whole text as an unsigned number in decimal digits (no sign, no blanks, no overflow).
bool decimal_digits(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

CLI::Validator finite_in(double low, double high, Lowest lowest) {
  const std::string range = lowest == Lowest::included ? "a number from " + plain(low) + " to " + plain(high)
                                                      : "a number > " + plain(low) + " and <= " + plain(high);
  return CLI::Validator(
      [=](std::string& text) {
        double value = 0.0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        const bool number = !text.empty() && error == std::errc() && end == text.data() + text.size();
        const bool inside = number && std::isfinite(value) && value <= high &&
                            (lowest == Lowest::included ? value >= low : value > low);
        return inside ? std::string() : "expected " + range + got(text);
      },
      (lowest == Lowest::included ? "[" : "(") + plain(low) + ", " + plain(high) + "]");
}

CLI::Validator whole_in(std::int64_t low, std::int64_t high) {
  const std::string range = "a whole number from " + std::to_string(low) + " to " + std::to_string(high);
  return CLI::Validator(
      [=](std::string& text) {
        const bool negative = !text.empty() && text[0] == '-';
        std::uint64_t magnitude = 0;
        if (!decimal_digits(negative ? text.substr(1) : text, magnitude) ||
            magnitude > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
          return "expected " + range + got(text);
        const auto value = static_cast<std::int64_t>(magnitude) * (negative ? -1 : 1);
        return value >= low && value <= high ? std::string() : "expected " + range + got(text);
      },
      "[" + std::to_string(low) + ", " + std::to_string(high) + "]");
}

CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) {
        std::uint64_t value = 0;
        return decimal_digits(text, value) ? std::string()
                                           : "expected a whole number from 0 to 18446744073709551615" + got(text);
      },
      "SEED");
}

}  // namespace fsmc::cli
