// Internal to fsmc::tuning: the helpers every option check and parser of the tuner words its
// errors with.
#pragma once

#include <string>

#include "fsmc/core/errors.hpp"
#include "fsmc/core/format_number.hpp"

namespace fsmc::tuning::detail {

//! Throws InputError(what) unless `ok`.
inline void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

//! A value as a message shows it: the number itself (format_number), as every library's messages.
inline std::string number(double v) { return format_number(v); }

}  // namespace fsmc::tuning::detail
