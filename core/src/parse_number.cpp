#include "fsmc/core/parse_number.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/word_list.hpp"

namespace fsmc {

std::optional<double> to_number(std::string_view text) noexcept {
  // One '+', and only before a digit, a point or "inf" (from_chars takes no '+' at all).
  if (text.size() > 1 && text.front() == '+' && text[1] != '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::uint64_t> to_whole_number(std::string_view text) noexcept {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos) return std::nullopt;
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

double parse_number(std::string_view text, const std::string& field) {
  const std::optional<double> value = to_number(text);
  if (!value || !std::isfinite(*value))
    throw InputError(field + ": expected a finite number, got '" + quoted_excerpt(text) + "'", field);
  return *value;
}

}  // namespace fsmc
