// Internal to fsmc::io: the unit words the record readers accept (--units), each its SI factor.
// The record reader (record_format.cpp) and the reference reader (reference_csv.cpp) share them.
#pragma once

#include <cmath>
#include <optional>
#include <string_view>

#include "fsmc/core/parse_number.hpp"

namespace fsmc::io::detail {

inline constexpr double pi = 3.14159265358979323846;

//! Counts per revolution of "counts:N" or (speed) "counts:N/s"; 0 when `unit` is not of that form.
inline double counts_per_revolution(std::string_view unit, bool speed) {
  constexpr std::string_view prefix = "counts:";
  if (unit.substr(0, prefix.size()) != prefix) return 0.0;
  std::string_view number = unit.substr(prefix.size());
  if (speed) {
    if (number.size() < 2 || number.substr(number.size() - 2) != "/s") return 0.0;
    number.remove_suffix(2);
  }
  const double n = to_number(number).value_or(0.0);
  return n > 0.0 && std::isfinite(n) ? n : 0.0;
}

//! s per unit of t: s, ms, us (or µs).
inline std::optional<double> seconds_per(std::string_view unit) {
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e-3;
  if (unit == "us" || unit == "\xC2\xB5s") return 1e-6;
  return std::nullopt;
}

//! rad per unit of an angle: rad, deg, rev, counts:N.
inline std::optional<double> radians_per(std::string_view unit) {
  if (unit == "rad") return 1.0;
  if (unit == "deg") return pi / 180.0;
  if (unit == "rev") return 2.0 * pi;
  if (const double n = counts_per_revolution(unit, false); n > 0.0) return 2.0 * pi / n;
  return std::nullopt;
}

//! m per unit of a length: m, mm, um (or µm).
inline std::optional<double> metres_per(std::string_view unit) {
  if (unit == "m") return 1.0;
  if (unit == "mm") return 1e-3;
  if (unit == "um" || unit == "\xC2\xB5m") return 1e-6;
  return std::nullopt;
}

}  // namespace fsmc::io::detail
