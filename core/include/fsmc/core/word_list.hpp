// Lists of words in a message or a help text, and the user's text quoted back in a message: one
// way each, so that every message reads alike ("a, b or c", "a | b | c", "'a long cell...'").
#pragma once

#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>

namespace fsmc {

//! The words joined by `separator`, the last two by `last` ("a, b and c" with ", " and " and ").
template <class Words>
[[nodiscard]] std::string join_words(const Words& words, std::string_view separator = ", ",
                                     std::string_view last = " and ") {
  std::string text;
  std::size_t i = 0;
  const std::size_t n = std::size(words);
  for (const auto& w : words) {
    if (i > 0) text += i + 1 == n ? last : separator;
    text += std::string_view(w);
    ++i;
  }
  return text;
}

//! The user's text as a message quotes it: whole up to 40 characters, else its first 37 and
//! "...", so that one bad cell or line cannot make a message nobody reads.
[[nodiscard]] inline std::string quoted_excerpt(std::string_view text) {
  constexpr std::size_t longest = 40;
  return text.size() <= longest ? std::string(text) : std::string(text.substr(0, longest - 3)) + "...";
}

}  // namespace fsmc
