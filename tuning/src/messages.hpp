// Internal to fsmc::tuning: the two helpers every option check of the tuner words its errors with.
#pragma once

#include <sstream>
#include <string>

#include "fsmc/core/errors.hpp"

namespace fsmc::tuning::detail {

//! Throws InputError(what) unless `ok`.
inline void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

//! A value as a message shows it: six significant digits ("0.333333", "1e+06").
inline std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace fsmc::tuning::detail
