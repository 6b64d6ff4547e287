// Internal to fsmc::tuning: the helpers every option check and parser of the tuner words its
// errors with.
#pragma once

#include <iterator>
#include <string>
#include <string_view>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/printf_string.hpp"

namespace fsmc::tuning::detail {

//! Throws InputError(what) unless `ok`.
inline void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

//! The accepted words of a parser's message, "a, b or c" (in the range's order).
template <class Words>
std::string one_of(const Words& words) {
  std::string text;
  std::size_t i = 0;
  const std::size_t n = std::size(words);
  for (std::string_view w : words) {
    text += i == 0 ? "" : (i + 1 == n ? " or " : ", ");
    text += w;
    ++i;
  }
  return text;
}

//! Throws InputError "<field>: expected <the words>, got '<text>'", the message of every parse_X.
[[noreturn]] inline void unknown_word(const std::string& field, const std::string& words, std::string_view text) {
  throw InputError(field + ": expected " + words + ", got '" + std::string(text) + "'");
}

//! A value as a message shows it: six significant digits ("0.333333", "1e+06").
inline std::string number(double v) { return printf_string("%g", v); }

}  // namespace fsmc::tuning::detail
