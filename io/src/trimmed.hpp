// Internal to fsmc::io: one way every text reader of io cuts the blanks around a piece of text.
#pragma once

#include <string_view>

namespace fsmc::io::detail {

//! `s` without the blanks, tabs and carriage returns around it.
[[nodiscard]] inline std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace fsmc::io::detail
