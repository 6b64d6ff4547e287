// Internal to fsmc::study: how the report, the verdict and the figures print a number for a
// reader (a chosen precision, unlike core's round-trip format_number) and a controller's name.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "fsmc/core/printf_string.hpp"
#include "fsmc/core/scenario.hpp"

namespace fsmc::study::detail {

//! `x` through a printf format ("%.4g" by default); "n/a" for NaN, the mark of a ratio that
//! cannot be formed.
inline std::string printed(double x, const char* format = "%.4g") {
  return std::isnan(x) ? "n/a" : printf_string(format, x);
}

inline std::string name_of(ControllerKind kind) { return std::string(to_string(kind)); }

}  // namespace fsmc::study::detail
