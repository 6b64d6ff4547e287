// Internal to fsmc::tuning: the helpers every option check and parser of the tuner words its
// errors with.
#pragma once

#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/printf_string.hpp"

namespace fsmc::tuning::detail {

//! Throws InputError(what) unless `ok`.
inline void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

//! A value as a message shows it: six significant digits ("0.333333", "1e+06").
inline std::string number(double v) { return printf_string("%g", v); }

}  // namespace fsmc::tuning::detail
