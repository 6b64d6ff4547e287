// The checks every validator repeats, with one message format:
//   "<field> must be <what>, got <value>"
// Public, not detail: core, identification, tuning and io all validate with them, so that every
// library words a bad value the same way.
#pragma once

#include <cmath>
#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"

namespace fsmc {

//! Throws InputError "<field> must be <expected>, got <got>", with place().key = field; the
//! value as format_number writes it (the number itself, as the user can type it back).
[[noreturn]] inline void reject(const std::string& field, const std::string& expected, double got) {
  throw InputError(field + " must be " + expected + ", got " + format_number(got), field);
}

inline void require_finite(double value, const std::string& field) {
  if (!std::isfinite(value)) reject(field, "a finite number", value);
}

inline void require_positive(double value, const std::string& field) {
  if (!std::isfinite(value) || value <= 0.0) reject(field, "finite and > 0", value);
}

inline void require_non_negative(double value, const std::string& field) {
  if (!std::isfinite(value) || value < 0.0) reject(field, "finite and >= 0", value);
}

//! Positive, or +infinity for "no limit".
inline void require_positive_or_infinite(double value, const std::string& field) {
  if (std::isnan(value) || value <= 0.0) reject(field, "> 0 (or .inf for no limit)", value);
}

}  // namespace fsmc
