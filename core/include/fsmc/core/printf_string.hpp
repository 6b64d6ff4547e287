// The one way we print numbers into a message or a report with a chosen precision (format_number
// is for text that must read back exactly): printf's format into a string as long as the text needs.
#pragma once

#include <cstdio>
#include <string>

namespace fsmc {

//! printf_string("%.3g V", 1.2345) == "1.23 V"; any length, never truncated.
template <class... Values>
[[nodiscard]] std::string printf_string(const char* format, Values... values) {
  const int size = std::snprintf(nullptr, 0, format, values...);
  if (size <= 0) return {};
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(text.data(), text.size(), format, values...);
  text.pop_back();
  return text;
}

}  // namespace fsmc
