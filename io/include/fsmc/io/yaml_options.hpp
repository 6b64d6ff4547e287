// An options struct read from a YAML mapping by its field table (core/option_fields.hpp): the key
// is the field's name, a number is checked by the field's rule as it is read (the error names the
// file, the line and the key), a word by the enum's table; a key left out keeps the member's own
// default, so no default is written in the reader.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "fsmc/core/enum_names.hpp"
#include "fsmc/core/option_fields.hpp"
#include "fsmc/io/yaml_reader.hpp"

namespace fsmc::io {

template <class Options, class... Enums, std::size_t N>
void read_options(YamlSection& section, Options& options, const std::array<OptionField<Options, Enums...>, N>& fields) {
  for_each_option(options, fields, [&](const auto& f, auto& value) {
    const std::string key(f.name);
    section.allow(key);
    if (!section.has(key)) return;
    using Value = std::remove_cvref_t<decltype(value)>;
    if constexpr (std::is_same_v<Value, double> || std::is_same_v<Value, std::optional<double>>) {
      value = section.number(key, f.rule);
    } else if constexpr (std::is_same_v<Value, int>) {
      value = section.integer(key);
      if (!keeps(f.rule, value)) section.fail(key, "expected a whole number " + std::string(rule_text(f.rule, true)) +
                                                       ", got " + std::to_string(value));
    } else if constexpr (NamedEnum<Value>) {
      value = section.word(key, [](const std::string& text, const std::string& field) { return parse_enum<Value>(text, field); });
    } else {
      // std::visit instantiates every member type of the table's variant; a table that puts a
      // seed or a flag in a YAML section needs its reader here first.
      throw std::logic_error("read_options: no YAML reader for the field '" + key + "'");
    }
  });
}

}  // namespace fsmc::io
