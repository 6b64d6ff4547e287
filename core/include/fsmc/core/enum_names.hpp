// The words of an enum, written once: a table beside the enum gives to_string, parse_enum and
// the lists that help texts and messages show, for every enum the user can name (in a file, on
// the command line, later from Python). A new value is one row.
//
//   enum class OutputKind { angle, speed };
//   template <> struct EnumNames<OutputKind> {
//     static constexpr std::array<EnumWord<OutputKind>, 2> words{{{OutputKind::angle, "angle"},
//                                                               {OutputKind::speed, "speed"}}};
//   };
//
// A value's first row is its name; further rows for it are aliases parse_enum also accepts (an
// NLopt algorithm's own name). A table may add `static constexpr std::string_view also` to say
// in a parse error what else is accepted. The table lives in the enum's namespace's header, as a
// specialisation in namespace fsmc.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/word_list.hpp"

namespace fsmc {

template <class E>
struct EnumWord {
  E value;
  std::string_view word;
};

//! Specialised beside each enum (see above); no primary definition, so an enum without a table
//! has no to_string.
template <class E>
struct EnumNames;

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires { EnumNames<E>::words; };

namespace detail {

//! Whether row i is the first row of its value (a name, not an alias).
template <NamedEnum E>
constexpr bool is_name_row(std::size_t i) {
  const auto& words = EnumNames<E>::words;
  for (std::size_t j = 0; j < i; ++j)
    if (words[j].value == words[i].value) return false;
  return true;
}

template <NamedEnum E>
constexpr std::size_t value_count() {
  std::size_t n = 0;
  for (std::size_t i = 0; i < EnumNames<E>::words.size(); ++i) n += is_name_row<E>(i) ? 1 : 0;
  return n;
}

}  // namespace detail

//! Every value once, in the table's order.
template <NamedEnum E>
[[nodiscard]] constexpr std::array<E, detail::value_count<E>()> enum_values() {
  std::array<E, detail::value_count<E>()> values{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < EnumNames<E>::words.size(); ++i)
    if (detail::is_name_row<E>(i)) values[n++] = EnumNames<E>::words[i].value;
  return values;
}

//! Every value's name, in the table's order.
template <NamedEnum E>
[[nodiscard]] constexpr std::array<std::string_view, detail::value_count<E>()> enum_words() {
  std::array<std::string_view, detail::value_count<E>()> names{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < EnumNames<E>::words.size(); ++i)
    if (detail::is_name_row<E>(i)) names[n++] = EnumNames<E>::words[i].word;
  return names;
}

//! The value's name ("unknown" for a value outside the table, which a cast can make).
template <NamedEnum E>
[[nodiscard]] constexpr std::string_view to_string(E value) noexcept {
  for (const EnumWord<E>& w : EnumNames<E>::words)
    if (w.value == value) return w.word;
  return "unknown";
}

//! The names joined by `separator`: "angle | speed" for a help text, "angle, speed" for a list.
template <NamedEnum E>
[[nodiscard]] std::string enum_word_list(std::string_view separator = " | ") {
  return join_words(enum_words<E>(), separator, separator);
}

//! The value named `text` (a name or an alias); otherwise InputError
//! "<field>: expected a, b or c, got '<text>'" (the text cut to 40 characters).
template <NamedEnum E>
[[nodiscard]] E parse_enum(std::string_view text, const std::string& field) {
  for (const EnumWord<E>& w : EnumNames<E>::words)
    if (w.word == text) return w.value;
  std::string expected = join_words(enum_words<E>(), ", ", " or ");
  if constexpr (requires { EnumNames<E>::also; }) expected += " " + std::string(EnumNames<E>::also);
  throw InputError(field + ": expected " + expected + ", got '" + quoted_excerpt(text) + "'", field);
}

}  // namespace fsmc
