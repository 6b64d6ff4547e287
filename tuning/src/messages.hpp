// Internal to fsmc::tuning: the check the tuner's parsers word their errors with.
#pragma once

#include <string>

#include "fsmc/core/errors.hpp"

namespace fsmc::tuning::detail {

//! Throws InputError(what) unless `ok`.
inline void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}

}  // namespace fsmc::tuning::detail
