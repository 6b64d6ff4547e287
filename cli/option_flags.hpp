// The flags of an options struct, from its field table (core/option_fields.hpp): each field that
// has a flag becomes one, bound to the struct's member, so its default is the member's own
// initialiser (shown by --help), its help the table's line, and its values checked by the
// field's rule as the text arrives. A word is read by the enum's table (parse_enum), whose
// error names the flag.
#pragma once

#include <CLI/CLI.hpp>

#include <climits>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>

#include "flag_checks.hpp"
#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/option_fields.hpp"

namespace fsmc::cli {

//! A number that keeps `rule` ("expected a number that is finite and > 0, got 'nan'").
[[nodiscard]] CLI::Validator number_keeping(OptionRule rule);

//! A flag whose value is one of an enum's words, read by its table (parse_enum, whose error names
//! the flag); the help ends with the words, the default shown is the value's own.
template <NamedEnum E>
CLI::Option* add_word_option(CLI::App& app, const std::string& flag, E& value, const std::string& help) {
  return app
      .add_option_function<std::string>(
          flag, [&value, flag](const std::string& text) { value = parse_enum<E>(text, flag); },
          help + ": " + enum_word_list<E>())
      ->default_str(std::string(to_string(value)));
}

namespace detail {

template <class Field>
std::string help_of(const Field& f) {
  std::string help(f.help);
  if (!f.unit.empty()) help += " (" + std::string(f.unit) + ")";
  return help;
}

template <class Field, class Value>
void add_flag_for(CLI::App& app, const Field& f, Value& value) {
  const std::string flag(f.flag);
  if constexpr (std::is_same_v<Value, double>) {
    CLI::Option* o = app.add_option(flag, value, help_of(f))->check(number_keeping(f.rule));
    if (std::isfinite(value)) o->capture_default_str();
  } else if constexpr (std::is_same_v<Value, std::optional<double>>) {
    app.add_option_function<double>(flag, [&value](double v) { value = v; }, help_of(f))->check(number_keeping(f.rule));
  } else if constexpr (std::is_same_v<Value, int>) {
    const std::int64_t lowest = f.rule == OptionRule::at_least_one ? 1 : f.rule == OptionRule::non_negative ? 0 : INT_MIN;
    app.add_option(flag, value, help_of(f))->capture_default_str()->check(whole_in(lowest, INT_MAX));
  } else if constexpr (std::is_same_v<Value, std::uint64_t>) {
    app.add_option(flag, value, help_of(f))->capture_default_str()->check(seed_value());
  } else if constexpr (std::is_same_v<Value, bool>) {
    app.add_flag(flag, value, help_of(f));
  } else {
    static_assert(NamedEnum<Value>, "an options field of a type the flags cannot read");
    add_word_option(app, flag, value, help_of(f));
  }
}

}  // namespace detail

//! Adds a flag for every field of `fields` that has one, bound to `options` (which must outlive
//! the parse).
template <class Options, class... Enums, std::size_t N>
void add_option_flags(CLI::App& app, Options& options, const std::array<OptionField<Options, Enums...>, N>& fields) {
  for (const auto& f : fields) {
    if (f.flag.empty()) continue;
    std::visit([&](auto member) { detail::add_flag_for(app, f, options.*member); }, f.member);
  }
}

}  // namespace fsmc::cli
