#include "fsmc/core/format_number.hpp"

#include <charconv>

namespace fsmc {

std::string format_number(double value) {
  char buffer[32];  // the longest shortest-round-trip double is 24 characters
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)error;  // cannot fail with room for 24
  return std::string(buffer, end);
}

}  // namespace fsmc
