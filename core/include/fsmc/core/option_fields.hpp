// Each options struct described once, field by field, as gain_fields.hpp describes the gains: the
// member's name (which the JSON key and the Python attribute repeat), the command-line flag that
// sets it, its unit, the values it accepts and one line of help. The table drives the struct's
// validation, its JSON (io and cli walk it with for_each_option), and the command line's flags,
// whose defaults and help come from it and from the struct's own member initialisers, so that no
// default is written twice and a message can name what the user wrote: the member from C++ or
// Python, the flag from the command line.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"
#include "fsmc/core/validation.hpp"

namespace fsmc {

//! The values a field accepts (an optional field is checked only when set).
enum class OptionRule {
  any,                   //!< no check (enums, flags: their type holds them)
  finite,                //!< a finite number
  positive,              //!< finite and > 0
  non_negative,          //!< finite and >= 0
  positive_or_infinite,  //!< > 0, or infinity for "no limit"
  fraction,              //!< in [0, 1]
  step_fraction,         //!< in (0, 1]
  at_least_one,          //!< a whole number >= 1
};

//! "finite and > 0", as the messages say it; `whole` for a field of whole numbers (">= 0").
[[nodiscard]] constexpr std::string_view rule_text(OptionRule rule, bool whole = false) noexcept {
  if (whole && rule == OptionRule::non_negative) return ">= 0";
  if (whole && rule == OptionRule::positive) return "> 0";
  switch (rule) {
    case OptionRule::any: return "any value";
    case OptionRule::finite: return "a finite number";
    case OptionRule::positive: return "finite and > 0";
    case OptionRule::non_negative: return "finite and >= 0";
    case OptionRule::positive_or_infinite: return "> 0 (or infinite for no limit)";
    case OptionRule::fraction: return "in [0, 1]";
    case OptionRule::step_fraction: return "in (0, 1]";
    case OptionRule::at_least_one: return ">= 1";
  }
  return "";
}

//! Whether `value` keeps `rule`.
[[nodiscard]] constexpr bool keeps(OptionRule rule, double value) noexcept {
  switch (rule) {
    case OptionRule::any: return true;
    case OptionRule::finite: return std::isfinite(value);
    case OptionRule::positive: return std::isfinite(value) && value > 0.0;
    case OptionRule::non_negative: return std::isfinite(value) && value >= 0.0;
    case OptionRule::positive_or_infinite: return !std::isnan(value) && value > 0.0;
    case OptionRule::fraction: return value >= 0.0 && value <= 1.0;
    case OptionRule::step_fraction: return value > 0.0 && value <= 1.0;
    case OptionRule::at_least_one: return value >= 1.0;
  }
  return false;
}

//! One field of the options struct `Options`; `Enums` are the enum types its fields hold.
template <class Options, class... Enums>
struct OptionField {
  using Member = std::variant<double Options::*, std::optional<double> Options::*, int Options::*,
                              std::uint64_t Options::*, bool Options::*, Enums Options::*...>;
  std::string_view name;  //!< the member, the JSON key and the Python attribute: "max_evaluations"
  std::string_view flag;  //!< the command line's: "--max-evals"; "" when no flag sets it alone
  std::string_view unit;  //!< "s", "V"; "" for a pure number
  OptionRule rule;
  std::string_view help;  //!< one line, for --help
  Member member;
};

//! Which of its names a message gives a field: the member's (a C++ or Python caller) or the
//! flag's (the command line), so that it names what the user wrote.
enum class FieldNames { member, flag };

template <class Options, class... Enums>
[[nodiscard]] std::string field_name(const OptionField<Options, Enums...>& f, FieldNames names,
                                     const std::string& prefix) {
  if (names == FieldNames::flag && !f.flag.empty()) return std::string(f.flag);
  return prefix.empty() ? std::string(f.name) : prefix + "." + std::string(f.name);
}

//! The field named `name` (a name the table lacks is a programming error: std::logic_error).
template <class Options, class... Enums, std::size_t N>
[[nodiscard]] constexpr const OptionField<Options, Enums...>& option_field(
    const std::array<OptionField<Options, Enums...>, N>& fields, std::string_view name) {
  for (const auto& f : fields)
    if (f.name == name) return f;
  throw std::logic_error("no option field '" + std::string(name) + "'");
}

//! Calls visit(field, value) for each field in the table's order, value the member's reference.
template <class Options, class... Enums, std::size_t N, class Visit>
void for_each_option(Options& options, const std::array<OptionField<Options, Enums...>, N>& fields, Visit&& visit) {
  for (const auto& f : fields) std::visit([&](auto member) { visit(f, options.*member); }, f.member);
}

template <class Options, class... Enums, std::size_t N, class Visit>
void for_each_option(const Options& options, const std::array<OptionField<Options, Enums...>, N>& fields,
                     Visit&& visit) {
  for (const auto& f : fields) std::visit([&](auto member) { visit(f, options.*member); }, f.member);
}

//! Checks every field by its rule, in the table's order: InputError "<name> must be <rule>, got
//! <value>" (the name as `names` asks, with place().key the same) for the first that breaks it.
template <class Options, class... Enums, std::size_t N>
void validate_options(const Options& options, const std::array<OptionField<Options, Enums...>, N>& fields,
                      FieldNames names = FieldNames::member, const std::string& prefix = "") {
  for_each_option(options, fields, [&](const auto& f, const auto& value) {
    using Value = std::remove_cvref_t<decltype(value)>;
    double number = 0.0;
    if constexpr (std::is_same_v<Value, std::optional<double>>) {
      if (!value) return;
      number = *value;
    } else if constexpr (std::is_arithmetic_v<Value> && !std::is_same_v<Value, bool>) {
      number = static_cast<double>(value);
    } else {
      return;  // bool and enums: their type holds them
    }
    if (!keeps(f.rule, number))
      reject(field_name(f, names, prefix), std::string(rule_text(f.rule, std::is_integral_v<Value>)), number);
  });
}

}  // namespace fsmc
